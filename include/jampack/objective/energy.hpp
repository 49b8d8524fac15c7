#pragma once
/// \file
/// The potential energy U(x) of a scene as a minimization objective (constant volume).

#include "../core/vector.hpp"
#include "../scene.hpp"
#include "concepts.hpp"
#include "detail/rounding.hpp"

namespace jampack {

/// Degrees of freedom: the Dim x N positions, viewed in place as one flat vector (no copy);
/// generalized forces are the particle forces. Holds references: the scene and the positions
/// must outlive it.
template <class Scene>
class [[nodiscard]] energy_objective {
 public:
  using scalar_type = typename Scene::scalar_type;
  using positions_type = typename Scene::positions_type;
  using flat_map = Eigen::Map<flat_vector_t<scalar_type>>;
  using const_flat_map = Eigen::Map<const flat_vector_t<scalar_type>>;
  /// the state is the positions and nothing else (minimize/newton.hpp needs this)
  static constexpr bool dof_are_positions = true;

  energy_objective(Scene& scene, positions_type& x)
      : m_scene(scene), m_x(x), m_f(Scene::dim, x.cols()) {
    m_f.setZero();
  }

  flat_map state() { return flat_map(m_x.data(), m_x.size()); }
  scalar_type evaluate() {
    ++m_evaluations;
    const auto e = m_scene.template compute<want_energy | want_forces>(m_x, &m_f);
    m_value = e.energy;
    m_contacts = e.contacts;
    return m_value;
  }
  /// Rounding error of the last value (detail::pair_sum_rounding): line searches treat smaller
  /// rises as no rise.
  scalar_type value_rounding() const {
    return detail::pair_sum_rounding(m_value, m_value, m_scene.dispersity().max_diameter(), m_contacts);
  }
  const_flat_map forces() const { return const_flat_map(m_f.data(), m_f.size()); }
  const positions_type& particle_forces() const noexcept { return m_f; }
  scalar_type value() const noexcept { return m_value; }
  scalar_type pressure_error() const noexcept { return scalar_type(0); }
  long evaluations() const noexcept { return m_evaluations; }

  Scene& scene() noexcept { return m_scene; }
  positions_type& positions() noexcept { return m_x; }

 private:
  Scene& m_scene;
  positions_type& m_x;
  positions_type m_f;
  scalar_type m_value{0};
  index_type m_contacts = 0;
  long m_evaluations = 0;
};

}  // namespace jampack
