// traced_objective around a real objective (a 3D BD harmonic packing of 32 overlapping spheres):
// - state() is the inner state in place, forces(), particle_forces(), pressure_error(),
//   value_rounding() and evaluations() are the inner ones;
// - the callback runs once per evaluation, after it, with the value the inner objective returned,
//   which is the scene's energy of the positions at that moment (an independent copy of the
//   scene recomputes it), and the inner objective's evaluation count so far;
// - a minimizer given the traced objective takes the very steps it takes on the bare one (same
//   result, positions equal bit for bit), for FIRE, FIRE 2.0 and CG; around an enthalpy
//   objective the callback sees U + P V as evaluate() returned it.

#include <doctest/doctest.h>

#include "support/packings.hpp"

#include <cmath>
#include <cstring>
#include <vector>

using namespace jt;

namespace {

struct call {
  long evaluations;
  double value;
};

template <class F>
void for_each_minimizer(F&& f) {
  fire_parameters pf;
  pf.max_iterations = 200;
  f(fire(pf));
  fire2_parameters p2;
  p2.max_iterations = 200;
  f(fire2(p2));
  cg_parameters pc;
  pc.max_iterations = 200;
  f(conjugate_gradient(pc));
}

}  // namespace

TEST_CASE("traced_objective forwards state, forces and counts to the inner objective") {
  auto p = random_bd_packing<double>(32, 0.80, 4);
  std::vector<call> calls;
  auto t = traced(energy_objective(p.scene, p.x), [&](const auto& inner, double v) { calls.push_back({inner.evaluations(), v}); });
  CHECK(t.state().data() == p.x.data());
  CHECK(t.evaluations() == 0);
  const double u = t.evaluate();
  REQUIRE(calls.size() == 1);
  CHECK(calls[0].evaluations == 1);  // the callback runs after the evaluation
  CHECK(calls[0].value == u);
  CHECK(t.evaluations() == 1);
  CHECK(t.inner().evaluations() == 1);
  CHECK(t.forces().data() == t.inner().forces().data());
  CHECK(&t.particle_forces() == &t.inner().particle_forces());
  CHECK(t.value_rounding() == t.inner().value_rounding());
  CHECK(t.pressure_error() == 0);
  positions_t<3, double> f;
  auto oracle = p.scene;
  const double e = oracle.energy_and_forces(p.x, f);
  CHECK(jt::relative(u, e) < 1e-13);
  CHECK((t.particle_forces() - f).cwiseAbs().maxCoeff() < 1e-13);
}

TEST_CASE("traced_objective calls back once per evaluation with the value the inner objective returned") {
  for_each_minimizer([](auto minimizer) {
    const std::string name = minimizer.name();
    CAPTURE(name);
    auto p = random_bd_packing<double>(32, 0.80, 4);
    auto oracle = p.scene;  // an independent copy recomputes each energy
    std::vector<call> calls;
    std::vector<double> recomputed;
    auto t = traced(energy_objective(p.scene, p.x), [&](const auto& inner, double v) {
      calls.push_back({inner.evaluations(), v});
      recomputed.push_back(oracle.energy(p.x));
    });
    const auto r = minimizer.minimize(t, max_force_below{1e-12});
    REQUIRE(r.iterations > 10);
    CHECK(long(calls.size()) == t.evaluations());
    CHECK(t.evaluations() == t.inner().evaluations());
    bool counted = true, agrees = true;
    for (std::size_t k = 0; k < calls.size(); ++k) {
      counted = counted && calls[k].evaluations == long(k) + 1;
      agrees = agrees && std::fabs(calls[k].value - recomputed[k]) <= 1e-13 * (1 + std::fabs(recomputed[k]));
    }
    CHECK(counted);
    CHECK(agrees);
    CHECK(calls.back().value == t.inner().value());
  });
}

TEST_CASE("a minimizer on the traced objective takes the same steps as on the bare one, bit for bit") {
  for_each_minimizer([](auto minimizer) {
    const std::string name = minimizer.name();
    CAPTURE(name);
    auto bare = random_bd_packing<double>(32, 0.80, 6);
    auto traced_p = bare;
    energy_objective o(bare.scene, bare.x);
    const auto a = minimizer.minimize(o, max_force_below{1e-12});
    long seen = 0;
    auto t = traced(energy_objective(traced_p.scene, traced_p.x), [&](const auto&, double) { ++seen; });
    const auto b = minimizer.minimize(t, max_force_below{1e-12});
    CHECK(a.status == b.status);
    CHECK(a.iterations == b.iterations);
    CHECK(a.value == b.value);
    CHECK(o.evaluations() == t.evaluations());
    CHECK(seen == t.evaluations());
    CHECK(std::memcmp(bare.x.data(), traced_p.x.data(), sizeof(double) * std::size_t(bare.x.size())) == 0);
  });
}

TEST_CASE("traced_objective around an enthalpy objective sees U + P V as evaluate() returned it") {
  auto p = random_bd_packing<double>(32, 0.80, 4);
  const double target = 1e-2;
  std::vector<double> values;
  auto t = traced(enthalpy_objective(p.scene, p.x, target), [&](const auto&, double v) { values.push_back(v); });
  CHECK(t.state().size() == p.x.size() + 1);  // the volume coordinate: forwarded, not the positions
  const double h = t.evaluate();
  REQUIRE(values.size() == 1);
  CHECK(values[0] == h);
  auto oracle = p.scene;  // evaluate() left box and positions at the state
  CHECK(jt::relative(h, oracle.energy(p.x) + target * oracle.box().volume()) < 1e-13);
  CHECK(t.pressure_error() == t.inner().pressure_error());
}
