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

#include <algorithm>
#include <cmath>

#include "../potential/concepts.hpp"

namespace jampack::detail {

/// Whether the objective lets a minimizer see its contacts (the energy objective does).
template <class O>
concept ObjectiveWithScene = requires(O& o) {
  o.scene();
  o.positions();
};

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
      if (!(k_max > 0)) return S(1);
      using std::sqrt;
      return std::clamp(S(1) / sqrt(k_max), S(0.125), S(1000));
    }
  }
  return S(1);
}

}  // namespace jampack::detail
