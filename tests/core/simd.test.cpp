// lane_sums, the packed kernel's compensated sums, in the portable build's one-lane backend
// (lanes_scalar): it is blocked_sum (core/compensated_sum.hpp) run lane by lane, and with one
// lane its value is blocked_sum's bit for bit, for every block length and term count (a partial
// last block included); on terms that plain addition gets wrong it keeps the exact sum.
// On the build's native lanes (one lane here; AVX2 or AVX-512 where CMake builds this file again
// with JAMPACK_NATIVE), W terms a tick, the sum over lanes of cancelling terms whose exact sum is
// known in integers is within blocked_sum's bound, 2 eps |sum| + Block eps sum|terms|.
// The lanes' pow (core/simd_math.hpp, the power-law potential's delta^(alpha - 1)) against long
// double powl over overlaps from 1e-14 to 1 (std::pow where the native lanes are one).

#include <doctest/doctest.h>

#include <jampack/core/compensated_sum.hpp>
#include <jampack/core/random.hpp>
#include <jampack/core/simd.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <utility>
#include <vector>

using namespace jampack;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

template <int Block>
void check_against_blocked_sum(int n, std::uint64_t seed) {
  rng r(seed);
  detail::lane_sums<detail::lanes_scalar, 3, Block> lanes;
  blocked_sum<double, 3, Block> blocked;
  for (int i = 0; i < n; ++i) {
    // three sums of different character: positive, of both signs, and large-then-small
    const std::array<double, 3> v{r.uniform(), (r.uniform() - 0.5) * (i % 7 == 0 ? 1e12 : 1.0), i == 0 ? 1e20 : r.uniform()};
    for (int k = 0; k < 3; ++k) lanes[k] = lanes[k] + v[static_cast<std::size_t>(k)];
    lanes.tick();
    blocked.add(v);
  }
  std::array<double, 3> out{};
  lanes.value(out);
  const auto ref = blocked.value();
  for (int k = 0; k < 3; ++k) {
    CAPTURE(k);
    CHECK(same_bits(out[static_cast<std::size_t>(k)], ref[static_cast<std::size_t>(k)]));
  }
}

}  // namespace

TEST_CASE("lane_sums on one lane equals blocked_sum bit for bit, for Block 1, 8 and 32 and partial last blocks") {
  static_assert(detail::lanes_scalar::width == 1);
  for (int n : {1, 7, 31, 32, 33, 1000, 10007}) {
    CAPTURE(n);
    check_against_blocked_sum<1>(n, 11 + std::uint64_t(n));
    check_against_blocked_sum<8>(n, 12 + std::uint64_t(n));
    check_against_blocked_sum<32>(n, 13 + std::uint64_t(n));
  }
}

TEST_CASE("lane_sums keeps 2^60 + 64000 in blocks of exact small partials, which plain addition drops") {
  detail::lane_sums<detail::lanes_scalar, 1, 32> lanes;
  lanes[0] = lanes[0] + 0x1p60;
  lanes.tick();
  for (int i = 1; i < 32; ++i) lanes.tick();  // 2^60 alone in the first block
  double plain = 0x1p60;
  for (int i = 0; i < 32 * 1000; ++i) {
    const double small = (i % 2) ? 1.0 : 3.0;
    lanes[0] = lanes[0] + small;
    lanes.tick();
    plain += small;
  }
  REQUIRE(plain == 0x1p60);
  std::array<double, 1> out{};
  lanes.value(out);
  CHECK(same_bits(out[0], static_cast<double>((std::int64_t(1) << 60) + 64000)));
}

TEST_CASE("lane_sums starts at zero and value() of nothing is +0") {
  detail::lane_sums<detail::lanes_scalar, 2> lanes;
  std::array<double, 2> out{1.0, 1.0};
  lanes.value(out);
  CHECK(same_bits(out[0], 0.0));
  CHECK(same_bits(out[1], 0.0));
}

TEST_CASE("lane_sums on the native lanes is within blocked_sum's bound of the exact sum of cancelling terms") {
  using L = detail::native_lanes;
  constexpr int W = L::width;
  const std::string lanes_name = L::name();
  CAPTURE(lanes_name);
  const double eps = std::numeric_limits<double>::epsilon();
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    // terms k 2^-30 with integers |k| < 2^52, +m and -m shuffled, small ones between: the exact
    // sum is an integer sum, its double one rounding
    rng r(seed);
    std::vector<std::int64_t> m;
    for (int i = 0; i < 3000 * W; ++i) {
      const auto big = static_cast<std::int64_t>(r.below(std::uint64_t(1) << 52));
      m.push_back(big);
      m.push_back(-big);
      m.push_back(static_cast<std::int64_t>(r.below(1u << 20)) - (1 << 19));
    }
    for (std::size_t i = m.size() - 1; i > 0; --i) std::swap(m[i], m[r.below(i + 1)]);
    __extension__ __int128 exact_units = 0;
    double abs_sum = 0;
    detail::lane_sums<L, 1, 32> lanes;
    alignas(64) double rows[4 * W] = {};  // W rows (x y z w): the terms go in the x column
    for (std::size_t i = 0; i < m.size(); i += W) {
      for (int l = 0; l < W; ++l) {
        rows[4 * l] = static_cast<double>(m[i + std::size_t(l)]) * 0x1p-30;
        exact_units += m[i + std::size_t(l)];
        abs_sum += std::fabs(rows[4 * l]);
      }
      typename L::vec x, y, z;
      typename L::tag w;
      L::load_rows(rows, x, y, z, w);
      lanes[0] = lanes[0] + x;
      lanes.tick();
    }
    std::array<double, 1> out{};
    lanes.value(out);
    const double exact = static_cast<double>(static_cast<long double>(exact_units)) * 0x1p-30;
    CAPTURE(seed);
    CHECK(std::fabs(out[0] - exact) <= 2 * eps * std::fabs(exact) + 32 * eps * abs_sum);
  }
}

TEST_CASE("pow on the native lanes is within (4 + 2 |y ln x|) ulp of long double powl, and exactly 0 at x <= 0") {
  // the power-law potential's delta^(alpha - 1): x log-uniform over (1e-14, 1], and a few
  // arguments from elsewhere (x > 1, x = 1); y the exponents alpha - 1 of soft spheres
  using L = detail::native_lanes;
  constexpr int W = L::width;
  const std::string lanes_name = L::name();
  CAPTURE(lanes_name);
  using std::pow;  // one lane: vec is double
  const double eps = std::numeric_limits<double>::epsilon();
  rng r(17);
  double worst = 0;  // in units of the allowed error
  for (double y : {0.25, 0.5, 0.75, 1.0, 1.5, 1.7, 2.3, 4.0}) {
    for (int round = 0; round < 4000 / W; ++round) {
      alignas(64) double x[W], p[W];
      for (int l = 0; l < W; ++l) x[l] = std::exp(-14 * std::log(10.0) * r.uniform());
      if (round == 0) {
        x[0] = 1.0;
        if (W > 1) x[W - 1] = 3.7;
      }
      L::store(pow(L::load(x), typename L::vec(y)), p);
      for (int l = 0; l < W; ++l) {
        const long double exact = std::pow(static_cast<long double>(x[l]), static_cast<long double>(y));
        const double allowed = (4 + 2 * std::fabs(y * std::log(x[l]))) * eps * static_cast<double>(exact);
        worst = std::max(worst, static_cast<double>(std::fabs(p[l] - exact)) / allowed);
      }
    }
  }
  CAPTURE(worst);
  CHECK(worst <= 1.0);
  alignas(64) double x[W], p[W];
  for (int l = 0; l < W; ++l) x[l] = W > 1 && l % 2 ? -1e-17 : 0.0;  // std::pow (one lane) gives NaN below 0
  L::store(pow(L::load(x), typename L::vec(1.5)), p);
  for (int l = 0; l < W; ++l) CHECK(p[l] == 0.0);
}
