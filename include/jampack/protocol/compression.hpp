#pragma once
/// \file
/// Isotropic compression at T = 0: set the packing fraction by an affine rescaling (the same as
/// inflating every particle instantly, up to the unit of length), then relax the energy.
/// Rapid quench, and the isotropic equation of state P(phi) by small steps.

#include <cmath>
#include <utility>
#include <vector>

#include "../boundary/affine.hpp"
#include "../core/error.hpp"
#include "../core/null_observer.hpp"
#include "../minimize/result.hpp"
#include "../observables/packing_fraction.hpp"
#include "../observables/snapshot.hpp"
#include "concepts.hpp"
#include "ensemble.hpp"
#include "relax.hpp"

namespace jampack {

/// Rescale box and positions so that the packing fraction becomes phi (no relaxation).
template <class Scene>
void set_packing_fraction(Scene& scene, typename Scene::positions_type& x, typename Scene::scalar_type phi) {
  using S = typename Scene::scalar_type;
  using std::isfinite;
  if (!(phi > 0 && phi < 1) || !isfinite(phi)) detail::throw_invalid("packing fraction is ", phi, "; it must lie in (0, 1)");
  const S now = packing_fraction(scene, x);
  affine_set_packing_fraction(scene.box(), x, now, phi);
}

/// Rapid quench (the paper's PD protocol): inflate instantly to phi, then minimize the energy.
template <class Scene, class M, class Conv>
[[nodiscard]] relax_record<Scene::dim, typename Scene::scalar_type> rapid_quench(Scene& scene, typename Scene::positions_type& x,
                                                                               M&& minimizer, const Conv& conv,
                                                                               typename Scene::scalar_type phi) {
  detail::relaxation_arguments<Scene, M, Conv, constant_volume>::check();
  set_packing_fraction(scene, x, phi);
  return relax(scene, x, minimizer, conv, constant_volume{});
}

/// Where an isotropic compression stands between two steps: the packing fraction it started
/// from and the steps done. A default state is a compression not yet begun.
template <class S>
struct compression_state {
  bool started = false;
  bool done = false;
  S phi0 = 0;      ///< packing fraction when the compression began
  long steps = 0;  ///< compression steps done
  long force_evaluations = 0;
};

/// Isotropic equation of state, resumable form: from `state` (default: the current packing
/// fraction), compress in steps of dphi to phi_target (the last step lands on it exactly),
/// relaxing the energy after each step; observer(record, scene, x) after each step, which ends
/// the compression if it did not converge. `at_checkpoint(state)` is called before every step
/// after the first, between two minimizations.
template <class Scene, class M, class Conv, class Obs, class Hook>
void isotropic_compression(Scene& scene, typename Scene::positions_type& x, M&& minimizer, const Conv& conv,
                           typename Scene::scalar_type phi_target, double dphi, Obs&& observer,
                           compression_state<typename Scene::scalar_type>& state, Hook&& at_checkpoint) {
  using S = typename Scene::scalar_type;
  detail::relaxation_arguments<Scene, M, Conv, constant_volume>::check();
  static_assert(Observer<std::remove_cvref_t<Obs>, relax_record<Scene::dim, S>, Scene>,
                "the observer must be callable as observer(record, scene, x) with a relax_record");
  if (!(dphi > 0)) detail::throw_invalid("compression step dphi is ", dphi, "; it must be > 0");
  if (!(phi_target > 0 && phi_target < 1)) detail::throw_invalid("target packing fraction is ", phi_target, "; it must lie in (0, 1)");
  auto& st = state;
  if (!st.started) {
    st.phi0 = packing_fraction(scene, x);
    if (phi_target < st.phi0)
      detail::throw_invalid("target packing fraction ", phi_target, " is below the start ", st.phi0, "; this is a compression");
    st.started = true;
  }
  const auto steps = static_cast<long>(std::ceil(double((phi_target - st.phi0) / S(dphi)) - 1e-9));
  while (!st.done && st.steps < steps) {
    if constexpr (!is_null_observer_v<Hook>)
      if (st.steps > 0) at_checkpoint(std::as_const(st));
    const long k = st.steps + 1;
    const S phi = k == steps ? phi_target : st.phi0 + S(k) * S(dphi);
    auto rec = rapid_quench(scene, x, minimizer, conv, phi);
    rec.step = st.steps = k;
    st.force_evaluations += rec.relaxation.force_evaluations;
    if constexpr (!is_null_observer_v<Obs>) observer(rec, scene, x);
    if (!rec.relaxation.converged()) break;
  }
  st.done = true;
}

/// Isotropic equation of state: from the current packing fraction, compress in steps of dphi
/// to phi_target (the last step lands on it exactly), relaxing the energy after each step. The
/// observer gets (record, scene, x); record.gamma holds the strain (unchanged), observed.phi
/// the packing fraction. Returns the records, one a step.
template <class Scene, class M, class Conv, class Obs = null_observer>
[[nodiscard]] std::vector<relax_record<Scene::dim, typename Scene::scalar_type>> isotropic_compression(
    Scene& scene, typename Scene::positions_type& x, M&& minimizer, const Conv& conv,
    typename Scene::scalar_type phi_target, double dphi = 1e-4, Obs&& observer = {}) {
  using S = typename Scene::scalar_type;
  static_assert(Observer<std::remove_cvref_t<Obs>, relax_record<Scene::dim, S>, Scene>,
                "the observer must be callable as observer(record, scene, x) with a relax_record");
  std::vector<relax_record<Scene::dim, S>> out;
  compression_state<S> state;
  auto keep = [&](const relax_record<Scene::dim, S>& rec, Scene& sc, typename Scene::positions_type& y) {
    if constexpr (!is_null_observer_v<Obs>) observer(rec, sc, y);
    out.push_back(rec);
  };
  isotropic_compression(scene, x, std::forward<M>(minimizer), conv, phi_target, dphi, keep, state, null_observer{});
  return out;
}

}  // namespace jampack
