#pragma once
/// \file
/// FIRE 2.0 (Guenole, Noehring, Vaid, Houlle, Xie, Prakash, Bitzek, Comput. Mater. Sci. 175,
/// 109584, 2020).

#include <algorithm>
#include <cmath>

#include "concepts.hpp"
#include "convergence.hpp"
#include "detail/progress.hpp"
#include "result.hpp"

namespace jampack {

/// Parameters of FIRE 2.0, defaults from Guenole et al. 2020 (Table 1), times in units of
/// sqrt(m D^2 / epsilon). `max_step` caps the largest displacement component of one step.
struct fire2_parameters {
  double dt = 0.05;
  double dt_max = 0.5;   ///< 10 dt
  double dt_min = 0.001; ///< 0.02 dt
  int n_delay = 20;
  double f_inc = 1.1;
  double f_dec = 0.5;
  double alpha_start = 0.25;
  double f_alpha = 0.99;
  long n_negative_max = 2000;  ///< consecutive uphill steps before giving up (reported as stalled)
  bool initial_delay = true;
  double max_step = 0;
  long max_iterations = 1000000;
  long stall_window = 20000;
};

/// FIRE 2.0: semi-implicit Euler steps (v += dt F, mixing, x += dt v); dt and alpha adapt only
/// after n_delay downhill steps; on an uphill step (P = F . v <= 0) the state goes back half a
/// step (x -= dt v / 2), v = 0, and dt shrinks (never below dt_min; not during the initial delay).
class fire2 {
 public:
  static constexpr const char* name() noexcept { return "fire2"; }
  fire2() = default;
  explicit fire2(fire2_parameters p) : m_p(p) {}
  const fire2_parameters& parameters() const noexcept { return m_p; }

  template <Objective O, class Conv>
  minimize_result<typename O::scalar_type> minimize(O& obj, const Conv& conv) {
    using S = typename O::scalar_type;
    using std::isfinite;
    minimize_result<S> res;
    auto q = obj.state();
    flat_vector_t<S> v = flat_vector_t<S>::Zero(q.size()), step(q.size());
    S dt = S(m_p.dt), alpha = S(m_p.alpha_start);
    long n_pos = 0, n_neg = 0;
    res.value = obj.evaluate();
    detail::progress_monitor<S> progress(m_p.stall_window);
    for (long it = 0;; ++it) {
      res.max_force = detail::max_component(obj.particle_forces());  // full measures once, at the end
      res.iterations = it;
      if (!isfinite(res.value) || !isfinite(res.max_force)) { res.status = minimize_status::non_finite; break; }
      if (conv(obj)) { res.status = minimize_status::converged; break; }
      if (it >= m_p.max_iterations) { res.status = minimize_status::iteration_limit; break; }
      if (!progress.update(it, res.max_force, res.value, obj.value_rounding())) { res.status = minimize_status::stalled; break; }
      const auto f = obj.forces();
      const S p = f.dot(v);
      if (p > 0) {
        ++n_pos;
        n_neg = 0;
        if (n_pos > m_p.n_delay) {
          dt = std::min(dt * S(m_p.f_inc), S(m_p.dt_max));
          alpha *= S(m_p.f_alpha);
        }
      } else {
        n_pos = 0;
        if (++n_neg > m_p.n_negative_max) { res.status = minimize_status::stalled; break; }
        if (!(m_p.initial_delay && it < m_p.n_delay)) {
          if (dt * S(m_p.f_dec) >= S(m_p.dt_min)) dt *= S(m_p.f_dec);
          alpha = S(m_p.alpha_start);
        }
        q -= (dt / 2) * v;  // half a step back to correct the overshoot
        v.setZero();
      }
      v += dt * f;
      const S fnorm = f.norm();
      if (fnorm > 0) v = (1 - alpha) * v + (alpha * v.norm() / fnorm) * f;
      step = dt * v;
      if (m_p.max_step > 0 && step.size()) {
        const S big = step.cwiseAbs().maxCoeff();
        if (big > S(m_p.max_step)) step *= S(m_p.max_step) / big;
      }
      q += step;
      res.value = obj.evaluate();
    }
    measure_residual(obj, conv, res);
    return res;
  }

 private:
  fire2_parameters m_p;
};

}  // namespace jampack
