#pragma once
/// \file
/// Ensembles: what is held fixed while the configuration relaxes. Each makes the objective a
/// minimizer works on: the energy U at constant volume, the enthalpy H = U + P V at constant
/// pressure (objective/enthalpy.hpp). Protocols take an ensemble and never branch on it.

#include "../objective/energy.hpp"
#include "../objective/enthalpy.hpp"
#include "../minimize/convergence.hpp"

namespace jampack {

/// Constant volume: minimize U over the positions.
struct constant_volume {
  static constexpr const char* name() noexcept { return "volume"; }
  /// The caller's convergence policy, unchanged.
  template <class Conv>
  const Conv& convergence(const Conv& conv) const noexcept {
    return conv;
  }
  template <class Scene>
  auto objective(Scene& scene, typename Scene::positions_type& x) const {
    return energy_objective<Scene>(scene, x);
  }
};

/// Constant pressure P*: minimize H = U + P* V over the positions and the volume (shape and
/// shear strain of the box kept). A relaxation is converged only when the caller's policy holds
/// and |P - P*| / P* < pressure_tolerance (the paper's PD criterion, 1e-4): particle forces alone
/// say nothing about the volume.
template <class S = double>
struct constant_pressure {
  S pressure;
  double pressure_tolerance = 1e-4;
  static constexpr const char* name() noexcept { return "pressure"; }
  template <class Conv>
  auto convergence(const Conv& conv) const {
    return all_of<Conv, pressure_within>{conv, {pressure_within{pressure_tolerance}}};
  }
  template <class Scene>
  auto objective(Scene& scene, typename Scene::positions_type& x) const {
    return enthalpy_objective<Scene>(scene, x, typename Scene::scalar_type(pressure));
  }
};

}  // namespace jampack
