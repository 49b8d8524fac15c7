// Sample averages of strain paths (the SI's <phi(gamma)>) against hand formulas and brute force:
// - average_series: at each step the mean and standard error sqrt(sum (x - m)^2 / (n (n-1)))
//   of the samples' values, as a direct loop computes them; truncated to the shortest run; one
//   sample gives itself and sem 0; runs on different strain grids and no runs are refused;
// - averaged_steady: samples phi_k = c_k + a gamma (a common drift a, offsets c_k): the averaged
//   curve's window mean is <c> + a <gamma>, its drift a x window, the sem that of the c_k
//   (the scatter of independent samples, not of the curve); the SI criterion |drift| < tol
//   holds exactly when a x window < tol, and never on a run shorter than the window;
// - independent noisy steady samples: the sem over samples scales as 1/sqrt(samples).

#include <doctest/doctest.h>

#include <jampack/core/random.hpp>
#include <jampack/observables/sample_average.hpp>

#include <cmath>
#include <vector>

using namespace jampack;

namespace {

strain_series ramp(int steps, double dgamma, double offset, double slope) {
  strain_series s;
  for (int i = 0; i < steps; ++i) {
    const double g = i * dgamma;
    s.gamma.push_back(g);
    s.phi.push_back(offset + slope * g);
    s.pressure.push_back(2 * offset);
    s.shear_stress.push_back(offset * g);
    s.mu.push_back(offset * g / (2 * offset));
  }
  return s;
}

}  // namespace

TEST_CASE("average_series: the step-by-step mean and standard error over samples, as a direct loop gives them") {
  std::vector<strain_series> runs;
  rng r(7);
  for (int k = 0; k < 5; ++k) {
    auto s = ramp(30, 1e-3, 0.64 + 0.001 * k, 0.01);
    for (auto& p : s.pressure) p += 1e-4 * r.normal();
    runs.push_back(s);
  }
  const auto avg = average_series(runs);
  REQUIRE(avg.size() == 30);
  CHECK(avg.samples == 5);
  for (std::size_t i = 0; i < 30; ++i) {
    double m = 0;
    for (const auto& s : runs) m += s.pressure[i];
    m /= 5;
    double v = 0;
    for (const auto& s : runs) v += (s.pressure[i] - m) * (s.pressure[i] - m);
    CHECK(avg.mean.pressure[i] == doctest::Approx(m).epsilon(1e-14));
    CHECK(avg.sem.pressure[i] == doctest::Approx(std::sqrt(v / (5 * 4))).epsilon(1e-12));
    CHECK(avg.mean.phi[i] == doctest::Approx(0.642 + 0.01 * avg.mean.gamma[i]).epsilon(1e-14));
  }
}

TEST_CASE("average_series: the common steps of runs of different length; one sample is itself with sem 0") {
  std::vector<strain_series> runs{ramp(40, 1e-3, 0.65, 0), ramp(25, 1e-3, 0.66, 0)};
  CHECK(average_series(runs).size() == 25);
  const auto one = average_series({runs.front()});
  CHECK(one.mean.phi == runs.front().phi);
  for (double e : one.sem.phi) CHECK(e == 0);
}

TEST_CASE("average_series refuses runs on different strain grids and an empty sample list") {
  std::vector<strain_series> runs{ramp(20, 1e-3, 0.65, 0), ramp(20, 1e-4, 0.65, 0)};
  CHECK_THROWS_WITH_AS(average_series(runs), doctest::Contains("sample 1 has gamma 0.0001 at step 1"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(average_series({}), doctest::Contains("no samples"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(averaged_steady({ramp(20, 1e-3, 0.65, 0)}, 0), doctest::Contains("window is 0"), std::invalid_argument);
}

TEST_CASE("averaged_steady: window mean <c> + a <gamma>, drift a x window, sem the scatter of the sample offsets") {
  const double a = 5e-4, window = 0.2;
  const std::vector<double> offsets{0.640, 0.643, 0.645, 0.641, 0.646, 0.644};
  std::vector<strain_series> runs;
  for (double c : offsets) runs.push_back(ramp(601, 1e-3, c, a));  // gamma 0 .. 0.6
  const auto s = averaged_steady(runs, window);
  CHECK(s.samples == offsets.size());
  CHECK(s.to == doctest::Approx(0.6));
  CHECK(s.from == doctest::Approx(0.4));
  const double c_mean = sample_mean(offsets).mean;
  CHECK(s.phi.mean == doctest::Approx(c_mean + a * 0.5).epsilon(1e-12));  // <gamma> over [0.4, 0.6] is 0.5
  CHECK(s.phi.drift == doctest::Approx(a * window).epsilon(1e-9));
  CHECK(s.phi.sem == doctest::Approx(sample_mean(offsets).sem).epsilon(1e-9));
  CHECK(s.reached(2e-4));       // 1e-4 < 2e-4
  CHECK_FALSE(s.reached(5e-5)); // 1e-4 > 5e-5
  CHECK(s.pressure.drift == doctest::Approx(0).scale(1e-12));
  CHECK(s.complete);
}

TEST_CASE("averaged_steady: a run shorter than the window is averaged over all of it and never declared steady") {
  std::vector<strain_series> runs{ramp(51, 1e-3, 0.65, 0), ramp(51, 1e-3, 0.66, 0)};  // gamma 0 .. 0.05, no drift
  const auto s = averaged_steady(runs, 0.2);
  CHECK_FALSE(s.complete);
  CHECK(s.from == 0);
  CHECK(s.phi.drift == doctest::Approx(0).scale(1e-15));
  CHECK_FALSE(s.reached(2e-4));
  CHECK_FALSE(s.pressure_steady());
}

TEST_CASE("averaged_steady: for independent noisy steady samples the error falls as 1/sqrt(samples)") {
  auto sem_of = [](int samples) {
    std::vector<strain_series> runs;
    rng r(11);
    for (int k = 0; k < samples; ++k) {
      auto s = ramp(201, 1e-3, 0.65 + 1e-3 * r.normal(), 0);  // sample-to-sample scatter 1e-3
      runs.push_back(s);
    }
    return averaged_steady(runs, 0.1).phi.sem;
  };
  const double s16 = sem_of(16), s256 = sem_of(256);
  CHECK(s16 == doctest::Approx(1e-3 / 4).epsilon(0.35));
  CHECK(s256 == doctest::Approx(1e-3 / 16).epsilon(0.12));
}
