// What no input may do to a reader: allocate for a count the file cannot hold (a header of
// 10^12 atoms was std::bad_alloc), read an endless or a 10 GB stream of garbage to its end, or
// put a value of any length into a message. Each is refused with invalid_input naming the value,
// after a bounded number of bytes. Regressions of issue 15 (docs/reliability.md).

#include <doctest/doctest.h>

#include "support/records.hpp"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <istream>
#include <sstream>
#include <streambuf>
#include <string>

#include <sys/stat.h>
#include "support/scalars.hpp"

using namespace jt;

namespace {

const char* const lammps_3 =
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

const char* const xyz_3 =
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

/// An endless input, like a pipe from /dev/urandom or /dev/zero: bytes from a generator (zero
/// for seed 0), counted, never seekable.
class endless_buffer : public std::streambuf {
 public:
  explicit endless_buffer(std::uint64_t seed) : m_rng(seed), m_zero(seed == 0) {}
  std::uint64_t delivered() const noexcept { return m_delivered; }

 protected:
  int_type underflow() override {
    for (char& c : m_block) c = m_zero ? '\0' : static_cast<char>(m_rng.below(256));
    setg(m_block, m_block, m_block + sizeof m_block);
    m_delivered += sizeof m_block;
    return traits_type::to_int_type(m_block[0]);
  }

 private:
  jampack::rng m_rng;
  bool m_zero;
  char m_block[4096];
  std::uint64_t m_delivered = 0;
};

/// A stream over a string that cannot seek, so a reader does not know how much is left.
class unseekable_buffer : public std::streambuf {
 public:
  explicit unseekable_buffer(std::string s) : m_s(std::move(s)) { setg(m_s.data(), m_s.data(), m_s.data() + m_s.size()); }

 private:
  std::string m_s;
};

}  // namespace

TEST_CASE_TEMPLATE("a LAMMPS header declaring 1000000000000 atoms is refused before anything is allocated", S, JT_EVERY_SCALAR) {
  const std::string text = replaced(lammps_3, "3 atoms", "1000000000000 atoms");
  // the count is compared with the jampack limit (any stream) and with the bytes left (files and
  // strings): the message names the count, its line and what the file can hold
  CHECK_THROWS_WITH_AS(parse_lammps_data<S>(text, "huge.data"),
                       doctest::Contains("huge.data:3: atom count 1000000000000 is more than jampack's limit"),
                       invalid_input);
  const std::string large = replaced(lammps_3, "3 atoms", "2000000 atoms");
  CHECK_THROWS_WITH_AS(parse_lammps_data<S>(large, "large.data"),
                       doctest::Contains("large.data:3: atom count 2000000 is more than the 10 atom lines of at least 13 "
                                         "characters that the remaining 144 bytes"),
                       invalid_input);
  // one more atom than the file has room for is refused at the header; exactly the room is not
  // (then the truncation is found where the atoms end)
  const std::string one_atom_short = replaced(lammps_3, "3 atoms", "11 atoms");
  CHECK_THROWS_WITH_AS(parse_lammps_data<S>(one_atom_short), doctest::Contains("atom count 11 is more than the 10"),
                       invalid_input);
  CHECK_THROWS_WITH_AS(parse_lammps_data<S>(replaced(lammps_3, "3 atoms", "10 atoms")),
                       doctest::Contains("file ends after 3 of 10 atoms"), invalid_input);
  // a stream of unknown size: no count check is possible, and none is needed, since atoms are
  // stored as they are read; the end of the stream is the truncation
  unseekable_buffer buf(large);
  std::istream in(&buf);
  CHECK_THROWS_WITH_AS(parse_lammps_data<S>(in, "pipe"), doctest::Contains("file ends after 3 of 2000000 atoms"),
                       invalid_input);
}

TEST_CASE_TEMPLATE("an extended XYZ count of 1000000000000 particles is refused before anything is allocated", S, JT_EVERY_SCALAR) {
  CHECK_THROWS_WITH_AS(parse_extended_xyz<S>(replaced(xyz_3, "3\n", "1000000000000\n"), "huge.xyz"),
                       doctest::Contains("huge.xyz:1: particle count 1000000000000 is more than jampack's limit"),
                       invalid_input);
  CHECK_THROWS_WITH_AS(parse_extended_xyz<S>(replaced(xyz_3, "3\n", "100000\n"), "large.xyz"),
                       doctest::Contains("large.xyz:1: particle count 100000 is more than the"), invalid_input);
}

TEST_CASE_TEMPLATE("an endless stream of random bytes or of zeros is refused after less than 128 KiB", S, JT_EVERY_SCALAR) {
  for (std::uint64_t seed : {0ull, 1ull, 2ull, 3ull, 4ull}) {
    CAPTURE(seed);
    {
      endless_buffer buf(seed);
      std::istream in(&buf);
      CHECK_THROWS_AS(parse_lammps_data<S>(in, "endless"), invalid_input);
      CHECK(buf.delivered() < 128 * 1024);
    }
    {
      endless_buffer buf(seed);
      std::istream in(&buf);
      CHECK_THROWS_AS(parse_extended_xyz<S>(in, "endless"), invalid_input);
      CHECK(buf.delivered() < 128 * 1024);
    }
  }
  // zeros hold no newline: the first line is refused at the line limit, with a short message
  endless_buffer zeros(0);
  std::istream in(&zeros);
  try {
    (void)parse_extended_xyz<S>(in, "zeros");
    FAIL("accepted");
  } catch (const invalid_input& e) {
    const std::string m = e.what();
    CHECK(m.find("zeros:1: line is longer than 65536 characters") != std::string::npos);
    CHECK(m.find("\\x00\\x00") != std::string::npos);  // the bytes shown escaped
    CHECK(m.size() < 400);
  }
}

TEST_CASE("a 10 GB file of zeros is refused in well under a second by both readers") {
  scratch_dir dir;
  const std::string path = dir.file("garbage.data");
  write_text(path, "");
  std::filesystem::resize_file(path, std::uintmax_t(10) << 30);  // sparse: no disk blocks
  struct stat st{};
  REQUIRE(::stat(path.c_str(), &st) == 0);
  if (st.st_blocks * 512 > (1 << 20)) {
    MESSAGE("the file system does not keep sparse files; not testing a 10 GB file here");
    return;
  }
  REQUIRE(std::filesystem::file_size(path) == std::uintmax_t(10) << 30);
  const auto start = std::chrono::steady_clock::now();
  CHECK_THROWS_WITH_AS(read_lammps_data<double>(path), doctest::Contains("line is longer than 65536"), invalid_input);
  const std::string xyz = dir.file("garbage.xyz");
  std::filesystem::rename(path, xyz);
  CHECK_THROWS_WITH_AS(read_configuration<double>(xyz), doctest::Contains("line is longer than 65536"), invalid_input);
  // reading 10 GB would take tens of seconds; 64 KiB takes microseconds (10 s leaves room for
  // sanitizers and a loaded machine)
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(10));
}

TEST_CASE_TEMPLATE("a LAMMPS file of garbage is refused at its first line that is no header line, naming it", S, JT_EVERY_SCALAR) {
  // what tests/programs/bad_input.sh feeds jampack-measure
  CHECK_THROWS_WITH_AS(parse_lammps_data<S>("not a data file\n\nhello world\n", "garbage.data"),
                       doctest::Contains("garbage.data:3: 'hello world' is not a LAMMPS data header line (no 'atoms' count"),
                       invalid_input);
  // past the atoms count: LAMMPS too refuses unknown header lines ("Unknown identifier")
  CHECK_THROWS_WITH_AS(parse_lammps_data<S>(replaced(lammps_3, "1 atom types\n", "1 atom types\n5 widgets\n"), "w.data"),
                       doctest::Contains("w.data:5: '5 widgets' is not a LAMMPS data header line or section keyword"),
                       invalid_input);
  // a line of a skipped section that does not start with a number
  CHECK_THROWS_WITH_AS(parse_lammps_data<S>(replaced(lammps_3, "Atoms # sphere", "Masses\n\n1 1\nbanana\n\nAtoms # sphere"), "m.data"),
                       doctest::Contains("m.data:14: 'banana' is neither a line of the Masses section"), invalid_input);
  // the other header lines LAMMPS knows are accepted and skipped
  const std::string more = replaced(lammps_3, "1 atom types\n",
                                    "1 atom types\n0 bonds\n0 bond types\n2 extra bond per atom\n0 ellipsoids\n");
  CHECK(parse_lammps_data<S>(more).size() == 3);
}

TEST_CASE_TEMPLATE("a value of any length is shown shortened and printable in the message", S, JT_EVERY_SCALAR) {
  const std::string token(5000, 'q');
  for (const std::string& text : {replaced(lammps_3, "1 1 1.1 1.43 1 2 3", "1 1 " + token + " 1.43 1 2 3"),
                                  replaced(lammps_3, "1 1 1.1 1.43 1 2 3", "1 1 1.1 1.43 1 \x01\x02\x03 3")}) {
    try {
      (void)parse_lammps_data<S>(text, "long.data");
      FAIL("accepted");
    } catch (const invalid_input& e) {
      const std::string m = e.what();
      CHECK(m.size() < 200);
      CHECK(m.find("long.data:13:") != std::string::npos);
      CHECK((m.find("qqq...'") != std::string::npos || m.find("\\x01\\x02\\x03") != std::string::npos));
    }
  }
}

TEST_CASE_TEMPLATE("LAMMPS data refuses what LAMMPS refuses and what jampack cannot represent, naming the value", S,
                   JT_EVERY_SCALAR) {
  const std::string ok = lammps_3;
  constexpr bool is_double = std::is_same_v<S, double>;  // long double holds 2e308
  struct bad_case {
    const char* what;
    std::string text;
    const char* message;
  };
  const std::vector<bad_case> cases = {
      {"duplicate id names both lines", replaced(ok, "3 1 1.3", "1 1 1.3"), "bad.data:15: atom id 1 appears twice (first on line 13)"},
      {"type above the header's atom types", replaced(ok, "2 1 0.9", "2 3 0.9"), "bad.data:14: atom type 3 is not in 1..1"},
      {"atom types not a count", replaced(ok, "1 atom types", "0 atom types"), "atom type count '0'"},
      {"density not a number", replaced(ok, "2.62", "dense"), "bad.data:14: density 'dense' is not a number"},
      {"dim neither 2 nor 3", replaced(ok, "dim 3", "dim 4"), "bad.data:1: dim is '4'; it must be 2 or 3"},
      {"sizes label not a word", replaced(ok, "sizes pd", "sizes p\"d"), "sizes label 'p\"d'"},
      {"second atoms line", replaced(ok, "1 atom types", "4 atoms"), "bad.data:4: a second 'atoms' count line"},
      {"second box line", replaced(ok, "0 10 zlo zhi", "0 10 ylo yhi"), "bad.data:8: a second ylo yhi line"},
      {"second tilt line", replaced(ok, "\nAtoms", "0 0 0 xy xz yz\nAtoms"), "a second xy xz yz line"},
      {"box length overflows", replaced(ok, "0 10 xlo xhi", "-1e308 1e308 xlo xhi"),
       is_double ? "xhi 1e308 has no finite length" : "differ by more than a factor 2^20"},
      {"box aspect ratio beyond 2^20", replaced(ok, "0 10 ylo yhi", "0 1e-7 ylo yhi"), "differ by more than a factor 2^20"},
      {"strain beyond 2^40 box lengths", replaced(ok, "strain 0.25", "strain 1e300"), "its tilt strain * L_g is more than 2^40 box lengths"},
      {"coordinate overflows off the origin",
       replaced(replaced(ok, "0 10 xlo xhi", "-1.5e308 -1e308 xlo xhi"), "1 1 1.1 1.43 1 2 3", "1 1 1.1 1.43 1.7e308 2 3"),
       is_double ? "bad.data:13: coordinate 0 of atom 1 is inf" : "differ by more than a factor 2^20"},
      {"image flag that overflows", replaced(ok, "7 8 9", "7 8 9 99999999999999999999 0 0"), "image flag '99999999999999999999'"},
      {"a second Atoms section", ok + "\nAtoms\n\n1 1 1 1 0 0 0\n", "a second Atoms section"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.what);
    CHECK_THROWS_WITH_AS(parse_lammps_data<S>(c.text, "bad.data"), doctest::Contains(c.message), invalid_input);
  }
}

TEST_CASE_TEMPLATE("LAMMPS data with Windows line endings reads as with Unix ones", S, JT_EVERY_SCALAR) {
  std::string crlf;
  for (const char c : std::string(lammps_3)) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  check_same_record(parse_lammps_data<S>(lammps_3), parse_lammps_data<S>(crlf));
  std::string xyz_crlf;
  for (const char c : std::string(xyz_3)) {
    if (c == '\n') xyz_crlf += '\r';
    xyz_crlf += c;
  }
  check_same_record(parse_extended_xyz<S>(xyz_3), parse_extended_xyz<S>(xyz_crlf));
}

TEST_CASE_TEMPLATE("extended XYZ columns follow Properties, and what jampack cannot read is refused naming it", S, JT_EVERY_SCALAR) {
  SUBCASE("other columns around pos and radius, as OVITO writes them") {
    const std::string text =
        "2\n"
        "Lattice=\"10 0 0 0 10 0 0 0 10\" Properties=id:I:1:radius:R:1:pos:R:3:species:S:1:c_pe:R:1 pbc=\"T T T\"\n"
        "7 0.5 1 2 3 2 -0.25\n"
        "8 0.7 4 5 6 1 0.5\n";
    const auto r = parse_extended_xyz<S>(text);
    CHECK(r.coords == std::vector<S>{S(1), S(2), S(3), S(4), S(5), S(6)});
    CHECK(r.diameters == std::vector<S>{S(1), S(7) / S(5)});
    CHECK(r.types == std::vector<int>{2, 1});
  }
  SUBCASE("refused") {
    const std::string ok = xyz_3;
    constexpr bool is_double = std::is_same_v<S, double>;
    struct bad_case {
      const char* what;
      std::string text;
      const char* message;
    };
    const std::vector<bad_case> cases = {
        {"no radius column", replaced(ok, ":radius:R:1", ""), "bad.xyz:2: Properties \"species:S:1:pos:R:3\" has no radius:R:1"},
        {"no pos column", replaced(ok, "pos:R:3", "pos:R:2"), "has no pos:R:3"},
        {"malformed Properties", replaced(ok, "radius:R:1", "radius:R"), "is not a list of name:type:count"},
        {"Properties type", replaced(ok, "radius:R:1", "radius:Q:1"), "Properties entry 'radius:Q:1'"},
        {"radius whose diameter overflows", replaced(ok, "6 0.45", is_double ? "6 1e308" : "6 1e4932"),
         is_double ? "bad.xyz:4: radius is 1e308; its diameter is not finite" : "bad.xyz:4: radius is 1e4932; its diameter is not finite"},
        {"dim neither 2 nor 3", replaced(ok, "dim=3", "dim=7"), "bad.xyz:2: dim is '7'"},
        {"Lattice twice", replaced(ok, "pbc=", "Lattice=\"1 0 0 0 1 0 0 0 1\" pbc="), "key Lattice appears twice"},
        {"Lattice of 10 numbers", replaced(ok, "2.5 0 10\"", "2.5 0 10 0\""), "has more than 9 numbers"},
        {"count line with more words", replaced(ok, "3\n", "3 particles\n"), "bad.xyz:1: first line '3 particles' is not a particle count"},
        {"sizes label not a word", replaced(ok, "sizes=pd", "sizes=p;d"), "sizes label 'p;d'"},
        {"strain beyond 2^40 box lengths", replaced(ok, "strain=0.25", "strain=-1e200"), "bad.xyz:2: strain is -"},
        {"box aspect ratio beyond 2^20", replaced(ok, "0 10 0 2.5", "0 1e-6 0 2.5"), "differ by more than a factor 2^20"},
    };
    for (const auto& c : cases) {
      CAPTURE(c.what);
      CHECK_THROWS_WITH_AS(parse_extended_xyz<S>(c.text, "bad.xyz"), doctest::Contains(c.message), invalid_input);
    }
  }
}

TEST_CASE_TEMPLATE("the writers refuse a record their readers would refuse and leave no file", S, JT_EVERY_SCALAR) {
  scratch_dir dir;
  const auto good = hard_record<3, S>(record_sizes::pd, 6, S(0.5), 21);
  struct bad_case {
    const char* what;
    configuration_record<S> r;
    const char* message;
  };
  std::vector<bad_case> cases;
  auto nan = good;
  nan.coords[4] = std::numeric_limits<S>::quiet_NaN();
  cases.push_back({"NaN coordinate", nan, "coordinate 1 of particle 1 is nan"});
  auto short_coords = good;
  short_coords.coords.pop_back();
  cases.push_back({"coordinates for another N", short_coords, "17 coordinates for 6 particles"});
  auto short_types = good;
  short_types.types.pop_back();
  cases.push_back({"types for another N", short_types, "5 types for 6 particles"});
  auto zero_d = good;
  zero_d.diameters[2] = 0;
  cases.push_back({"zero diameter", zero_d, "diameter of particle 2 is 0"});
  auto label = good;
  label.sizes_label = "two words";
  cases.push_back({"label of two words", label, "sizes label 'two words'"});
  auto dim = good;
  dim.dim = 4;
  cases.push_back({"dim 4", dim, "dimension is 4"});
  for (const auto& c : cases) {
    CAPTURE(c.what);
    CHECK_THROWS_WITH_AS(write_lammps_data(dir.file("out.data"), c.r), doctest::Contains(c.message), invalid_input);
    CHECK_THROWS_WITH_AS(write_extended_xyz(dir.file("out.xyz"), c.r), doctest::Contains(c.message), invalid_input);
    CHECK(dir.entries().empty());
  }
}

// lammps_data_text took the largest type with *max_element of an empty list (undefined
// behaviour) when a record held no particle.
TEST_CASE_TEMPLATE("a configuration of no particles is written and read back in both formats", S, JT_EVERY_SCALAR) {
  auto r = hard_record<2, S>(record_sizes::mono, 0, S(0.25), 3);
  REQUIRE(r.size() == 0);
  check_same_record(r, parse_lammps_data<S>(lammps_data_text(r)));
  check_same_record(r, parse_extended_xyz<S>(extended_xyz_text(r)));
}

TEST_CASE("a directory given as an input file is refused by name") {
  scratch_dir dir;
  CHECK_THROWS_WITH_AS(read_lammps_data<double>(dir.path().string()), doctest::Contains("is a directory"), invalid_input);
  CHECK_THROWS_WITH_AS(read_extended_xyz<double>(dir.path().string()), doctest::Contains("is a directory"), invalid_input);
}
