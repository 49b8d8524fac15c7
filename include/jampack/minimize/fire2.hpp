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
  long stall_window = 200000;  ///< as FIRE: marginal packings need long windows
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
    using std::abs;
    using std::isfinite;
    using std::sqrt;
    minimize_result<S> res;
    auto q = obj.state();
    const Eigen::Index n = q.size();
    flat_vector_t<S> v = flat_vector_t<S>::Zero(n), step(n);
    S dt = S(m_p.dt), alpha = S(m_p.alpha_start);
    long n_pos = 0, n_neg = 0;
    res.value = obj.evaluate();
    detail::progress_monitor<S> progress(m_p.stall_window);
    for (long it = 0;; ++it) {
      // P = F.v, |F|^2, |v|^2, max |F_k| (Eigen's vectorized reductions)
      const auto fv = obj.forces();
      const S* f = fv.data();
      S* vp = v.data();
      S* xp = q.data();
      S p = fv.dot(v), ff = fv.squaredNorm(), vv = v.squaredNorm();
      const S fmax = detail::max_component(fv);
      res.iterations = it;
      if (!isfinite(res.value) || !isfinite(fmax)) { res.status = minimize_status::non_finite; break; }
      if (conv(obj)) { res.status = minimize_status::converged; break; }
      if (it >= m_p.max_iterations) { res.status = minimize_status::iteration_limit; break; }
      if (!progress.update(it, fmax, res.value, obj.value_rounding())) { res.status = minimize_status::stalled; break; }
      S back = 0;  // uphill: x -= dt v / 2 (with the reduced dt), v = 0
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
        back = dt / 2;
        p = 0;
        vv = 0;
      }
      // semi-implicit Euler v += dt F, mixing v <- (1 - alpha) v + alpha |v| F/|F|, x += dt v;
      // |v + dt F|^2 follows from the sums above, so all of it is one more pass
      const S keep_v = back > 0 ? S(0) : S(1);
      const S kicked = sqrt(std::max(S(0), keep_v * vv + 2 * dt * p + dt * dt * ff));
      const S mix_f = ff > 0 ? alpha * kicked / sqrt(ff) : S(0);
      const S c_v = (1 - alpha) * keep_v, c_f = (1 - alpha) * dt + mix_f;
      if (m_p.max_step > 0) {
        for (Eigen::Index k = 0; k < n; ++k) {
          const S vk = c_v * vp[k] + c_f * f[k];
          step[k] = dt * vk - back * vp[k];
          vp[k] = vk;
        }
        const S big = step.cwiseAbs().maxCoeff();
        if (big > S(m_p.max_step)) step *= S(m_p.max_step) / big;
        q += step;
      } else {
        for (Eigen::Index k = 0; k < n; ++k) {
          const S vk = c_v * vp[k] + c_f * f[k];
          xp[k] += dt * vk - back * vp[k];
          vp[k] = vk;
        }
      }
      res.value = obj.evaluate();
    }
    measure_residual(obj, conv, res);
    return res;
  }

 private:
  fire2_parameters m_p;
};

}  // namespace jampack
