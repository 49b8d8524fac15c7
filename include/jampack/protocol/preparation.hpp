#pragma once
/// \file
/// Preparation of jammed packings (the paper's Methods, "Protocols to prepare initial
/// configurations"): (i) for BD, equilibrated hard spheres at phi = 0.363, rapid compression,
/// then the T = 0 compression/decompression search for phi_J; and mechanical annealing by cyclic
/// AQS at phi > phi_J, which unjams the packing, followed by the search for its phi_j > phi_J.

#include <cstdint>
#include <string>
#include <utility>

#include "../core/error.hpp"
#include "../core/null_observer.hpp"
#include "aqs_shear.hpp"
#include "compression.hpp"
#include "hard_sphere_mc.hpp"
#include "jamming_search.hpp"

namespace jampack {

/// Relax x at phi (1 + margin) and dilate back to phi: the soft-sphere minimum at the slightly
/// higher density has no overlap beyond round-off, and the dilation opens every contact by a
/// relative margin/d, so the result is a valid hard-sphere configuration at phi. Returns false
/// if the relaxed energy is not zero (phi is too dense to be unjammed).
template <class Scene, class M, class Conv>
[[nodiscard]] bool remove_overlaps(Scene& scene, typename Scene::positions_type& x, M&& minimizer, const Conv& conv,
                     typename Scene::scalar_type phi, double margin = 1e-4) {
  using S = typename Scene::scalar_type;
  detail::relaxation_arguments<Scene, M, Conv, constant_volume>::check();
  auto rec = rapid_quench(scene, x, minimizer, conv, phi * S(1 + margin));
  set_packing_fraction(scene, x, phi);
  return rec.relaxation.value / S(particle_count(x)) < S(1e-20);
}

struct preparation_parameters {
  double phi_hard_spheres = 0.363;  ///< hard-sphere equilibration density
  long adapt_sweeps = 200;          ///< MC sweeps tuning the step to ~40% acceptance
  long sweeps = 2000;               ///< MC sweeps at fixed step (detailed balance holds)
  double quench_phi = 0.60;         ///< rapid compression target before the T = 0 search
  jamming_parameters search;
};

template <class S>
struct preparation_result {
  hard_sphere_mc_statistics mc;
  double mc_displacement = 0;
  minimize_result<S> quench;  ///< the relaxation after the rapid compression to quench_phi
  jamming_result<S> jamming;
};

/// Hard-sphere MC at phi_hard_spheres (from any start: overlaps are relaxed away first), rapid
/// compression to quench_phi with a minimization, then the jamming search. Leaves x at phi_J.
template <class Scene, class M, class Conv>
[[nodiscard]] preparation_result<typename Scene::scalar_type> prepare_at_jamming(Scene& scene, typename Scene::positions_type& x,
                                                                   M&& minimizer, const Conv& conv,
                                                                   const preparation_parameters& p, std::uint64_t seed) {
  using S = typename Scene::scalar_type;
  detail::relaxation_arguments<Scene, M, Conv, constant_volume>::check();
  preparation_result<S> out;
  if (!remove_overlaps(scene, x, minimizer, conv, S(p.phi_hard_spheres)))
    detail::throw_invalid("hard-sphere density ", p.phi_hard_spheres, " is too dense to remove every overlap");
  {
    hard_sphere_mc mc(scene.box(), scene.dispersity(), x, seed);
    mc.run(p.adapt_sweeps, true);
    mc.reset_statistics();
    mc.run(p.sweeps, false);
    out.mc = mc.statistics();
    out.mc_displacement = double(mc.max_displacement());
  }
  scene.neighbors().invalidate();
  out.quench = rapid_quench(scene, x, minimizer, conv, S(p.quench_phi)).relaxation;
  out.jamming = jamming_search(scene, x, minimizer, conv, p.search);
  return out;
}

struct annealing_parameters {
  double phi = 0.655;           ///< annealing density, above phi_J
  double compress_step = 1e-4;  ///< quasistatic compression from phi_J to phi
  double amplitude = 0.07;      ///< cyclic strain amplitude gamma_max
  double dgamma = 1e-3;
  long max_cycles = 50;
  double return_tolerance = 1e-8;
  double unjammed_energy = 1e-16;  ///< E/N below this after annealing: unjammed
  jamming_parameters search;
};

template <class S>
struct annealing_result {
  long cycles = 0;
  long absorbing_cycle = 0;
  S energy_per_particle = 0;  ///< after annealing, at phi
  bool unjammed = false;
  long force_evaluations = 0;
  long fallbacks = 0;  ///< minimizations continued by a fallback rule, before the search
  jamming_result<S> jamming;  ///< the search for phi_j from the annealed packing
};

/// Where a mechanical annealing stands: its stage, the compression's, the cyclic shear's and
/// the search's own states, and the result so far. A default state is an annealing not yet
/// begun.
enum class annealing_stage { compress, cycle, search, done };

template <int Dim, class S>
struct annealing_state {
  annealing_stage stage = annealing_stage::compress;
  compression_state<S> compression;
  shear_state<Dim, S> shear;
  jamming_state<S> search;
  annealing_result<S> result;
};

/// Mechanical annealing (Das, Vinutha, Sastry, PNAS 2020), first half: compress a packing from
/// its phi_J to phi in small steps and shear it cyclically 0 -> A -> 0 -> -A -> 0 until the
/// absorbing state (or max_cycles). Leaves x annealed at phi (unjammed if it worked).
///
/// Resumable form: goes on from `state` and calls `at_checkpoint(state)` between the
/// minimizations of the compression and of the cyclic shear; stops at stage `search`.
template <class Scene, class M, class Conv, class Hook = null_observer>
[[nodiscard]] annealing_result<typename Scene::scalar_type> anneal_by_cyclic_shear(Scene& scene, typename Scene::positions_type& x, M&& minimizer,
                                                                     const Conv& conv, const annealing_parameters& p,
                                                                     annealing_state<Scene::dim, typename Scene::scalar_type>& state,
                                                                     Hook&& at_checkpoint = {}) {
  using S = typename Scene::scalar_type;
  detail::relaxation_arguments<Scene, M, Conv, constant_volume>::check();
  auto& out = state.result;
  auto hook = [&](const auto&) {
    if constexpr (!is_null_observer_v<Hook>) at_checkpoint(std::as_const(state));
  };
  if (state.stage == annealing_stage::compress) {
    if (!state.compression.started) {
      const S phi0 = packing_fraction(scene, x);
      if (!(S(p.phi) > phi0)) detail::throw_invalid("annealing density ", p.phi, " is not above the start ", phi0);
    }
    auto count = [&](const auto& rec, const auto&, const auto&) { out.fallbacks += rec.relaxation.fallbacks; };
    isotropic_compression(scene, x, minimizer, conv, S(p.phi), p.compress_step, count, state.compression, hook);
    out.force_evaluations += state.compression.force_evaluations;
    state.stage = annealing_stage::cycle;
  }
  if (state.stage == annealing_stage::cycle) {
    cyclic_parameters cp;
    cp.dgamma = p.dgamma;
    cp.amplitude = p.amplitude;
    cp.cycles = p.max_cycles;
    cp.return_tolerance = p.return_tolerance;
    cp.stop_when_absorbed = true;
    const auto cyc = cyclic_shear(scene, x, minimizer, conv, cp, constant_volume{}, null_observer{}, state.shear, hook);
    out.cycles = cyc.cycles;
    out.absorbing_cycle = cyc.absorbing_cycle;
    out.force_evaluations += cyc.force_evaluations;
    out.fallbacks += cyc.fallbacks;
    out.energy_per_particle = cyc.last.observed.energy_per_particle;
    out.unjammed = out.energy_per_particle < S(p.unjammed_energy);
    state.stage = annealing_stage::search;
  }
  return out;
}

/// The first half from the start, in one go.
template <class Scene, class M, class Conv>
[[nodiscard]] annealing_result<typename Scene::scalar_type> anneal_by_cyclic_shear(Scene& scene, typename Scene::positions_type& x,
                                                                                   M&& minimizer, const Conv& conv,
                                                                                   const annealing_parameters& p) {
  annealing_state<Scene::dim, typename Scene::scalar_type> state;
  return anneal_by_cyclic_shear(scene, x, std::forward<M>(minimizer), conv, p, state);
}

/// The summary of an annealing as key/value pairs, emit(key, value): phi_j of the annealed
/// packing, the cycles run, the absorbing cycle (0: none), whether it unjammed, then the
/// search's own lines under `prefix` + "annealed_".
template <class S, class Emit>
void summarize(const annealing_result<S>& r, const std::string& prefix, Emit&& emit) {
  emit(prefix + "phi_j_annealed", double(r.jamming.phi_j));
  emit(prefix + "anneal_cycles", r.cycles);
  emit(prefix + "absorbing_cycle", r.absorbing_cycle);
  emit(prefix + "anneal_unjammed", r.unjammed);
  if (r.fallbacks) emit(prefix + "anneal_fallbacks", r.fallbacks);
  summarize(r.jamming, prefix + "annealed_", emit);
}

/// Mechanical annealing, whole: anneal_by_cyclic_shear, then the jamming search for the
/// jamming density phi_j of the annealed packing. Leaves x at phi_j. `on_annealed(scene, x,
/// result)` sees the annealed packing at phi before the search moves it (to write it, say).
///
/// Resumable form: goes on from `state`, `at_checkpoint(state)` between minimizations of the
/// compression, the cyclic shear and the search; on_annealed is called when the cycles end, so not again by a
/// run resumed in the search.
template <class Scene, class M, class Conv, class Hook, class Checkpoint>
[[nodiscard]] annealing_result<typename Scene::scalar_type> mechanical_annealing(Scene& scene, typename Scene::positions_type& x, M&& minimizer,
                                                                   const Conv& conv, const annealing_parameters& p, Hook&& on_annealed,
                                                                   annealing_state<Scene::dim, typename Scene::scalar_type>& state,
                                                                   Checkpoint&& at_checkpoint) {
  if (state.stage == annealing_stage::compress || state.stage == annealing_stage::cycle) {
    (void)anneal_by_cyclic_shear(scene, x, minimizer, conv, p, state, at_checkpoint);
    if constexpr (!is_null_observer_v<Hook>) on_annealed(std::as_const(scene), std::as_const(x), std::as_const(state.result));
  }
  if (state.stage == annealing_stage::search) {
    auto hook = [&](const auto&) {
      if constexpr (!is_null_observer_v<Checkpoint>) at_checkpoint(std::as_const(state));
    };
    state.result.jamming = jamming_search(scene, x, minimizer, conv, p.search, state.search, hook);
    state.stage = annealing_stage::done;
  }
  return state.result;
}

/// The annealing from the start, in one go.
template <class Scene, class M, class Conv, class Hook = null_observer>
[[nodiscard]] annealing_result<typename Scene::scalar_type> mechanical_annealing(Scene& scene, typename Scene::positions_type& x,
                                                                  M&& minimizer, const Conv& conv,
                                                                  const annealing_parameters& p, Hook&& on_annealed = {}) {
  annealing_state<Scene::dim, typename Scene::scalar_type> state;
  return mechanical_annealing(scene, x, std::forward<M>(minimizer), conv, p, std::forward<Hook>(on_annealed), state, null_observer{});
}

}  // namespace jampack
