#pragma once
/// \file
/// The rounding error of a pair-energy sum, shared by the energy and the enthalpy objectives.

#include <cmath>
#include <limits>

#include "../../core/config.hpp"

namespace jampack::detail {

/// Rounding error of U = sum over contacts of V(r_ij), with `value` the objective (U, or
/// U + P V) and `energy` U. Each pair energy V(r) inherits the error eps r |V'(r)| of r (the
/// overlap 1 - r/D cancels digits near contact), so the total is about
/// eps sum |f_ij| r_ij <= eps D_max sqrt(2 N_c U) for harmonic contacts (Cauchy-Schwarz); near
/// jamming this is far above eps U. The value adds its own eps |value|.
template <class S>
S pair_sum_rounding(S value, S energy, S max_diameter, index_type contacts) {
  using std::abs;
  using std::sqrt;
  const S eps = std::numeric_limits<S>::epsilon();
  return eps * (abs(value) + max_diameter * sqrt(2 * S(contacts) * abs(energy)));
}

}  // namespace jampack::detail
