#pragma once
/// \file
/// FIRE, the fast inertial relaxation engine (Bitzek, Koskinen, Gaehler, Moseler, Gumbsch,
/// PRL 97, 170201, 2006).

#include <algorithm>
#include <cmath>

#include "concepts.hpp"
#include "convergence.hpp"
#include "detail/progress.hpp"
#include "result.hpp"

namespace jampack {

/// Parameters of FIRE, defaults as in Bitzek et al. 2006. Times are in units of
/// sqrt(m D^2 / epsilon) (mass 1): harmonic contacts have unit stiffness. dt = 0.05 keeps
/// dt_max = 10 dt = 0.5 near the velocity-Verlet stability limit 2/omega_max of a jammed
/// packing (omega_max^2 ~ 2 Z k / m ~ 14); dt = 0.1 made FIRE stall on 3D BD packings at
/// phi = 0.66-0.70 (docs/accuracy.md). `max_step` optionally caps the largest displacement
/// component of one step (0: off, as in the paper).
struct fire_parameters {
  double dt = 0.05;
  double dt_max = 0.5;  ///< 10 dt
  int n_min = 5;
  double f_inc = 1.1;
  double f_dec = 0.5;
  double alpha_start = 0.1;
  double f_alpha = 0.99;
  double max_step = 0;
  long max_iterations = 1000000;
  long stall_window = 200000;  ///< iterations without a 1% fall of the max force (or a fall of the value beyond its rounding) before `stalled`
};

/// FIRE with velocity-Verlet MD steps (unit masses): after each MD step, with P = F . v,
/// v <- (1 - alpha) v + alpha |v| F/|F|; if P > 0 for more than n_min steps, dt grows by f_inc
/// (up to dt_max) and alpha shrinks by f_alpha; if P <= 0, v = 0, dt *= f_dec, alpha = alpha_start.
class fire {
 public:
  static constexpr const char* name() noexcept { return "fire"; }
  fire() = default;
  explicit fire(fire_parameters p) : m_p(p) {}
  const fire_parameters& parameters() const noexcept { return m_p; }

  template <Objective O, class Conv>
  minimize_result<typename O::scalar_type> minimize(O& obj, const Conv& conv) {
    using S = typename O::scalar_type;
    using std::isfinite;
    using std::sqrt;
    minimize_result<S> res;
    auto q = obj.state();
    const Eigen::Index n = q.size();
    flat_vector_t<S> v = flat_vector_t<S>::Zero(n), f_old(n), step(n);
    S dt = S(m_p.dt), alpha = S(m_p.alpha_start);
    S keep_v = 1, add_f = 0;  // mixing v <- keep_v v + add_f F, applied with the next move
    int n_pos = 0;
    res.value = obj.evaluate();
    S fmax = detail::max_component(obj.forces());
    detail::progress_monitor<S> progress(m_p.stall_window);
    for (long it = 0;; ++it) {
      res.iterations = it;
      if (!isfinite(res.value) || !isfinite(fmax)) { res.status = minimize_status::non_finite; break; }
      if (conv(obj)) { res.status = minimize_status::converged; break; }
      if (it >= m_p.max_iterations) { res.status = minimize_status::iteration_limit; break; }
      if (!progress.update(it, fmax, res.value, obj.value_rounding())) { res.status = minimize_status::stalled; break; }
      // mixing, then the velocity-Verlet move x += dt v + dt^2/2 F, in one pass
      {
        const S* f = obj.forces().data();
        S* vp = v.data();
        S* fo = f_old.data();
        S* xp = q.data();
        const S half_dt2 = dt * dt / 2;
        if (m_p.max_step > 0) {
          for (Eigen::Index k = 0; k < n; ++k) {
            vp[k] = keep_v * vp[k] + add_f * f[k];
            step[k] = dt * vp[k] + half_dt2 * f[k];
            fo[k] = f[k];
          }
          limit_step(step);
          q += step;
        } else {
          for (Eigen::Index k = 0; k < n; ++k) {
            const S vk = keep_v * vp[k] + add_f * f[k];
            vp[k] = vk;
            fo[k] = f[k];
            xp[k] += dt * vk + half_dt2 * f[k];
          }
        }
      }
      res.value = obj.evaluate();
      // second half kick v += dt/2 (F_old + F), then the sums P = F.v, |F|^2, |v|^2 and max |F_k|
      // (Eigen's vectorized reductions: a fused scalar loop serializes on its accumulators)
      v += (dt / 2) * (f_old + obj.forces());
      const auto fn = obj.forces();
      const S p = fn.dot(v), ff = fn.squaredNorm(), vv = v.squaredNorm();
      fmax = detail::max_component(fn);
      // FIRE: mixing coefficients and the adaptive time step
      if (p > 0) {
        keep_v = 1 - alpha;
        add_f = ff > 0 ? alpha * sqrt(vv / ff) : S(0);
        if (n_pos > m_p.n_min) {
          dt = std::min(dt * S(m_p.f_inc), S(m_p.dt_max));
          alpha *= S(m_p.f_alpha);
        }
        ++n_pos;
      } else {
        keep_v = 0;
        add_f = 0;
        dt *= S(m_p.f_dec);
        alpha = S(m_p.alpha_start);
        n_pos = 0;
      }
    }
    measure_residual(obj, conv, res);
    return res;
  }

 private:
  template <class V>
  void limit_step(V& step) const {
    using S = typename V::Scalar;
    if (m_p.max_step <= 0 || step.size() == 0) return;
    const S big = step.cwiseAbs().maxCoeff();
    if (big > S(m_p.max_step)) step *= S(m_p.max_step) / big;
  }
  fire_parameters m_p;
};

}  // namespace jampack
