#pragma once
/// \file
/// An objective that reports every evaluation to a callback: traces of the residual against
/// time or evaluations, checks that a minimizer never raises its objective, progress output.
/// Forwards everything else to the wrapped objective, so any minimizer accepts it.

#include <utility>

#include "concepts.hpp"

namespace jampack {

template <Objective Inner, class Callback>
class traced_objective {
 public:
  using scalar_type = typename Inner::scalar_type;
  static constexpr bool dof_are_positions = requires { requires Inner::dof_are_positions; };

  traced_objective(Inner inner, Callback callback) : m_inner(std::move(inner)), m_callback(std::move(callback)) {}

  auto state() { return m_inner.state(); }
  scalar_type evaluate() {
    const scalar_type v = m_inner.evaluate();
    m_callback(static_cast<const Inner&>(m_inner), v);
    return v;
  }
  auto forces() const { return m_inner.forces(); }
  decltype(auto) particle_forces() const { return m_inner.particle_forces(); }
  scalar_type pressure_error() const { return m_inner.pressure_error(); }
  scalar_type value_rounding() const { return m_inner.value_rounding(); }
  long evaluations() const { return m_inner.evaluations(); }
  /// The wrapped objective's scene and positions, where it has them (minimize/newton.hpp).
  decltype(auto) scene()
    requires requires(Inner& i) { i.scene(); }
  {
    return m_inner.scene();
  }
  decltype(auto) positions()
    requires requires(Inner& i) { i.positions(); }
  {
    return m_inner.positions();
  }
  /// The wrapped objective's target pressure, where it has one (minimize/contact_time_scale.hpp).
  auto target_pressure() const
    requires requires(const Inner& i) { i.target_pressure(); }
  {
    return m_inner.target_pressure();
  }
  /// The wrapped objective, to inspect (its positions, its own counts).
  const Inner& inner() const noexcept { return m_inner; }

 private:
  Inner m_inner;
  Callback m_callback;
};

/// traced(objective, [](const auto& inner, auto value) { ... })
template <Objective Inner, class Callback>
traced_objective<Inner, Callback> traced(Inner inner, Callback callback) {
  return {std::move(inner), std::move(callback)};
}

}  // namespace jampack
