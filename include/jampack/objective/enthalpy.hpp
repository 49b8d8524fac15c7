#pragma once
/// \file
/// The enthalpy H = U + P* V at an imposed pressure P* as a minimization objective: positions
/// and the volume relax together, the box keeping its shape and its shear strain.

#include <cmath>
#include <limits>

#include "../boundary/concepts.hpp"
#include "../core/error.hpp"
#include "../core/vector.hpp"
#include "../observables/stress.hpp"
#include "../scene.hpp"
#include "concepts.hpp"
#include "detail/rounding.hpp"

namespace jampack {

/// Degrees of freedom q = (s, eta): reduced positions s and a scaled log-volume eta, with
///   lambda = exp(epsilon / d), epsilon = ln(V / V_0) = eta / c,  x = lambda s,  L = lambda L_0,
/// (V_0, L_0, s = x the state at construction). Generalized forces:
///   -dH/ds_i = lambda f_i,   -dH/deta = (V / c) (P - P*),   P = tr(W) / (d V) the virial pressure,
/// since dU/d epsilon = -P V for an affine dilation. The scale c = sqrt(V_0) makes the stiffness
/// of eta, ~ (V/c^2) x bulk modulus, comparable with a particle's, so FIRE and CG can share one
/// step for all coordinates. Convergence policies see the physical forces f_i and
/// |P - P*| / P*. Every evaluation leaves the scene's box and the caller's positions at the
/// evaluated state, so after a minimization they hold the minimum.
template <class Scene>
class enthalpy_objective {
  static_assert(VolumeControlledBoundary<typename Scene::boundary_type>,
                "the enthalpy needs a boundary whose volume can change (periodic_box or lees_edwards_box)");

 public:
  using scalar_type = typename Scene::scalar_type;
  using positions_type = typename Scene::positions_type;
  using box_type = typename Scene::boundary_type;
  using flat_map = Eigen::Map<flat_vector_t<scalar_type>>;
  using const_flat_map = Eigen::Map<const flat_vector_t<scalar_type>>;
  static constexpr int dim = Scene::dim;

  enthalpy_objective(Scene& scene, positions_type& x, scalar_type target_pressure)
      : m_scene(scene), m_x(x), m_box0(scene.box()), m_target(target_pressure) {
    using std::isfinite;
    using std::sqrt;
    if (!(target_pressure > 0) || !isfinite(target_pressure))
      detail::throw_invalid("target pressure is ", target_pressure, "; constant-pressure runs need a finite P > 0");
    const auto n = x.size();
    m_q.resize(n + 1);
    m_q.head(n) = Eigen::Map<const flat_vector_t<scalar_type>>(x.data(), n);
    m_q[n] = 0;
    m_c = sqrt(m_box0.volume());
    m_g.setZero(n + 1);
    m_f.setZero(dim, x.cols());
  }

  flat_map state() { return flat_map(m_q.data(), m_q.size()); }

  scalar_type evaluate() {
    using std::exp;
    using std::isfinite;
    ++m_evaluations;
    const auto n = m_x.size();
    const scalar_type epsilon = m_q[n] / m_c;
    const scalar_type lambda = exp(epsilon / scalar_type(dim));
    if (!isfinite(lambda) || !(lambda > 0)) {
      m_value = std::numeric_limits<scalar_type>::quiet_NaN();
      m_g.setConstant(m_value);
      return m_value;
    }
    m_scene.box() = m_box0;
    m_scene.box().scale_by(lambda);
    Eigen::Map<flat_vector_t<scalar_type>>(m_x.data(), n) = lambda * m_q.head(n);
    const auto e = m_scene.template compute<want_all>(m_x, &m_f);
    const scalar_type v = m_scene.box().volume();
    m_pressure = jampack::pressure(e, v);
    m_energy = e.energy;
    m_contacts = e.contacts;
    m_value = e.energy + m_target * v;
    m_g.head(n) = lambda * Eigen::Map<const flat_vector_t<scalar_type>>(m_f.data(), n);
    m_g[n] = v / m_c * (m_pressure - m_target);
    return m_value;
  }

  const_flat_map forces() const { return const_flat_map(m_g.data(), m_g.size()); }
  const positions_type& particle_forces() const noexcept { return m_f; }
  scalar_type value() const noexcept { return m_value; }
  scalar_type energy() const noexcept { return m_energy; }
  /// Virial pressure of the last evaluation.
  scalar_type pressure() const noexcept { return m_pressure; }
  scalar_type target_pressure() const noexcept { return m_target; }
  scalar_type pressure_error() const noexcept {
    using std::abs;
    return abs(m_pressure - m_target) / m_target;
  }
  /// The scene and the positions of the last evaluation (in the box it left): what FIRE's
  /// contact time scale reads (minimize/contact_time_scale.hpp).
  Scene& scene() noexcept { return m_scene; }
  positions_type& positions() noexcept { return m_x; }
  /// dH/d ln V = V (P* - P) at the last evaluation.
  scalar_type volume_derivative() const noexcept { return m_scene.box().volume() * (m_target - m_pressure); }
  /// Rounding error of H: that of U plus eps P* V (detail::pair_sum_rounding).
  scalar_type value_rounding() const {
    return detail::pair_sum_rounding(m_value, m_energy, m_scene.dispersity().max_diameter(), m_contacts);
  }
  long evaluations() const noexcept { return m_evaluations; }

 private:
  Scene& m_scene;
  positions_type& m_x;
  box_type m_box0;
  scalar_type m_target;
  scalar_type m_c{1};
  flat_vector_t<scalar_type> m_q, m_g;
  positions_type m_f;
  scalar_type m_value{0}, m_energy{0}, m_pressure{0};
  index_type m_contacts = 0;
  long m_evaluations = 0;
};

}  // namespace jampack
