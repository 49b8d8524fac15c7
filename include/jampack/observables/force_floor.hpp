#pragma once
/// \file
/// The round-off floor of the force residual: the smallest max force component a minimizer can
/// reach in a scene's scalar. Coordinates are stored to one ulp of their magnitude, so near a
/// minimum every separation carries an error of about ulp(L) (L the box length) and every
/// contact force an error of k ulp(L), k the pair stiffness d2V/dr2. The largest component over
/// a packing sits a few of those above zero: measured in double on relaxed 3D BD packings at
/// phi = 0.66, the floor is 2-4e-15 at N = 2000 (L = 14.4, ulp 1.8e-15) and 1e-14 is reached at
/// N = 16,000 (ulp 3.6e-15), while at N = 1e6 (L = 114, ulp 1.4e-14) it is not (docs/stability.md
/// and docs/performance.md). The estimate is `factor` k_max ulp(L_max) with factor 2, k_max the
/// stiffest contact of the configuration it is given; for Hertzian and steeper pairs the
/// stiffness falls as overlaps shrink, so from an unrelaxed start the estimate is an upper bound.
/// Enthalpy minimizations (constant pressure) move the box at every evaluation and sit a few
/// times higher (docs/accuracy.md).

#include <algorithm>
#include <cmath>
#include <limits>

#include "../core/config.hpp"
#include "../potential/concepts.hpp"

namespace jampack {

/// The floor estimate and what it is made of.
template <class S>
struct force_floor_estimate {
  S floor = 0;      ///< factor * stiffness * box_ulp: tolerances below it are not reachable
  S box_ulp = 0;    ///< spacing of the scalar at the largest box length
  S stiffness = 0;  ///< largest pair stiffness d2V/dr2 over the contacts (0: no contact)
  static constexpr double factor = 2;
};

/// The spacing of scalar S at |v| (one ulp), for any RealScalar with frexp and ldexp.
template <class S>
S ulp_at(S v) {
  using std::frexp;
  using std::ldexp;
  using std::abs;
  int e = 0;
  (void)frexp(abs(v), &e);  // |v| = m 2^e with m in [0.5, 1)
  return ldexp(std::numeric_limits<S>::epsilon(), e - 1);
}

/// The round-off floor of the max force component of `scene` at positions x.
template <class Scene>
force_floor_estimate<typename Scene::scalar_type> force_floor(Scene& scene, const typename Scene::positions_type& x) {
  using S = typename Scene::scalar_type;
  static_assert(PairPotentialWithCurvature<std::remove_cvref_t<decltype(scene.potential())>>,
                "force_floor needs the pair stiffness d2V/dr2 of the potential");
  using std::sqrt;
  force_floor_estimate<S> out;
  out.box_ulp = ulp_at(S(scene.box().lengths().maxCoeff()));
  const auto& pot = scene.potential();
  scene.for_each_interacting_pair(x, [&](index_type, index_type, const auto&, S r2, S dij) {
    const S r = sqrt(r2);
    if (r < contact_distance(pot, dij)) out.stiffness = std::max(out.stiffness, S(pot.stiffness(r, dij)));
  });
  out.floor = S(force_floor_estimate<S>::factor) * out.stiffness * out.box_ulp;
  return out;
}

/// The same floor without a pass over the pairs, for a start that overlaps everywhere (a random
/// start) and a potential of constant stiffness epsilon / D^2 (exponent 2: harmonic): k_max =
/// epsilon / D_min^2, the stiffest pair the sizes allow, equal to `force_floor`'s where two of
/// the smallest particles touch and an upper bound otherwise (polydisperse: by (D_pair / D_min)^2
/// at most). It costs nothing at any N, where `force_floor` builds the neighbor list (0.9 s at
/// N = 1e6). Other potentials get `force_floor(scene, x)` itself.
template <class Scene>
force_floor_estimate<typename Scene::scalar_type> force_floor_of_overlapping_start(Scene& scene,
                                                                                 const typename Scene::positions_type& x) {
  using S = typename Scene::scalar_type;
  const auto& pot = scene.potential();
  if constexpr (requires { pot.exponent(); pot.epsilon; }) {
    if (pot.exponent() == S(2)) {
      force_floor_estimate<S> out;
      out.box_ulp = ulp_at(S(scene.box().lengths().maxCoeff()));
      const S d = scene.dispersity().min_diameter();
      out.stiffness = S(pot.epsilon) / (d * d);
      out.floor = S(force_floor_estimate<S>::factor) * out.stiffness * out.box_ulp;
      return out;
    }
  }
  return force_floor(scene, x);
}

}  // namespace jampack
