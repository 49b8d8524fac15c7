// FIRE's time step follows the stiffness of the contacts (minimize/contact_time_scale.hpp), in
// double and long double:
// - harmonic contacts have unit stiffness at any overlap: the scale is exactly 1 and FIRE's
//   path is the same to the bit with the scaling on or off;
// - for Hertzian contacts the scale is 1 / sqrt(max (3/2) delta^(1/2)) over the overlapping
//   pairs, found by a brute-force loop over all pairs (minimum image), and 1 without contacts;
// - a Hertzian packing within 2e-4 of its jamming density, compressed by 1e-6, reaches the same
//   minimum (energies within 1e-6) with the scaled step in at least 5x fewer evaluations.

#include <doctest/doctest.h>

#include "support/packings.hpp"

#include <cmath>
#include "support/scalars.hpp"

using namespace jt;

namespace {

template <class S>
using hertz_scene = scene<hertzian<S>, bidisperse<S>, lees_edwards_box<3, S>, verlet_list<3, S>>;

template <class S>
hertz_scene<S> as_hertzian(const bd_scene<S>& s) {
  return hertz_scene<S>(hertzian<S>{}, s.dispersity(), s.box(), verlet_list<3, S>(S(0.1)));
}

template <class S>
fire fire_scaled(bool on) {
  fire_parameters p;
  p.contact_time_scale = on;
  return fire(p);
}

}  // namespace

TEST_CASE_TEMPLATE("harmonic contacts: the time scale is exactly 1 and FIRE's path is unchanged to the bit", S, JT_SCALARS_NOT_QUAD) {
  auto p = random_bd_packing<S>(64, S(0.70), 4);
  {
    energy_objective obj(p.scene, p.x);
    CHECK(detail::contact_time_scale(obj) == S(1));
  }
  auto q = p;
  const auto a = relax(p.scene, p.x, fire_scaled<S>(true), max_force_below{force_tolerance<S>()});
  const auto b = relax(q.scene, q.x, fire_scaled<S>(false), max_force_below{force_tolerance<S>()});
  CHECK(a.relaxation.converged());
  CHECK(a.relaxation.force_evaluations == b.relaxation.force_evaluations);
  CHECK(p.x == q.x);
}

TEST_CASE_TEMPLATE("Hertzian contacts: the time scale is 1 / sqrt(max 3/2 delta^(1/2)) over all pairs, 1 without contacts",
                   S, JT_SCALARS_NOT_QUAD) {
  auto p = random_bd_packing<S>(64, S(0.64), 5);
  auto hs = as_hertzian(p.scene);
  S k_max = 0;  // brute force over all pairs
  for (index_type i = 0; i < 64; ++i)
    for (index_type j = i + 1; j < 64; ++j) {
      const S d = hs.dispersity().pair_diameter(i, j);
      const S r = sqrt(hs.box().minimum_image((p.x.col(i) - p.x.col(j)).eval()).squaredNorm());
      if (r < d) k_max = std::max(k_max, S(1.5) * sqrt(1 - r / d));
    }
  REQUIRE(k_max > 0);
  energy_objective obj(hs, p.x);
  const S expected = std::clamp(1 / sqrt(k_max), S(0.125), S(1000));
  CHECK(abs(detail::contact_time_scale(obj) - expected) <= 64 * std::numeric_limits<S>::epsilon() * expected);
  // spheres far apart: no contact, the harmonic step
  auto far = random_bd_packing<S>(64, S(0.001), 5);
  auto hf = as_hertzian(far.scene);
  energy_objective none(hf, far.x);
  CHECK(detail::contact_time_scale(none) == S(1));
}

TEST_CASE_TEMPLATE("a Hertzian packing just above jamming reaches the same minimum in 5x fewer FIRE evaluations", S,
                   JT_SCALARS_NOT_QUAD) {
  // a jammed Hertzian minimum of 128 BD spheres at phi = 0.645, decompressed in steps of 2e-4
  // (relative) while it stays jammed: the last jammed state is within 2e-4 of its jamming point,
  // its overlaps ~1e-4 and its contact stiffness ~1e-2
  auto p = random_bd_packing<S>(128, S(0.645), 6);
  auto hs = as_hertzian(p.scene);
  const double ftol = force_tolerance<S>();
  REQUIRE(relax(hs, p.x, fire_scaled<S>(true), max_force_below{ftol}).relaxation.converged());
  REQUIRE(hs.energy(p.x) > 0);
  S phi = packing_fraction(hs, p.x);
  for (int k = 0; k < 200; ++k) {
    auto y = p.x;
    auto hy = hs;
    const auto r = rapid_quench(hy, y, fire_scaled<S>(true), max_force_below{ftol}, phi * (1 - S(2e-4)));
    REQUIRE(r.relaxation.converged());
    if (!(r.observed.energy_per_particle > S(1e-16))) break;  // unjammed: keep the last jammed one
    p.x = y;
    hs = hy;
    phi = r.observed.phi;
  }
  auto y = p.x;
  auto hy = hs;
  const auto off = rapid_quench(hs, p.x, fire_scaled<S>(false), max_force_below{ftol}, phi * (1 + S(1e-6)));
  const auto on = rapid_quench(hy, y, fire_scaled<S>(true), max_force_below{ftol}, phi * (1 + S(1e-6)));
  CHECK(off.relaxation.converged());
  CHECK(on.relaxation.converged());
  CAPTURE(off.relaxation.force_evaluations);
  CAPTURE(on.relaxation.force_evaluations);
  CAPTURE(off.observed.energy_per_particle);
  CHECK(5 * on.relaxation.force_evaluations <= off.relaxation.force_evaluations);
  CHECK(abs(on.observed.energy - off.observed.energy) <= S(1e-6) * off.observed.energy);
}

TEST_CASE_TEMPLATE("the enthalpy objective shows FIRE the same contacts as the energy objective", S, JT_SCALARS_NOT_QUAD) {
  auto p = random_bd_packing<S>(64, S(0.66), 7);
  auto hs = as_hertzian(p.scene);
  REQUIRE(relax(hs, p.x, fire{}, max_force_below{force_tolerance<S>()}).relaxation.converged());
  auto y = p.x;
  auto hy = hs;
  energy_objective e(hs, p.x);
  // a target pressure far below the packing's: its contacts are stiffer than the target's
  enthalpy_objective h(hy, y, S(1e-8));
  h.evaluate();  // at the start: q = (x, 0), the box unchanged
  CHECK(detail::contact_time_scale(h) == detail::contact_time_scale(e));
  CHECK(detail::contact_time_scale(h) > S(1));  // relaxed, soft contacts: a longer time step
}

TEST_CASE_TEMPLATE("FIRE compresses a barely touching 2D Hertzian packing to P = 1e-4 and lands where CG does", S,
                   JT_SCALARS_NOT_QUAD) {
  // 64 BD disks relaxed apart at phi = 0.80 (unjammed), then one pair brought to an overlap of
  // 1e-12: its Hertzian stiffness (~1e-6) alone gives FIRE a time scale of 816 (dt = 41),
  // under which the box's first steps at P* = 1e-4 crushed and then blew it up (the near-jamming
  // run in 2D ended at phi = 1e-12, non_finite). CG has no time step: the independent route.
  using hz2 = scene<hertzian<S>, bidisperse<S>, lees_edwards_box<2, S>, verlet_list<2, S>>;
  auto p = random_bd_packing<S, 2>(64, S(0.80), 9);
  REQUIRE(relax(p.scene, p.x, fire{}, max_force_below{1e-14}).relaxation.converged());
  index_type j = 1;  // the nearest neighbour of particle 0
  const auto sep = [&](index_type k) { return p.scene.box().minimum_image((p.x.col(k) - p.x.col(0)).eval()); };
  for (index_type k = 2; k < 64; ++k)
    if (sep(k).norm() / p.scene.dispersity().pair_diameter(0, k) < sep(j).norm() / p.scene.dispersity().pair_diameter(0, j))
      j = k;
  const vector_t<2, S> d = sep(j);
  p.x.col(j) = p.x.col(0) + d / d.norm() * p.scene.dispersity().pair_diameter(0, j) * (1 - S(1e-12));
  hz2 a(hertzian<S>{}, p.scene.dispersity(), p.scene.box(), verlet_list<2, S>(S(0.1)));
  hz2 b = a;
  auto xa = p.x, xb = p.x;
  {
    energy_objective e(a, xa);
    REQUIRE(detail::contact_time_scale(e) > S(500));  // the case: one contact, barely (816: dt = 41)
  }
  const double ftol = force_tolerance<S>();
  const auto conv = all_of{max_force_below{ftol}, pressure_within{1e-9}};
  const auto by_fire = relax(a, xa, fire{}, conv, constant_pressure<S>{S(1e-4)});
  const auto by_cg = relax(b, xb, with_fallback(conjugate_gradient{}, fire{}), conv, constant_pressure<S>{S(1e-4)});
  CHECK(by_fire.relaxation.converged());
  CHECK(by_cg.relaxation.converged());
  CAPTURE(by_fire.observed.phi);
  CAPTURE(by_cg.observed.phi);
  CHECK(abs(by_fire.observed.phi - by_cg.observed.phi) <= S(1e-3));
  CHECK(by_fire.observed.phi > S(0.80));
  CHECK(by_fire.observed.phi < S(0.90));
}
