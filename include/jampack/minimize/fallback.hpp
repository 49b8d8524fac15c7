#pragma once
/// \file
/// A minimizer that continues, with a second rule, where the first one stalls. CG's line search
/// can stall short of its tolerance where the landscape is not smooth on the scale of a step:
/// just above unjamming, where contacts open and close along the line (the energy is piecewise
/// quadratic), and on the enthalpy near its round-off floor. FIRE's inertia can walk over such
/// kinks, but it is no cure: in one BD jamming search (N = 500, seed 11) both of CG's stalls,
/// just below phi_J, were continued by FIRE, which then ran to its iteration limit. The change
/// is never silent: the result's `fallbacks` says that it happened, its iterations and
/// evaluations are those of both runs, and its name stays the first rule's.
///
/// \code
///   auto cg = jampack::with_fallback(jampack::conjugate_gradient{}, jampack::fire{});
///   auto r = cg.minimize(objective, jampack::max_force_below{1e-14});  // r.fallbacks: 0 or 1
/// \endcode

#include "concepts.hpp"
#include "progress.hpp"

namespace jampack {

/// Runs `First`; if it ends `stalled`, runs `Then` from the state it left.
template <class First, class Then>
class fallback_minimizer {
 public:
  fallback_minimizer(First first, Then then) : m_first(first), m_then(then) {}
  static constexpr const char* name() noexcept { return First::name(); }
  const First& first() const noexcept { return m_first; }
  const Then& then() const noexcept { return m_then; }

  template <Objective O, ConvergencePolicy<O> Conv>
  [[nodiscard]] minimize_result<typename O::scalar_type> minimize(O& obj, const Conv& conv) const {
    no_progress none;
    return minimize(obj, conv, none);
  }

  /// The same, reporting both runs' iterations to `report` (the second run counts from 0 again).
  template <Objective O, ConvergencePolicy<O> Conv, ProgressObserver<typename O::scalar_type> Report>
  [[nodiscard]] minimize_result<typename O::scalar_type> minimize(O& obj, const Conv& conv, Report& report) const {
    const auto first = m_first.minimize(obj, conv, report);
    if (first.status != minimize_status::stalled) return first;
    auto out = m_then.minimize(obj, conv, report);  // evaluations() counts both runs already
    out.iterations += first.iterations;
    out.fallbacks = first.fallbacks + 1;
    return out;
  }

 private:
  First m_first;
  Then m_then;
};

/// `first`, continued by `then` where it stalls.
template <class First, class Then>
fallback_minimizer<First, Then> with_fallback(First first, Then then) {
  return {first, then};
}

}  // namespace jampack
