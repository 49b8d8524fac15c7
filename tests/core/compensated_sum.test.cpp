// Compensated sums against exact references. Every term is an integer multiple of a power of two,
// so the exact sum is an int64 (or __int128) and its double is one correct rounding:
// - neumaier_sum recovers 1e16 + 1 - 1e16 = 1 and 2^60 + many small terms, which plain double
//   addition loses entirely, and on terms of both signs that cancel stays within its bound
//   2 eps |sum| + n eps^2 sum|terms| of the exact sum (plain summation does not);
// - blocked_sum: a large term alone in its block loses nothing from the blocks after it (their
//   plain partials are exact, the Neumaier fold keeps what 2^60 cannot hold); any mixture stays
//   within Block eps sum|terms|; its lanes are independent; add(k, v) + tick() is add(array).

#include <doctest/doctest.h>

#include <jampack/core/compensated_sum.hpp>
#include <jampack/core/random.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

using namespace jampack;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

double naive(const std::vector<double>& v) {
  double s = 0;
  for (double a : v) s += a;
  return s;
}

double neumaier(const std::vector<double>& v) {
  neumaier_sum<double> s;
  for (double a : v) s.add(a);
  return s.value();
}

/// Terms m_i 2^-30 with integers |m_i| < 2^52 of both signs; the exact sum in integers.
struct exact_terms {
  std::vector<double> terms;
  __extension__ __int128 exact_units = 0;  // sum of m_i (int64 partial sums could overflow)
  double abs_sum = 0;        // sum |terms| (to rounding: only used in a bound)
  double exact() const { return static_cast<double>(static_cast<long double>(exact_units)) * 0x1p-30; }
};

/// Large terms +m and -m in shuffled order, with small terms between: the exact sum is the small
/// part (about 0.05) while plain partial sums wander to 2^29 and round at every step.
exact_terms cancelling_terms(int n, std::uint64_t seed) {
  rng r(seed);
  std::vector<std::int64_t> m;
  for (int i = 0; i < n / 3; ++i) {
    const auto big = static_cast<std::int64_t>(r.below(std::uint64_t(1) << 52));
    m.push_back(big);
    m.push_back(-big);
    m.push_back(static_cast<std::int64_t>(r.below(1u << 20)) - (1 << 19));
  }
  for (std::size_t i = m.size() - 1; i > 0; --i) std::swap(m[i], m[r.below(i + 1)]);  // Fisher-Yates
  exact_terms t;
  for (std::int64_t k : m) {
    t.terms.push_back(static_cast<double>(k) * 0x1p-30);  // exact: |k| < 2^53
    t.exact_units += k;
    t.abs_sum += std::fabs(t.terms.back());
  }
  return t;
}

}  // namespace

TEST_CASE("neumaier_sum gives 1e16 + 1 - 1e16 = 1, where plain double addition gives 0") {
  const std::vector<double> v{1e16, 1.0, -1e16};
  REQUIRE(naive(v) == 0.0);  // 1e16 + 1 rounds back to 1e16 (the spacing there is 2)
  CHECK(neumaier(v) == 1.0);
  const std::vector<double> w{1.0, 1e100, 1.0, -1e100};  // Kahan's own sum fails this one
  REQUIRE(naive(w) == 0.0);
  CHECK(neumaier(w) == 2.0);
}

TEST_CASE("neumaier_sum keeps 2^60 + 100000 small terms exactly; plain addition drops every one") {
  std::vector<double> v{0x1p60};
  std::int64_t exact = std::int64_t(1) << 60;
  for (int i = 0; i < 100000; ++i) {
    const double small = (i % 2) ? 64.0 : 127.0;  // below half the spacing (128) of doubles at 2^60
    v.push_back(small);
    exact += static_cast<std::int64_t>(small);
  }
  REQUIRE(naive(v) == 0x1p60);
  const double reference = static_cast<double>(exact);  // one rounding of the exact sum
  CHECK(same_bits(neumaier(v), reference));
}

TEST_CASE("neumaier_sum of cancelling terms is within 2 eps |sum| + n eps^2 sum|terms| of the exact sum") {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto t = cancelling_terms(30000, seed);
    const double exact = t.exact();
    const double bound = 2 * eps * std::fabs(exact) + double(t.terms.size()) * eps * eps * t.abs_sum;
    CAPTURE(seed);
    CHECK(std::fabs(neumaier(t.terms) - exact) <= bound);
    // the test can fail: plain summation misses this bound by orders of magnitude
    CHECK(std::fabs(naive(t.terms) - exact) > 100 * bound);
  }
}

TEST_CASE("blocked_sum: a large term alone in its block loses nothing from the exact blocks after it") {
  blocked_sum<double, 1, 32> s;
  std::vector<double> plain{0x1p60};
  s.add({0x1p60});
  for (int i = 1; i < 32; ++i) s.add({0.0});  // the first block: 2^60 alone
  std::int64_t exact = std::int64_t(1) << 60;
  for (int i = 0; i < 32 * 1000; ++i) {
    const double small = (i % 2) ? 1.0 : 3.0;  // each block's partial is 64: exact, below 128
    s.add({small});
    plain.push_back(small);
    exact += static_cast<std::int64_t>(small);
  }
  REQUIRE(naive(plain) == 0x1p60);
  CHECK(same_bits(s.value()[0], static_cast<double>(exact)));
}

TEST_CASE("blocked_sum of cancelling terms is within Block eps sum|terms| of the exact sum, for Block 1, 8 and 32") {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const auto t = cancelling_terms(30000, seed);
    const double exact = t.exact();
    blocked_sum<double, 1, 1> s1;
    blocked_sum<double, 1, 8> s8;
    blocked_sum<double, 1, 32> s32;
    for (double a : t.terms) {
      s1.add({a});
      s8.add({a});
      s32.add({a});
    }
    CAPTURE(seed);
    const double slack = double(t.terms.size()) * eps * eps * t.abs_sum;
    CHECK(std::fabs(s1.value()[0] - exact) <= 2 * eps * std::fabs(exact) + slack);  // Block 1 is neumaier_sum
    CHECK(same_bits(s1.value()[0], neumaier(t.terms)));
    CHECK(std::fabs(s8.value()[0] - exact) <= 2 * eps * std::fabs(exact) + 8 * eps * t.abs_sum);
    CHECK(std::fabs(s32.value()[0] - exact) <= 2 * eps * std::fabs(exact) + 32 * eps * t.abs_sum);
  }
}

TEST_CASE("blocked_sum lanes are independent sums, and add(k, v) + tick() is add(array) bit for bit") {
  const auto a = cancelling_terms(10007, 3), b = cancelling_terms(10007, 4);
  blocked_sum<double, 2, 32> both, by_element;
  blocked_sum<double, 1, 32> only_a, only_b;
  for (std::size_t i = 0; i < a.terms.size(); ++i) {
    both.add({a.terms[i], b.terms[i]});
    by_element.add(0, a.terms[i]);
    by_element.add(1, b.terms[i]);
    by_element.tick();
    only_a.add({a.terms[i]});
    only_b.add({b.terms[i]});
  }
  const auto v = both.value(), w = by_element.value();
  CHECK(same_bits(v[0], only_a.value()[0]));
  CHECK(same_bits(v[1], only_b.value()[0]));
  CHECK(same_bits(v[0], w[0]));
  CHECK(same_bits(v[1], w[1]));
  // value() folds the open partial: asking twice changes nothing
  const auto again = both.value();
  CHECK(same_bits(again[0], v[0]));
  CHECK(same_bits(again[1], v[1]));
}
