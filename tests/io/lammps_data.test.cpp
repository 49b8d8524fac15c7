// LAMMPS data files (atom_style sphere, triclinic box). jampack's own files read back bit for
// bit in double and long double, 2D and 3D, BD (types 1 small, 2 large), PD and mono; a file laid
// out the way LAMMPS and people write them (comments, blank lines, Masses, atoms out of id order,
// image flags, a Velocities section after Atoms) is read as LAMMPS reads it; malformed and
// truncated files throw jampack::invalid_input naming the offending value; a failed write throws
// and leaves nothing on disk.

#include <doctest/doctest.h>

#include "support/cases.hpp"
#include "support/records.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>
#include "support/scalars.hpp"

using namespace jt;

namespace {

/// Energy of a record's configuration (its box, diameters and coordinates) in a fresh scene.
template <int Dim, class S>
S record_energy(const configuration_record<S>& r) {
  scene s(harmonic<S>{}, sizes_of(r), box_of<Dim, S>(r), all_pairs{});
  return s.energy(positions_of<Dim, S>(r));
}

template <int Dim, class S>
void check_round_trip(record_sizes kind, S strain, std::uint64_t seed) {
  CAPTURE(Dim);
  CAPTURE(int(kind));
  CAPTURE(strain);
  const auto r = hard_record<Dim, S>(kind, 40, strain, seed);
  scratch_dir dir;
  const std::string path = dir.file("config.data");
  write_lammps_data(path, r);
  const auto back = read_lammps_data<S>(path);
  check_same_record(r, back);
  // the same through the text functions and the dispatch on the extension
  check_same_record(r, parse_lammps_data<S>(lammps_data_text(r)));
  check_same_record(r, read_configuration<S>(path));
  // and so the same physics: the box rebuilt from the strain has the same tilt
  const auto box = box_of<Dim, S>(back);
  CHECK(same_bits(box.tilt(), r.tilt));
  CHECK(same_bits(box.strain(), r.strain));
  CHECK(same_bits(record_energy<Dim, S>(back), record_energy<Dim, S>(r)));
  CHECK(dir.entries() == std::vector<std::string>{"config.data"});  // no partial file left
}

}  // namespace

TEST_CASE_TEMPLATE("LAMMPS data files read back every coordinate, diameter, length, tilt and strain bit for bit", S,
                   JT_EVERY_SCALAR) {
  std::uint64_t seed = 1;
  for (record_sizes kind : {record_sizes::bd, record_sizes::pd, record_sizes::mono})
    for (S strain : {S(0), S(0.3), S(-0.5), S(7.3), S(0.1) / S(3)}) {
      check_round_trip<2, S>(kind, strain, ++seed);
      check_round_trip<3, S>(kind, strain, ++seed);
    }
}

namespace {

/// The whitespace-separated columns of the lines of the Atoms section.
std::vector<std::vector<std::string>> atom_lines(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::vector<std::vector<std::string>> out;
  bool in_atoms = false;
  while (std::getline(in, line)) {
    std::istringstream w(line);
    std::vector<std::string> cols;
    for (std::string t; w >> t;) cols.push_back(t);
    if (cols.empty()) continue;
    if (cols[0] == "Atoms") {
      in_atoms = true;
      continue;
    }
    if (in_atoms) out.push_back(cols);
  }
  return out;
}

}  // namespace

TEST_CASE_TEMPLATE("jampack's LAMMPS files give BD types 1 (small) and 2 (large) and every particle mass 1", S, JT_EVERY_SCALAR) {
  for (int dim : {2, 3}) {
    CAPTURE(dim);
    const auto r = dim == 2 ? hard_record<2, S>(record_sizes::bd, 30, S(0.2), 5)
                            : hard_record<3, S>(record_sizes::bd, 30, S(0.2), 6);
    const std::string text = lammps_data_text(r);
    CHECK(text.find("\n2 atom types\n") != std::string::npos);
    const auto lines = atom_lines(text);
    REQUIRE(lines.size() == 30);
    int small = 0, large = 0;
    for (const auto& cols : lines) {
      REQUIRE(cols.size() == 7);
      S d{}, rho{};
      REQUIRE(detail::parse_scalar(cols[2], d));
      REQUIRE(detail::parse_scalar(cols[3], rho));
      CHECK(cols[1] == (d == S(1) ? "1" : "2"));
      small += d == S(1);
      large += d == S(7) / S(5);
      // mass = density x particle volume; in 2D the density is per area (as LAMMPS reads 2D spheres)
      const S pi = jampack::pi<S>();
      const S vol = dim == 3 ? pi / 6 * d * d * d : pi / 4 * d * d;
      CHECK(rho * vol == doctest::Approx(1.0).epsilon(1e-15));
    }
    CHECK(small + large == 30);
    CHECK(small > 0);
    CHECK(large > 0);
  }
}

TEST_CASE_TEMPLATE("a LAMMPS data file laid out as LAMMPS writes it is read correctly", S, JT_EVERY_SCALAR) {
  SUBCASE("3D: comments, blank lines, Masses, atoms out of order, image flags, Velocities") {
    const std::string text =
        "LAMMPS data file via write_data, version 2 Aug 2023, timestep = 5000, units = lj\n"
        "\n"
        "# a comment between header lines\n"
        "4 atoms\n"
        "2 atom types   # two species\n"
        "\n"
        "-2.5 7.5 xlo xhi\n"
        "0 8 ylo yhi\n"
        "-1 11 zlo zhi\n"
        "0 1.5 0 xy xz yz\n"
        "\n"
        "Masses\n"
        "\n"
        "1 1\n"
        "2 1\n"
        "\n"
        "Atoms # sphere\n"
        "\n"
        "3 2 1.4 0.69606 1.25 2.5 3.75 0 0 0\n"
        "\n"
        "1 1 1 1.90986 -2.25 0.5 -0.75 1 0 0\n"
        "# a comment inside the section\n"
        "4 2 1.4 0.69606 7.25 7.75 10.5 0 -1 1\n"
        "2 1 1 1.90986 0 0 0 -1 2 -1\n"
        "\n"
        "Velocities\n"
        "\n"
        "1 0.1 0 0 0 0 0\n"
        "2 0 0.2 0 0 0 0\n"
        "3 0 0 0.3 0 0 0\n"
        "4 0 0 0 0 0 0\n";
    const auto r = parse_lammps_data<S>(text);
    CHECK(r.dim == 3);
    CHECK(r.size() == 4);
    CHECK(r.lengths[0] == S(10));
    CHECK(r.lengths[1] == S(8));
    CHECK(r.lengths[2] == S(12));
    CHECK(r.tilt == S(1.5));
    CHECK(r.strain == S(0.125));  // tilt / L_z when the file does not carry jampack's strain
    CHECK(r.types == std::vector<int>{1, 1, 2, 2});
    CHECK(r.diameters == std::vector<S>{S(1), S(1), S(7) / S(5), S(7) / S(5)});
    // unwrapped through the triclinic cell vectors a = (10,0,0), b = (0,8,0), c = (1.5,0,12),
    // relative to the origin (xlo, ylo, zlo)
    const std::vector<S> expected = {
        S(10.25), S(0.5),  S(0.25),   // 1: x - xlo + 1 a
        S(-9),    S(16),   S(-11),    // 2: x - xlo - a + 2 b - c
        S(3.75),  S(2.5),  S(4.75),   // 3: x - xlo
        S(11.25), S(-0.25), S(23.5),  // 4: x - xlo - b + c
    };
    CHECK(r.coords == expected);
  }
  SUBCASE("2D, with jampack's metadata line: dim, sizes and the accumulated strain") {
    const std::string text =
        "LAMMPS data file: jampack dim 2 sizes bd strain 9.125\n"
        "\n"
        "3 atoms\n"
        "2 atom types\n"
        "0 4 xlo xhi\n"
        "0 8 ylo yhi\n"
        "-0.5 0.5 zlo zhi\n"
        "1 0 0 xy xz yz\n"
        "\n"
        "Atoms # sphere\n"
        "\n"
        "2 2 1.4 0.6496 1 2 0\n"
        "1 1 1 1.2732 0.5 7.5 0 0 -1 0\n"
        "3 1 1 1.2732 3.5 0.25 0\n";
    const auto r = parse_lammps_data<S>(text);
    CHECK(r.dim == 2);
    CHECK(r.sizes_label == "bd");
    CHECK(r.strain == S(9.125));  // kept, although the tilt only knows it modulo L_x / L_y
    CHECK(r.tilt == S(1));
    CHECK(r.lengths[0] == S(4));
    CHECK(r.lengths[1] == S(8));
    CHECK(r.coords == std::vector<S>{S(-0.5), S(-0.5), S(1), S(2), S(3.5), S(0.25)});
    CHECK(r.types == std::vector<int>{1, 2, 1});
    // the box of the record: 9.125 * 8 = 73 = 1 modulo 4
    const auto box = box_of<2, S>(r);
    CHECK(box.tilt() == S(1));
    CHECK(box.strain() == S(9.125));
  }
}

namespace {

const char* const valid_3d =
    "LAMMPS data file: jampack dim 3 sizes pd strain 0.25\n"
    "\n"
    "3 atoms\n"
    "1 atom types\n"
    "\n"
    "0 10 xlo xhi\n"
    "0 10 ylo yhi\n"
    "0 10 zlo zhi\n"
    "0 2.5 0 xy xz yz\n"
    "\n"
    "Atoms # sphere\n"
    "\n"
    "1 1 1.1 1.43 1 2 3\n"
    "2 1 0.9 2.62 4 5 6\n"
    "3 1 1.3 0.87 7 8 9\n";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  REQUIRE_MESSAGE(p != std::string::npos, from);
  return text.replace(p, from.size(), to);
}

struct bad_case {
  const char* what;
  std::string text;
  const char* message;  // a piece of the message that names the value
};

}  // namespace

TEST_CASE_TEMPLATE("malformed LAMMPS data throws invalid_input naming the offending value", S, JT_EVERY_SCALAR) {
  const std::string ok = valid_3d;
  REQUIRE(parse_lammps_data<S>(ok).size() == 3);
  const std::vector<bad_case> cases = {
      {"no Atoms section", ok.substr(0, ok.find("Atoms")), "no Atoms section"},
      {"truncated Atoms section", ok.substr(0, ok.find("3 1 1.3")), "file ends after 2 of 3 atoms"},
      {"duplicate id", replaced(ok, "3 1 1.3", "2 1 1.3"), "atom id 2 appears twice"},
      {"id out of range", replaced(ok, "3 1 1.3", "7 1 1.3"), "atom id '7' is not in 1..3"},
      {"id not an integer", replaced(ok, "3 1 1.3", "three 1 1.3"), "atom id 'three'"},
      {"diameter zero", replaced(ok, "2 1 0.9", "2 1 0"), "diameter of atom 2 is 0"},
      {"diameter negative", replaced(ok, "2 1 0.9", "2 1 -1.5"), "diameter of atom 2 is -1.5"},
      {"diameter not finite", replaced(ok, "2 1 0.9", "2 1 inf"), "diameter is inf"},
      {"coordinate inf", replaced(ok, "4 5 6", "4 inf 6"), "coordinate is inf"},
      {"coordinate nan", replaced(ok, "4 5 6", "4 5 nan"), "coordinate is nan"},
      {"coordinate overflow", replaced(ok, "4 5 6", "1e99999 5 6"), "coordinate is 1e99999"},
      {"coordinate not a number", replaced(ok, "4 5 6", "4 5.0.1 6"), "coordinate '5.0.1' is not a number"},
      {"too few columns", replaced(ok, "4 5 6", "4 5"), "atom line has 6 columns"},
      {"type zero", replaced(ok, "2 1 0.9", "2 0 0.9"), "atom type '0'"},
      {"image flag not an integer", replaced(ok, "7 8 9", "7 8 9 0 1.5 0"), "image flag '1.5'"},
      {"atom count not a count", replaced(ok, "3 atoms", "three atoms"), "atom count 'three'"},
      {"atom count negative", replaced(ok, "3 atoms", "-3 atoms"), "atom count '-3'"},
      {"no atom count", replaced(ok, "3 atoms\n", ""), "'atoms' count"},
      {"empty box extent", replaced(ok, "0 10 ylo yhi", "5 5 ylo yhi"), "box extent ylo 5 yhi 5 is empty"},
      {"inverted box extent", replaced(ok, "0 10 ylo yhi", "10 0 ylo yhi"), "box extent ylo 10 yhi 0 is empty"},
      {"box bound not finite", replaced(ok, "0 10 zlo zhi", "0 nan zlo zhi"), "zhi is nan"},
      {"missing box extent", replaced(ok, "0 10 zlo zhi\n", ""), "box extent along axis 2 is missing"},
      {"tilt yz", replaced(ok, "0 2.5 0 xy", "0 2.5 0.5 xy"), "tilt yz is 0.5"},
      {"tilt not a number", replaced(ok, "0 2.5 0 xy", "0 2,5 0 xy"), "xz '2,5' is not a number"},
      {"3D file sheared in xy", replaced(ok, "0 2.5 0 xy", "1.5 2.5 0 xy"), "tilt xy = 1.5"},
      {"atom style", replaced(ok, "Atoms # sphere", "Atoms # atomic"), "atomic"},
      {"strain not a number", replaced(ok, "strain 0.25", "strain 0.2.5"), "strain '0.2.5' is not a number"},
      {"strain not finite", replaced(ok, "strain 0.25", "strain -inf"), "strain is -inf"},
      {"empty file", "", "not a LAMMPS data file"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.what);
    CHECK_THROWS_WITH_AS(parse_lammps_data<S>(c.text, "bad.data"), doctest::Contains(c.message), invalid_input);
    // the message says which file
    CHECK_THROWS_WITH_AS(parse_lammps_data<S>(c.text, "bad.data"), doctest::Contains("bad.data"), invalid_input);
  }
  // a 2D file whose tilt is not xy
  const std::string two_d = replaced(replaced(ok, "dim 3", "dim 2"), "0 10 zlo zhi", "-0.5 0.5 zlo zhi");
  CHECK_THROWS_WITH_AS(parse_lammps_data<S>(two_d), doctest::Contains("2D file with tilt xz = 2.5"), invalid_input);
  // diameters <= 0 and non-finite coordinates are reported with the line they are on
  CHECK_THROWS_WITH_AS(parse_lammps_data<S>(replaced(ok, "2 1 0.9", "2 1 -1.5"), "bad.data"),
                       doctest::Contains("bad.data:14:"), invalid_input);
}

// LAMMPS itself reads exactly the declared number of atom lines and then expects a section
// keyword; an extra atom line is an error there ("Unknown identifier in data file"). A file that
// holds more atoms than it declares is malformed (its count or its atoms are wrong).
TEST_CASE_TEMPLATE("a LAMMPS Atoms section with more atoms than the count throws invalid_input", S, JT_EVERY_SCALAR) {
  std::string extra = valid_3d;  // appended, not operator+ on a temporary: GCC 12 warns falsely there (-Warray-bounds)
  extra += "4 1 1.2 1.1 2 2 2\n";
  CHECK_THROWS_AS(parse_lammps_data<S>(extra, "extra.data"), invalid_input);
}

TEST_CASE_TEMPLATE("a LAMMPS data file cut short anywhere before its last value throws invalid_input", S, JT_EVERY_SCALAR) {
  for (int dim : {2, 3}) {
    const auto r = dim == 2 ? hard_record<2, S>(record_sizes::bd, 4, S(0.7), 3)
                            : hard_record<3, S>(record_sizes::pd, 4, S(7.3), 4);
    const std::string text = lammps_data_text(r);
    REQUIRE_NOTHROW(parse_lammps_data<S>(text));
    const std::size_t last = last_token_start(text);
    REQUIRE(last > text.size() / 2);
    int accepted = 0;
    for (std::size_t cut = 0; cut <= last; ++cut) {
      try {
        (void)parse_lammps_data<S>(text.substr(0, cut), "cut.data");
        if (++accepted <= 3) {
          CAPTURE(cut);
          CAPTURE(text.substr(0, cut));
          FAIL_CHECK("a truncated file was accepted");
        }
      } catch (const invalid_input& e) {
        if (std::string(e.what()).find("cut.data") == std::string::npos) FAIL_CHECK(e.what());
      }
    }
    CHECK(accepted == 0);
  }
}

TEST_CASE_TEMPLATE("a failed LAMMPS write throws and leaves no file behind", S, JT_EVERY_SCALAR) {
  const auto r = hard_record<3, S>(record_sizes::bd, 10, S(0.1), 8);
  scratch_dir dir;
  SUBCASE("the directory does not exist") {
    const std::string path = dir.file("no-such-dir/out.data");
    CHECK_THROWS_WITH_AS(write_lammps_data(path, r), doctest::Contains("no-such-dir"), invalid_input);
    CHECK(dir.entries().empty());
  }
  SUBCASE("a path component is a regular file") {
    write_text(dir.file("plain"), "x");
    CHECK_THROWS_AS(write_lammps_data(dir.file("plain/out.data"), r), invalid_input);
    CHECK(dir.entries() == std::vector<std::string>{"plain"});
    CHECK(read_text(dir.file("plain")) == "x");
  }
  SUBCASE("the target is a directory") {
    std::filesystem::create_directory(dir.file("target"));
    write_text(dir.file("target/keep"), "keep");
    CHECK_THROWS_WITH_AS(write_lammps_data(dir.file("target"), r), doctest::Contains("target"), invalid_input);
    CHECK(dir.entries() == std::vector<std::string>{"target"});  // no .jampack-partial left over
    CHECK(read_text(dir.file("target/keep")) == "keep");
  }
  SUBCASE("the directory is read-only (unless we are root, who may write anyway)") {
    if (::geteuid() != 0) {
      const auto ro = dir.path() / "ro";
      std::filesystem::create_directory(ro);
      std::filesystem::permissions(ro, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
      CHECK_THROWS_AS(write_lammps_data((ro / "out.data").string(), r), invalid_input);
      CHECK(std::filesystem::is_empty(ro));
      std::filesystem::permissions(ro, std::filesystem::perms::owner_all);
    }
  }
  SUBCASE("a successful write replaces an existing file whole") {
    write_text(dir.file("out.data"), "old contents that are longer than nothing at all");
    write_lammps_data(dir.file("out.data"), r);
    check_same_record(r, read_lammps_data<S>(dir.file("out.data")));
    CHECK(dir.entries() == std::vector<std::string>{"out.data"});
  }
  SUBCASE("reading a missing file names it") {
    CHECK_THROWS_WITH_AS(read_lammps_data<S>(dir.file("missing.data")), doctest::Contains("missing.data"),
                         invalid_input);
  }
}
