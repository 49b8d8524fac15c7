// Steady-state analysis of a strain path against hand formulas and known limits:
// - steady_window on a linear ramp y = a gamma + b: mean = a <gamma> + b, drift = a x (window
//   length) to rounding, and not steady; on a constant: drift 0, sem 0, steady;
// - on a constant plus iid noise of width sigma over many seeds: the block sem estimates
//   sigma / sqrt(n) (mean of sem^2 within 20%), the drift's scatter is the least-squares one,
//   sigma sqrt(12 (n-1) / (n (n+1))), and the window mean is within a few sem of the constant;
// - steady() of such a window holds in about 95% of seeds, as a two-sigma test would
//   (expected failure: drift is compared with the sem of the mean, sqrt(12) times smaller than
//   its own error, so a truly steady series passes only ~40% of the time: 78 of 200 seeds);
// - only points with gamma >= gamma_start count; fewer than 2 give NaN and not steady;
//   mismatched lengths and blocks < 2 are refused naming the values;
// - sample_mean: mean and sem sqrt(sum (x - m)^2 / (n (n - 1))) of hand-computed cases;
// - find_peak: the first maximum, as a brute-force scan finds it, skipping NaN.

#include <doctest/doctest.h>

#include <jampack/core/random.hpp>
#include <jampack/observables/steady_state.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using namespace jampack;

namespace {

std::vector<double> strains(int n, double dgamma) {
  std::vector<double> g;
  for (int k = 0; k < n; ++k) g.push_back(k * dgamma);
  return g;
}

std::vector<double> noisy_constant(int n, double c, double sigma, std::uint64_t seed) {
  rng r(seed);
  std::vector<double> y;
  for (int k = 0; k < n; ++k) y.push_back(c + sigma * r.normal());
  return y;
}

}  // namespace

TEST_CASE("steady_window: a linear ramp has mean a <gamma> + b and drift a x window, and is not steady") {
  const auto g = strains(201, 1e-3);  // 0 .. 0.2
  for (double a : {2.0, -0.5, 1e-3}) {
    std::vector<double> y;
    for (double x : g) y.push_back(a * x + 0.3);
    const auto s = steady_window(g, y, 0.1);  // points 100 .. 200: gamma 0.1 .. 0.2
    CAPTURE(a);
    CHECK(s.points == 101);
    CHECK(std::fabs(s.mean - (a * 0.15 + 0.3)) <= 1e-14);
    CHECK(std::fabs(s.drift - a * 0.1) <= 1e-12 * std::fabs(a));
    CHECK(s.sem > 0);
    CHECK_FALSE(s.steady());
  }
}

TEST_CASE("steady_window: a constant has drift 0 and sem 0 and is steady") {
  const auto g = strains(100, 1e-2);
  const std::vector<double> y(100, 0.125);
  const auto s = steady_window(g, y, 0.5);
  CHECK(s.points == 50);
  CHECK(s.mean == 0.125);
  CHECK(s.drift == 0);
  CHECK(s.sem == 0);
  CHECK(s.steady());
}

TEST_CASE("steady_window on iid noise: block sem ~ sigma/sqrt(n), drift scatter the least-squares one, mean within sem") {
  const int n = 1000, seeds = 200;
  const double sigma = 0.2, c = 1.5;
  const auto g = strains(n, 1e-3);
  double sem2 = 0, drift2 = 0;
  int within = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const auto s = steady_window(g, noisy_constant(n, c, sigma, std::uint64_t(seed)), 0.0, 20);
    REQUIRE(s.points == n);
    sem2 += s.sem * s.sem;
    drift2 += s.drift * s.drift;
    within += std::fabs(s.mean - c) <= 3 * sigma / std::sqrt(double(n));
    // each block sem within a factor 2 of the truth (chi with 19 degrees of freedom)
    CHECK(s.sem > 0.5 * sigma / std::sqrt(double(n)));
    CHECK(s.sem < 2.0 * sigma / std::sqrt(double(n)));
  }
  sem2 /= seeds;
  drift2 /= seeds;
  const double true_sem2 = sigma * sigma / n;
  const double true_drift2 = sigma * sigma * 12.0 * (n - 1) / (double(n) * (n + 1));
  CHECK(sem2 / true_sem2 > 0.8);
  CHECK(sem2 / true_sem2 < 1.2);
  CHECK(drift2 / true_drift2 > 0.7);  // the mean of 200 chi-square(1): within 3 standard errors
  CHECK(drift2 / true_drift2 < 1.3);
  CHECK(within >= 0.97 * seeds);  // 3 sigma: 99.7%
}

TEST_CASE("steady() of a constant plus iid noise holds in about 95% of windows (known deviation: ~40%)" *
          doctest::should_fail()) {
  const int n = 1000, seeds = 200;
  const auto g = strains(n, 1e-3);
  int steady = 0;
  for (int seed = 1; seed <= seeds; ++seed) steady += steady_window(g, noisy_constant(n, 0.0, 1.0, std::uint64_t(seed)), 0.0).steady();
  CAPTURE(steady);
  CHECK(steady >= 0.9 * seeds);
}

TEST_CASE("steady_window counts only gamma >= gamma_start; fewer than 2 points give NaN and not steady") {
  const std::vector<double> g{0.0, 0.1, 0.2, 0.3}, y{100.0, 1.0, 2.0, 3.0};
  const auto s = steady_window(g, y, 0.1, 3);
  CHECK(s.points == 3);
  CHECK(s.mean == doctest::Approx(2.0).epsilon(1e-15));
  // three blocks of one point: sem = sqrt(var{1,2,3} / 3) = sqrt(1/3)
  CHECK(s.sem == doctest::Approx(std::sqrt(1.0 / 3)).epsilon(1e-14));
  const auto one = steady_window(g, y, 0.3);
  CHECK(one.points == 1);
  CHECK(std::isnan(one.mean));
  CHECK_FALSE(one.steady());
  CHECK(steady_window(g, y, 1.0).points == 0);
}

TEST_CASE("steady_window refuses mismatched lengths and fewer than 2 blocks, naming the values") {
  const std::vector<double> g{0.0, 0.1, 0.2}, y{1.0, 2.0};
  CHECK_THROWS_WITH_AS((void)steady_window(g, y, 0.0), doctest::Contains("3 strains but 2 values"), invalid_input);
  CHECK_THROWS_WITH_AS((void)steady_window(g, g, 0.0, 1), doctest::Contains("block count is 1"), invalid_input);
}

TEST_CASE("sample_mean: mean and sem sqrt(sum (x - m)^2 / (n (n - 1))) of hand-computed cases") {
  const auto s = sample_mean({1.0, 2.0, 3.0, 4.0});
  CHECK(s.points == 4);
  CHECK(s.mean == 2.5);
  CHECK(s.sem == doctest::Approx(std::sqrt(5.0 / 12)).epsilon(1e-15));  // (2.25+0.25+0.25+2.25) / 12
  CHECK(s.drift == 0);
  CHECK(s.steady());
  const auto t = sample_mean({0.1, 0.1, 0.7});
  CHECK(t.mean == doctest::Approx(0.3).epsilon(1e-15));
  CHECK(t.sem == doctest::Approx(std::sqrt((0.04 + 0.04 + 0.16) / 6)).epsilon(1e-14));
  const auto one = sample_mean({7.0});
  CHECK(one.mean == 7.0);
  CHECK(one.sem == 0);
  const auto none = sample_mean({});
  CHECK(none.points == 0);
  CHECK(std::isnan(none.mean));
  CHECK_FALSE(none.steady());
}

TEST_CASE("find_peak is the first maximum a brute-force scan finds, skipping NaN") {
  rng r(5);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> g, y;
    for (int k = 0; k < 100; ++k) {
      g.push_back(0.01 * k);
      y.push_back(std::floor(10 * r.uniform()));  // many ties: the first maximum must win
    }
    const auto it = std::max_element(y.begin(), y.end());  // the first of equal maxima
    const auto p = find_peak(g, y);
    CHECK(p.value == *it);
    CHECK(p.gamma == g[static_cast<std::size_t>(it - y.begin())]);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto p = find_peak({0.0, 0.1, 0.2, 0.3}, {nan, 2.0, nan, 1.0});
  CHECK(p.value == 2.0);
  CHECK(p.gamma == 0.1);
  const auto empty = find_peak({}, {});
  CHECK(std::isnan(empty.value));
  CHECK(find_peak({0.0, 0.1}, {1.0, 5.0, 9.0}).value == 5.0);  // only the pairs that exist
}
