#pragma once
/// \file
/// Nonlinear conjugate gradient, Polak-Ribiere+ with restarts, and a line search on the
/// directional derivative.

#include <algorithm>
#include <cmath>
#include <limits>

#include "concepts.hpp"
#include "convergence.hpp"
#include "detail/progress.hpp"
#include "result.hpp"

namespace jampack {

struct cg_parameters {
  double line_tolerance = 0.1;   ///< accept a step when |phi'(a)| <= line_tolerance |phi'(0)|
  double initial_step = 1e-2;    ///< first trial step: largest displacement component
  double max_step = 0.1;         ///< no trial moves any component further than this
  int max_line_evaluations = 40;
  long max_iterations = 1000000;
  long restart_every = 0;        ///< steepest-descent restart period (0: only when needed)
  long stall_window = 20000;
};

/// Polak-Ribiere+ conjugate gradient (Nocedal and Wright, Numerical Optimization, 5.2):
/// beta = max(0, F_k+1 . (F_k+1 - F_k) / F_k . F_k), d <- F + beta d, restarted along F when d
/// is not a descent direction or a line search fails.
///
/// The line search brackets the zero of phi'(a) = -F(q + a d) . d by safeguarded secant steps.
/// It uses forces, not energy differences: near a minimum the energy changes by F^2/k, far below
/// its rounding (eps U), while the forces still carry ~15 digits; an energy-based search stalls
/// at |F| ~ sqrt(eps U k) ~ 1e-9, which is where LAMMPS' CG stops on 'linesearch alpha is zero'.
/// The energy still guards every step: a trial that raises it by more than 16 times its rounding
/// error (Objective::value_rounding) is refused. When
/// U = 0 exactly (an unjammed packing) the forces vanish and the run ends converged at once.
/// A step that cannot move any coordinate (below one ulp) ends the run as `stalled`.
class conjugate_gradient {
 public:
  static constexpr const char* name() noexcept { return "cg"; }
  conjugate_gradient() = default;
  explicit conjugate_gradient(cg_parameters p) : m_p(p) {}
  const cg_parameters& parameters() const noexcept { return m_p; }

  template <Objective O, class Conv>
  minimize_result<typename O::scalar_type> minimize(O& obj, const Conv& conv) {
    using S = typename O::scalar_type;
    using std::abs;
    using std::isfinite;
    minimize_result<S> res;
    auto q = obj.state();
    const auto n = q.size();
    flat_vector_t<S> d(n), q0(n), f0(n);
    res.value = obj.evaluate();
    d = obj.forces();
    bool steepest = true;
    S alpha_prev = 0, slope_prev = 0;
    long since_restart = 0;
    detail::progress_monitor<S> progress(m_p.stall_window);
    for (long it = 0;; ++it) {
      res.max_force = detail::max_component(obj.particle_forces());  // full measures once, at the end
      res.iterations = it;
      if (!isfinite(res.value) || !isfinite(res.max_force)) { res.status = minimize_status::non_finite; break; }
      if (conv(obj)) { res.status = minimize_status::converged; break; }
      if (it >= m_p.max_iterations) { res.status = minimize_status::iteration_limit; break; }
      if (!progress.update(it, res.max_force, res.value, obj.value_rounding())) { res.status = minimize_status::stalled; break; }
      S slope = -obj.forces().dot(d);  // phi'(0)
      if (!(slope < 0)) {
        d = obj.forces();
        steepest = true;
        slope = -d.squaredNorm();
      }
      const S dmax = d.cwiseAbs().maxCoeff();
      S alpha = (steepest || alpha_prev == 0) ? S(m_p.initial_step) / dmax : alpha_prev * slope_prev / slope;
      alpha = std::min(alpha, S(m_p.max_step) / dmax);
      q0 = q;
      f0 = obj.forces();
      const S phi0 = res.value;
      const line_outcome ls = line_search(obj, q, q0, d, phi0, slope, alpha, res.value);
      if (ls == line_outcome::no_motion) { q = q0; res.value = obj.evaluate(); res.status = minimize_status::stalled; break; }
      if (ls == line_outcome::failed) {
        q = q0;
        res.value = obj.evaluate();
        if (steepest) { res.status = minimize_status::stalled; break; }
        d = obj.forces();  // restart along steepest descent
        steepest = true;
        alpha_prev = 0;
        continue;
      }
      alpha_prev = alpha;
      slope_prev = slope;
      const auto f = obj.forces();
      const S beta = std::max(S(0), f.dot(f - f0) / f0.squaredNorm());
      ++since_restart;
      if (m_p.restart_every > 0 && since_restart >= m_p.restart_every) {
        d = f;
        since_restart = 0;
        steepest = true;
      } else {
        d = f + beta * d;
        steepest = false;
      }
    }
    measure_residual(obj, conv, res);
    return res;
  }

 private:
  enum class line_outcome { accepted, failed, no_motion };

  /// Safeguarded secant search for phi'(alpha) = 0 along d from q0. On success the objective
  /// is evaluated at q = q0 + alpha d and `value` holds phi(alpha).
  template <class O, class Q, class V, class S>
  line_outcome line_search(O& obj, Q& q, const V& q0, const V& d, S phi0, S slope0, S& alpha, S& value) const {
    using std::abs;
    using std::isfinite;
    const S eta = S(m_p.line_tolerance);
    const S rounding0 = obj.value_rounding();
    S lo = 0, slope_lo = slope0;     // phi'(lo) < 0
    S hi = -1, slope_hi = 0;         // phi'(hi) > 0 once bracketed (hi < 0: not yet)
    for (int k = 0; k < m_p.max_line_evaluations; ++k) {
      q = q0 + alpha * d;
      if (q == q0) return line_outcome::no_motion;
      value = obj.evaluate();
      const S slope = -obj.forces().dot(d);
      const S rounding = 16 * std::max(rounding0, obj.value_rounding());
      if (!isfinite(value) || !isfinite(slope) || value > phi0 + rounding) {
        hi = alpha;  // overshoot (or a kink): shrink towards lo
        slope_hi = isfinite(slope) && slope > 0 ? slope : S(0);
        alpha = slope_hi > 0 ? secant(lo, slope_lo, hi, slope_hi) : (lo + hi) / 2;
        continue;
      }
      if (abs(slope) <= eta * abs(slope0)) return line_outcome::accepted;
      if (slope < 0) {
        const S prev_lo = lo, prev_slope = slope_lo;
        lo = alpha;
        slope_lo = slope;
        if (hi < 0) {  // not bracketed: extrapolate by secant, at least doubling, at most x8
          const S cap = S(m_p.max_step) / d.cwiseAbs().maxCoeff();
          if (lo >= cap * S(0.999999)) return line_outcome::accepted;  // at the step cap: take it
          const S guess = slope != prev_slope ? lo - slope * (lo - prev_lo) / (slope - prev_slope) : 2 * lo;
          alpha = std::min(std::clamp(guess, 2 * lo, 8 * lo), cap);
        } else {
          alpha = secant(lo, slope_lo, hi, slope_hi);
        }
      } else {
        hi = alpha;
        slope_hi = slope;
        alpha = secant(lo, slope_lo, hi, slope_hi);
      }
    }
    return line_outcome::failed;
  }

  /// Zero of the line through (a, sa < 0) and (b, sb >= 0), kept 1% inside the bracket.
  template <class S>
  static S secant(S a, S sa, S b, S sb) {
    const S width = b - a;
    S x = sb != sa ? a - sa * width / (sb - sa) : (a + b) / 2;
    const S margin = width / 100;
    return std::clamp(x, a + margin, b - margin);
  }

  cg_parameters m_p;
};

}  // namespace jampack
