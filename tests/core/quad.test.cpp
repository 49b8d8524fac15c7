// The quad scalar (core/quad.hpp), where the build has it (JAMPACK_QUAD):
// - jampack::pi is pi correctly rounded in every scalar (the decimal of pi to 50 digits,
//   parsed); quad is a RealScalar of 113 bits;
// - format_scalar writes 36 significant digits, which read back to the same 128 bits, for
//   thirds, powers of ten and values that use every bit;
// - the class-type branches of round_nearest and floor_fast are nearest-away and floor.

#include <doctest/doctest.h>

#include "support/scalars.hpp"

const char* const pi_50 = "3.14159265358979323846264338327950288419716939937510";

TEST_CASE("pi<S>() is pi correctly rounded in double and long double") {
  CHECK(jampack::pi<double>() == jt::decimal<double>(pi_50));
  CHECK(jampack::pi<long double>() == jt::decimal<long double>(pi_50));
}

#ifdef JAMPACK_HAS_QUAD

#include <jampack/core/random.hpp>
#include <jampack/io/checkpoint.hpp>
#include <jampack/io/detail/text.hpp>

#include <cstring>
#include <numbers>
#include <string>

using jampack::quad;

namespace {

bool same_bits(const quad& a, const quad& b) { return std::memcmp(&a, &b, sizeof(quad)) == 0; }

int significant_digits(const std::string& s) {
  int n = 0;
  bool leading = true;
  for (char c : s) {
    if (c == 'e' || c == 'E') break;
    if (c < '0' || c > '9') continue;
    if (leading && c == '0') continue;
    leading = false;
    ++n;
  }
  return n;
}
}  // namespace

TEST_CASE("quad is a RealScalar of 113 bits and pi<quad>() is pi correctly rounded") {
  static_assert(jampack::RealScalar<quad>);
  CHECK(std::numeric_limits<quad>::digits == 113);
  CHECK(std::string(jampack::scalar_name<quad>()) == "quad");
  CHECK(same_bits(jampack::pi<quad>(), jt::decimal<quad>(pi_50)));
}

TEST_CASE("quad prints with 36 significant digits and reads back to the same 128 bits") {
  jampack::rng gen(17);
  std::vector<quad> values{quad(1) / 3, quad(-2) / 3, quad(1e-300) / 7, quad(10), quad(0.1), jt::nextafter(quad(1), quad(2)),
                           std::numeric_limits<quad>::min(), std::numeric_limits<quad>::max()};
  for (int k = 0; k < 1000; ++k)
    values.push_back((quad(gen.uniform()) + quad(gen.uniform()) * quad(0x1p-53) + quad(gen.uniform()) * quad(0x1p-106)) *
                     quad(1e3) - quad(500));
  for (const quad& v : values) {
    const std::string text = jampack::detail::format_scalar(v);
    CAPTURE(text);
    CHECK(significant_digits(text) <= 36);
    quad back;
    REQUIRE(jampack::detail::parse_scalar(text, back));
    CHECK(same_bits(back, v));
  }
  CHECK(significant_digits(jampack::detail::format_scalar(quad(1) / 3)) == 36);
  quad bad;
  CHECK_FALSE(jampack::detail::parse_scalar("1.5.2", bad));
  CHECK_FALSE(jampack::detail::parse_scalar("0.5x", bad));
}

TEST_CASE("a quad in a checkpoint reads back to the same 128 bits") {
  for (const quad& v : {quad(1) / 3, -quad(2) / 7, std::numeric_limits<quad>::min(), std::numeric_limits<quad>::max()}) {
    const std::string text = jampack::detail::exact_text(v);
    CAPTURE(text);
    quad back;
    REQUIRE(jampack::detail::parse_exact(text, back));
    CHECK(same_bits(back, v));
  }
  quad bad;
  CHECK_FALSE(jampack::detail::parse_exact(std::string("dec:0.5x"), bad));
  CHECK_FALSE(jampack::detail::parse_exact(std::string("0x1p-2"), bad));
}

TEST_CASE("round_nearest and floor_fast of quad are round half away from zero and floor") {
  for (const char* text : {"0.5", "-0.5", "1.5", "-2.5", "2.4999999999999999999999999999999", "-7.25", "3", "-0.0", "1e-30",
                           "-1e-30", "12345.75"}) {
    CAPTURE(text);
    const quad s = jt::decimal<quad>(text);
    CHECK(jampack::detail::round_nearest(s) == jt::round(s));
    CHECK(jampack::detail::floor_fast(s) == jt::floor(s));
  }
}

#endif
