// Structural relaxation: S(k) of a lattice, F_s(k, t) of a rigid translation across the
// periodic wall, and the relaxation time of a dilute gas against the ballistic (Maxwell-
// Boltzmann) law F_s = exp(-k^2 T t^2 / 2).
#include <doctest/doctest.h>

#include <jampack/hard_sphere/preparation.hpp>
#include <jampack/hard_sphere/relaxation.hpp>

#include <cmath>
#include <numbers>

using namespace jampack;

namespace {

hard_sphere_system<3> cubic_lattice(int n, double a) {
  positions_t<3, double> x(3, n * n * n);
  int p = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) x.col(p++) << (i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a;
  return hard_sphere_system<3>(periodic_box<3>(Eigen::Vector3d::Constant(n * a)), x, std::vector<double>(static_cast<std::size_t>(p), 1.0));
}

}  // namespace

TEST_CASE("S(k) of a simple cubic lattice is N at its reciprocal vector and 0 elsewhere; the shell peak is found there") {
  const auto sys = cubic_lattice(6, 1.1);
  for (const auto& [k, s] : structure_factor_axes(sys, 12)) {
    const int n = static_cast<int>(std::lround(k * 6.6 / (2 * std::numbers::pi)));
    if (n % 6 == 0) CHECK(s == doctest::Approx(216.0).epsilon(1e-12));
    else CHECK(std::abs(s) < 1e-20 * 216 + 1e-12);
  }
  // shells: the only reciprocal vectors with 4 <= |k| <= 10 of a lattice of spacing 0.8 are
  // (2 pi / 0.8)(+-1, 0, 0) and permutations; every other vector of their shell has S = 0
  CHECK(first_peak_wavenumber(cubic_lattice(6, 0.8)) == doctest::Approx(2 * std::numbers::pi / 0.8).epsilon(1e-12));
}

TEST_CASE("the first peak of S(k) of a dense hard-sphere liquid lies near 2 pi / D") {
  // phi = 0.50, D = 1: the shell-averaged peak sits at k D ~ 6.5-7.5 (Percus-Yevick: ~6.8-7)
  const auto sys = random_hard_spheres<3>(std::vector<double>(500, 1.0), 0.50, 2);
  const double k = first_peak_wavenumber(sys);
  MESSAGE("first peak at k = " << k);
  CHECK(k > 6.2);
  CHECK(k < 7.8);
}

TEST_CASE("F_s(k, t) of a rigid translation by d along x is (cos(k d) + 2) / 3, also after crossing the wall") {
  auto sys = cubic_lattice(4, 1.5);
  const double k = 5.0;
  self_scattering<3, double> fs(sys, k);
  CHECK(fs.sample(sys) == doctest::Approx(1.0).epsilon(1e-15));
  double d = 0;
  for (int s = 0; s < 40; ++s) {  // 40 steps of 0.4: 16, more than twice the box length 6
    sys.positions().row(0).array() += 0.4;
    d += 0.4;
    sys.wrap();
    CHECK(fs.sample(sys) == doctest::Approx((std::cos(k * d) + 2) / 3).epsilon(1e-12));
  }
}

TEST_CASE("a dilute gas relaxes ballistically: tau_alpha = sqrt(2 / T) / k") {
  // phi = 0.01: mean free time ~ 10, so up to t ~ 0.2 the flights are free and
  // F_s(k, t) = <cos(k v_x t)> = exp(-k^2 T t^2 / 2), which falls to 1/e at t = sqrt(2 / T) / k
  auto sys = random_hard_spheres<3>(std::vector<double>(2000, 1.0), 0.01, 5);
  relaxation_parameters p;
  p.method = hard_sphere_method::edmd;
  p.k = 7.0;
  p.every = 0.005;
  p.andersen_rate = 0;
  p.max_samples = 200;
  const auto r = measure_relaxation(sys, p);
  REQUIRE(r.reached());
  MESSAGE("tau = " << r.tau << " against " << std::sqrt(2.0) / 7.0);
  CHECK(r.tau == doctest::Approx(std::sqrt(2.0) / 7.0).epsilon(0.03));
  CHECK(r.unit == "time");
  CHECK(r.fs.front() == 1.0);
}
