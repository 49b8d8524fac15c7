#pragma once
/// \file
/// The one minimization loop. A minimizer is an update rule (a *stepper*, in the sense of
/// Boost.Odeint's steppers); the driver owns everything around it, written once: the entry check
/// of the state, the stop tests in their order (non-finite objective, convergence, iteration
/// cap, stall at round-off), progress, and the residual measures of the result. Adding a
/// minimizer means writing its stepper and deriving from stepping_minimizer:
/// \code
///   class my_minimizer : public stepping_minimizer<my_minimizer> {
///    public:
///     static constexpr const char* name() noexcept { return "mine"; }
///     static constexpr watched_forces watches = watched_forces::generalized;
///     driver_limits limits() const noexcept;
///     template <Objective O> my_stepper<O> start(O& obj) const;  // after the first evaluation
///   };
/// \endcode
/// where the stepper's step(obj, value) moves obj.state(), evaluates, stores the new objective
/// in `value` and returns step_outcome::moved, or step_outcome::stalled when no step can lower
/// the objective any more.

#include <cmath>
#include <limits>

#include "../core/vector.hpp"
#include "concepts.hpp"
#include "convergence.hpp"
#include "detail/progress.hpp"
#include "progress.hpp"
#include "result.hpp"

namespace jampack {

/// What one step of an update rule did.
enum class step_outcome {
  moved,    ///< the state moved and the objective was evaluated there
  stalled,  ///< the rule can make no further progress (round-off floor, or repeated uphill steps)
};

/// Which residual the driver watches for finiteness and for the stall test: the generalized
/// forces -dF/dq (all degrees of freedom, the volume's included), or the particle forces.
enum class watched_forces { generalized, particle };

/// The driver's limits: iteration cap, and iterations without progress before `stalled`.
struct driver_limits {
  long max_iterations = 1000000;
  long stall_window = 200000;
};

namespace detail {

/// Scales a step so that no component exceeds max_step (max_step <= 0: no cap).
template <class V>
void cap_step(V& step, double max_step) {
  using S = typename V::Scalar;
  if (max_step <= 0 || step.size() == 0) return;
  const S big = step.cwiseAbs().maxCoeff();
  if (big > S(max_step)) step *= S(max_step) / big;
}

template <watched_forces W, class O>
typename O::scalar_type watched_residual(const O& obj) {
  if constexpr (W == watched_forces::generalized) return max_component(obj.forces());
  else return max_component(obj.particle_forces());
}

/// The minimization loop around stepper `M::start(obj)`; `report` sees every iteration.
template <class M, Objective O, class Conv, class Report = no_progress>
minimize_result<typename O::scalar_type> drive(const M& minimizer, O& obj, const Conv& conv, Report&& report = {}) {
  using S = typename O::scalar_type;
  using std::isfinite;
  minimize_result<S> res;
  if (!obj.state().allFinite()) {  // never evaluate, let alone "converge", a non-finite state
    res.status = minimize_status::non_finite;
    res.value = res.max_force = res.rms_force = std::numeric_limits<S>::quiet_NaN();
    return res;
  }
  const driver_limits limits = minimizer.limits();
  res.value = obj.evaluate();
  auto stepper = minimizer.start(obj);
  progress_monitor<S> progress(limits.stall_window);
  for (long it = 0;; ++it) {
    const S residual = watched_residual<M::watches>(obj);
    res.iterations = it;
    report(minimize_progress<S>{M::name(), it, obj.evaluations(), res.value, residual});
    if (!isfinite(res.value) || !isfinite(residual)) { res.status = minimize_status::non_finite; break; }
    if (conv(obj)) { res.status = minimize_status::converged; break; }
    if (it >= limits.max_iterations) { res.status = minimize_status::iteration_limit; break; }
    if (!progress.update(it, residual, res.value, obj.value_rounding())) { res.status = minimize_status::stalled; break; }
    if (stepper.step(obj, res.value) == step_outcome::stalled) { res.status = minimize_status::stalled; break; }
  }
  measure_residual(obj, conv, res);
  return res;
}

}  // namespace detail

/// Base of the minimizers: minimize() is the driver around the derived class's stepper.
template <class Derived>
class stepping_minimizer {
 public:
  /// Minimizes `obj` from its current state until `conv` holds, or says why not.
  template <Objective O, ConvergencePolicy<O> Conv>
  [[nodiscard]] minimize_result<typename O::scalar_type> minimize(O& obj, const Conv& conv) const {
    return detail::drive(static_cast<const Derived&>(*this), obj, conv);
  }
  /// The same, reporting every iteration to `report` (minimize/progress.hpp).
  template <Objective O, ConvergencePolicy<O> Conv, ProgressObserver<typename O::scalar_type> Report>
  [[nodiscard]] minimize_result<typename O::scalar_type> minimize(O& obj, const Conv& conv, Report& report) const {
    return detail::drive(static_cast<const Derived&>(*this), obj, conv, report);
  }
};

}  // namespace jampack
