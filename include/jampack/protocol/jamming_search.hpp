#pragma once
/// \file
/// The jamming-density search of the paper's SI ("Finite size analysis", after Coslovich et al.
/// 2017): alternate instantaneous compressions and decompressions with energy minimization,
/// halving the step at each change of state, then a final compression/decompression cycle.

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

#include "../core/error.hpp"
#include "../core/null_observer.hpp"
#include "../minimize/result.hpp"
#include "compression.hpp"
#include "concepts.hpp"

namespace jampack {

/// The energies are the SI's thresholds for harmonic contacts. For a potential of another
/// exponent alpha the search compares E/N with (epsilon / alpha) (2 E_h / epsilon)^(alpha / 2)
/// (detail::energy_at_harmonic_overlap), the energy of a contact at the overlap where a
/// harmonic one holds E_h, applied to E/N as if per contact: one criterion in overlaps whatever
/// the potential (to a factor (Z/2)^(1 - alpha/2), 0.76 for Hertz at Z = 6). At the harmonic
/// energies a Hertzian search (N = 500) counted as jammed only at 40x the overlap, and its
/// final compression ran on to phi_J + 0.013, from where the final decompression's 1e-6 steps
/// take 13,000 minimizations (docs/stability.md).
struct jamming_parameters {
  double dphi_start = 5e-4;          ///< first compression step
  double dphi_min = 1e-6;            ///< bisection ends once the step is below this
  double jammed_energy = 1e-16;      ///< jammed when E/N > this after minimization (harmonic; see above)
  double final_compress_step = 1e-5; ///< final cycle: compress in these steps ...
  double final_compress_energy = 1e-6;  ///< ... until E/N > this (harmonic; see above),
  double final_decompress_step = 1e-6;  ///< then decompress in steps of at least this until unjammed
  /// Final decompression by the scaling E ~ (phi - phi_J)^alpha of a jammed packing (alpha the
  /// pair's exponent): each step is this fraction of the distance to the phi_J that the last two
  /// minimizations extrapolate to, never below final_decompress_step; 0 gives the SI's fixed
  /// steps of final_decompress_step all the way down (the reference; docs/performance.md).
  double final_decompress_fraction = 0;
  bool final_cycle = true;
  double phi_max = 0.95;             ///< no bracket if compression passes this unjammed
  double phi_min = 0.05;             ///< no bracket if decompression passes this jammed
  long max_minimizations = 200000;
};

enum class jamming_status {
  converged,         ///< bracket found and the final cycle done
  no_bracket,        ///< phi_max/phi_min or max_minimizations reached before bracketing
  minimizer_failed,  ///< bracketed, but some minimization did not converge (classification may be off)
};

constexpr const char* to_string(jamming_status s) noexcept {
  switch (s) {
    case jamming_status::converged: return "converged";
    case jamming_status::no_bracket: return "no_bracket";
    case jamming_status::minimizer_failed: return "minimizer_failed";
  }
  return "unknown";
}

template <class S>
struct jamming_result {
  jamming_status status = jamming_status::no_bracket;
  S phi_j = std::numeric_limits<S>::quiet_NaN();  ///< unjamming density of the final decompression
  S phi_unjammed = std::numeric_limits<S>::quiet_NaN();  ///< bracket: highest unjammed phi seen last
  S phi_jammed = std::numeric_limits<S>::quiet_NaN();    ///< bracket: lowest jammed phi seen last
  S energy_per_particle_jammed = 0;  ///< E/N at phi_jammed
  long minimizations = 0;
  long force_evaluations = 0;
  long failed_minimizations = 0;
  long fallbacks = 0;  ///< minimizations continued by a fallback rule (minimize/fallback.hpp)
  /// The first minimization that did not converge: why, at which phi, with which max force.
  minimize_status first_failure = minimize_status::converged;
  S first_failure_phi = std::numeric_limits<S>::quiet_NaN();
  S first_failure_max_force = std::numeric_limits<S>::quiet_NaN();
};

/// "status at phi ... with max_force ..." of a search's first failed minimization (empty if none).
template <class S>
std::string first_failure_text(const jamming_result<S>& r) {
  if (r.failed_minimizations == 0) return {};
  std::ostringstream why;
  why.precision(10);
  why << to_string(r.first_failure) << " at phi " << double(r.first_failure_phi) << " with max_force "
      << double(r.first_failure_max_force);
  return why.str();
}

/// The summary of a search as key/value pairs, emit(key, value) in order: phi_J, the final
/// bracket, the minimizations, and the failed ones with the first failure (only if any).
template <class S, class Emit>
void summarize(const jamming_result<S>& r, const std::string& prefix, Emit&& emit) {
  emit(prefix + "phi_J", double(r.phi_j));
  emit(prefix + "bracket", std::to_string(double(r.phi_unjammed)) + " " + std::to_string(double(r.phi_jammed)));
  emit(prefix + "minimizations", r.minimizations);
  if (r.fallbacks) emit(prefix + "fallbacks", r.fallbacks);
  if (r.failed_minimizations) {
    emit(prefix + "failed_minimizations", r.failed_minimizations);
    emit(prefix + "first_failure", first_failure_text(r));
  }
}

namespace detail {

/// The pair's exponent alpha (V ~ delta^alpha), 2 for potentials that do not state one.
template <class Pot>
double energy_exponent(const Pot& pot) {
  if constexpr (requires { pot.exponent(); }) return double(pot.exponent());
  else return 2;
}

/// The energy per contact at the overlap where a harmonic contact holds e_harmonic:
/// delta = sqrt(2 e / epsilon), V = (epsilon / alpha) delta^alpha. e itself for alpha = 2 (and
/// for potentials without an exponent).
template <class Pot>
double energy_at_harmonic_overlap(const Pot& pot, double e_harmonic) {
  const double alpha = energy_exponent(pot);
  if constexpr (requires { pot.epsilon; }) {
    if (alpha == 2) return e_harmonic;
    const double eps = double(pot.epsilon);
    return eps / alpha * std::pow(2 * e_harmonic / eps, alpha / 2);
  } else {
    return e_harmonic;
  }
}

inline void check_jamming(const jamming_parameters& p) {
  auto positive = [](double v, const char* what) {
    if (!(v > 0) || !std::isfinite(v)) throw_invalid(what, " is ", v, "; it must be finite and > 0");
  };
  positive(p.dphi_start, "dphi_start");
  positive(p.dphi_min, "dphi_min");
  positive(p.jammed_energy, "jammed_energy");
  positive(p.final_compress_step, "final_compress_step");
  positive(p.final_compress_energy, "final_compress_energy");
  positive(p.final_decompress_step, "final_decompress_step");
  if (!(p.final_decompress_fraction >= 0 && p.final_decompress_fraction < 1))
    throw_invalid("final_decompress_fraction is ", p.final_decompress_fraction, "; it must lie in [0, 1)");
  if (!(p.phi_max > 0 && p.phi_max < 1)) throw_invalid("phi_max is ", p.phi_max, "; it must lie in (0, 1)");
  if (!(p.phi_min > 0 && p.phi_min < p.phi_max)) throw_invalid("phi_min is ", p.phi_min, "; it must lie in (0, phi_max)");
}

}  // namespace detail

/// Where a jamming search stands between two minimizations: everything it needs to go on, so
/// that a search continued from a copy of it (with the same scene, x and neighbor list) gives
/// the same bits as one that never stopped. A default state is a search not yet begun.
enum class jamming_phase { start, bisect, compress, decompress, done };

template <class S>
struct jamming_state {
  jamming_phase phase = jamming_phase::start;
  S phi = 0;             ///< packing fraction of the last minimization
  S dphi = 0;            ///< the bisection's step
  bool jammed = false;   ///< the last classification (compress: E/N above final_compress_energy)
  bool bracketed = false;
  S last_unjammed = std::numeric_limits<S>::quiet_NaN(), last_jammed = std::numeric_limits<S>::quiet_NaN();
  S energy = std::numeric_limits<S>::quiet_NaN();       ///< E/N of the last minimization
  S prev_phi = std::numeric_limits<S>::quiet_NaN();     ///< phi and E/N of the one before
  S prev_energy = std::numeric_limits<S>::quiet_NaN();
  jamming_result<S> result;  ///< the counts and the bracket so far; final once phase is done
};

namespace detail {

/// The final decompression's next step: `fraction` of the distance to the phi_J where the
/// line through the last two (phi, (E/N)^(1/alpha)) points meets zero, at least `fine`; `fine`
/// where those points do not define a rising line (the first step, an energy at zero).
template <class S>
S decompression_step(const jamming_state<S>& st, double alpha, double fraction, S fine) {
  using std::pow;
  if (fraction == 0 || !(st.energy > 0) || !(st.prev_energy > 0) || st.prev_phi == st.phi) return fine;
  const S e = pow(st.energy, S(1 / alpha)), ep = pow(st.prev_energy, S(1 / alpha));
  const S slope = (ep - e) / (st.prev_phi - st.phi);
  if (!(slope > 0) || !std::isfinite(double(slope))) return fine;
  const S step = S(fraction) * (e / slope);
  return step > fine ? step : fine;
}

}  // namespace detail

/// Jamming-density search from the current configuration. Leaves x at phi_j (unjammed, relaxed).
/// Jammed means E/N > jammed_energy after minimization. The energy is relaxed at each density
/// from the previous minimum, so the search follows one basin down to its jamming point.
///
/// Resumable form: the search goes on from `state` (a default state: from the start) and calls
/// `at_checkpoint(state)` before every minimization after the first, where a caller may save
/// the state with the scene (protocol/checkpoint.hpp) or stop the run by throwing. No
/// minimizer state crosses that point: each minimization starts afresh.
template <class Scene, class M, class Conv, class Hook = null_observer>
[[nodiscard]] jamming_result<typename Scene::scalar_type> jamming_search(Scene& scene, typename Scene::positions_type& x, M&& minimizer,
                                                           const Conv& conv, const jamming_parameters& p,
                                                           jamming_state<typename Scene::scalar_type>& state,
                                                           Hook&& at_checkpoint = {}) {
  using S = typename Scene::scalar_type;
  detail::relaxation_arguments<Scene, M, Conv, constant_volume>::check();
  detail::check_jamming(p);
  auto& st = state;
  auto& out = st.result;
  const S n = S(particle_count(x));
  const S jammed_energy = S(detail::energy_at_harmonic_overlap(scene.potential(), p.jammed_energy));
  const S compress_energy = S(detail::energy_at_harmonic_overlap(scene.potential(), p.final_compress_energy));
  const double alpha = detail::energy_exponent(scene.potential());
  // relax at phi and classify; false when the budget is spent
  auto relax_at = [&](S target, bool& jammed, S threshold) -> bool {
    if (out.minimizations >= p.max_minimizations) return false;
    auto rec = rapid_quench(scene, x, minimizer, conv, target);
    ++out.minimizations;
    out.force_evaluations += rec.relaxation.force_evaluations;
    out.fallbacks += rec.relaxation.fallbacks;
    if (!rec.relaxation.converged() && out.failed_minimizations++ == 0) {
      out.first_failure = rec.relaxation.status;
      out.first_failure_phi = target;
      out.first_failure_max_force = rec.relaxation.max_force;
    }
    st.prev_phi = st.phi;
    st.prev_energy = st.energy;
    st.phi = target;
    st.energy = rec.relaxation.value / n;
    jammed = st.energy > S(threshold);
    if (jammed) out.energy_per_particle_jammed = st.energy;
    return true;
  };
  auto stop = [&] {  // out of range or out of budget: no_bracket, as the result stands
    st.phase = jamming_phase::done;
  };
  auto finish = [&] {
    out.phi_j = out.phi_unjammed;
    out.status = out.failed_minimizations ? jamming_status::minimizer_failed : jamming_status::converged;
    st.phase = jamming_phase::done;
  };
  if (st.phase == jamming_phase::start) {
    st.phi = packing_fraction(scene, x);
    if (!(st.phi < S(p.phi_max))) detail::throw_invalid("start packing fraction ", st.phi, " is not below phi_max ", p.phi_max);
    if (!relax_at(st.phi, st.jammed, jammed_energy)) return stop(), out;
    st.dphi = S(p.dphi_start);
    st.phase = jamming_phase::bisect;
  }
  while (st.phase != jamming_phase::done) {
    if constexpr (!is_null_observer_v<Hook>) at_checkpoint(std::as_const(st));
    if (st.phase == jamming_phase::bisect) {
      // bisection by alternating sweeps: compress while unjammed, decompress while jammed
      if (st.jammed) st.last_jammed = st.phi; else st.last_unjammed = st.phi;
      if (st.bracketed && st.dphi < S(p.dphi_min)) {
        out.phi_unjammed = st.last_unjammed;
        out.phi_jammed = st.last_jammed;
        if (!p.final_cycle) {
          finish();
        } else {  // final cycle: compress in coarse steps until clearly jammed
          st.jammed = false;
          st.phase = jamming_phase::compress;
        }
        continue;
      }
      const S next = st.jammed ? st.phi - st.dphi : st.phi + st.dphi;
      if (next >= S(p.phi_max) || next <= S(p.phi_min)) { stop(); break; }
      const bool was = st.jammed;
      if (!relax_at(next, st.jammed, jammed_energy)) { stop(); break; }
      if (st.jammed != was) {
        st.bracketed = true;
        st.dphi /= 2;
      }
    } else if (st.phase == jamming_phase::compress) {
      const S next = st.phi + S(p.final_compress_step);
      if (next >= S(p.phi_max)) { stop(); break; }
      if (!relax_at(next, st.jammed, compress_energy)) { stop(); break; }
      if (st.jammed) st.phase = jamming_phase::decompress;  // then decompress finely until unjammed
    } else {
      const S next = st.phi - detail::decompression_step(st, alpha, p.final_decompress_fraction, S(p.final_decompress_step));
      if (next <= S(p.phi_min)) { stop(); break; }
      const S before = st.phi;
      if (!relax_at(next, st.jammed, jammed_energy)) { stop(); break; }
      if (st.jammed) out.phi_jammed = st.phi; else out.phi_jammed = before;
      if (!st.jammed) {
        out.phi_unjammed = st.phi;
        finish();
      }
    }
  }
  return out;
}

/// The search from the start, in one go.
template <class Scene, class M, class Conv>
[[nodiscard]] jamming_result<typename Scene::scalar_type> jamming_search(Scene& scene, typename Scene::positions_type& x,
                                                                         M&& minimizer, const Conv& conv,
                                                                         const jamming_parameters& p = {}) {
  jamming_state<typename Scene::scalar_type> state;
  return jamming_search(scene, x, std::forward<M>(minimizer), conv, p, state);
}

}  // namespace jampack
