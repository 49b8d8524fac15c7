#pragma once
/// \file
/// Convergence policies, combinable with `all_of`. The defaults are the paper's:
/// CG (BD model) stops on the max force component (the paper asks 1e-16 and reaches ~1e-14);
/// FIRE (PD model) when more than 99.5% of particles have |f_i| <= 1e-14; constant-pressure runs
/// add |P - P*| / P* < 1e-4.

#include <cmath>
#include <string>

#include "../core/error.hpp"
#include "../core/vector.hpp"
#include "concepts.hpp"

namespace jampack {

namespace detail {
template <class F>
auto max_component(const F& f) {
  using S = typename F::Scalar;
  return f.size() ? f.cwiseAbs().template maxCoeff<Eigen::PropagateNaN>() : S(0);  // NaN forces must show
}
template <class F>
double fraction_balanced(const F& f, double threshold) {
  using S = typename F::Scalar;
  const S t2 = S(threshold) * S(threshold);
  Eigen::Index ok = 0;
  for (Eigen::Index i = 0; i < f.cols(); ++i) ok += f.col(i).squaredNorm() <= t2 ? 1 : 0;
  return f.cols() ? double(ok) / double(f.cols()) : 1.0;
}
}  // namespace detail

/// max_i,k |f_ik| <= tolerance.
struct max_force_below {
  double tolerance = 1e-14;
  double balance_threshold() const noexcept { return tolerance; }
  template <Objective O>
  bool operator()(const O& o) const {
    return detail::max_component(o.particle_forces()) <= typename O::scalar_type(tolerance);
  }
};

/// sqrt(mean f_ik^2) <= tolerance.
struct rms_force_below {
  double tolerance = 1e-14;
  double balance_threshold() const noexcept { return tolerance; }
  template <Objective O>
  bool operator()(const O& o) const {
    using std::sqrt;
    const auto& f = o.particle_forces();
    return f.size() == 0 || sqrt(f.squaredNorm() / typename O::scalar_type(f.size())) <= typename O::scalar_type(tolerance);
  }
};

/// More than `fraction` of the particles have |f_i| <= threshold (the paper's FIRE criterion).
struct balanced_fraction_above {
  double threshold = 1e-14;
  double fraction = 0.995;
  double balance_threshold() const noexcept { return threshold; }
  template <Objective O>
  bool operator()(const O& o) const {
    return detail::fraction_balanced(o.particle_forces(), threshold) > fraction;
  }
};

/// |P - P*| / P* < tolerance (enthalpy objectives; 0 for the energy, so always true there).
struct pressure_within {
  double tolerance = 1e-4;
  double balance_threshold() const noexcept { return 0; }
  template <Objective O>
  bool operator()(const O& o) const {
    return o.pressure_error() < typename O::scalar_type(tolerance);
  }
};

/// Every policy holds. The balanced fraction is reported at the first policy's threshold.
template <class First, class... Rest>
struct all_of {
  First first;
  all_of<Rest...> rest;
  double balance_threshold() const noexcept { return first.balance_threshold(); }
  template <Objective O>
  bool operator()(const O& o) const {
    return first(o) && rest(o);
  }
};
template <class Only>
struct all_of<Only> {
  Only first;
  double balance_threshold() const noexcept { return first.balance_threshold(); }
  template <Objective O>
  bool operator()(const O& o) const {
    return first(o);
  }
};
template <class... C>
all_of(C...) -> all_of<C...>;

static_assert(ConvergencePolicy<max_force_below, detail::objective_archetype<double>>);
static_assert(ConvergencePolicy<rms_force_below, detail::objective_archetype<double>>);
static_assert(ConvergencePolicy<balanced_fraction_above, detail::objective_archetype<double>>);
static_assert(ConvergencePolicy<pressure_within, detail::objective_archetype<double>>);
static_assert(ConvergencePolicy<all_of<max_force_below, pressure_within>, detail::objective_archetype<double>>);

/// A criterion chosen at run time, one type for all choices (programs instantiate each minimizer
/// once): every component below ftol, or more than `fraction` of the particles with
/// |f_i| <= ftol (the paper's FIRE criterion).
struct runtime_convergence {
  bool balanced = false;
  double ftol = 1e-14;
  double fraction = 0.995;
  double balance_threshold() const noexcept { return ftol; }
  template <Objective O>
  bool operator()(const O& o) const {
    return balanced ? balanced_fraction_above{ftol, fraction}(o) : max_force_below{ftol}(o);
  }
};
static_assert(ConvergencePolicy<runtime_convergence, detail::objective_archetype<double>>);

/// The criterion named "max-force" or "balanced" at tolerance ftol > 0; throws invalid_input
/// naming a bad value.
inline runtime_convergence convergence_named(const std::string& criterion, double ftol) {
  runtime_convergence c;
  if (criterion == "balanced") c.balanced = true;
  else if (criterion != "max-force") detail::throw_invalid("convergence criterion is '", criterion, "'; choose max-force or balanced");
  if (!(ftol > 0) || !std::isfinite(ftol)) detail::throw_invalid("force tolerance is ", ftol, "; it must be finite and > 0");
  c.ftol = ftol;
  return c;
}

/// Fill the residual measures of a result from an evaluated objective.
template <Objective O, class Conv>
void measure_residual(const O& o, const Conv& conv, minimize_result<typename O::scalar_type>& r) {
  using std::sqrt;
  using S = typename O::scalar_type;
  const auto& f = o.particle_forces();
  r.max_force = detail::max_component(f);
  r.rms_force = f.size() ? sqrt(f.squaredNorm() / S(f.size())) : S(0);
  const double t = conv.balance_threshold() > 0 ? conv.balance_threshold() : 1e-14;
  r.balanced_fraction = detail::fraction_balanced(f, t);
  r.pressure_error = o.pressure_error();
  r.force_evaluations = o.evaluations();
}

}  // namespace jampack
