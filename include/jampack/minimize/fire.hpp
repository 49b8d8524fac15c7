#pragma once
/// \file
/// FIRE, the fast inertial relaxation engine (Bitzek, Koskinen, Gaehler, Moseler, Gumbsch,
/// PRL 97, 170201, 2006).

#include <algorithm>
#include <cmath>

#include "contact_time_scale.hpp"
#include "driver.hpp"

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
  /// Scale dt and dt_max by the contacts' time unit (detail::contact_time_scale: 1 for
  /// harmonic; up to 1000 for soft Hertzian or power-law contacts near jamming), measured at
  /// the start, at every restart and every `rescale_every` iterations.
  bool contact_time_scale = true;
  int rescale_every = 256;
};

/// FIRE with velocity-Verlet MD steps (unit masses): after each MD step, with P = F . v,
/// v <- (1 - alpha) v + alpha |v| F/|F|; if P > 0 for more than n_min steps, dt grows by f_inc
/// (up to dt_max) and alpha shrinks by f_alpha; if P <= 0, v = 0, dt *= f_dec, alpha = alpha_start.
class fire : public stepping_minimizer<fire> {
 public:
  static constexpr const char* name() noexcept { return "fire"; }
  static constexpr watched_forces watches = watched_forces::generalized;
  fire() = default;
  explicit fire(fire_parameters p) : m_p(p) {}
  const fire_parameters& parameters() const noexcept { return m_p; }
  driver_limits limits() const noexcept { return {m_p.max_iterations, m_p.stall_window}; }

  /// One run's state: velocities, the last forces, the time step and the mixing.
  template <Objective O>
  class stepper {
   public:
    using S = typename O::scalar_type;
    stepper(const fire_parameters& p, O& obj)
        : m_p(p), m_v(flat_vector_t<S>::Zero(obj.state().size())), m_f_old(m_v.size()), m_step(m_v.size()),
          m_scale(p.contact_time_scale ? detail::contact_time_scale(obj) : S(1)), m_dt(S(p.dt) * m_scale),
          m_alpha(S(p.alpha_start)) {}

    /// Mixing and the velocity-Verlet move x += dt v + dt^2/2 F in one pass, the evaluation,
    /// the second half kick v += dt/2 (F_old + F), then FIRE's adaptation of dt and alpha.
    step_outcome step(O& obj, S& value) {
      using std::sqrt;
      auto q = obj.state();
      const Eigen::Index n = q.size();
      {
        // locals, not members: stores through the state pointers could alias the members, and
        // the compiler would reload them every element instead of vectorizing the pass
        const S dt = m_dt, keep_v = m_keep_v, add_f = m_add_f, half_dt2 = dt * dt / 2;
        const S* f = obj.forces().data();
        S* vp = m_v.data();
        S* fo = m_f_old.data();
        S* xp = q.data();
        if (m_p.max_step > 0) {
          S* st = m_step.data();
          for (Eigen::Index k = 0; k < n; ++k) {
            vp[k] = keep_v * vp[k] + add_f * f[k];
            st[k] = dt * vp[k] + half_dt2 * f[k];
            fo[k] = f[k];
          }
          detail::cap_step(m_step, m_p.max_step);
          q += m_step;
        } else {
          for (Eigen::Index k = 0; k < n; ++k) {
            const S vk = keep_v * vp[k] + add_f * f[k];
            vp[k] = vk;
            fo[k] = f[k];
            xp[k] += dt * vk + half_dt2 * f[k];
          }
        }
      }
      value = obj.evaluate();
      // P = F.v, |F|^2, |v|^2 by Eigen's vectorized reductions (a fused scalar loop serializes
      // on its accumulators)
      m_v += (m_dt / 2) * (m_f_old + obj.forces());
      const auto fn = obj.forces();
      const S p = fn.dot(m_v), ff = fn.squaredNorm(), vv = m_v.squaredNorm();
      if (p > 0) {
        m_keep_v = 1 - m_alpha;
        m_add_f = ff > 0 ? m_alpha * sqrt(vv / ff) : S(0);
        if (m_n_pos > m_p.n_min) {
          m_dt = std::min(m_dt * S(m_p.f_inc), S(m_p.dt_max) * m_scale);
          m_alpha *= S(m_p.f_alpha);
        }
        ++m_n_pos;
      } else {
        m_keep_v = 0;
        m_add_f = 0;
        m_dt *= S(m_p.f_dec);
        m_alpha = S(m_p.alpha_start);
        m_n_pos = 0;
      }
      if constexpr (detail::ObjectiveWithScene<O>) rescale(obj, p <= 0);
      return step_outcome::moved;
    }

   private:
    /// The contacts' time unit again at a restart and every rescale_every iterations: contacts
    /// that stiffen as the minimization compresses them shorten the step before it goes unstable.
    void rescale(O& obj, bool restarted) {
      if (!m_p.contact_time_scale) return;
      if (!restarted && ++m_since_rescale < m_p.rescale_every) return;
      m_since_rescale = 0;
      m_scale = detail::contact_time_scale(obj);
      m_dt = std::min(m_dt, S(m_p.dt_max) * m_scale);
    }

    fire_parameters m_p;
    flat_vector_t<S> m_v, m_f_old, m_step;
    S m_scale;
    int m_since_rescale = 0;
    S m_dt, m_alpha;
    S m_keep_v = 1, m_add_f = 0;  // mixing v <- keep_v v + add_f F, applied with the next move
    int m_n_pos = 0;
  };

  template <Objective O>
  stepper<O> start(O& obj) const {
    return stepper<O>(m_p, obj);
  }

 private:
  fire_parameters m_p;
};

static_assert(Minimizer<fire>);

}  // namespace jampack
