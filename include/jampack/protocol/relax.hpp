#pragma once
/// \file
/// Relaxation in place: the first call of every protocol and of most research codes. Minimizes
/// the ensemble's objective (the energy U at constant volume, the enthalpy U + P V at constant
/// pressure) from x and measures the relaxed configuration.

#include "../boundary/concepts.hpp"
#include "../minimize/result.hpp"
#include "../observables/snapshot.hpp"
#include "concepts.hpp"
#include "ensemble.hpp"

namespace jampack {

/// One relaxed configuration as protocols and observers see it.
template <int Dim, class S>
struct relax_record {
  long step = 0;                  ///< the protocol's step counter (0 for a lone relaxation)
  S gamma = 0;                    ///< shear strain of the box (0 for a box that cannot shear)
  minimize_result<S> relaxation;  ///< how the minimization ended: status, residual, cost
  snapshot<Dim, S> observed;      ///< energy, stress, pressure, mu, phi, Z and Z_NR after it
};

namespace detail {
template <class Box>
typename Box::scalar_type strain_of(const Box& box) {
  if constexpr (ShearableBoundary<Box>) return box.strain();
  else return typename Box::scalar_type(0);
}
}  // namespace detail

/// Relax x in place at the box's current shape and strain, in the ensemble given (constant
/// volume by default), until `conv` holds (and the ensemble's own criterion, e.g. the pressure).
/// Throws invalid_input, before any work, if x cannot be simulated in the scene (scene::check).
template <class Scene, class M, class Conv, class E = constant_volume>
[[nodiscard]] relax_record<Scene::dim, typename Scene::scalar_type> relax(Scene& scene, typename Scene::positions_type& x,
                                                                          M&& minimizer, const Conv& conv,
                                                                          const E& ensemble = {}) {
  detail::relaxation_arguments<Scene, M, Conv, E>::check();
  scene.check(x);  // N >= 2, sizes for N particles, finite coordinates, box wide enough: else invalid_input
  relax_record<Scene::dim, typename Scene::scalar_type> rec;
  auto objective = ensemble.objective(scene, x);
  rec.relaxation = minimizer.minimize(objective, ensemble.convergence(conv));
  rec.gamma = detail::strain_of(scene.box());
  rec.observed = measure(scene, x);
  return rec;
}

}  // namespace jampack
