// Constant pressure: minimizing H = U + P* V over positions and volume, in double and long
// double, on 3D BD packings (FIRE throughout; CG is covered by the descent test in
// tests/minimize/conjugate_gradient.test.cpp):
// - at gamma = 0 the minimum has P within 1e-4 of P* for P* = 1e-5 ... 1e-1, measured afresh
//   from the scene, and dH/dlnV vanishes there relative to P* V, both as the objective's
//   volume_derivative() and as a central difference of U + P* V under affine dilation;
// - that minimum is a constant-volume minimum at the phi it reached: nothing moves when the
//   energy is minimized at fixed volume, a perturbation relaxes back, and P stays P*;
// - an unjammed start (phi = 0.5) at P* = 1e-6 compresses until it jams: phi > 0.6 and an
//   isostatic contact network, Z_NR near 2d;
// - a pressure <= 0 is rejected with invalid_input naming the value, before anything moves;
// - constant-pressure AQS keeps P at P* at every step, with the box shape and strain imposed.

#include <doctest/doctest.h>

#include "support/packings.hpp"

#include <cmath>
#include <vector>
#include "support/scalars.hpp"

using namespace jt;

namespace {

/// Convergence at constant pressure: the force tolerance and |P - P*| / P* < 1e-6 (tighter
/// than the 1e-4 the tests check, so that a fresh evaluation has room for its rounding).
template <class S>
auto pressure_convergence() {
  return all_of{max_force_below{force_tolerance<S>()}, pressure_within{1e-6}};
}

/// H(ln V) = U + P* V at the packing dilated affinely by ln V -> ln V + t.
template <class S>
S enthalpy_dilated(packing<S> p, S target, S t) {
  using std::exp;
  affine_scale(p.scene.box(), p.x, exp(t / 3));
  p.scene.neighbors().invalidate();
  return p.scene.energy(p.x) + target * p.scene.box().volume();
}

template <class S>
packing<S> relaxed_packing(index_type n, S phi, std::uint64_t seed) {
  auto p = random_bd_packing<S>(n, phi, seed);
  fire minimizer;
  REQUIRE(relax(p.scene, p.x, minimizer, max_force_below{force_tolerance<S>()}).relaxation.converged());
  return p;
}

}  // namespace

// not quad: several constant-pressure relaxations of N >= 64 to quad's tolerance take minutes in software arithmetic
TEST_CASE_TEMPLATE("the enthalpy minimum has P = P* and dH/dlnV = 0, for P* from 1e-5 to 1e-1", S, JT_SCALARS_NOT_QUAD) {
  using std::abs;
  auto start = relaxed_packing<S>(64, S(0.70), 3);
  const S p_start = measure(start.scene, start.x).pressure;
  for (double target_d : {1e-5, 1e-4, 1e-3, 1e-2, 1e-1}) {
    const S target = S(target_d);
    CAPTURE(target_d);
    auto p = start;
    fire minimizer;
    enthalpy_objective o(p.scene, p.x, target);
    const auto r = minimizer.minimize(o, pressure_convergence<S>());
    REQUIRE(r.status == minimize_status::converged);
    CHECK(r.max_force <= S(force_tolerance<S>()));
    const auto m = measure(p.scene, p.x);
    CHECK(relative(m.pressure, target) < S(1e-4));
    CHECK(relative(o.pressure(), m.pressure) < S(1e-8));  // the objective left the scene at its state
    const S pv = target * m.volume;
    CHECK(abs(o.volume_derivative()) < S(1e-4) * pv);
    const S h = S(1e-6);
    const S fd = (enthalpy_dilated(p, target, h) - enthalpy_dilated(p, target, -h)) / (2 * h);
    CHECK(abs(fd) < S(1e-4) * pv);
    // the volume did move: P* is far from the start's pressure (~1e-2) except for P* = 1e-2
    if (abs(target / p_start - 1) > S(0.5)) CHECK(relative(m.volume, start.scene.box().volume()) > S(1e-3));
    CHECK(relative(r.value, m.energy + pv) < S(1e-10));
  }
}

// not quad: several constant-pressure relaxations of N >= 64 to quad's tolerance take minutes in software arithmetic
TEST_CASE_TEMPLATE("the constant-pressure minimum at P* is a constant-volume minimum with pressure P*", S, JT_SCALARS_NOT_QUAD) {
  const double tol = force_tolerance<S>();
  auto p = relaxed_packing<S>(64, S(0.70), 3);
  const S target = S(1e-3);
  fire minimizer;
  REQUIRE(relax(p.scene, p.x, minimizer, pressure_convergence<S>(), constant_pressure<S>{target}).relaxation.converged());
  const positions_t<3, S> x_h = p.x;
  const S v_h = p.scene.box().volume();
  // at fixed volume: already balanced, nothing to do
  {
    auto q = p;
    conjugate_gradient cg;
    energy_objective o(q.scene, q.x);
    const auto r = cg.minimize(o, max_force_below{tol});
    CHECK(r.status == minimize_status::converged);
    CHECK(r.iterations == 0);
    CHECK(r.max_force <= S(tol));
    CHECK(q.x == x_h);
  }
  // a perturbation relaxes back to the same configuration at the same pressure; it sums to
  // zero, since no force can undo a translation of the whole packing
  auto q = p;
  rng gen(8);
  positions_t<3, S> kick(3, q.x.cols());
  for (Eigen::Index k = 0; k < kick.size(); ++k) kick.data()[k] = S(1e-6) * S(2 * gen.uniform() - 1);
  kick.colwise() -= kick.rowwise().mean();
  q.x += kick;
  REQUIRE(max_displacement(q.scene.box(), q.x, x_h) > S(1e-6));
  conjugate_gradient cg;
  const auto rec = relax(q.scene, q.x, cg, max_force_below{tol});
  REQUIRE(rec.relaxation.converged());
  CHECK(q.scene.box().volume() == v_h);
  const auto rattlers = rec.observed.contacts.is_rattler;
  // back by a factor of ten or more; not to 1e-9: at P* = 1e-3 the softest modes of 64 spheres
  // are stiff only ~1e-6, so a residual force of 1e-14 leaves ~1e-8 of play along them
  CHECK(max_displacement(q.scene.box(), q.x, x_h, rattlers) < S(1e-7));
  CHECK(relative(rec.observed.pressure, target) < S(1e-4));
}

// not quad: several constant-pressure relaxations of N >= 64 to quad's tolerance take minutes in software arithmetic
TEST_CASE_TEMPLATE("an unjammed packing at P* = 1e-6 compresses until it jams, isostatic", S, JT_SCALARS_NOT_QUAD) {
  // 32 spheres keep this fast (the compression from 0.5 to jamming is the slow part); the box
  // (L ~ 3.7 at phi 0.63) is still wider than twice the interaction range plus skin (3.0)
  auto p = relaxed_packing<S>(32, S(0.50), 1);
  REQUIRE(measure(p.scene, p.x).energy == 0);
  const S target = S(1e-6);
  fire minimizer;
  const auto rec = relax(p.scene, p.x, minimizer, pressure_convergence<S>(), constant_pressure<S>{target});
  REQUIRE(rec.relaxation.status == minimize_status::converged);
  const auto& m = rec.observed;
  CAPTURE(m.phi);
  CAPTURE(m.contacts.z_nr);
  CHECK(m.phi > S(0.6));
  CHECK(m.phi < S(0.67));
  CHECK(relative(m.pressure, target) < S(1e-4));
  // mechanically stable at vanishing pressure: the isostatic count d (N_nr - 1) + 1 of
  // non-rattler contacts, and hardly more
  const auto& c = m.contacts;
  CHECK(c.non_rattlers >= 24);
  CHECK(c.non_rattler_contacts >= 3 * (c.non_rattlers - 1) + 1);
  CHECK(c.z_nr > 5.5);
  CHECK(c.z_nr < 6.3);
}

TEST_CASE_TEMPLATE("a pressure <= 0 is rejected with invalid_input naming the value, before anything moves", S, JT_SCALARS) {
  auto p = random_bd_packing<S>(64, S(0.70), 2);
  const auto x0 = p.x;
  const S v0 = p.scene.box().volume();
  fire minimizer;
  const auto conv = pressure_convergence<S>();
  CHECK_THROWS_WITH_AS((void)relax(p.scene, p.x, minimizer, conv, constant_pressure<S>{S(-1e-3)}),
                       doctest::Contains("target pressure is -0.001"), invalid_input);
  CHECK_THROWS_WITH_AS((void)relax(p.scene, p.x, minimizer, conv, constant_pressure<S>{S(0)}),
                       doctest::Contains("target pressure is 0"), invalid_input);
  aqs_parameters ap;
  ap.dgamma = 1e-3;
  ap.gamma_max = 2e-3;
  CHECK_THROWS_WITH_AS((void)aqs_shear(p.scene, p.x, minimizer, conv, ap, constant_pressure<S>{S(-2)}),
                       doctest::Contains("target pressure is -2"), invalid_input);
  CHECK(p.scene.box().volume() == v0);
  // aqs_step shears before it builds the objective: the first step's affine strain is applied
  // by then, but no relaxation happened
  CHECK(p.x.row(1) == x0.row(1));
}

// not quad: several constant-pressure relaxations of N >= 64 to quad's tolerance take minutes in software arithmetic
TEST_CASE_TEMPLATE("constant-pressure AQS keeps P at P* at every step, with the imposed strain and box shape", S, JT_SCALARS_NOT_QUAD) {
  auto p = relaxed_packing<S>(64, S(0.70), 3);
  const S target = S(1e-3);
  fire minimizer;
  const auto conv = pressure_convergence<S>();
  REQUIRE(relax(p.scene, p.x, minimizer, conv, constant_pressure<S>{target}).relaxation.converged());
  const auto l0 = p.scene.box().lengths();
  aqs_parameters ap;
  ap.dgamma = 1e-3;
  ap.gamma_max = 0.01;
  std::vector<S> phis;
  long k = 0;
  const auto out = aqs_shear(p.scene, p.x, minimizer, conv, ap, constant_pressure<S>{target},
                             [&](const auto& rec, auto& sc, auto& x) {
                               ++k;
                               CAPTURE(k);
                               CHECK(rec.relaxation.converged());
                               const auto m = measure(sc, x);
                               CHECK(relative(m.pressure, target) < S(1e-4));
                               CHECK(sc.box().strain() == S(k) * S(1e-3));
                               // isotropic volume changes only: the cell keeps its aspect ratios
                               const auto& l = sc.box().lengths();
                               CHECK(relative(l[0] / l[2], l0[0] / l0[2]) < S(1e-13));
                               CHECK(relative(l[1] / l[2], l0[1] / l0[2]) < S(1e-13));
                               phis.push_back(m.phi);
                             });
  CHECK(out.status == minimize_status::converged);
  CHECK(out.steps == 10);
  REQUIRE(phis.size() == 10);
  // the volume is free: phi changes along the path (dilatancy), unlike at constant volume
  CHECK(relative(phis.back(), phis.front()) > S(1e-5));
}
