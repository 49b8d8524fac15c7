// A minimizer never stops silently: each of FIRE, FIRE 2.0 and CG, in double and long double,
// reports iteration_limit after exactly max_iterations, non_finite on coinciding centres
// (r = 0 has no force direction), and stalled, never converged, when asked for a force below
// the round-off floor of its precision, with the residual it did reach (above the tolerance,
// but at the floor).

#include <doctest/doctest.h>

#include "support/packings.hpp"

#include <cmath>
#include <string>
#include "support/scalars.hpp"

using namespace jt;

namespace {

template <class F>
void for_each_minimizer(long max_iterations, F&& f) {
  fire_parameters pf;
  pf.max_iterations = max_iterations;
  f(fire(pf));
  fire2_parameters p2;
  p2.max_iterations = max_iterations;
  f(fire2(p2));
  cg_parameters pc;
  pc.max_iterations = max_iterations;
  f(conjugate_gradient(pc));
}

}  // namespace

TEST_CASE_TEMPLATE("a minimizer stopped by max_iterations reports iteration_limit after exactly that many iterations", S,
                   JT_SCALARS) {
  const auto start = random_bd_packing<S>(64, S(0.70), 2);
  for_each_minimizer(3, [&](auto minimizer) {
    const std::string name = minimizer.name();
    CAPTURE(name);
    auto p = start;
    energy_objective o(p.scene, p.x);
    const auto r = minimizer.minimize(o, max_force_below{force_tolerance<S>()});
    CHECK(r.status == minimize_status::iteration_limit);
    CHECK_FALSE(r.converged());
    CHECK(r.iterations == 3);
    CHECK(r.max_force > S(1e-3));  // a random start is far from balanced
    using std::isfinite;
    CHECK(isfinite(r.value));
    CHECK(r.value < p.scene.energy(start.x));  // it did descend
    CHECK(std::string(to_string(r.status)) == "iteration_limit");
  });
}

TEST_CASE_TEMPLATE("coinciding centres give non_finite, not a result that looks converged", S, JT_SCALARS) {
  auto start = random_bd_packing<S>(64, S(0.70), 2);
  start.x.col(9) = start.x.col(4);  // r = 0 exactly: the pair force direction d / r is 0 / 0
  for_each_minimizer(1000000, [&](auto minimizer) {
    const std::string name = minimizer.name();
    CAPTURE(name);
    auto p = start;
    energy_objective o(p.scene, p.x);
    const auto r = minimizer.minimize(o, max_force_below{force_tolerance<S>()});
    CHECK(r.status == minimize_status::non_finite);
    CHECK_FALSE(r.converged());
    using std::isfinite;
    CHECK_FALSE((isfinite(r.value) && isfinite(r.max_force)));
    CHECK(std::string(to_string(r.status)) == "non_finite");
  });
}

// not quad: reaching quad's floor by three minimizers takes minutes (docs/stability.md measures it)
TEST_CASE_TEMPLATE("a tolerance below the round-off floor ends stalled, with the floor's residual above the tolerance", S,
                   JT_SCALARS_NOT_QUAD) {
  // relaxed first to the reachable tolerance, then asked for 1e-20 (double) / 1e-23 (long
  // double): no state of this packing has forces that small
  auto relaxed = random_bd_packing<S>(64, S(0.70), 2);
  {
    conjugate_gradient cg;
    energy_objective o(relaxed.scene, relaxed.x);
    REQUIRE(cg.minimize(o, max_force_below{force_tolerance<S>()}).converged());
  }
  const S impossible = S(unreachable_tolerance<S>());
  for_each_minimizer(1000000, [&](auto minimizer) {
    const std::string name = minimizer.name();
    CAPTURE(name);
    auto p = relaxed;
    energy_objective o(p.scene, p.x);
    const auto r = minimizer.minimize(o, max_force_below{double(impossible)});
    CHECK(r.status == minimize_status::stalled);
    CHECK_FALSE(r.converged());
    CHECK(r.max_force > impossible);
    CHECK(r.max_force <= S(force_tolerance<S>()));  // still at the floor it started from
    CHECK(r.iterations < 1000000);                  // gave up on its own, well before the limit
    CHECK(relative(r.value, p.scene.energy(relaxed.x)) < S(1e-10));  // the same minimum
    CHECK(std::string(to_string(r.status)) == "stalled");
  });
}
