#pragma once
/// \file
/// The minimizer contract. An *objective* owns a flat vector of degrees of freedom (the
/// positions for the energy, positions plus a log-volume for the enthalpy), evaluates itself
/// there and exposes the generalized forces -dF/dq, plus the physical particle forces that
/// convergence policies judge. Minimizers move `state()` and call `evaluate()`; they never know
/// which objective they minimize (odeint's system/stepper split).

#include <concepts>

#include "../core/vector.hpp"
#include "result.hpp"

namespace jampack {

template <class O>
concept Objective = requires(O& o, const O& co) {
  typename O::scalar_type;
  { o.state() } -> std::same_as<Eigen::Map<flat_vector_t<typename O::scalar_type>>>;
  { o.evaluate() } -> std::same_as<typename O::scalar_type>;
  { co.forces() } -> std::same_as<Eigen::Map<const flat_vector_t<typename O::scalar_type>>>;
  { co.particle_forces() };
  { co.pressure_error() } -> std::same_as<typename O::scalar_type>;
  { co.value_rounding() } -> std::same_as<typename O::scalar_type>;
  { co.evaluations() } -> std::convertible_to<long>;
};

/// A convergence policy judges an evaluated objective and names the per-particle force
/// threshold it uses for the balanced fraction it reports.
template <class C, class O>
concept ConvergencePolicy = Objective<O> && requires(const C& c, const O& o) {
  { c(o) } -> std::convertible_to<bool>;
  { c.balance_threshold() } -> std::convertible_to<double>;
};

}  // namespace jampack
