// lane_sums, the packed kernel's compensated sums, in the portable build's one-lane backend
// (lanes_scalar): it is blocked_sum (core/compensated_sum.hpp) run lane by lane, and with one
// lane its value is blocked_sum's bit for bit, for every block length and term count (a partial
// last block included); on terms that plain addition gets wrong it keeps the exact sum.

#include <doctest/doctest.h>

#include <jampack/core/compensated_sum.hpp>
#include <jampack/core/random.hpp>
#include <jampack/core/simd.hpp>

#include <array>
#include <cstdint>
#include <cstring>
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
