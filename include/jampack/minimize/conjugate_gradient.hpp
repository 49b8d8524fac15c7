#pragma once
/// \file
/// Nonlinear conjugate gradient, Polak-Ribiere+ with restarts, and a line search on the
/// directional derivative.

#include <algorithm>
#include <cmath>
#include <limits>

#include "driver.hpp"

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
class conjugate_gradient : public stepping_minimizer<conjugate_gradient> {
 public:
  static constexpr const char* name() noexcept { return "cg"; }
  static constexpr watched_forces watches = watched_forces::particle;
  conjugate_gradient() = default;
  explicit conjugate_gradient(cg_parameters p) : m_p(p) {}
  const cg_parameters& parameters() const noexcept { return m_p; }
  driver_limits limits() const noexcept { return {m_p.max_iterations, m_p.stall_window}; }

  /// One run's state: the search direction, the last accepted step and slope, the restart count.
  template <Objective O>
  class stepper {
   public:
    using S = typename O::scalar_type;
    stepper(const conjugate_gradient& cg, O& obj)
        : m_cg(cg), m_d(obj.forces()), m_q0(m_d.size()), m_f0(m_d.size()) {}

    /// One line search along d, then the Polak-Ribiere+ update of d (or a restart).
    step_outcome step(O& obj, S& value) {
      const cg_parameters& p = m_cg.m_p;
      auto q = obj.state();
      S slope = -obj.forces().dot(m_d);  // phi'(0)
      if (!(slope < 0)) {
        m_d = obj.forces();
        m_steepest = true;
        slope = -m_d.squaredNorm();
      }
      const S dmax = m_d.cwiseAbs().maxCoeff();
      S alpha = (m_steepest || m_alpha_prev == 0) ? S(p.initial_step) / dmax : m_alpha_prev * m_slope_prev / slope;
      alpha = std::min(alpha, S(p.max_step) / dmax);
      m_q0 = q;
      m_f0 = obj.forces();
      const S phi0 = value;
      const line_outcome ls = m_cg.line_search(obj, q, m_q0, m_d, phi0, slope, alpha, value);
      if (ls == line_outcome::no_motion) {
        q = m_q0;
        value = obj.evaluate();
        return step_outcome::stalled;
      }
      if (ls == line_outcome::failed) {
        q = m_q0;
        value = obj.evaluate();
        if (m_steepest) return step_outcome::stalled;
        m_d = obj.forces();  // restart along steepest descent
        m_steepest = true;
        m_alpha_prev = 0;
        return step_outcome::moved;
      }
      m_alpha_prev = alpha;
      m_slope_prev = slope;
      const auto f = obj.forces();
      const S beta = std::max(S(0), f.dot(f - m_f0) / m_f0.squaredNorm());
      ++m_since_restart;
      if (p.restart_every > 0 && m_since_restart >= p.restart_every) {
        m_d = f;
        m_since_restart = 0;
        m_steepest = true;
      } else {
        m_d = f + beta * m_d;
        m_steepest = false;
      }
      return step_outcome::moved;
    }

   private:
    const conjugate_gradient& m_cg;
    flat_vector_t<S> m_d, m_q0, m_f0;
    bool m_steepest = true;
    S m_alpha_prev = 0, m_slope_prev = 0;
    long m_since_restart = 0;
  };

  template <Objective O>
  stepper<O> start(O& obj) const {
    return stepper<O>(*this, obj);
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

static_assert(Minimizer<conjugate_gradient>);

}  // namespace jampack
