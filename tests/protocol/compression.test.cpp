// Isotropic compression at T = 0, in double and long double, on 3D (and 2D) BD packings:
// - set_packing_fraction rescales box and positions affinely: phi lands on the target (to a few
//   ulps), every minimum-image separation scales by (phi_0 / phi)^(1/d), the energy landscape is
//   only relabelled (no relaxation);
// - rapid_quench sets phi the same way and relaxes to the force tolerance;
// - isotropic_compression steps phi by dphi and lands exactly on phi_target (a short last step
//   when the range is not a multiple), with the pressure of a jammed packing rising every step;
// - remove_overlaps leaves a configuration with no overlap (brute force) at exactly the requested
//   phi, and says false when the density is too high for that;
// - bad targets and steps throw invalid_input naming the value.

#include <doctest/doctest.h>

#include "support/packings.hpp"

#include <cmath>
#include <limits>
#include <vector>
#include "support/scalars.hpp"

using namespace jt;

namespace {

/// Smallest r_ij / D_ij over all pairs, by brute force.
template <class Scene, class X>
typename Scene::scalar_type min_gap_ratio(const Scene& sc, const X& x) {
  using S = typename Scene::scalar_type;
  S best = std::numeric_limits<S>::infinity();
  for (Eigen::Index i = 0; i < x.cols(); ++i)
    for (Eigen::Index j = i + 1; j < x.cols(); ++j) {
      using std::sqrt;
      const S r = sqrt(sc.box().minimum_image((x.col(i) - x.col(j)).eval()).squaredNorm());
      best = std::min(best, r / sc.dispersity().pair_diameter(index_type(i), index_type(j)));
    }
  return best;
}

template <class S>
S ulps(S n) {
  return n * std::numeric_limits<S>::epsilon();
}

}  // namespace

TEST_CASE_TEMPLATE("set_packing_fraction lands on phi and scales every separation by (phi_0 / phi)^(1/d)", S, JT_SCALARS) {
  using std::pow;
  auto p = random_bd_packing<S>(64, S(0.60), 1);
  affine_shear(p.scene.box(), p.x, S(0.2));  // the shear strain is kept
  const auto x0 = p.x;
  const auto box0 = p.scene.box();
  set_packing_fraction(p.scene, p.x, S(0.65));
  CHECK(relative(packing_fraction(p.scene, p.x), S(0.65)) <= ulps(S(8)));
  CHECK(p.scene.box().strain() == box0.strain());
  const S f = pow(S(0.60) / S(0.65), S(1) / 3);
  S worst = 0;
  for (index_type i = 0; i < 64; i += 5)
    for (index_type j = i + 1; j < 64; j += 3) {
      const S r0 = box0.minimum_image((x0.col(i) - x0.col(j)).eval()).norm();
      const S r = p.scene.box().minimum_image((p.x.col(i) - p.x.col(j)).eval()).norm();
      worst = std::max(worst, relative(r, f * r0));
    }
  CHECK(worst <= ulps(S(64)));
}

TEST_CASE_TEMPLATE("rapid_quench sets phi exactly and relaxes the energy there", S, JT_SCALARS) {
  auto p = random_bd_packing<S>(64, S(0.50), 2);
  conjugate_gradient cg;
  const auto rec = rapid_quench(p.scene, p.x, cg, max_force_below{force_tolerance<S>()}, S(0.70));
  CHECK(rec.relaxation.status == minimize_status::converged);
  CHECK(rec.relaxation.max_force <= S(force_tolerance<S>()));
  CHECK(relative(rec.observed.phi, S(0.70)) <= ulps(S(8)));
  CHECK(relative(packing_fraction(p.scene, p.x), S(0.70)) <= ulps(S(8)));
  CHECK(rec.observed.energy > 0);  // phi = 0.70 is above jamming
  CHECK(relative(rec.observed.energy, p.scene.energy(p.x)) <= ulps(S(64)));
}

// not quad: a compression of many relaxations takes over a minute in software arithmetic
TEST_CASE_TEMPLATE("isotropic_compression lands on phi_target exactly and the pressure rises every step", S, JT_SCALARS_NOT_QUAD) {
  conjugate_gradient cg;
  const max_force_below conv{force_tolerance<S>()};
  // a quench from a random start is fragile (its first compression steps rearrange it and can
  // lower P): compress it once to 0.665 first, so the measured path is a loading path
  auto p = random_bd_packing<S>(64, S(0.66), 3);
  REQUIRE(relax(p.scene, p.x, cg, conv).relaxation.converged());
  REQUIRE(isotropic_compression(p.scene, p.x, cg, conv, S(0.665), 1e-3).back().relaxation.converged());
  const S p0 = measure(p.scene, p.x).pressure;
  REQUIRE(p0 > 0);  // jammed at the start
  // 0.665 -> 0.6705 by 1e-3: five full steps and a last one of 5e-4
  std::vector<S> seen;
  const auto recs = isotropic_compression(p.scene, p.x, cg, conv, S(0.6705), 1e-3,
                                          [&](const auto& rec, auto&, auto&) { seen.push_back(rec.observed.phi); });
  REQUIRE(recs.size() == 6);
  CHECK(seen.size() == 6);
  S previous = p0;
  for (std::size_t k = 0; k < recs.size(); ++k) {
    CAPTURE(k);
    CHECK(recs[k].step == long(k + 1));
    CHECK(recs[k].relaxation.converged());
    const S want = k + 1 == recs.size() ? S(0.6705) : S(0.665) + S(k + 1) * S(1e-3);
    CHECK(relative(recs[k].observed.phi, want) <= ulps(S(8)));
    CHECK(recs[k].observed.pressure > previous);
    previous = recs[k].observed.pressure;
  }
  CHECK(relative(packing_fraction(p.scene, p.x), S(0.6705)) <= ulps(S(8)));
  // a jammed harmonic packing: P grows about linearly with phi, so the steps of 1e-3 add about
  // twice what the half step adds
  const S d_full = recs[4].observed.pressure - recs[3].observed.pressure;
  const S d_half = recs[5].observed.pressure - recs[4].observed.pressure;
  CHECK(d_half / d_full > S(0.3));
  CHECK(d_half / d_full < S(0.7));
}

TEST_CASE_TEMPLATE("remove_overlaps leaves no overlap at exactly the requested phi", S, JT_SCALARS) {
  conjugate_gradient cg;
  const max_force_below conv{force_tolerance<S>()};
  {
    auto p = random_bd_packing<S>(100, S(0.363), 4);
    REQUIRE(min_gap_ratio(p.scene, p.x) < 1);  // the random start overlaps
    CHECK(remove_overlaps(p.scene, p.x, cg, conv, S(0.363)));
    CHECK(relative(packing_fraction(p.scene, p.x), S(0.363)) <= ulps(S(8)));
    CHECK(min_gap_ratio(p.scene, p.x) >= 1);
    p.scene.neighbors().invalidate();
    CHECK(p.scene.energy(p.x) == 0);
  }
  {
    auto p = random_bd_packing<S, 2>(100, S(0.70), 5);  // 2D, near but below jamming (~0.84)
    CHECK(remove_overlaps(p.scene, p.x, cg, conv, S(0.70)));
    CHECK(relative(packing_fraction(p.scene, p.x), S(0.70)) <= ulps(S(8)));
    CHECK(min_gap_ratio(p.scene, p.x) >= 1);
  }
  {
    auto p = random_bd_packing<S>(64, S(0.75), 6);  // far above jamming: overlaps must remain
    CHECK_FALSE(remove_overlaps(p.scene, p.x, cg, conv, S(0.75)));
    CHECK(min_gap_ratio(p.scene, p.x) < 1);
  }
}

TEST_CASE("compression protocols reject bad targets and steps, naming the value") {
  conjugate_gradient cg;
  const max_force_below conv{};
  auto p = random_bd_packing<double>(64, 0.60, 7);
  CHECK_THROWS_WITH_AS(set_packing_fraction(p.scene, p.x, 1.5), doctest::Contains("packing fraction is 1.5"), invalid_input);
  CHECK_THROWS_WITH_AS(set_packing_fraction(p.scene, p.x, 0.0), doctest::Contains("packing fraction is 0"), invalid_input);
  CHECK_THROWS_AS(set_packing_fraction(p.scene, p.x, std::numeric_limits<double>::quiet_NaN()), invalid_input);
  CHECK_THROWS_AS(rapid_quench(p.scene, p.x, cg, conv, -0.3), invalid_input);
  CHECK_THROWS_WITH_AS(isotropic_compression(p.scene, p.x, cg, conv, 0.65, 0.0), doctest::Contains("dphi is 0"),
                       invalid_input);
  CHECK_THROWS_WITH_AS(isotropic_compression(p.scene, p.x, cg, conv, 0.55, 1e-3), doctest::Contains("fraction 0.5500000"),
                       invalid_input);
  CHECK_THROWS_WITH_AS(isotropic_compression(p.scene, p.x, cg, conv, 1.2, 1e-3), doctest::Contains("1.2"), invalid_input);
  CHECK(packing_fraction(p.scene, p.x) == doctest::Approx(0.60).epsilon(1e-14));  // nothing changed
}
