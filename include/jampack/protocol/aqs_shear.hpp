#pragma once
/// \file
/// Athermal quasistatic shear (Maloney and Lemaitre 2006; the paper's Methods): each step
/// applies an affine simple shear x -> x + dgamma z (x + dgamma y in 2D) together with the box
/// tilt, then relaxes the configuration in the chosen ensemble. Uniform and cyclic strain paths.

#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

#include "../boundary/affine.hpp"
#include "../core/error.hpp"
#include "../core/null_observer.hpp"
#include "../minimize/result.hpp"
#include "concepts.hpp"
#include "ensemble.hpp"
#include "relax.hpp"

namespace jampack {

namespace detail {
/// The checks of relax plus a boundary that can shear, before anything reads the strain.
template <class Scene, class M, class Conv, class E>
struct shear_arguments : relaxation_arguments<Scene, M, Conv, E> {
  static_assert(ShearableBoundary<typename Scene::boundary_type>,
                "AQS needs a boundary that can shear: use lees_edwards_box<Dim, Scalar>, not periodic_box");
};

/// Positions follow the unreduced shear, x -> x + gamma z, so over a long path they drift to
/// |x| ~ gamma L and their rounding (an ulp of gamma L) sets the force floor: in double, N =
/// 128 at phi 0.66 stalls at max |f| = 1.3e-14 by gamma = 18 (docs/stability.md). Where the
/// reduced tilt has just flipped by L_x (once per unit of strain), every particle is wrapped
/// into the primary cell: the same configuration to round-off, positions of order L again. The
/// neighbor list sees particles jump by a period and rebuilds. Paths that never reach a
/// half-integer strain (the paper's) are untouched, bit for bit.
template <class Box, class X>
void wrap_at_tilt_flip(const Box& box, X& x, typename Box::scalar_type tilt_before, typename Box::scalar_type dgamma) {
  using std::abs;
  const auto expected = tilt_before + dgamma * box.lengths()[Box::gradient_axis];
  if (abs(box.tilt() - expected) > box.lengths()[0] / 2) wrap_into_box(box, x);
}
}  // namespace detail

/// One AQS step as observers see it: the strain reached, the relaxation's result, and the
/// observables of the relaxed configuration.
template <int Dim, class S>
using aqs_record = relax_record<Dim, S>;

/// Strain target `gamma`, reached from the box's current strain by one affine step, then a
/// relaxation. The increment is taken from the target (not accumulated), so a path of many
/// steps lands exactly on k * dgamma.
template <class Scene, class M, class Conv, class E = constant_volume>
[[nodiscard]] aqs_record<Scene::dim, typename Scene::scalar_type> aqs_step(Scene& scene, typename Scene::positions_type& x,
                                                                           M&& minimizer, const Conv& conv,
                                                                           typename Scene::scalar_type gamma,
                                                                           const E& ensemble = {}) {
  detail::shear_arguments<Scene, M, Conv, E>::check();
  const auto tilt_before = scene.box().tilt();
  const auto step = gamma - scene.box().strain();
  affine_shear(scene.box(), x, step);
  detail::wrap_at_tilt_flip(scene.box(), x, tilt_before, step);
  return relax(scene, x, minimizer, conv, ensemble);
}

/// Summary of a strain path.
template <int Dim, class S>
struct aqs_result {
  minimize_status status = minimize_status::converged;  ///< first failure, or converged
  long steps = 0;
  long force_evaluations = 0;
  long fallbacks = 0;  ///< steps whose minimization was continued by a fallback rule
  S max_force = 0;  ///< worst residual over all steps
  aqs_record<Dim, S> last;
  /// first strain where sigma_xg exceeded the threshold, and where Z_NR >= 2d (NaN if never)
  S gamma_stress = std::numeric_limits<S>::quiet_NaN();
  S gamma_isostatic = std::numeric_limits<S>::quiet_NaN();
  /// cyclic paths: the first cycle after which every particle returned (0 if never)
  long absorbing_cycle = 0;
  long cycles = 0;
  S last_cycle_displacement = 0;  ///< max |x_i(end) - x_i(start)| of the last cycle
};

struct aqs_parameters {
  double dgamma = 1e-4;
  double gamma_max = 0.3;
  double stress_threshold = 1e-11;  ///< shear jamming: sigma_xg above this (paper: BD 1e-11, PD 1e-8)
  bool stop_on_failure = true;      ///< stop at the first step that does not converge
};

namespace detail {

template <int Dim, class S>
void accumulate(aqs_result<Dim, S>& out, const aqs_record<Dim, S>& rec, double stress_threshold) {
  using std::isnan;
  ++out.steps;
  out.force_evaluations += rec.relaxation.force_evaluations;
  out.fallbacks += rec.relaxation.fallbacks;
  out.max_force = std::max(out.max_force, rec.relaxation.max_force);
  if (!rec.relaxation.converged() && out.status == minimize_status::converged) out.status = rec.relaxation.status;
  if (isnan(out.gamma_stress) && rec.observed.shear_stress > S(stress_threshold)) out.gamma_stress = rec.gamma;
  if (isnan(out.gamma_isostatic) && rec.observed.contacts.z_nr >= 2.0 * Dim) out.gamma_isostatic = rec.gamma;
  out.last = rec;
}

inline void check_aqs(const aqs_parameters& p) {
  if (!(p.dgamma > 0) || !std::isfinite(p.dgamma)) throw_invalid("strain step dgamma is ", p.dgamma, "; it must be finite and > 0");
  if (!(p.gamma_max >= 0) || !std::isfinite(p.gamma_max)) throw_invalid("maximum strain is ", p.gamma_max, "; it must be finite and >= 0");
}

/// Appends the strains of one leg from `from` to `to` (relative to the start) in steps of dg:
/// exactly k dg (k integer) when the leg is a whole number of steps, as a run of n steps of
/// dgamma should land on n dgamma; otherwise from + k dg and a shorter last step onto `to`, so
/// the strain asked for is the strain reached. The one rule of uniform and cyclic shear.
template <class S>
void append_leg(std::vector<S>& path, S from, S to, double dgamma) {
  using std::abs;
  const S dg = S(dgamma);
  const double ratio = double(abs(to - from)) / dgamma;
  if (!(ratio > 0)) return;
  const long whole = std::llround(ratio);
  const S sign = to > from ? S(1) : S(-1);
  if (whole >= 1 && std::abs(ratio - double(whole)) <= 1e-9 * ratio) {
    const long m0 = std::llround(double(from) / dgamma);
    const bool on_grid = std::abs(double(from) / dgamma - double(m0)) <= 1e-9 * std::max(1.0, ratio);
    for (long k = 1; k <= whole; ++k)
      path.push_back(on_grid ? S(m0 + long(sign) * k) * dg : (k == whole ? to : from + sign * S(k) * dg));
    return;
  }
  for (long k = 1;; ++k) {
    const S g = from + sign * S(k) * dg;
    if (sign * (to - g) <= dg * S(1e-9)) break;
    path.push_back(g);
  }
  path.push_back(to);
}

}  // namespace detail

/// Where a strain path stands between two steps: the strain it started from, the steps done,
/// (cyclic) the cycle under way and the positions at its start, and the result so far. A
/// path continued from a copy of it, with the scene, x and neighbor list of that moment
/// (protocol/checkpoint.hpp), gives the same bits as one that never stopped. A default state is
/// a path not yet begun.
template <int Dim, class S>
struct shear_state {
  bool started = false;
  bool done = false;
  S gamma0 = 0;      ///< the box's strain when the path began
  long next = 0;     ///< steps of the path (uniform) or of the cycle under way (cyclic) done
  long step = 0;     ///< steps done in all: the records' counter
  long cycle = 1;    ///< cyclic: the cycle under way
  positions_t<Dim, S> cycle_start;  ///< cyclic: x at the start of the cycle under way
  aqs_result<Dim, S> result;
};

/// Uniform shear from the current strain gamma_0 to gamma_0 + gamma_max in steps of dgamma (a
/// shorter last step when gamma_max is not a whole number of steps).
/// The observer is called as observer(record, scene, x) after every step.
///
/// Resumable form: goes on from `state` (default: from the start) and calls
/// `at_checkpoint(state)` before every step after the first, between two minimizations (no
/// minimizer state crosses it), where a caller may save the state or stop by throwing.
template <class Scene, class M, class Conv, class E, class Obs, class Hook>
[[nodiscard]] aqs_result<Scene::dim, typename Scene::scalar_type> aqs_shear(Scene& scene, typename Scene::positions_type& x, M&& minimizer,
                                                              const Conv& conv, const aqs_parameters& p, const E& ensemble,
                                                              Obs&& observer, shear_state<Scene::dim, typename Scene::scalar_type>& state,
                                                              Hook&& at_checkpoint) {
  using S = typename Scene::scalar_type;
  detail::shear_arguments<Scene, M, Conv, E>::check();
  static_assert(Observer<std::remove_cvref_t<Obs>, aqs_record<Scene::dim, S>, Scene>,
                "the observer must be callable as observer(record, scene, x) with an aqs_record");
  detail::check_aqs(p);
  auto& st = state;
  if (!st.started) {
    st.gamma0 = scene.box().strain();
    st.started = true;
  }
  std::vector<S> path;
  detail::append_leg(path, S(0), S(p.gamma_max), p.dgamma);
  while (!st.done && st.next < long(path.size())) {
    if constexpr (!is_null_observer_v<Hook>)
      if (st.next > 0) at_checkpoint(std::as_const(st));
    auto rec = aqs_step(scene, x, minimizer, conv, st.gamma0 + path[std::size_t(st.next)], ensemble);
    rec.step = st.step = ++st.next;
    detail::accumulate(st.result, rec, p.stress_threshold);
    if constexpr (!is_null_observer_v<Obs>) observer(rec, scene, x);
    if (p.stop_on_failure && !rec.relaxation.converged()) break;
  }
  st.done = true;
  return st.result;
}

/// The uniform path from the start, in one go.
template <class Scene, class M, class Conv, class E = constant_volume, class Obs = null_observer>
[[nodiscard]] aqs_result<Scene::dim, typename Scene::scalar_type> aqs_shear(Scene& scene, typename Scene::positions_type& x,
                                                                           M&& minimizer, const Conv& conv,
                                                                           const aqs_parameters& p, const E& ensemble = {},
                                                                           Obs&& observer = {}) {
  shear_state<Scene::dim, typename Scene::scalar_type> state;
  return aqs_shear(scene, x, std::forward<M>(minimizer), conv, p, ensemble, std::forward<Obs>(observer), state, null_observer{});
}

struct cyclic_parameters {
  double dgamma = 1e-3;
  double amplitude = 0.07;         ///< gamma_max of the cycle 0 -> A -> 0 -> -A -> 0
  long cycles = 10;
  double return_tolerance = 1e-8;  ///< absorbing: every particle back within this distance
  bool stop_when_absorbed = false;
  bool stop_on_failure = true;
  double stress_threshold = 1e-11;
};

/// Cyclic shear 0 -> A -> 0 -> -A -> 0 around the current strain, `cycles` times, in steps of
/// dgamma (the last step of each leg is shorter if A is not a multiple of dgamma). After each
/// cycle the configuration is compared with the one at its start (minimum-image displacement
/// of every particle); the first cycle after which all moved less than return_tolerance is the
/// absorbing cycle (the state is a limit cycle of period one).
///
/// Resumable form: as aqs_shear's, `at_checkpoint(state)` before every step after the first.
template <class Scene, class M, class Conv, class E, class Obs, class Hook>
[[nodiscard]] aqs_result<Scene::dim, typename Scene::scalar_type> cyclic_shear(Scene& scene, typename Scene::positions_type& x, M&& minimizer,
                                                                 const Conv& conv, const cyclic_parameters& p, const E& ensemble,
                                                                 Obs&& observer, shear_state<Scene::dim, typename Scene::scalar_type>& state,
                                                                 Hook&& at_checkpoint) {
  using S = typename Scene::scalar_type;
  detail::shear_arguments<Scene, M, Conv, E>::check();
  static_assert(Observer<std::remove_cvref_t<Obs>, aqs_record<Scene::dim, S>, Scene>,
                "the observer must be callable as observer(record, scene, x) with an aqs_record");
  using std::sqrt;
  detail::check_aqs({p.dgamma, p.amplitude, p.stress_threshold, p.stop_on_failure});
  if (p.cycles < 0) detail::throw_invalid("cycle count is ", p.cycles, "; it must be >= 0");
  if (!(p.amplitude > 0)) detail::throw_invalid("cyclic amplitude is ", p.amplitude, "; it must be > 0");
  auto& st = state;
  auto& out = st.result;
  if (!st.started) {
    st.gamma0 = scene.box().strain();
    st.started = true;
  }
  // one cycle: 0 -> A -> -A -> 0 in steps of dgamma, each leg landing on its turning point
  std::vector<S> path;
  detail::append_leg(path, S(0), S(p.amplitude), p.dgamma);
  detail::append_leg(path, S(p.amplitude), S(-p.amplitude), p.dgamma);
  detail::append_leg(path, S(-p.amplitude), S(0), p.dgamma);
  for (; !st.done && st.cycle <= p.cycles; ++st.cycle, st.next = 0) {
    if (st.next == 0) st.cycle_start = x;
    bool failed = false;
    for (; st.next < long(path.size()); ++st.next) {
      if constexpr (!is_null_observer_v<Hook>)
        if (st.step > 0) at_checkpoint(std::as_const(st));
      auto rec = aqs_step(scene, x, minimizer, conv, st.gamma0 + path[std::size_t(st.next)], ensemble);
      rec.step = ++st.step;
      detail::accumulate(out, rec, p.stress_threshold);
      if constexpr (!is_null_observer_v<Obs>) observer(rec, scene, x);
      if (p.stop_on_failure && !rec.relaxation.converged()) { failed = true; break; }
    }
    if (failed) break;
    out.cycles = st.cycle;
    S worst2 = 0;
    for (Eigen::Index i = 0; i < x.cols(); ++i)
      worst2 = std::max(worst2, scene.box().minimum_image((x.col(i) - st.cycle_start.col(i)).eval()).squaredNorm());
    out.last_cycle_displacement = sqrt(worst2);
    if (out.absorbing_cycle == 0 && out.last_cycle_displacement < S(p.return_tolerance)) {
      out.absorbing_cycle = st.cycle;
      if (p.stop_when_absorbed) break;
    }
  }
  st.done = true;
  return out;
}

/// The cycles from the start, in one go.
template <class Scene, class M, class Conv, class E = constant_volume, class Obs = null_observer>
[[nodiscard]] aqs_result<Scene::dim, typename Scene::scalar_type> cyclic_shear(Scene& scene, typename Scene::positions_type& x,
                                                                              M&& minimizer, const Conv& conv,
                                                                              const cyclic_parameters& p,
                                                                              const E& ensemble = {}, Obs&& observer = {}) {
  shear_state<Scene::dim, typename Scene::scalar_type> state;
  return cyclic_shear(scene, x, std::forward<M>(minimizer), conv, p, ensemble, std::forward<Obs>(observer), state, null_observer{});
}

}  // namespace jampack
