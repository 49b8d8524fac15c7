// Files by name, against the full readers and hand-made expectations:
// - configuration_dimension reads a file's dimension from its header alone, and it is the
//   dimension the full reader (read_configuration) finds: for files jampack writes (LAMMPS data
//   and extended XYZ, 2D and 3D, BD/PD/mono) and for hand-written headers with and without
//   jampack's keys, where the reader's rule is the only one (LAMMPS: the key/value pairs after the
//   word `jampack`; extended XYZ: the dim key, its value quoted or not); a missing file is refused with invalid_input naming the path;
// - sample_path: one sample keeps the path, else `_k` before the extension or at the end, a dot
//   in a directory name is not an extension, and the names of all samples are distinct.

#include <doctest/doctest.h>

#include "support/records.hpp"

#include <set>
#include <string>

using namespace jt;

namespace {

/// A small 2D or 3D LAMMPS data file with the given title line.
std::string lammps_text(const std::string& title, int dim) {
  std::string t = title + "\n\n2 atoms\n1 atom types\n\n0 10 xlo xhi\n0 10 ylo yhi\n";
  t += dim == 3 ? "0 10 zlo zhi\n" : "-0.5 0.5 zlo zhi\n";
  t += "\nAtoms # sphere\n\n";
  t += dim == 3 ? "1 1 1 1 1 1 1\n2 1 1 1 3 3 3\n" : "1 1 1 1 1 1 0\n2 1 1 1 3 3 0\n";
  return t;
}

std::string xyz_text(const std::string& comment_keys, int dim) {
  std::string t = "2\nLattice=\"10 0 0 0 10 0 0 0 10\" Properties=species:S:1:pos:R:3:radius:R:1 " + comment_keys + "\n";
  t += dim == 3 ? "A 1 1 1 0.5\nA 3 3 3 0.5\n" : "A 1 1 0 0.5\nA 3 3 0 0.5\n";
  return t;
}

}  // namespace

TEST_CASE("configuration_dimension of every file jampack writes is the dimension its reader finds") {
  scratch_dir dir;
  int n = 0;
  for (record_sizes kind : {record_sizes::bd, record_sizes::pd, record_sizes::mono})
    for (const char* ext : {".data", ".xyz", ".lmp"}) {
      const std::string p2 = dir.file("c" + std::to_string(++n) + ext), p3 = dir.file("c" + std::to_string(++n) + ext);
      write_configuration(p2, hard_record<2, double>(kind, 20, 0.25, std::uint64_t(n)));
      write_configuration(p3, hard_record<3, double>(kind, 20, 0.25, std::uint64_t(n)));
      CAPTURE(p2);
      CHECK(configuration_dimension(p2) == 2);
      CHECK(configuration_dimension(p2) == read_configuration<double>(p2).dim);
      CHECK(configuration_dimension(p3) == 3);
      CHECK(configuration_dimension(p3) == read_configuration<double>(p3).dim);
    }
}

TEST_CASE("configuration_dimension of hand-written headers agrees with the full reader") {
  scratch_dir dir;
  struct header {
    const char* text;
    int dim;  // the file's real dimension (its box and coordinates)
  };
  int n = 0;
  for (const header h : {header{"LAMMPS data file: jampack dim 2 sizes bd strain 0", 2},
                         header{"LAMMPS data file: jampack dim 3", 3}, header{"LAMMPS data file from elsewhere", 3},
                         header{"jampack sizes pd dim 2", 2},
                         // jampack's keys are the pairs after the word `jampack`, nothing else
                         header{"a 2D run from elsewhere, dim 2", 3}, header{"LAMMPS dim 2 jampack dim 3", 3},
                         header{"jampack sizes dim strain 0", 3}}) {
    const std::string path = dir.file("h" + std::to_string(++n) + ".data");
    write_text(path, lammps_text(h.text, h.dim));
    const std::string text = h.text;
    CAPTURE(text);
    const int full = read_configuration<double>(path).dim;
    CHECK(full == h.dim);
    CHECK(configuration_dimension(path) == full);
  }
  for (const header h : {header{"dim=2 sizes=bd", 2}, header{"pbc=\"T T T\" dim=3", 3}, header{"pbc=\"T T T\"", 3},
                         header{"dim=\"2\"", 2},  // a quoted value, as extended XYZ allows
                         header{"note=\"not dim=2\" dim=3", 3}}) {
    const std::string path = dir.file("h" + std::to_string(++n) + ".xyz");
    write_text(path, xyz_text(h.text, h.dim));
    const std::string text = h.text;
    CAPTURE(text);
    const int full = read_configuration<double>(path).dim;
    CHECK(full == h.dim);
    CHECK(configuration_dimension(path) == full);
  }
}

TEST_CASE("configuration_dimension refuses a missing file, naming its path") {
  scratch_dir dir;
  const std::string path = dir.file("absent.data");
  CHECK_THROWS_WITH_AS((void)configuration_dimension(path), doctest::Contains(path.c_str()), invalid_input);
}

TEST_CASE("sample_path: one sample keeps the path, else _k before the extension or at the end, all distinct") {
  CHECK(sample_path("out.data", 0, 1) == "out.data");
  CHECK(sample_path("out.data", 3, 5) == "out_3.data");
  CHECK(sample_path("runs/out.xyz", 0, 2) == "runs/out_0.xyz");
  CHECK(sample_path("out", 2, 3) == "out_2");
  CHECK(sample_path("run.v1/out", 1, 2) == "run.v1/out_1");  // the dot of a directory is no extension
  CHECK(sample_path("a.b.data", 4, 9) == "a.b_4.data");      // the last dot is the extension
  CHECK(sample_path("out.data", 12, 20) == "out_12.data");
  // the extension survives, so the format dispatch (.xyz) is the one the user asked for
  CHECK(sample_path("c.xyz", 7, 8).ends_with(".xyz"));
  for (const char* base : {"out.data", "out", "d.x/out", "./out.xyz"}) {
    std::set<std::string> names;
    for (int k = 0; k < 100; ++k) names.insert(sample_path(base, k, 100));
    CAPTURE(base);
    CHECK(names.size() == 100);
  }
}
