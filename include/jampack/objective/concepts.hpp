#pragma once
/// \file
/// The objective contract. An *objective* owns a flat vector of degrees of freedom q (the
/// positions for the energy, positions plus a log-volume for the enthalpy), evaluates itself
/// there and exposes the generalized forces -dF/dq, plus the physical particle forces that
/// convergence policies judge. Minimizers move `state()` and call `evaluate()`; they never know
/// which objective they minimize (odeint's system/stepper split).
///
/// Models: energy_objective (objective/energy.hpp), enthalpy_objective (objective/enthalpy.hpp),
/// traced_objective (objective/traced.hpp).

#include <concepts>

#include "../core/vector.hpp"

namespace jampack {

template <class O>
concept Objective = requires(O& o, const O& co) {
  typename O::scalar_type;
  /// the degrees of freedom, in place: minimizers write them, then call evaluate()
  { o.state() } -> std::same_as<Eigen::Map<flat_vector_t<typename O::scalar_type>>>;
  /// the objective at state(): energy U or enthalpy H (also refreshes the forces)
  { o.evaluate() } -> std::same_as<typename O::scalar_type>;
  /// generalized forces -dF/dq at the last evaluation, one per degree of freedom
  { co.forces() } -> std::same_as<Eigen::Map<const flat_vector_t<typename O::scalar_type>>>;
  /// the physical Dim x N particle forces that convergence policies judge
  { co.particle_forces() };
  /// |P - P*| / P* (constant pressure), 0 where no pressure is imposed
  { co.pressure_error() } -> std::same_as<typename O::scalar_type>;
  /// the rounding error of the last value: line searches treat smaller rises as no rise
  { co.value_rounding() } -> std::same_as<typename O::scalar_type>;
  { co.evaluations() } -> std::convertible_to<long>;
};

namespace detail {

/// An objective with nothing behind it: the concepts that take an objective (ConvergencePolicy,
/// Minimizer) are checked against it, so a model is checked where it is written.
template <class S>
struct objective_archetype {
  using scalar_type = S;
  Eigen::Map<flat_vector_t<S>> state();
  S evaluate();
  Eigen::Map<const flat_vector_t<S>> forces() const;
  const positions_t<3, S>& particle_forces() const;
  S pressure_error() const;
  S value_rounding() const;
  long evaluations() const;
};

}  // namespace detail

static_assert(Objective<detail::objective_archetype<double>>);

}  // namespace jampack
