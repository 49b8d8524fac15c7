#pragma once
/// \file
/// FIRE 2.0 (Guenole, Noehring, Vaid, Houlle, Xie, Prakash, Bitzek, Comput. Mater. Sci. 175,
/// 109584, 2020).

#include <algorithm>
#include <cmath>

#include "driver.hpp"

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
class fire2 : public stepping_minimizer<fire2> {
 public:
  static constexpr const char* name() noexcept { return "fire2"; }
  static constexpr watched_forces watches = watched_forces::generalized;
  fire2() = default;
  explicit fire2(fire2_parameters p) : m_p(p) {}
  const fire2_parameters& parameters() const noexcept { return m_p; }
  driver_limits limits() const noexcept { return {m_p.max_iterations, m_p.stall_window}; }

  /// One run's state: velocities, time step, mixing, and the counts of downhill and uphill steps.
  template <Objective O>
  class stepper {
   public:
    using S = typename O::scalar_type;
    stepper(const fire2_parameters& p, O& obj)
        : m_p(p), m_v(flat_vector_t<S>::Zero(obj.state().size())), m_step(m_v.size()), m_dt(S(p.dt)),
          m_alpha(S(p.alpha_start)) {}

    step_outcome step(O& obj, S& value) {
      using std::sqrt;
      auto q = obj.state();
      const Eigen::Index n = q.size();
      // P = F.v, |F|^2, |v|^2 (Eigen's vectorized reductions)
      const auto fv = obj.forces();
      const S* f = fv.data();
      S* vp = m_v.data();
      S* xp = q.data();
      S p = fv.dot(m_v), ff = fv.squaredNorm(), vv = m_v.squaredNorm();
      S back = 0;  // uphill: x -= dt v / 2 (with the reduced dt), v = 0
      if (p > 0) {
        ++m_n_pos;
        m_n_neg = 0;
        if (m_n_pos > m_p.n_delay) {
          m_dt = std::min(m_dt * S(m_p.f_inc), S(m_p.dt_max));
          m_alpha *= S(m_p.f_alpha);
        }
      } else {
        m_n_pos = 0;
        if (++m_n_neg > m_p.n_negative_max) return step_outcome::stalled;
        if (!(m_p.initial_delay && m_iteration < m_p.n_delay)) {
          if (m_dt * S(m_p.f_dec) >= S(m_p.dt_min)) m_dt *= S(m_p.f_dec);
          m_alpha = S(m_p.alpha_start);
        }
        back = m_dt / 2;
        p = 0;
        vv = 0;
      }
      ++m_iteration;
      // semi-implicit Euler v += dt F, mixing v <- (1 - alpha) v + alpha |v| F/|F|, x += dt v;
      // |v + dt F|^2 follows from the sums above, so all of it is one more pass
      // locals, not members, in the pass: stores through the state pointers could alias them
      const S dt = m_dt, alpha = m_alpha;
      const S keep_v = back > 0 ? S(0) : S(1);
      const S kicked = sqrt(std::max(S(0), keep_v * vv + 2 * dt * p + dt * dt * ff));
      const S mix_f = ff > 0 ? alpha * kicked / sqrt(ff) : S(0);
      const S c_v = (1 - alpha) * keep_v, c_f = (1 - alpha) * dt + mix_f;
      if (m_p.max_step > 0) {
        S* st = m_step.data();
        for (Eigen::Index k = 0; k < n; ++k) {
          const S vk = c_v * vp[k] + c_f * f[k];
          st[k] = dt * vk - back * vp[k];
          vp[k] = vk;
        }
        detail::cap_step(m_step, m_p.max_step);
        q += m_step;
      } else {
        for (Eigen::Index k = 0; k < n; ++k) {
          const S vk = c_v * vp[k] + c_f * f[k];
          xp[k] += dt * vk - back * vp[k];
          vp[k] = vk;
        }
      }
      value = obj.evaluate();
      return step_outcome::moved;
    }

   private:
    fire2_parameters m_p;
    flat_vector_t<S> m_v, m_step;
    S m_dt, m_alpha;
    long m_n_pos = 0, m_n_neg = 0;
    long m_iteration = 0;  // steps taken: the initial delay counts them
  };

  template <Objective O>
  stepper<O> start(O& obj) const {
    return stepper<O>(m_p, obj);
  }

 private:
  fire2_parameters m_p;
};

static_assert(Minimizer<fire2>);

}  // namespace jampack
