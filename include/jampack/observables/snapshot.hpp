#pragma once
/// \file
/// Everything the protocols observe about one configuration, measured in one pass.

#include "../scene.hpp"
#include "contacts.hpp"
#include "packing_fraction.hpp"
#include "stress.hpp"

namespace jampack {

template <int Dim, class S>
struct snapshot {
  S energy{0};
  S energy_per_particle{0};
  S volume{0};
  S phi{0};
  S pressure{0};
  S shear_stress{0};  ///< sigma_xz (3D), sigma_xy (2D)
  S mu{0};            ///< shear_stress / pressure (0 if P = 0)
  matrix_t<Dim, S> stress = matrix_t<Dim, S>::Zero();
  contact_statistics contacts;
};

/// Energy, stress, pressure, friction, phi and contact numbers of a scene at x.
template <class Scene>
snapshot<Scene::dim, typename Scene::scalar_type> measure(Scene& scene, const typename Scene::positions_type& x) {
  using S = typename Scene::scalar_type;
  snapshot<Scene::dim, S> s;
  const auto e = scene.energy_and_virial(x);
  const auto n = particle_count(x);
  s.energy = e.energy;
  s.energy_per_particle = e.energy / S(n);
  s.volume = scene.box().volume();
  s.phi = packing_fraction(scene, x);
  s.pressure = pressure(e, s.volume);
  s.shear_stress = shear_stress(e, s.volume);
  s.mu = macroscopic_friction(e, s.volume);
  s.stress = stress_tensor(e, s.volume);
  s.contacts = contact_numbers(scene, x);
  return s;
}

}  // namespace jampack
