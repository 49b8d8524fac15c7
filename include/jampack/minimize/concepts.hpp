#pragma once
/// \file
/// The contracts of minimization: a *convergence policy* judges an evaluated objective; a
/// *minimizer* drives an objective (objective/concepts.hpp) until a policy holds, and says how it
/// ended in a minimize_result.
///
/// Models: max_force_below, rms_force_below, balanced_fraction_above, pressure_within, all_of,
/// runtime_convergence (minimize/convergence.hpp); fire, fire2, conjugate_gradient.

#include <concepts>

#include "../objective/concepts.hpp"
#include "result.hpp"

namespace jampack {

/// A convergence policy judges an evaluated objective and names the per-particle force
/// threshold it uses for the balanced fraction it reports.
template <class C, class O>
concept ConvergencePolicy = Objective<O> && requires(const C& c, const O& o) {
  { c(o) } -> std::convertible_to<bool>;
  { c.balance_threshold() } -> std::convertible_to<double>;
};

/// A minimizer of objective O under policy C: minimize(o, c) moves o.state() and reports.
template <class M, class O, class C>
concept MinimizerOf = Objective<O> && ConvergencePolicy<C, O> && requires(M& m, O& o, const C& c) {
  { m.minimize(o, c) } -> std::same_as<minimize_result<typename O::scalar_type>>;
};

namespace detail {
/// The smallest convergence policy, for checking minimizers where they are written.
struct convergence_archetype {
  template <class O>
  bool operator()(const O&) const;
  double balance_threshold() const;
};
}  // namespace detail

/// A minimizer: a name for summaries and a minimize() that takes any objective and policy.
template <class M>
concept Minimizer = requires {
  { M::name() } -> std::convertible_to<const char*>;
} && MinimizerOf<M, detail::objective_archetype<double>, detail::convergence_archetype>;

}  // namespace jampack
