// Athermal quasistatic shear at constant volume, in double and long double, on relaxed 3D BD
// packings at phi = 0.70 (CG, max force 1e-14 / 1e-17):
// - small strains (10 steps of 1e-6) follow the elastic branch: sigma_xz(gamma) is a line
//   (fit residual below 1e-4 of its rise) with slope G > 0; G agrees with a central difference
//   of sigma_xz at gamma = 0, and with the curvature of the relaxed energy U(gamma) / V, which
//   goes through the energy alone, not the virial; the energy's slope is V sigma_xz;
// - shearing back to gamma = 0 returns every non-rattler within 1e-9 and the energy;
// - a cycle of amplitude 1e-4 is reversible (absorbing_cycle == 1), and a packing at the
//   absorbing state of a larger cycle (0.02) comes back to itself after one more cycle;
// - gamma_stress and gamma_isostatic are the first strains where the observed sigma_xz exceeds
//   the threshold and where Z_NR >= 2d; NaN when never (an unjammed packing);
// - the strain lands exactly on gamma_0 + k dgamma (not on an accumulated sum);
// - bad strain parameters throw invalid_input naming the value.

#include <doctest/doctest.h>

#include "support/packings.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>
#include "support/scalars.hpp"

using namespace jt;

// not quad: tens of AQS relaxations of N = 128 take minutes in software arithmetic
TEST_CASE_TEMPLATE("small strains of a jammed packing follow the elastic branch, and shearing back returns the start", S,
                   JT_SCALARS_NOT_QUAD) {
  using std::abs;
  const double tol = force_tolerance<S>();
  const max_force_below conv{tol};
  conjugate_gradient cg;
  auto p = relaxed_packing<S>(128, 5);
  const positions_t<3, S> x0 = p.x;
  const auto start = measure(p.scene, p.x);
  const S v = p.scene.box().volume();
  REQUIRE(start.contacts.z_nr > 6);  // jammed, hyperstatic

  std::vector<S> gamma{0}, sigma{start.shear_stress}, energy{start.energy};
  aqs_parameters ap;
  ap.dgamma = 1e-6;
  ap.gamma_max = 1e-5;
  const auto out = aqs_shear(p.scene, p.x, cg, conv, ap, constant_volume{}, [&](const auto& rec, auto&, auto&) {
    gamma.push_back(rec.gamma);
    sigma.push_back(rec.observed.shear_stress);
    energy.push_back(rec.observed.energy);
    // no rearrangement on the elastic branch: the contact network stays as it was
    CHECK(rec.observed.contacts.contacts == start.contacts.contacts);
  });
  REQUIRE(out.status == minimize_status::converged);
  REQUIRE(out.steps == 10);
  CHECK(out.max_force <= S(tol));

  const auto line = fit_line(gamma, sigma);
  const S g_fit = line.slope;
  CAPTURE(g_fit);
  CHECK(g_fit > 0);
  CHECK(line.max_residual < S(1e-4) * g_fit * S(1e-5));
  CHECK(relative(line.intercept, start.shear_stress) < S(1e-6));

  // central difference of sigma_xz at gamma = 0, from the start, either way
  const S h = S(2e-6);
  auto sigma_at = [&](S g) {
    auto q = p;
    q.x = x0;
    q.scene.box().set_strain(0);
    return aqs_step(q.scene, q.x, cg, conv, g).observed.shear_stress;
  };
  const S g_fd = (sigma_at(h) - sigma_at(-h)) / (2 * h);
  CHECK(relative(g_fd, g_fit) < S(1e-4));

  // the energy route: U(gamma) = U0 + V sigma_0 gamma + V G gamma^2 / 2 along the relaxed path
  const S dg = S(5e-6);
  const S g_energy = (energy[10] - 2 * energy[5] + energy[0]) / (v * dg * dg);
  CHECK(relative(g_energy, g_fit) < S(1e-4));
  CHECK(relative((energy[10] - energy[0]) / (v * S(1e-5)), sigma[5]) < S(1e-6));

  // back down to gamma = 0 along the same steps
  for (int k = 9; k >= 0; --k) REQUIRE(aqs_step(p.scene, p.x, cg, conv, S(k) * S(1e-6)).relaxation.converged());
  CHECK(p.scene.box().strain() == 0);
  const auto back = measure(p.scene, p.x);
  CHECK(max_displacement(p.scene.box(), p.x, x0, start.contacts.is_rattler) < S(1e-9));
  CHECK(relative(back.energy, start.energy) < S(1e-12));
  CHECK(abs(back.shear_stress - start.shear_stress) < S(1e-6) * g_fit * S(1e-5));
}

// not quad: tens of AQS relaxations of N = 128 take minutes in software arithmetic
TEST_CASE_TEMPLATE("a cyclic shear of amplitude 1e-4 is reversible: the first cycle is absorbing", S, JT_SCALARS_NOT_QUAD) {
  conjugate_gradient cg;
  auto p = relaxed_packing<S>(64, 5);
  const positions_t<3, S> x0 = p.x;
  const auto rattlers = contact_numbers(p.scene, p.x).is_rattler;
  cyclic_parameters cp;
  cp.dgamma = 1e-5;
  cp.amplitude = 1e-4;
  cp.cycles = 1;
  long steps = 0;
  S peak = 0, trough = 0;
  const auto out = cyclic_shear(p.scene, p.x, cg, max_force_below{force_tolerance<S>()}, cp, constant_volume{},
                                [&](const auto& rec, auto&, auto&) {
                                  ++steps;
                                  peak = std::max(peak, rec.gamma);
                                  trough = std::min(trough, rec.gamma);
                                });
  CHECK(out.status == minimize_status::converged);
  CHECK(out.cycles == 1);
  CHECK(out.absorbing_cycle == 1);
  CHECK(out.last_cycle_displacement < S(1e-8));
  CHECK(steps == 40);  // 0 -> A -> 0 -> -A -> 0 in steps of A / 10
  CHECK(peak == S(10) * S(1e-5));
  CHECK(trough == -S(10) * S(1e-5));
  CHECK(p.scene.box().strain() == 0);
  CHECK(max_displacement(p.scene.box(), p.x, x0) < S(1e-8));
  CHECK(max_displacement(p.scene.box(), p.x, x0, rattlers) <= out.last_cycle_displacement);
}

// not quad: tens of AQS relaxations of N = 128 take minutes in software arithmetic
TEST_CASE_TEMPLATE("a packing at the absorbing state of a cyclic shear returns to itself after one more cycle", S, JT_SCALARS_NOT_QUAD) {
  conjugate_gradient cg;
  const max_force_below conv{force_tolerance<S>()};
  auto p = relaxed_packing<S>(64, 4);
  cyclic_parameters cp;
  cp.dgamma = 2e-3;
  cp.amplitude = 0.02;
  cp.cycles = 8;
  cp.stop_when_absorbed = true;
  const positions_t<3, S> x_start = p.x;
  const auto anneal = cyclic_shear(p.scene, p.x, cg, conv, cp);
  REQUIRE(anneal.status == minimize_status::converged);
  REQUIRE(anneal.absorbing_cycle > 0);
  CHECK(anneal.cycles == anneal.absorbing_cycle);  // stop_when_absorbed
  // the amplitude is large enough to rearrange the packing on the way to the absorbing state
  CHECK(max_displacement(p.scene.box(), p.x, x_start) > S(1e-3));

  const positions_t<3, S> x_abs = p.x;
  const S u_abs = p.scene.energy(p.x);
  S farthest = 0;  // how far the configuration goes during the cycle (non-affine part included)
  cp.cycles = 1;
  const auto again = cyclic_shear(p.scene, p.x, cg, conv, cp, constant_volume{}, [&](const auto&, auto& sc, auto& x) {
    farthest = std::max(farthest, max_displacement(sc.box(), x, x_abs));
  });
  CHECK(again.status == minimize_status::converged);
  CHECK(again.absorbing_cycle == 1);
  CHECK(max_displacement(p.scene.box(), p.x, x_abs) < S(1e-8));
  CHECK(relative(p.scene.energy(p.x), u_abs) < S(1e-10));
  CHECK(farthest > S(1e-2));  // it did move: the return is not a packing standing still
}

// not quad: tens of AQS relaxations of N = 128 take minutes in software arithmetic
TEST_CASE_TEMPLATE("gamma_stress and gamma_isostatic are the first strains past the stress threshold and Z_NR = 2d", S,
                   JT_SCALARS_NOT_QUAD) {
  conjugate_gradient cg;
  const max_force_below conv{force_tolerance<S>()};
  auto jammed = relaxed_packing<S>(64, 3);
  aqs_parameters ap;
  ap.dgamma = 1e-3;
  ap.gamma_max = 0.008;
  // run once to see the path, then set the threshold to the median stress: the first crossing
  // is a known step, and a rerun of the same path (deterministic) must report it
  std::vector<S> gammas, sigmas;
  std::vector<double> z_nr;
  {
    auto q = jammed;
    const auto path = aqs_shear(q.scene, q.x, cg, conv, ap, constant_volume{}, [&](const auto& rec, auto&, auto&) {
      gammas.push_back(rec.gamma);
      sigmas.push_back(rec.observed.shear_stress);
      z_nr.push_back(rec.observed.contacts.z_nr);
    });
    REQUIRE(path.status == minimize_status::converged);
  }
  REQUIRE(gammas.size() == 8);
  std::vector<S> sorted = sigmas;
  std::sort(sorted.begin(), sorted.end());
  ap.stress_threshold = double((sorted[3] + sorted[4]) / 2);
  S expect_stress = std::numeric_limits<S>::quiet_NaN(), expect_iso = std::numeric_limits<S>::quiet_NaN();
  for (std::size_t k = 0; k < gammas.size(); ++k) {
    using std::isnan;
    if (isnan(expect_stress) && sigmas[k] > S(ap.stress_threshold)) expect_stress = gammas[k];
    if (isnan(expect_iso) && z_nr[k] >= 6) expect_iso = gammas[k];
  }
  auto q = jammed;
  const auto out = aqs_shear(q.scene, q.x, cg, conv, ap);
  CHECK(out.gamma_stress == expect_stress);
  CHECK(out.gamma_isostatic == expect_iso);
  CHECK(out.steps == 8);
  CHECK(out.last.gamma == gammas.back());

  // an unjammed packing carries no stress and no contacts: neither strain is ever reached
  auto loose = random_bd_packing<S>(64, S(0.50), 3);
  REQUIRE(relax(loose.scene, loose.x, cg, conv).observed.energy == 0);
  ap.gamma_max = 0.005;
  ap.stress_threshold = 1e-11;
  const auto none = aqs_shear(loose.scene, loose.x, cg, conv, ap);
  CHECK(none.status == minimize_status::converged);
  using std::isnan;
  CHECK(isnan(none.gamma_stress));
  CHECK(isnan(none.gamma_isostatic));
  CHECK(none.last.observed.shear_stress == 0);
}

TEST_CASE_TEMPLATE("aqs_shear lands exactly on gamma_0 + k dgamma at every step", S, JT_SCALARS) {
  conjugate_gradient cg;
  auto p = relaxed_packing<S>(64, 2);
  const S gamma0 = S(0.3);
  affine_shear(p.scene.box(), p.x, gamma0);
  aqs_parameters ap;
  ap.dgamma = 1e-3;
  ap.gamma_max = 0.01;
  if constexpr (std::is_same_v<S, double>) {
    // the premise: ten additions of 1e-3 miss 10 * 1e-3 in double, so an accumulating loop fails
    S sum = 0;
    for (int k = 0; k < 10; ++k) sum += S(1e-3);
    REQUIRE(sum != S(10) * S(1e-3));
  }
  long k = 0;
  const auto out = aqs_shear(p.scene, p.x, cg, max_force_below{force_tolerance<S>()}, ap, constant_volume{},
                             [&](const auto& rec, auto& sc, auto&) {
                               ++k;
                               CHECK(rec.step == k);
                               CHECK(rec.gamma == gamma0 + S(k) * S(1e-3));
                               CHECK(sc.box().strain() == rec.gamma);
                             });
  CHECK(out.steps == 10);
  CHECK(p.scene.box().strain() == gamma0 + S(10) * S(1e-3));
  CHECK(out.last.gamma == gamma0 + S(10) * S(1e-3));
}

TEST_CASE("AQS rejects a strain step or range that is not finite and positive, naming the value") {
  conjugate_gradient cg;
  auto p = random_bd_packing<double>(64, 0.7, 2);
  const max_force_below conv{};
  aqs_parameters ap;
  ap.dgamma = -1e-3;
  CHECK_THROWS_WITH_AS(aqs_shear(p.scene, p.x, cg, conv, ap), doctest::Contains("dgamma is -0.001"), invalid_input);
  ap.dgamma = 0;
  CHECK_THROWS_WITH_AS(aqs_shear(p.scene, p.x, cg, conv, ap), doctest::Contains("dgamma is 0"), invalid_input);
  ap.dgamma = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(aqs_shear(p.scene, p.x, cg, conv, ap), invalid_input);
  ap.dgamma = 1e-3;
  ap.gamma_max = -0.1;
  CHECK_THROWS_WITH_AS(aqs_shear(p.scene, p.x, cg, conv, ap), doctest::Contains("-0.1"), invalid_input);
  cyclic_parameters cp;
  cp.cycles = -1;
  CHECK_THROWS_WITH_AS(cyclic_shear(p.scene, p.x, cg, conv, cp), doctest::Contains("cycle count is -1"), invalid_input);
  cp.cycles = 1;
  cp.dgamma = 0;
  CHECK_THROWS_AS(cyclic_shear(p.scene, p.x, cg, conv, cp), invalid_input);
  CHECK(p.scene.box().strain() == 0);  // nothing was sheared before the checks
}

TEST_CASE("a cyclic amplitude that is not a whole number of strain steps is refused or reached, never rounded silently") {
  // cyclic_shear runs round(amplitude / dgamma) steps a quarter cycle. With amplitude < dgamma/2
  // (0 included) that would be 0 steps: each "cycle" would apply no strain, compare the packing
  // with itself and report absorbing_cycle = 1, a reversible state never sheared. With
  // amplitude = 1.4 dgamma the cycle silently goes to 1.0 dgamma, and nothing reports the
  // amplitude actually used. Either the call is rejected as bad input, or the cycle reaches the
  // amplitude asked for.
  conjugate_gradient cg;
  const max_force_below conv{};
  auto p = relaxed_packing<double>(64, 1);
  for (double amplitude : {0.0, 4e-4, 1.4e-3}) {
    CAPTURE(amplitude);
    auto q = p;
    cyclic_parameters cp;
    cp.dgamma = 1e-3;
    cp.amplitude = amplitude;
    cp.cycles = 2;
    double peak = 0;
    try {
      const auto out = cyclic_shear(q.scene, q.x, cg, conv, cp, constant_volume{},
                                    [&](const auto& rec, auto&, auto&) { peak = std::max(peak, double(rec.gamma)); });
      CHECK(out.steps > 0);
      CHECK(peak == doctest::Approx(amplitude).epsilon(1e-12));
      if (out.steps == 0) CHECK(out.absorbing_cycle == 0);  // no strain, no evidence of reversibility
    } catch (const invalid_input& e) {
      CHECK(std::string(e.what()).find("amplitude") != std::string::npos);
    }
  }
}

// not quad: 100 AQS relaxations of N = 64, a minute in software arithmetic
TEST_CASE_TEMPLATE("a long AQS path keeps positions within the cell and the force floor of its scalar", S, JT_SCALARS_NOT_QUAD) {
  // the premise: positions sheared affinely to gamma = 400 without wrapping carry the rounding of
  // |x| ~ 400 L, and that floor sits above the scalar's tolerance
  {
    auto p = relaxed_packing<S>(64, 3);
    affine_shear(p.scene.box(), p.x, S(400));
    const auto drifted = relax(p.scene, p.x, fire{}, max_force_below{force_tolerance<S>()});
    REQUIRE(p.x.cwiseAbs().maxCoeff() > 300 * p.scene.box().lengths()[0]);
    CHECK_FALSE(drifted.relaxation.converged());
    wrap_into_box(p.scene.box(), p.x);  // the same configuration, positions of order L
    CHECK(relax(p.scene, p.x, fire{}, max_force_below{force_tolerance<S>()}).relaxation.converged());
  }
  // aqs_shear wraps at every flip of the reduced tilt (half-integer strains): 5 strain units in
  // steps of 0.05, every step converged, every coordinate within two box lengths of the origin
  auto p = relaxed_packing<S>(64, 3);
  aqs_parameters ap;
  ap.dgamma = 0.05;
  ap.gamma_max = 5;
  S widest = 0;
  const auto out = aqs_shear(p.scene, p.x, fire{}, max_force_below{force_tolerance<S>()}, ap, constant_volume{},
                             [&](const auto&, auto&, auto& y) { widest = std::max(widest, S(y.cwiseAbs().maxCoeff())); });
  CHECK(out.status == minimize_status::converged);
  CHECK(out.steps == 100);
  CHECK(widest <= 2 * p.scene.box().lengths()[0]);
  CHECK(out.max_force <= S(force_tolerance<S>()));
}
