#pragma once
/// \file
/// Newton-Raphson polish of a state near a minimum of the energy, in any scalar, with the
/// Hessian factorized in double: mixed-precision iterative refinement. Each step solves
///   (H + mu I) dx = f
/// with H the sparse Hessian (observables/hessian.hpp) assembled in the objective's scalar,
/// rounded to double and factorized once (Eigen's SimplicialLDLT, AMD ordering), and f the
/// forces in the objective's scalar; the step is added in that scalar. The residual of each step
/// is computed in full precision, so the iteration converges to the high-precision minimum
/// although the solve is in double: a step cuts the residual by about max(mu / lambda_min,
/// cond(H) eps_double) in the modes that matter, 1e-7 and more on a jammed packing, so a double
/// minimum (max |f| ~ 1e-14) reaches a quad floor (1e-28) in two or three evaluations where FIRE
/// in quad takes thousands.
///
/// The shift mu = relative_shift x mean |H_ii| (raised x100, at most twice, while the
/// factorization has a non-positive pivot; beyond that the state is not near a minimum and
/// Newton ends `stalled`) keeps the zero modes (translations, rattlers' free directions)
/// solvable: the force has no component along them, so they are not moved. The factorization is kept
/// while steps cut the residual by at least `keep_below`; a weaker step refactorizes at the new
/// point (contacts opened or closed). A step that does not lower the residual is undone; with a
/// fresh factorization it ends `stalled`, as does a freshly factorized step that does not halve
/// the residual (the state is not in Newton's basin: continue with FIRE). Steps are capped at
/// `max_step` per component.
///
/// Newton needs the positions and the scene behind the objective (energy_objective, or traced
/// around it): it polishes at fixed volume. It converges only near a minimum: from a random
/// start, relax with FIRE first, or continue a stalled Newton with FIRE (minimize/fallback.hpp).
/// It is no AQS minimizer as it stands: after an affine step of 1e-4 on the N = 2000 packing of
/// docs/stability.md the Hessian is not positive definite at any small shift, and one
/// factorization (0.7 s) costs nine FIRE-relaxed AQS steps (80 ms each).
///
/// \code
///   relax(scene, x, jampack::fire{}, jampack::max_force_below{1e-14});        // double, SIMD
///   auto xq = x.cast<jampack::quad>();  // ... a quad scene on the same box
///   relax(scene_q, xq, jampack::newton{}, jampack::max_force_below{1e-28});  // 2-3 quad evaluations
/// \endcode

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>

#include "../observables/hessian.hpp"
#include "driver.hpp"

namespace jampack {

/// An objective whose degrees of freedom are exactly the particle positions of its scene (no
/// box variable): energy_objective, and wrappers that forward to it.
template <class O>
concept PositionObjective = Objective<O> && O::dof_are_positions && requires(O& o) {
  o.scene();
  o.positions();
};

/// Parameters of the Newton polish; see the file comment.
struct newton_parameters {
  long max_iterations = 100;     ///< Newton steps
  double relative_shift = 1e-12;  ///< mu / mean |H_ii|
  int max_shift_raises = 2;       ///< x100 each, while the shifted Hessian is not positive definite
  double keep_below = 1e-3;       ///< keep the factorization while a step cuts max |f| below this factor
  double stall_above = 0.5;       ///< `stalled` after a freshly factorized step that leaves more than this factor
  double max_step = 0.1;          ///< largest displacement component of one step (diameters; 0: no cap)
};

/// Newton-Raphson with a double-precision factorization of the shifted Hessian (file comment).
class newton : public stepping_minimizer<newton> {
 public:
  static constexpr const char* name() noexcept { return "newton"; }
  static constexpr watched_forces watches = watched_forces::generalized;

  newton() = default;
  explicit newton(newton_parameters p) : m_p(p) {}
  const newton_parameters& parameters() const noexcept { return m_p; }
  driver_limits limits() const noexcept { return {m_p.max_iterations, m_p.max_iterations + 1}; }

  /// One run's state: the factorization, where it was made, and the last residual.
  template <Objective O>
  class stepper {
   public:
    using S = typename O::scalar_type;
    stepper(const newton_parameters& p, O& obj) : m_p(p), m_residual(detail::max_component(obj.forces())) {
      static_assert(PositionObjective<O>,
                    "newton polishes at fixed volume: its objective must be an energy_objective (or wrap one)");
    }

    /// Factorizes if needed, steps, evaluates; undoes a step that does not lower the residual.
    step_outcome step(O& obj, S& value) {
      if (!m_current && !factorize(obj)) return step_outcome::stalled;
      auto q = obj.state();
      const flat_vector_t<S> before = q;
      const S value_before = value, residual_before = m_residual;
      Eigen::VectorXd dx = m_ldlt.solve(obj.forces().template cast<double>().eval());
      if (!dx.allFinite()) return step_outcome::stalled;
      detail::cap_step(dx, m_p.max_step);
      q += dx.cast<S>();
      value = obj.evaluate();
      m_residual = detail::max_component(obj.forces());
      using std::isfinite;
      const bool lower = isfinite(value) && m_residual < residual_before && value <= value_before + obj.value_rounding();
      if (lower) {
        const bool fresh = m_fresh;
        m_fresh = false;
        m_current = m_residual < S(m_p.keep_below) * residual_before;  // else refactorize at the new point
        // a step with a fresh factorization that does not halve the residual: not Newton's basin
        return fresh && m_residual > S(m_p.stall_above) * residual_before ? step_outcome::stalled : step_outcome::moved;
      }
      q = before;  // undo, and retry once from here with a factorization made here
      value = obj.evaluate();
      m_residual = detail::max_component(obj.forces());
      if (m_fresh) return step_outcome::stalled;
      m_current = false;
      return factorize(obj) ? step_outcome::moved : step_outcome::stalled;
    }

   private:
    /// (H + mu I) at the objective's state, in double; false when no shift makes it positive.
    bool factorize(O& obj) {
      const energy_hessian<S> full = hessian(obj.scene(), obj.positions());
      Eigen::SparseMatrix<double> h = full.h.template cast<double>();
      const double scale = h.rows() > 0 ? h.diagonal().cwiseAbs().mean() : 0.0;
      if (!(scale > 0)) return false;  // no contacts: nothing to solve
      Eigen::SparseMatrix<double> id(h.rows(), h.cols());
      id.setIdentity();
      double mu = m_p.relative_shift * scale;
      m_ldlt.analyzePattern(h + id);  // the pattern of every shift, rattlers' diagonals included
      for (int k = 0; k <= m_p.max_shift_raises; ++k, mu *= 100) {
        m_ldlt.factorize(h + mu * id);
        if (m_ldlt.info() == Eigen::Success && (m_ldlt.vectorD().array() > 0).all()) {
          m_current = m_fresh = true;
          return true;
        }
      }
      return false;
    }

    newton_parameters m_p;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> m_ldlt;
    S m_residual;
    bool m_current = false;  ///< the factorization may serve the next step
    bool m_fresh = false;    ///< the factorization was made at the current state
  };

  template <Objective O>
  stepper<O> start(O& obj) const {
    return stepper<O>(m_p, obj);
  }

 private:
  newton_parameters m_p;
};

}  // namespace jampack
