// Extended XYZ (ASE/OVITO): jampack's files read back bit for bit in double and long double, 2D
// and 3D, BD, PD and mono; a file written by another program (no jampack keys, the tilt only in
// the Lattice) is read correctly; malformed and truncated files throw jampack::invalid_input
// naming the offending value; a failed write throws and leaves nothing on disk.

#include <doctest/doctest.h>

#include "support/cases.hpp"
#include "support/records.hpp"

#include <filesystem>
#include <string>
#include <vector>
#include "support/scalars.hpp"

using namespace jt;

namespace {

template <int Dim, class S>
void check_round_trip(record_sizes kind, S strain, std::uint64_t seed) {
  CAPTURE(Dim);
  CAPTURE(int(kind));
  CAPTURE(strain);
  const auto r = hard_record<Dim, S>(kind, 40, strain, seed);
  scratch_dir dir;
  const std::string path = dir.file("config.xyz");
  write_extended_xyz(path, r);
  check_same_record(r, read_extended_xyz<S>(path));
  check_same_record(r, parse_extended_xyz<S>(extended_xyz_text(r)));
  check_same_record(r, read_configuration<S>(path));  // dispatch on .xyz
  write_configuration(dir.file("again.xyz"), r);
  CHECK(read_text(dir.file("again.xyz")) == read_text(path));
  const auto box = box_of<Dim, S>(read_extended_xyz<S>(path));
  CHECK(same_bits(box.tilt(), r.tilt));
  // the same configuration through both formats
  write_lammps_data(dir.file("config.data"), r);
  check_same_record(read_lammps_data<S>(dir.file("config.data")), read_extended_xyz<S>(path));
}

}  // namespace

TEST_CASE_TEMPLATE("extended XYZ files read back every coordinate, diameter, length, tilt and strain bit for bit", S,
                   JT_EVERY_SCALAR) {
  std::uint64_t seed = 100;
  for (record_sizes kind : {record_sizes::bd, record_sizes::pd, record_sizes::mono})
    for (S strain : {S(0), S(0.3), S(-0.5), S(7.3), S(0.1) / S(3)}) {
      check_round_trip<2, S>(kind, strain, ++seed);
      check_round_trip<3, S>(kind, strain, ++seed);
    }
}

TEST_CASE_TEMPLATE("an extended XYZ file from another program is read correctly", S, JT_EVERY_SCALAR) {
  SUBCASE("3D, no jampack keys: the strain is the tilt over L_z") {
    const std::string text =
        "3\n"
        "Lattice=\"10 0 0 0 8 0 2.5 0 12.5\" Properties=species:S:1:pos:R:3:radius:R:1 pbc=\"T T T\" Time=0.0\n"
        "A 1.25 2.5 3.75 0.5\n"
        "B -0.5 7.75 12 0.7\n"
        "A 0 0 0 0.5\n";
    const auto r = parse_extended_xyz<S>(text);
    CHECK(r.dim == 3);
    CHECK(r.size() == 3);
    CHECK(r.lengths[0] == S(10));
    CHECK(r.lengths[1] == S(8));
    CHECK(r.lengths[2] == S(12.5));
    CHECK(r.tilt == S(2.5));
    CHECK(r.strain == S(1) / S(5));
    CHECK(r.coords == std::vector<S>{S(1.25), S(2.5), S(3.75), S(-0.5), S(7.75), S(12), S(0), S(0), S(0)});
    CHECK(r.diameters == std::vector<S>{S(1), S(7) / S(5), S(1)});
  }
  SUBCASE("2D, with jampack's dim and strain keys") {
    const std::string text =
        "2\n"
        "Lattice=\"6 0 0 -1.5 9 0 0 0 1\" Properties=species:S:1:pos:R:3:radius:R:1 pbc=\"T T F\" dim=2 "
        "sizes=bd strain=3.1666666666666665\n"
        "1 1 2 0 0.5\n"
        "2 5.5 -0.25 0 0.7\n";
    const auto r = parse_extended_xyz<S>(text);
    CHECK(r.dim == 2);
    CHECK(r.sizes_label == "bd");
    CHECK(r.lengths[0] == S(6));
    CHECK(r.lengths[1] == S(9));
    CHECK(r.tilt == S(-1.5));
    CHECK(r.strain == jt::decimal<S>("3.1666666666666665"));
    CHECK(r.coords == std::vector<S>{S(1), S(2), S(5.5), S(-0.25)});
    CHECK(r.types == std::vector<int>{1, 2});
    CHECK(r.diameters == std::vector<S>{S(1), S(7) / S(5)});
  }
}

namespace {

const char* const valid_xyz =
    "3\n"
    "Lattice=\"10 0 0 0 10 0 2.5 0 10\" Properties=species:S:1:pos:R:3:radius:R:1 pbc=\"T T T\" dim=3 "
    "sizes=pd strain=0.25\n"
    "1 1 2 3 0.55\n"
    "1 4 5 6 0.45\n"
    "1 7 8 9 0.65\n";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  REQUIRE_MESSAGE(p != std::string::npos, from);
  return text.replace(p, from.size(), to);
}

struct bad_case {
  const char* what;
  std::string text;
  const char* message;
};

}  // namespace

TEST_CASE_TEMPLATE("malformed extended XYZ throws invalid_input naming the offending value", S, JT_EVERY_SCALAR) {
  const std::string ok = valid_xyz;
  REQUIRE(parse_extended_xyz<S>(ok).size() == 3);
  const std::vector<bad_case> cases = {
      {"count not a number", replaced(ok, "3\n", "three\n"), "first line 'three' is not a particle count"},
      {"negative count", replaced(ok, "3\n", "-3\n"), "first line '-3'"},
      {"empty file", "", "is not a particle count"},
      {"no comment line", "3\n", "no comment line"},
      {"no Lattice", replaced(ok, "Lattice=\"10 0 0 0 10 0 2.5 0 10\" ", ""), "no Lattice"},
      {"short Lattice", replaced(ok, "2.5 0 10\"", "2.5 0\""), "fewer than 9 numbers"},
      {"Lattice entry not a number", replaced(ok, "0 10 0 2.5", "0 ten 0 2.5"), "lattice entry 'ten' is not a number"},
      {"Lattice entry not finite", replaced(ok, "0 10 0 2.5", "0 inf 0 2.5"), "lattice entry is inf"},
      {"Lattice not a shear along x", replaced(ok, "10 0 0 0 10 0", "10 0.5 0 0 10 0"), "is not a box sheared along x only"},
      {"unterminated quote", replaced(ok, "2.5 0 10\" Properties=species:S:1:pos:R:3:radius:R:1 pbc=\"T T T\"", "2.5 0 10"),
       "unterminated quote"},
      {"strain not a number", replaced(ok, "strain=0.25", "strain=0.2.5"), "strain '0.2.5' is not a number"},
      {"truncated", ok.substr(0, ok.find("1 7 8 9")), "file ends after 2 of 3 particles"},
      {"too few columns", replaced(ok, "1 4 5 6 0.45", "1 4 5 6"), "particle line has 4 columns"},
      {"radius zero", replaced(ok, "6 0.45", "6 0"), "radius is 0"},
      {"radius negative", replaced(ok, "6 0.45", "6 -0.45"), "radius is -0.45"},
      {"radius not finite", replaced(ok, "6 0.45", "6 nan"), "radius is nan"},
      {"coordinate inf", replaced(ok, "4 5 6", "4 inf 6"), "coordinate is inf"},
      {"coordinate nan", replaced(ok, "4 5 6", "4 5 nan"), "coordinate is nan"},
      {"coordinate not a number", replaced(ok, "4 5 6", "4 5 6x"), "coordinate '6x' is not a number"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.what);
    CHECK_THROWS_WITH_AS(parse_extended_xyz<S>(c.text, "bad.xyz"), doctest::Contains(c.message), invalid_input);
    CHECK_THROWS_WITH_AS(parse_extended_xyz<S>(c.text, "bad.xyz"), doctest::Contains("bad.xyz"), invalid_input);
  }
  CHECK_THROWS_WITH_AS(parse_extended_xyz<S>(replaced(ok, "6 0.45", "6 -0.45"), "bad.xyz"),
                       doctest::Contains("bad.xyz:4:"), invalid_input);
}

// The LAMMPS reader refuses an empty box extent; a Lattice whose cell vectors have length <= 0
// along their own axis is the same malformed box and must be refused while the file is read,
// not later by whoever builds a box from the record.
TEST_CASE_TEMPLATE("an extended XYZ Lattice with a non-positive box length throws invalid_input", S, JT_EVERY_SCALAR) {
  const std::string ok = valid_xyz;
  CHECK_THROWS_AS(parse_extended_xyz<S>(replaced(ok, "Lattice=\"10 0 0", "Lattice=\"0 0 0"), "bad.xyz"), invalid_input);
  CHECK_THROWS_AS(parse_extended_xyz<S>(replaced(ok, "0 10 0 2.5 0 10\"", "0 -10 0 2.5 0 10\""), "bad.xyz"),
                  invalid_input);
}

TEST_CASE_TEMPLATE("an extended XYZ file cut short anywhere before its last value throws invalid_input", S, JT_EVERY_SCALAR) {
  for (int dim : {2, 3}) {
    const auto r = dim == 2 ? hard_record<2, S>(record_sizes::pd, 4, S(0.7), 13)
                            : hard_record<3, S>(record_sizes::bd, 4, S(7.3), 14);
    const std::string text = extended_xyz_text(r);
    REQUIRE_NOTHROW(parse_extended_xyz<S>(text));
    const std::size_t last = last_token_start(text);
    REQUIRE(last > text.size() / 2);
    int accepted = 0;
    for (std::size_t cut = 0; cut <= last; ++cut) {
      try {
        (void)parse_extended_xyz<S>(text.substr(0, cut), "cut.xyz");
        if (++accepted <= 3) {
          CAPTURE(cut);
          CAPTURE(text.substr(0, cut));
          FAIL_CHECK("a truncated file was accepted");
        }
      } catch (const invalid_input& e) {
        if (std::string(e.what()).find("cut.xyz") == std::string::npos) FAIL_CHECK(e.what());
      }
    }
    CHECK(accepted == 0);
  }
}

TEST_CASE_TEMPLATE("a failed extended XYZ write throws and leaves no file behind", S, JT_EVERY_SCALAR) {
  const auto r = hard_record<2, S>(record_sizes::pd, 10, S(0.1), 9);
  scratch_dir dir;
  CHECK_THROWS_WITH_AS(write_extended_xyz(dir.file("no-such-dir/out.xyz"), r), doctest::Contains("no-such-dir"),
                       invalid_input);
  CHECK(dir.entries().empty());
  std::filesystem::create_directory(dir.file("target.xyz"));
  CHECK_THROWS_AS(write_configuration(dir.file("target.xyz"), r), invalid_input);
  CHECK(dir.entries() == std::vector<std::string>{"target.xyz"});
  CHECK(std::filesystem::is_directory(dir.file("target.xyz")));
  CHECK_THROWS_WITH_AS(read_extended_xyz<S>(dir.file("missing.xyz")), doctest::Contains("missing.xyz"), invalid_input);
}
