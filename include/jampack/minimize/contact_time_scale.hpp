#pragma once
/// \file
/// The time unit of an objective's contacts, for minimizers that integrate dynamics (FIRE).
/// FIRE's time steps (dt = 0.05, dt_max = 0.5) are set for harmonic contacts, whose stiffness
/// epsilon / D^2 does not depend on the overlap. A contact of V ~ delta^alpha with alpha > 2 has
/// stiffness k = (alpha - 1) epsilon delta^(alpha - 2) / D^2, which vanishes at jamming: a
/// Hertzian packing at phi_J + 1e-6 has k ~ 1e-3 and a vibrational time ~ 1 / sqrt(k) thirty
/// times longer, so FIRE at the harmonic time step took 51x more evaluations than with this
/// scale (78,652 against 1,549 at N = 128; docs/stability.md (d)). The scale is
///   s = 1 / sqrt(max_ij k_ij D_ij^2 / epsilon),  clamped to [1/8, 1000],
/// the harmonic time unit over the stiffest contact's; 1 without contacts, and exactly 1 with no
/// pass over the pairs for a potential of exponent 2 (harmonic: unchanged to the bit).
///
/// At constant pressure P* (an objective with a target_pressure()) the contacts stiffen as the
/// box reaches P*, and the box itself moves under the force (P - P*) V whatever the contacts'
/// stiffness: a scale taken from the start's near-zero overlaps alone (s = 1000 at a harmonic
/// phi_J packing read as Hertzian, dt = 50) let FIRE's first steps crush the box and blow it up
/// to phi = 1e-12 (2D, N = 128, P* = 1e-4; docs/stability.md (d) case 1). So k is taken at least
/// at the overlap delta* whose contact force over D^(d-1) is P*, f = epsilon delta^(alpha-1) / D:
///   k* D^2 / epsilon = (alpha - 1) (P* D^d / epsilon)^((alpha - 2) / (alpha - 1)),
/// with D the largest diameter (1e-3 at P* = 1e-4 for Hertzian, s = 8: dt = 0.4).

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "../potential/concepts.hpp"

namespace jampack::detail {

/// Whether the objective lets a minimizer see its contacts (the energy objective does).
template <class O>
concept ObjectiveWithScene = requires(O& o) {
  o.scene();
  o.positions();
};

/// k* D^2 / epsilon of a contact whose force over D^(d-1) is the objective's target pressure
/// (see the file comment).
template <class O, class P>
typename O::scalar_type stiffness_at_pressure(O& obj, const P& pot) {
  using S = typename O::scalar_type;
  using std::pow;
  const S d = obj.scene().dispersity().max_diameter(), alpha = S(pot.exponent());
  const S load = S(obj.target_pressure()) * pow(d, S(std::remove_cvref_t<decltype(obj.scene())>::dim)) / S(pot.epsilon);
  return (alpha - 1) * pow(load, (alpha - 2) / (alpha - 1));
}

template <class O>
typename O::scalar_type contact_time_scale(O& obj) {
  using S = typename O::scalar_type;
  if constexpr (ObjectiveWithScene<O>) {
    auto& scene = obj.scene();
    const auto& pot = scene.potential();
    using P = std::remove_cvref_t<decltype(pot)>;
    if constexpr (PairPotentialWithCurvature<P> && requires { pot.epsilon; pot.exponent(); }) {
      if (pot.exponent() == S(2)) return S(1);
      S k_max = 0;
      scene.for_each_interacting_pair(obj.positions(), [&](auto, auto, const auto&, S r2, S d) {
        using std::sqrt;
        k_max = std::max(k_max, S(pot.stiffness(sqrt(r2), d) * d * d));
      });
      k_max /= S(pot.epsilon);
      if constexpr (requires { obj.target_pressure(); }) k_max = std::max(k_max, stiffness_at_pressure(obj, pot));
      if (!(k_max > 0)) return S(1);
      using std::sqrt;
      return std::clamp(S(1) / sqrt(k_max), S(0.125), S(1000));
    }
  }
  return S(1);
}

}  // namespace jampack::detail
