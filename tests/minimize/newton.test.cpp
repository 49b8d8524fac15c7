// Newton-Raphson polish with the Hessian factorized in double (minimize/newton.hpp):
// - from a double minimum it reaches the floor of long double (1e-17) and quad (1e-28) in a few
//   evaluations, where FIRE in the same scalar needs hundreds to thousands, and lands on the
//   same minimum as FIRE (non-rattler positions within 1e-8, energies within 1e-12);
// - the residual falls by many decades per step (iterative refinement: each step is a double
//   solve of the shifted Hessian against forces computed in full precision);
// - it works through a traced objective, and never ends a polish with a raised energy;
// - where no Newton step helps (a random overlapping start, an indefinite Hessian) it ends
//   `stalled` at a state no higher than the start, and FIRE continues it to convergence;
// - a Hertzian packing (stiffness ~ overlap^(1/2)) is polished too.

#include <doctest/doctest.h>

#include <jampack/minimize/newton.hpp>

#include "support/packings.hpp"
#include "support/scalars.hpp"

#include <vector>

using namespace jt;

namespace {

/// A 3D BD packing at phi = 0.70 relaxed by FIRE in double to 1e-14, then carried to scalar S
/// (the same seed gives the same box and sizes in S; the positions are the double minimum's).
template <class S>
packing<S> double_minimum_in(index_type n, std::uint64_t seed) {
  auto d = random_bd_packing<double>(n, 0.70, seed);
  REQUIRE(relax(d.scene, d.x, fire(), max_force_below{1e-14}).relaxation.converged());
  auto p = random_bd_packing<S>(n, S(0.70), seed);
  p.x = d.x.template cast<S>();
  return p;
}

/// The max force after every evaluation of a minimization of the packing's energy.
template <class S, class M>
std::pair<minimize_result<S>, std::vector<S>> traced_run(packing<S>& p, const M& m, double ftol) {
  std::vector<S> trace;
  auto obj = traced(energy_objective(p.scene, p.x), [&](const auto& inner, S) {
    trace.push_back(detail::max_component(inner.particle_forces()));
  });
  const auto r = m.minimize(obj, max_force_below{ftol});
  return {r, trace};
}

}  // namespace

TEST_CASE_TEMPLATE("Newton polishes a double minimum to the scalar's floor in a few evaluations, where FIRE needs hundreds", S,
                   JT_SCALARS) {
  const double ftol = force_tolerance<S>();
  auto a = double_minimum_in<S>(128, 3);
  auto b = a;
  const auto [polished, trace] = traced_run<S>(a, newton(), ftol);
  REQUIRE(polished.status == minimize_status::converged);
  CHECK(polished.max_force <= S(ftol));
  CHECK(polished.force_evaluations <= 6);
  // every step that was kept cut the residual by at least 1e4 (the refinement works)
  for (std::size_t k = 1; k < trace.size(); ++k) CHECK(trace[k] <= S(1e-4) * trace[k - 1]);

  const auto [fired, fire_trace] = traced_run<S>(b, fire(), ftol);
  REQUIRE(fired.converged());
  if constexpr (!std::is_same_v<S, double>) CHECK(fired.force_evaluations >= 50 * polished.force_evaluations);
  // the same minimum: the non-rattlers agree far below any distance between minima (1e-3)
  const auto c = contact_numbers(a.scene, a.x);
  CHECK(double(max_displacement(a.scene.box(), a.x, b.x, c.is_rattler)) <= 1e-8);
  CHECK(double(relative(polished.value, fired.value)) <= 1e-12);
}

TEST_CASE("a Newton step is a solve against the full-precision forces: quad goes from 1e-14 below 1e-28 in two steps") {
#ifdef JAMPACK_HAS_QUAD
  using S = jampack::quad;
#else
  using S = long double;
#endif
  auto p = double_minimum_in<S>(256, 8);
  const auto [r, trace] = traced_run<S>(p, newton(), force_tolerance<S>());
  REQUIRE(r.converged());
  REQUIRE(trace.size() >= 2);
  CHECK(trace.front() > S(1e-16));  // a double minimum, seen in the higher scalar
  CHECK(trace.size() <= 3);         // the start and at most two steps
}

TEST_CASE("where Newton cannot help it stalls at no higher energy, and FIRE continues it to convergence") {
  auto p = random_bd_packing<double>(64, 0.80, 21);  // overlapping random start: H indefinite
  energy_objective start(p.scene, p.x);
  const double e0 = start.evaluate();
  auto q = p;
  const auto alone = relax(q.scene, q.x, newton(), max_force_below{1e-14});
  CHECK(alone.relaxation.status != minimize_status::non_finite);
  CHECK(alone.relaxation.value <= e0);
  if (alone.relaxation.status != minimize_status::converged) CHECK(alone.relaxation.status == minimize_status::stalled);
  const auto r = relax(p.scene, p.x, with_fallback(newton(), fire()), max_force_below{1e-14});
  CHECK(r.relaxation.converged());
  CHECK(r.relaxation.max_force <= 1e-14);
}

TEST_CASE_TEMPLATE("a Hertzian double minimum is polished by Newton to the scalar's floor", S, JT_SCALARS_NOT_QUAD) {
  using hertz = scene<hertzian<S>, bidisperse<S>, lees_edwards_box<3, S>, verlet_list<3, S>>;
  auto d = random_bd_packing<double>(128, 0.70, 5);
  auto hd = scene<hertzian<double>, bidisperse<double>, lees_edwards_box<3, double>, verlet_list<3, double>>(
      hertzian<double>{}, d.scene.dispersity(), d.scene.box(), verlet_list<3, double>(0.1));
  REQUIRE(relax(hd, d.x, fire(), max_force_below{1e-14}).relaxation.converged());
  auto p = random_bd_packing<S>(128, S(0.70), 5);
  hertz h(hertzian<S>{}, p.scene.dispersity(), p.scene.box(), verlet_list<3, S>(S(0.1)));
  positions_t<3, S> x = d.x.template cast<S>();
  const auto r = relax(h, x, newton(), max_force_below{force_tolerance<S>()});
  CHECK(r.relaxation.converged());
  CHECK(r.relaxation.force_evaluations <= 8);
}
