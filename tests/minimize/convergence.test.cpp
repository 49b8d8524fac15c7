// Convergence policies on objectives whose force arrays are set by hand, in double and long
// double: max_force_below judges the largest |component| (inclusive bound), rms_force_below the
// root mean square of all components, balanced_fraction_above the fraction of particles whose
// force *vector* has |f_i| <= threshold (strictly more than the fraction; defaults are the
// paper's 99.5% at 1e-14), pressure_within |P - P*| / P* (strict bound, 1e-4 by default);
// all_of is their conjunction and reports the first policy's threshold; measure_residual copies
// exactly these measures into a result.

#include <doctest/doctest.h>

#include "support/packings.hpp"

#include <cmath>
#include <limits>
#include "support/scalars.hpp"

using namespace jt;

namespace {

/// An objective that only holds what the policies read: fixed particle forces and a pressure
/// error.
template <class S, int Dim = 3>
struct fixed_objective {
  using scalar_type = S;
  positions_t<Dim, S> f;
  flat_vector_t<S> q;
  S p_err = 0;
  long n_eval = 0;

  explicit fixed_objective(index_type n) : f(positions_t<Dim, S>::Zero(Dim, n)), q(flat_vector_t<S>::Zero(Dim * n)) {}
  Eigen::Map<flat_vector_t<S>> state() { return Eigen::Map<flat_vector_t<S>>(q.data(), q.size()); }
  S evaluate() {
    ++n_eval;
    return 0;
  }
  Eigen::Map<const flat_vector_t<S>> forces() const { return Eigen::Map<const flat_vector_t<S>>(f.data(), f.size()); }
  const positions_t<Dim, S>& particle_forces() const noexcept { return f; }
  S pressure_error() const noexcept { return p_err; }
  S value_rounding() const noexcept { return 0; }
  long evaluations() const noexcept { return n_eval; }
};
static_assert(Objective<fixed_objective<double>>);
static_assert(ConvergencePolicy<max_force_below, fixed_objective<long double>>);
static_assert(ConvergencePolicy<all_of<max_force_below, pressure_within>, fixed_objective<double>>);

template <class S>
S up(S v) {
  return jt::nextafter(v, std::numeric_limits<S>::infinity());
}

}  // namespace

TEST_CASE_TEMPLATE("max_force_below bounds the largest force component, sign ignored, bound included", S, JT_SCALARS) {
  fixed_objective<S> o(10);
  const S tol = S(1e-14);
  o.f.setConstant(S(0.5e-14));
  CHECK(max_force_below{}(o));  // default tolerance 1e-14
  o.f(2, 7) = -tol;
  CHECK(max_force_below{1e-14}(o));
  o.f(2, 7) = -up(tol);
  CHECK_FALSE(max_force_below{1e-14}(o));
  CHECK(max_force_below{1e-13}(o));
  // one component is enough to fail, however small the rest
  o.f.setZero();
  o.f(0, 3) = S(2e-14);
  CHECK_FALSE(max_force_below{1e-14}(o));
  CHECK(max_force_below{}.balance_threshold() == 1e-14);
}

TEST_CASE_TEMPLATE("rms_force_below bounds sqrt(mean f_ik^2), so one large component among many can pass it", S, JT_SCALARS) {
  fixed_objective<S> o(1000);
  // every component +/- c: the rms is c
  for (Eigen::Index k = 0; k < o.f.size(); ++k) o.f.data()[k] = (k % 3 ? 1 : -1) * S(0.9e-14);
  CHECK(rms_force_below{1e-14}(o));
  for (Eigen::Index k = 0; k < o.f.size(); ++k) o.f.data()[k] = (k % 3 ? 1 : -1) * S(1.1e-14);
  CHECK_FALSE(rms_force_below{1e-14}(o));
  // 1e-13 in one of 3000 components: rms = 1e-13 / sqrt(3000) = 1.8e-15, max = 1e-13
  o.f.setZero();
  o.f(1, 500) = S(1e-13);
  CHECK(rms_force_below{1e-14}(o));
  CHECK_FALSE(rms_force_below{1e-15}(o));
  CHECK_FALSE(max_force_below{1e-14}(o));
}

TEST_CASE_TEMPLATE("balanced_fraction_above counts particles with |f_i| <= threshold and needs strictly more than the fraction",
                   S, JT_SCALARS) {
  const balanced_fraction_above paper;
  CHECK(paper.threshold == 1e-14);  // the paper's FIRE criterion
  CHECK(paper.fraction == 0.995);
  CHECK(paper.balance_threshold() == 1e-14);
  fixed_objective<S> o(1000);
  o.f.setConstant(S(0.5e-14));  // |f_i| = 0.87e-14: balanced
  for (index_type i = 0; i < 5; ++i) o.f.col(i).setConstant(S(1));
  CHECK_FALSE(paper(o));  // 995 / 1000 is not more than 0.995
  o.f.col(4).setConstant(S(0.5e-14));
  CHECK(paper(o));  // 996 / 1000
  // the particle's force vector counts, not its components: (0.8, 0.8, 0) 1e-14 has
  // |f| = 1.13e-14 although each component is below the threshold
  o.f.col(4) << S(0.8e-14), S(0.8e-14), 0;
  CHECK_FALSE(paper(o));
  CHECK_FALSE(max_force_below{1e-14}(o));  // the large particles fail this one too
  for (index_type i = 0; i < 4; ++i) o.f.col(i).setConstant(S(0.5e-14));
  CHECK(max_force_below{1e-14}(o));        // every component <= 1e-14 ...
  CHECK(paper(o));                         // ... and 999 of 1000 balanced
  // with |f_i| exactly at the threshold a particle is balanced
  o.f.setZero();
  o.f.row(0).setConstant(S(1e-14));
  CHECK(balanced_fraction_above{1e-14, 0.5}(o));
  o.f.row(0).setConstant(up(S(1e-14)));
  CHECK_FALSE(balanced_fraction_above{1e-14, 0.5}(o));
}

TEST_CASE_TEMPLATE("pressure_within bounds |P - P*| / P* strictly", S, JT_SCALARS) {
  fixed_objective<S> o(4);
  CHECK(pressure_within{}.tolerance == 1e-4);
  o.p_err = S(0.99e-4);
  CHECK(pressure_within{}(o));
  o.p_err = S(1e-4);
  CHECK_FALSE(pressure_within{}(o));
  CHECK(pressure_within{2e-4}(o));
  // the energy objective has no pressure target: its pressure error is 0, always within
  auto p = random_bd_packing<S>(64, S(0.7), 1);
  energy_objective e(p.scene, p.x);
  e.evaluate();
  CHECK(pressure_within{1e-300}(e));
}

TEST_CASE_TEMPLATE("all_of holds exactly when every policy holds and reports the first policy's threshold", S, JT_SCALARS) {
  fixed_objective<S> o(100);
  const auto both = all_of{max_force_below{1e-14}, pressure_within{1e-4}};
  CHECK(both.balance_threshold() == 1e-14);
  const auto three = all_of{balanced_fraction_above{2e-14, 0.9}, max_force_below{1e-12}, rms_force_below{1e-13}};
  CHECK(three.balance_threshold() == 2e-14);
  for (bool forces_ok : {false, true})
    for (bool pressure_ok : {false, true}) {
      CAPTURE(forces_ok);
      CAPTURE(pressure_ok);
      o.f.setConstant(forces_ok ? S(1e-15) : S(1e-13));
      o.p_err = pressure_ok ? S(1e-5) : S(1e-3);
      CHECK(bool(both(o)) == (forces_ok && pressure_ok));
      CHECK(bool(all_of{pressure_within{1e-4}}(o)) == pressure_ok);
    }
  // three policies: each one alone can veto
  o.p_err = 0;
  o.f.setConstant(S(1e-15));
  CHECK(three(o));
  o.f(0, 0) = S(1e-11);  // max fails; rms = 1e-11 / sqrt(300) = 5.8e-13 fails too; 99% balanced
  CHECK_FALSE(three(o));
  o.f(0, 0) = S(5e-13);  // max passes, rms = 2.9e-14 passes, 99/100 balanced > 0.9
  CHECK(three(o));
  for (index_type i = 0; i < 11; ++i) o.f(1, i) = S(3e-14);  // 89/100 balanced: only the fraction fails
  CHECK(max_force_below{1e-12}(o));
  CHECK(rms_force_below{1e-13}(o));
  CHECK_FALSE(three(o));
}

TEST_CASE_TEMPLATE("measure_residual copies the policies' measures into the result", S, JT_SCALARS) {
  fixed_objective<S> o(4);
  o.f << 3, 0, 0, 0,  //
      0, -4, 0, 0,    //
      0, 0, 0, 0;
  o.p_err = S(0.25);
  o.evaluate();
  o.evaluate();
  minimize_result<S> r;
  measure_residual(o, max_force_below{3.5}, r);
  CHECK(r.max_force == 4);
  CHECK(r.rms_force == doctest::Approx(jt::sqrt(25.0 / 12.0)).epsilon(1e-15));
  CHECK(r.balanced_fraction == 0.75);  // particle 1 has |f| = 4 > 3.5
  CHECK(r.pressure_error == S(0.25));
  CHECK(r.force_evaluations == 2);
  // a policy without a force threshold (pressure only) reports the fraction at 1e-14
  measure_residual(o, pressure_within{}, r);
  CHECK(r.balanced_fraction == 0.5);
}

TEST_CASE_TEMPLATE("the energy objective hands the policies the particle forces of two overlapping spheres", S, JT_SCALARS) {
  // unit spheres at r = 0.5 along x: |f| = eps / D (1 - r / D) = 1/2 on each, along x
  scene<harmonic<S>, monodisperse<S>, periodic_box<3, S>, all_pairs> sc(harmonic<S>{}, {}, periodic_box<3, S>::cube(1000));
  positions_t<3, S> x(3, 2);
  x.col(0) << 5, 5, 5;
  x.col(1) << S(5.5), 5, 5;
  energy_objective o(sc, x);
  o.evaluate();
  CHECK(o.particle_forces()(0, 0) == doctest::Approx(-0.5).epsilon(1e-15));
  CHECK(o.particle_forces()(0, 1) == doctest::Approx(0.5).epsilon(1e-15));
  CHECK(max_force_below{0.5}(o));
  CHECK_FALSE(max_force_below{0.4999}(o));
  CHECK(rms_force_below{0.5 / jt::sqrt(3.0) + 1e-12}(o));
  CHECK_FALSE(rms_force_below{0.5 / jt::sqrt(3.0) - 1e-12}(o));
  CHECK_FALSE(balanced_fraction_above{0.4999, 0.0}(o));
  CHECK(balanced_fraction_above{0.5 + 1e-12, 0.5}(o));
}
