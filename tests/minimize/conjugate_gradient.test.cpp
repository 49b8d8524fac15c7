// Conjugate gradient is a descent method: across its accepted iterations the objective never
// rises by more than its own rounding (the line search refuses any trial that raises it by
// more than 16 value_rounding()). Pinned for the energy U (a random overlapping start, and a
// perturbed minimum where every change is near the rounding floor) and for the enthalpy
// H = U + P V (a packing expanding at low pressure and one compressed at high pressure), in
// double and long double. The accepted iterates are read through the convergence policy, which
// the minimizer consults once per iteration, on the accepted state.

#include <doctest/doctest.h>

#include "support/packings.hpp"

#include <algorithm>
#include <vector>
#include "support/scalars.hpp"

using namespace jt;

namespace {

template <class S>
struct entry {
  S value, rounding;
};

/// A policy that also records the objective's value and rounding each time it is asked.
template <class S, class Inner>
struct recording_policy {
  Inner inner;
  std::vector<entry<S>>* log;
  double balance_threshold() const noexcept { return inner.balance_threshold(); }
  template <Objective O>
  bool operator()(const O& o) const {
    log->push_back({o.value(), o.value_rounding()});
    return inner(o);
  }
};

/// Minimizes with CG and checks that the accepted values never rise beyond 16 roundings.
template <class S, class O, class Conv>
void check_cg_descends(O& objective, const Conv& conv, S& first, S& last) {
  std::vector<entry<S>> log;
  conjugate_gradient cg;
  const auto r = cg.minimize(objective, recording_policy<S, Conv>{conv, &log});
  CHECK(r.status == minimize_status::converged);
  REQUIRE(log.size() == static_cast<std::size_t>(r.iterations + 1));  // one look per iteration
  int rises = 0;
  S worst = 0;  // largest rise in units of the allowance
  for (std::size_t k = 1; k < log.size(); ++k) {
    const S allowance = 16 * std::max(log[k - 1].rounding, log[k].rounding);
    const S rise = log[k].value - log[k - 1].value;
    if (rise > allowance) ++rises;
    if (rise > 0) worst = std::max(worst, rise / allowance);
  }
  CAPTURE(worst);
  CHECK(rises == 0);
  first = log.front().value;
  last = log.back().value;
  CHECK(last == r.value);
}

}  // namespace

TEST_CASE_TEMPLATE("cg never raises the energy beyond its rounding across accepted iterations", S, JT_SCALARS) {
  const double tol = force_tolerance<S>();
  auto p = random_bd_packing<S>(64, S(0.70), 11);
  S first = 0, last = 0;
  {
    energy_objective o(p.scene, p.x);
    check_cg_descends(o, max_force_below{tol}, first, last);
    CHECK(last < first / 2);  // a real descent from the random start
  }
  // near the minimum: a 1e-6 perturbation costs ~1e-12 in energy, a few thousand roundings
  rng gen(5);
  for (Eigen::Index k = 0; k < p.x.size(); ++k) p.x.data()[k] += S(1e-6) * S(2 * gen.uniform() - 1);
  energy_objective o(p.scene, p.x);
  check_cg_descends(o, max_force_below{tol}, first, last);
  CHECK(last < first);
}

// not quad: three constant-pressure relaxations to quad's tolerance take 25 s (the energy case runs it)
TEST_CASE_TEMPLATE("cg never raises the enthalpy beyond its rounding across accepted iterations", S, JT_SCALARS_NOT_QUAD) {
  const double tol = force_tolerance<S>();
  auto relaxed = random_bd_packing<S>(64, S(0.70), 11);
  {
    conjugate_gradient cg;
    energy_objective o(relaxed.scene, relaxed.x);
    REQUIRE(cg.minimize(o, max_force_below{tol}).converged());
  }
  // P* = 1e-3 is below the packing's pressure (~1e-2): it expands; P* = 0.1 compresses it
  for (double target : {1e-3, 1e-1}) {
    CAPTURE(target);
    auto p = relaxed;
    const S v0 = p.scene.box().volume();
    enthalpy_objective o(p.scene, p.x, S(target));
    S first = 0, last = 0;
    // max_force_below alone would stop at once: the particle forces are already balanced, and
    // only pressure_within judges the volume
    check_cg_descends(o, all_of{max_force_below{tol}, pressure_within{1e-6}}, first, last);
    CHECK(last < first);
    CHECK((target < 1e-2 ? p.scene.box().volume() > v0 : p.scene.box().volume() < v0));
  }
}
