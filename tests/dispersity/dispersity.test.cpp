// Size sets. BD: the paper's D_small = 1, D_large = 1.4 at 50:50, contact distances from the
// (D_i + D_j)/2 table. PD: P(D) ~ D^-3 on [D_min, D_min/0.45] with mean 1 (D_min = 0.725),
// deterministic for a seed; its sample mean, extremes and histogram are checked against the
// exact distribution (mean 2 D_min D_max / (D_min + D_max), second moment
// c ln(D_max/D_min), CDF F(D) = (D_min^-2 - D^-2) / (D_min^-2 - D_max^-2)). Bad sizes throw
// jampack::invalid_input naming the value.

#include <doctest/doctest.h>

#include <jampack/dispersity.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>
#include "support/scalars.hpp"

using namespace jampack;

namespace {

template <class S>
S eps() {
  return std::numeric_limits<S>::epsilon();
}

}  // namespace

TEST_CASE_TEMPLATE("bidisperse defaults are the paper's BD model: D = 1 and 1.4 at 50:50", S, JT_SCALARS) {
  for (index_type n : {2, 100, 2000}) {
    const bidisperse<S> bd(n);
    CHECK(bd.small_diameter() == S(1));
    CHECK(bd.large_diameter() == doctest::Approx(1.4).epsilon(1e-15));
    CHECK(bd.min_diameter() == bd.small_diameter());
    CHECK(bd.max_diameter() == bd.large_diameter());
    index_type large = 0;
    for (index_type i = 0; i < n; ++i) {
      large += bd.type(i);
      CHECK(bd.diameter(i) == (bd.type(i) ? bd.large_diameter() : bd.small_diameter()));
    }
    CHECK(2 * large == n);
    CHECK_NOTHROW(bd.check(n));
  }
  // an odd count splits as evenly as it can
  const bidisperse<S> odd(101);
  index_type large = 0;
  for (index_type i = 0; i < 101; ++i) large += odd.type(i);
  CHECK((large == 50 || large == 51));
  // other fractions round to the nearest count
  const bidisperse<S> quarter(100, S(1), S(2), 0.25);
  large = 0;
  for (index_type i = 0; i < 100; ++i) large += quarter.type(i);
  CHECK(large == 25);
}

// The paper's ratio is 1.4 exactly; in long double "1.4" must be the long double nearest 1.4,
// not the double nearest 1.4 widened (which is 9e-17 short: ~800 ulps of a long double).
TEST_CASE_TEMPLATE("bidisperse default diameters are 1 and 1.4 to the scalar's precision", S, JT_SCALARS) {
  using std::abs;
  const S exact = S(7) / S(5);
  CHECK(abs(bidisperse<S>(10).large_diameter() - exact) <= eps<S>() * exact);
  CHECK(abs(bidisperse<S>().large_diameter() - exact) <= eps<S>() * exact);
  CHECK(bidisperse<S>().small_diameter() == S(1));
  // and the mixed contact distance is their mean, (1 + 1.4)/2 = 1.2
  const bidisperse<S> mixed(std::vector<std::uint8_t>{0, 1}, S(1), exact);
  CHECK(abs(mixed.pair_diameter(0, 1) - S(6) / S(5)) <= eps<S>() * S(1.2));
}

TEST_CASE_TEMPLATE("bidisperse contact distances are (D_i + D_j)/2 from the table", S, JT_SCALARS) {
  using std::abs;
  for (auto [ds, dl] : {std::pair<S, S>{S(1), S(7) / S(5)}, std::pair<S, S>{S(0.8), S(1.3)}, std::pair<S, S>{S(2), S(1)}}) {
    const bidisperse<S> bd(std::vector<std::uint8_t>{0, 1, 0, 1, 1}, ds, dl);
    for (index_type i = 0; i < 5; ++i)
      for (index_type j = 0; j < 5; ++j) {
        const S want = (bd.diameter(i) + bd.diameter(j)) / 2;
        CHECK(abs(bd.pair_diameter(i, j) - want) <= eps<S>() * want);
        CHECK(bd.pair_diameter(i, j) == bd.pair_diameter(j, i));
      }
    CHECK(bd.pair_diameter(0, 1) == (ds + dl) / 2);
    CHECK(bd.max_diameter() == std::max(ds, dl));
    CHECK(bd.min_diameter() == std::min(ds, dl));
  }
  bidisperse<S> bd(std::vector<std::uint8_t>{0, 1, 1}, S(1), S(7) / S(5));
  const S before = bd.pair_diameter(0, 2);
  bd.swap(0, 1);  // a swap move exchanges species, not positions
  CHECK(bd.type(0) == 1);
  CHECK(bd.type(1) == 0);
  CHECK(bd.pair_diameter(0, 2) == bd.large_diameter());
  CHECK(bd.pair_diameter(1, 2) == before);
}

TEST_CASE_TEMPLATE("bad bidisperse sizes throw invalid_input naming the value", S, JT_SCALARS) {
  CHECK_THROWS_WITH_AS(bidisperse<S>(10, S(0)), doctest::Contains("small diameter is 0"), invalid_input);
  CHECK_THROWS_WITH_AS(bidisperse<S>(10, S(1), S(-1.5)), doctest::Contains("large diameter is -1.5"), invalid_input);
  CHECK_THROWS_WITH_AS(bidisperse<S>(10, S(1), std::numeric_limits<S>::infinity()),
                       doctest::Contains("large diameter is inf"), invalid_input);
  CHECK_THROWS_WITH_AS(bidisperse<S>(10, std::numeric_limits<S>::quiet_NaN()), doctest::Contains("small diameter is nan"),
                       invalid_input);
  CHECK_THROWS_WITH_AS(bidisperse<S>(10, S(1), S(1.4), 1.5), doctest::Contains("fraction of large particles is 1.5"),
                       invalid_input);
  CHECK_THROWS_WITH_AS(bidisperse<S>(-3), doctest::Contains("particle count is -3"), invalid_input);
  CHECK_THROWS_WITH_AS(bidisperse<S>(std::vector<std::uint8_t>{0, 2}, S(1), S(1.4)),
                       doctest::Contains("type of particle 1 is 2"), invalid_input);
  CHECK_THROWS_WITH_AS(bidisperse<S>(10).check(12), doctest::Contains("hold 10 particles but the configuration has 12"),
                       invalid_input);
}

TEST_CASE_TEMPLATE("polydisperse holds one diameter a particle and rejects diameters <= 0 by index and value", S, JT_SCALARS) {
  const polydisperse<S> pd(std::vector<S>{S(1.25), S(0.75), S(1.5)});
  CHECK(pd.pair_diameter(0, 1) == S(1));
  CHECK(pd.pair_diameter(1, 2) == S(1.125));
  CHECK(pd.pair_diameter(2, 2) == S(1.5));
  CHECK(pd.min_diameter() == S(0.75));
  CHECK(pd.max_diameter() == S(1.5));
  CHECK_NOTHROW(pd.check(3));
  CHECK_THROWS_WITH_AS(pd.check(4), doctest::Contains("hold 3 diameters but the configuration has 4"), invalid_input);
  CHECK_THROWS_WITH_AS(polydisperse<S>(std::vector<S>{S(1), S(0), S(1)}), doctest::Contains("diameter of particle 1 is 0"),
                       invalid_input);
  CHECK_THROWS_WITH_AS(polydisperse<S>(std::vector<S>{S(1), S(1), S(-0.5)}),
                       doctest::Contains("diameter of particle 2 is -0.5"), invalid_input);
  CHECK_THROWS_WITH_AS(polydisperse<S>(std::vector<S>{std::numeric_limits<S>::quiet_NaN()}),
                       doctest::Contains("diameter of particle 0 is nan"), invalid_input);
  CHECK_THROWS_WITH_AS(polydisperse<S>(std::vector<S>{S(1), std::numeric_limits<S>::infinity()}),
                       doctest::Contains("diameter of particle 1 is inf"), invalid_input);
  CHECK_THROWS_WITH_AS(inverse_cube_diameters<S>(10, S(0), S(0.45), 1), doctest::Contains("minimum diameter is 0"),
                       invalid_input);
  CHECK_THROWS_WITH_AS(inverse_cube_diameters<S>(10, S(1), S(1.5), 1), doctest::Contains("size ratio D_min/D_max is 1.5"),
                       invalid_input);
  CHECK_THROWS_WITH_AS(inverse_cube_diameters<S>(10, S(1), S(0), 1), doctest::Contains("size ratio D_min/D_max is 0"),
                       invalid_input);
  CHECK_THROWS_WITH_AS(inverse_cube_diameters<S>(-1, S(1), S(0.45), 1), doctest::Contains("particle count is -1"),
                       invalid_input);
}

namespace {

/// The paper's PD law, exactly: P(D) = c D^-3 on [d_min, d_max].
template <class S>
struct inverse_cube_law {
  S d_min = S(29) / S(40);       // 0.725
  S d_max = d_min / (S(9) / S(20));  // 0.725 / 0.45
  S a = 1 / (d_min * d_min);
  S b = 1 / (d_max * d_max);
  S c = 2 / (a - b);
  S mean() const { return c * (1 / d_min - 1 / d_max); }
  S second_moment() const {
    using std::log;
    return c * log(d_max / d_min);
  }
  S cdf(S d) const { return (a - 1 / (d * d)) / (a - b); }
  /// The quantile: the diameter below which a fraction u of the particles lie.
  S quantile(S u) const {
    using std::sqrt;
    return 1 / sqrt(a - u * (a - b));
  }
};

}  // namespace

TEST_CASE_TEMPLATE("the paper's PD law has mean diameter 1 with D_min = 0.725 and D_max = D_min / 0.45", S, JT_SCALARS) {
  const inverse_cube_law<S> law;
  using std::abs;
  CHECK(abs(law.mean() - 1) <= 16 * eps<S>());
  CHECK(abs(law.cdf(law.d_max) - 1) <= 16 * eps<S>());
  CHECK(law.cdf(law.d_min) == S(0));
}

TEST_CASE_TEMPLATE("paper_polydisperse is deterministic for a seed and draws from P(D) ~ D^-3 on [0.725, 0.725/0.45]", S,
                   JT_SCALARS) {
  using std::abs;
  using std::sqrt;
  const inverse_cube_law<S> law;
  const index_type n = 100000;
  const auto pd = paper_polydisperse<S>(n, 42);
  const auto& d = pd.diameters();
  REQUIRE(d.size() == static_cast<std::size_t>(n));
  // deterministic: the same seed gives the same bits, another seed another sample
  CHECK(paper_polydisperse<S>(n, 42).diameters() == d);
  CHECK(paper_polydisperse<S>(1000, 43).diameters() != paper_polydisperse<S>(1000, 42).diameters());
  // the support, to a few ulps of rounding in the inversion
  CHECK(pd.min_diameter() >= law.d_min * (1 - 4 * eps<S>()));
  CHECK(pd.max_diameter() <= law.d_max * (1 + 4 * eps<S>()));
  // and the sample reaches both ends: the density is 2 D^-3 / (a - b) there, so the extremes of
  // 10^5 draws lie within ~1e-5 (lower end) and ~1e-4 (upper end) of the bounds
  CHECK(pd.min_diameter() - law.d_min < S(1e-4));
  CHECK(law.d_max - pd.max_diameter() < S(1e-3));
  // sample mean within four standard errors of 1
  S sum = 0, sum2 = 0;
  for (S di : d) {
    sum += di;
    sum2 += di * di;
  }
  const S mean = sum / S(n);
  const S variance = law.second_moment() - law.mean() * law.mean();
  const S se = sqrt(variance / S(n));
  CAPTURE(mean);
  CAPTURE(se);
  CHECK(abs(mean - 1) <= 4 * se);
  CHECK(abs(sum2 / S(n) - law.second_moment()) <= S(0.01) * law.second_moment());
  // histogram in 40 bins of equal probability under the law: chi-square with 39 degrees of
  // freedom (mean 39, sd 8.8); 96 is its 1e-6 upper quantile
  const int bins = 40;
  std::vector<S> edges(bins + 1);
  for (int k = 0; k <= bins; ++k) edges[static_cast<std::size_t>(k)] = law.quantile(S(k) / S(bins));
  std::vector<int> counts(bins, 0);
  for (S di : d) {
    int k = 0;
    while (k + 1 < bins && di >= edges[static_cast<std::size_t>(k + 1)]) ++k;
    ++counts[static_cast<std::size_t>(k)];
  }
  const double expected = double(n) / bins;
  double chi2 = 0;
  for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
  CAPTURE(chi2);
  CHECK(chi2 < 96);
  // the same test has the power to tell D^-3 from a nearby law: against P(D) ~ D^-2.5 on the
  // same support the chi-square is far beyond any chance value
  using std::pow;
  const S lo = pow(law.d_min, S(-1.5)), hi = pow(law.d_max, S(-1.5));
  double chi2_alt = 0;
  for (int k = 0; k < bins; ++k) {
    const S f0 = (lo - pow(edges[static_cast<std::size_t>(k)], S(-1.5))) / (lo - hi);
    const S f1 = (lo - pow(edges[static_cast<std::size_t>(k + 1)], S(-1.5))) / (lo - hi);
    const double e = double(n) * double(f1 - f0);
    chi2_alt += (counts[static_cast<std::size_t>(k)] - e) * (counts[static_cast<std::size_t>(k)] - e) / e;
  }
  CAPTURE(chi2_alt);
  CHECK(chi2_alt > 1000);
  // the fraction below the median diameter of the law is 1/2 within 4 standard errors
  index_type below = 0;
  const S median = law.quantile(S(0.5));
  for (S di : d) below += di < median;
  CHECK(abs(S(below) / S(n) - S(0.5)) <= 4 * sqrt(S(0.25) / S(n)));
}
