#pragma once
// jampack-jam --from-phi-j: a packing file taken as already at its jamming density (the
// --output of an earlier search) instead of searching again, after a check that it is.

#include <jampack/jampack.hpp>

namespace tools {

/// The search result of a packing at its own phi_J: relaxed at its packing fraction it must be
/// unjammed (E/N at most the search's jammed_energy, for this pair potential), and phi_J is that
/// packing fraction. A jammed input is refused, naming its energy, phi and the threshold; a
/// relaxation that fails is reported as the search's first failure, as a search would.
template <class Scene, class M, class Conv>
jampack::jamming_result<typename Scene::scalar_type> input_at_phi_j(Scene& scene, typename Scene::positions_type& x, M& minimizer,
                                                                    const Conv& conv, const jampack::jamming_parameters& p) {
  using S = typename Scene::scalar_type;
  const S phi = jampack::packing_fraction(scene, x);
  const auto rec = jampack::rapid_quench(scene, x, minimizer, conv, phi);
  jampack::jamming_result<S> out;
  out.minimizations = 1;
  out.force_evaluations = rec.relaxation.force_evaluations;
  out.fallbacks = rec.relaxation.fallbacks;
  if (!rec.relaxation.converged()) {
    out.failed_minimizations = 1;
    out.first_failure = rec.relaxation.status;
    out.first_failure_phi = phi;
    out.first_failure_max_force = rec.relaxation.max_force;
    out.status = jampack::jamming_status::minimizer_failed;
    return out;
  }
  const S energy = rec.relaxation.value / S(jampack::particle_count(x));
  const double threshold = jampack::detail::energy_at_harmonic_overlap(scene.potential(), p.jammed_energy);
  if (double(energy) > threshold)
    jampack::detail::throw_invalid("--from-phi-j: the input relaxes to E/N = ", double(energy), " at its phi = ", double(phi),
                                   ", above the jammed threshold ", threshold, ": it is jammed there, not at its phi_J "
                                   "(without --from-phi-j the search finds it)");
  out.phi_j = out.phi_unjammed = phi;
  out.status = jampack::jamming_status::converged;
  return out;
}

}  // namespace tools
