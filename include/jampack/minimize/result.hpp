#pragma once
/// \file
/// What a minimization reports. A minimizer never stops silently: it ends converged, at its
/// iteration limit, stalled at round-off (no step can change the state or lower the residual
/// any further), or on a non-finite objective, and says which.

#include <cmath>
#include <limits>

namespace jampack {

enum class minimize_status {
  converged,        ///< the convergence policy is satisfied
  iteration_limit,  ///< max_iterations spent first
  stalled,          ///< round-off floor: the state no longer changes, or the residual stopped falling
  non_finite,       ///< energy or forces became NaN/inf (overlapping centres, bad input)
};

constexpr const char* to_string(minimize_status s) noexcept {
  switch (s) {
    case minimize_status::converged: return "converged";
    case minimize_status::iteration_limit: return "iteration_limit";
    case minimize_status::stalled: return "stalled";
    case minimize_status::non_finite: return "non_finite";
  }
  return "unknown";
}

template <class S>
struct minimize_result {
  minimize_status status = minimize_status::iteration_limit;
  long iterations = 0;         ///< minimizer iterations (MD steps for FIRE, line searches for CG)
  long force_evaluations = 0;  ///< objective evaluations (each computes energy and forces)
  S value = 0;                 ///< final objective: U, or H = U + P V
  S max_force = 0;             ///< largest |component| of any particle force (physical units)
  S rms_force = 0;             ///< sqrt(mean of squared components)
  double balanced_fraction = 0;  ///< fraction of particles with |f_i| <= the policy's threshold
  S pressure_error = 0;        ///< |P - P*| / P* for enthalpy objectives, else 0
  long fallbacks = 0;          ///< runs continued by a fallback rule after a stall (minimize/fallback.hpp)

  bool converged() const noexcept { return status == minimize_status::converged; }
};

}  // namespace jampack
