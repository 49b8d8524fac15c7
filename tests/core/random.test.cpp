// The rng stream (xoshiro256** seeded by SplitMix64) against the published algorithms, and its
// transforms against their distributions over 1e6 draws, each within 5 standard errors (fixed
// seeds, so a pass is reproducible; a wrong transform misses by far more):
// - the seeding and the stream equal a transcription of the reference C code (Vigna), anchored
//   by SplitMix64's known first output from state 0; same seed same stream, different seeds differ;
// - uniform() is in [0, 1), a multiple of 2^-53, with mean 1/2 and variance 1/12;
// - below(n) is in [0, n) and uniform over the n bins (chi-square), below(1) is 0;
// - normal() has mean 0, variance 1 and kurtosis 3, and is never infinite.

#include <doctest/doctest.h>

#include <jampack/core/random.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

using namespace jampack;

namespace {

/// Reference SplitMix64 and xoshiro256** (prng.di.unimi.it, splitmix64.c and xoshiro256starstar.c).
struct reference_xoshiro {
  std::uint64_t s[4];
  static std::uint64_t splitmix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  explicit reference_xoshiro(std::uint64_t seed) {
    for (auto& w : s) w = splitmix64(seed);
  }
  std::uint64_t next() {
    const std::uint64_t result = rotl(s[1] * 5, 7) * 9;
    const std::uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
  }
};

constexpr int draws = 1000000;

}  // namespace

TEST_CASE("rng: SplitMix64 seeding and the xoshiro256** stream equal the reference algorithms") {
  std::uint64_t zero = 0;
  REQUIRE(reference_xoshiro::splitmix64(zero) == 0xe220a8397b1dcdafULL);  // the published first output
  for (std::uint64_t seed : {0ULL, 1ULL, 42ULL, 0xffffffffffffffffULL}) {
    rng r(seed);
    reference_xoshiro ref(seed);
    CAPTURE(seed);
    bool same = true;
    for (int i = 0; i < 10000; ++i) same = same && r.next() == ref.next();
    CHECK(same);
  }
}

TEST_CASE("rng: the same seed gives the same stream, different seeds streams with no value in common") {
  rng a(7), b(7), c(8), d(1ULL << 32 | 7);
  std::vector<std::uint64_t> va, vc, vd;
  for (int i = 0; i < 1000; ++i) {
    va.push_back(a.next());
    CHECK(b.next() == va.back());
    vc.push_back(c.next());
    vd.push_back(d.next());
  }
  int common = 0;
  for (auto x : va)
    for (std::size_t j = 0; j < vc.size(); ++j) common += (x == vc[j]) + (x == vd[j]);
  CHECK(common == 0);  // 64-bit values: a coincidence has probability ~1e-13
  // the default seed is 1
  rng dflt, one(1);
  CHECK(dflt.next() == one.next());
}

TEST_CASE("rng: uniform() lies in [0, 1) on the 2^-53 grid with mean 1/2 and variance 1/12") {
  rng r(2024);
  double sum = 0, sq = 0;
  bool in_range = true, on_grid = true;
  for (int i = 0; i < draws; ++i) {
    const double u = r.uniform();
    in_range = in_range && u >= 0 && u < 1;
    const double scaled = u * 0x1p53;
    on_grid = on_grid && scaled == std::floor(scaled);
    sum += u;
    sq += (u - 0.5) * (u - 0.5);
  }
  CHECK(in_range);
  CHECK(on_grid);
  const double mean = sum / draws, var = sq / draws;
  CHECK(std::fabs(mean - 0.5) < 5 * std::sqrt(1.0 / 12 / draws));
  // Var[(u - 1/2)^2] = 1/80 - 1/144 = 1/180
  CHECK(std::fabs(var - 1.0 / 12) < 5 * std::sqrt(1.0 / 180 / draws));
  // the largest value it can give is 1 - 2^-53, never 1
  CHECK(static_cast<double>((~std::uint64_t(0)) >> 11) * 0x1p-53 < 1.0);
}

TEST_CASE("rng: below(n) lies in [0, n) and is uniform over n bins (chi-square), below(1) is 0") {
  for (std::uint64_t n : {2ULL, 7ULL, 10ULL, 1000ULL}) {
    rng r(n);
    std::vector<long> count(static_cast<std::size_t>(n), 0);
    bool in_range = true;
    for (int i = 0; i < draws; ++i) {
      const auto k = r.below(n);
      in_range = in_range && k < n;
      if (k < n) ++count[static_cast<std::size_t>(k)];
    }
    CAPTURE(n);
    CHECK(in_range);
    const double expected = double(draws) / double(n);
    double chi2 = 0;
    for (long c : count) chi2 += (double(c) - expected) * (double(c) - expected) / expected;
    const double dof = double(n - 1);
    CAPTURE(chi2);
    CHECK(chi2 < dof + 5 * std::sqrt(2 * dof));  // chi-square: mean dof, variance 2 dof
    CHECK(chi2 > dof - 5 * std::sqrt(2 * dof));  // not suspiciously flat either (not a counter)
  }
  rng r(3);
  bool zero = true;
  for (int i = 0; i < 1000; ++i) zero = zero && r.below(1) == 0;
  CHECK(zero);
}

TEST_CASE("rng: normal() has mean 0, variance 1 and fourth moment 3, and stays finite") {
  rng r(99);
  double m1 = 0, m2 = 0, m4 = 0;
  bool finite = true;
  for (int i = 0; i < draws; ++i) {
    const double z = r.normal();
    finite = finite && std::isfinite(z);
    m1 += z;
    m2 += z * z;
    m4 += z * z * z * z;
  }
  CHECK(finite);
  m1 /= draws;
  m2 /= draws;
  m4 /= draws;
  CHECK(std::fabs(m1) < 5 * std::sqrt(1.0 / draws));
  CHECK(std::fabs(m2 - 1) < 5 * std::sqrt(2.0 / draws));   // Var[z^2] = 3 - 1
  CHECK(std::fabs(m4 - 3) < 5 * std::sqrt(96.0 / draws));  // Var[z^4] = 105 - 9
}
