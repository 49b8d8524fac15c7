// The two objectives the minimizers work on, in double and long double, on an overlapping 3D BD
// packing in a sheared box (strain 0.3):
// - energy_objective: state() is the positions themselves (no copy), evaluate() is the scene's
//   energy, forces() are the particle forces and equal -dU/dq by central differences;
// - enthalpy_objective: q = (s, eta) with V = V0 exp(eta / c), c = sqrt(V0); evaluate() returns
//   U + P* V and leaves the box (shape and strain kept) and the positions x = lambda s at the
//   evaluated state; the generalized forces equal -dH/dq by central differences, volume
//   component included; volume_derivative() = V (P* - P) equals dH/dlnV by central differences;
//   a target pressure <= 0 or non-finite is rejected with invalid_input naming the value.

#include <doctest/doctest.h>

#include "support/cases.hpp"
#include "support/packings.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include "support/scalars.hpp"

using namespace jt;

namespace {

/// Central difference of objective.evaluate() along state coordinate k.
template <class O, class S>
S state_derivative(O& o, Eigen::Index k, S h) {
  auto q = o.state();
  const S q0 = q[k];
  q[k] = q0 + h;
  const S up = o.evaluate();
  q[k] = q0 - h;
  const S down = o.evaluate();
  q[k] = q0;
  return (up - down) / (2 * h);
}

template <class S>
packing<S> sheared_packing() {
  auto p = random_bd_packing<S>(64, S(0.75), 21);
  affine_shear(p.scene.box(), p.x, S(0.3));
  return p;
}

/// A few state coordinates spread over the particles.
inline std::vector<Eigen::Index> sample_coordinates(Eigen::Index n) {
  std::vector<Eigen::Index> out;
  for (Eigen::Index k = 0; k < n; k += 7) out.push_back(k);
  return out;
}

}  // namespace

TEST_CASE_TEMPLATE("energy_objective: the state is the positions in place, the value the energy, the forces -dU/dq", S,
                   JT_SCALARS) {
  using std::abs;
  auto p = sheared_packing<S>();
  energy_objective o(p.scene, p.x);
  REQUIRE(o.state().size() == p.x.size());
  CHECK(o.state().data() == p.x.data());  // a view, not a copy
  o.state()[4] += S(0.01);
  CHECK(p.x(1, 1) == o.state()[4]);
  const S u = o.evaluate();
  CHECK(u == o.value());
  CHECK(relative(u, p.scene.energy(p.x)) <= 16 * std::numeric_limits<S>::epsilon());
  CHECK(o.evaluations() == 1);
  positions_t<3, S> f;
  p.scene.energy_and_forces(p.x, f);
  CHECK((o.particle_forces() - f).cwiseAbs().maxCoeff() <= 64 * std::numeric_limits<S>::epsilon());
  for (Eigen::Index k = 0; k < o.forces().size(); ++k) REQUIRE(o.forces()[k] == o.particle_forces().data()[k]);
  const S fmax = f.cwiseAbs().maxCoeff();
  REQUIRE(fmax > S(1e-2));
  const S h = fd_step<S>();
  S worst = 0;
  const flat_vector_t<S> g = o.forces();
  for (Eigen::Index k : sample_coordinates(o.state().size())) worst = std::max(worst, abs(-state_derivative(o, k, h) - g[k]));
  CHECK(worst <= 50 * h * h * (1 + fmax));
  CHECK(o.pressure_error() == 0);
  o.evaluate();
  CHECK(o.value_rounding() >= std::numeric_limits<S>::epsilon() * o.value());
  CHECK(o.value_rounding() < S(1e-6) * o.value());
}

TEST_CASE_TEMPLATE("enthalpy_objective: H = U + P* V, and evaluate leaves the box and positions at the state", S, JT_SCALARS) {
  using std::abs;
  using std::exp;
  using std::sqrt;
  auto p = sheared_packing<S>();
  const auto box0 = p.scene.box();
  const positions_t<3, S> x0 = p.x;
  const S v0 = box0.volume(), target = S(0.02);
  enthalpy_objective o(p.scene, p.x, target);
  REQUIRE(o.state().size() == p.x.size() + 1);
  for (Eigen::Index k = 0; k < p.x.size(); ++k) REQUIRE(o.state()[k] == x0.data()[k]);
  CHECK(o.state()[p.x.size()] == 0);
  CHECK(o.target_pressure() == target);
  // at the construction state: the physical energy, forces and pressure of the scene
  const S h0 = o.evaluate();
  const auto m = measure(p.scene, p.x);
  CHECK(relative(h0, m.energy + target * v0) <= 16 * std::numeric_limits<S>::epsilon());
  CHECK(relative(o.energy(), m.energy) <= 16 * std::numeric_limits<S>::epsilon());
  CHECK(relative(o.pressure(), m.pressure) <= 1e3 * std::numeric_limits<S>::epsilon());
  CHECK(relative(o.pressure_error(), abs(m.pressure - target) / target) <= 1e3 * std::numeric_limits<S>::epsilon());
  const Eigen::Index n = p.x.size();
  CHECK(relative(o.forces()[n], v0 / sqrt(v0) * (o.pressure() - target)) <= 16 * std::numeric_limits<S>::epsilon());
  // a changed volume coordinate: V = V0 exp(eta / c), the box keeps its shape and strain, x = lambda s
  const S eta = S(0.05) * sqrt(v0);
  o.state()[n] = eta;
  o.state()[5] += S(0.01);
  o.evaluate();
  const S lambda = exp(S(0.05) / 3);
  CHECK(relative(p.scene.box().volume(), v0 * exp(S(0.05))) <= 16 * std::numeric_limits<S>::epsilon());
  CHECK(p.scene.box().strain() == box0.strain());
  for (int k = 0; k < 3; ++k) CHECK(relative(p.scene.box().lengths()[k], lambda * box0.lengths()[k]) <= 8 * std::numeric_limits<S>::epsilon());
  CHECK(relative(p.x(2, 1), lambda * (x0(2, 1) + S(0.01))) <= 8 * std::numeric_limits<S>::epsilon());
  CHECK(relative(p.x(0, 20), lambda * x0(0, 20)) <= 8 * std::numeric_limits<S>::epsilon());
  CHECK(relative(o.value(), p.scene.energy(p.x) + target * p.scene.box().volume()) <= 16 * std::numeric_limits<S>::epsilon());
  // a bad volume coordinate gives a non-finite value, not an exception
  o.state()[n] = std::numeric_limits<S>::infinity();
  using std::isfinite;
  CHECK_FALSE(isfinite(o.evaluate()));
}

TEST_CASE_TEMPLATE("enthalpy_objective: generalized forces are -dH/dq, and volume_derivative is dH/dlnV = V (P* - P)", S,
                   JT_SCALARS) {
  using std::abs;
  using std::sqrt;
  auto p = sheared_packing<S>();
  const S v0 = p.scene.box().volume();
  for (S target : {S(1e-3), S(0.2)}) {
    CAPTURE(target);
    auto q = p;
    enthalpy_objective o(q.scene, q.x, target);
    const Eigen::Index n = q.x.size();
    o.state()[n] = S(0.02) * sqrt(v0);  // away from the construction state
    o.evaluate();
    const flat_vector_t<S> g = o.forces();
    const S gmax = g.cwiseAbs().maxCoeff();
    const S h = fd_step<S>();
    S worst = 0;
    for (Eigen::Index k : sample_coordinates(n)) worst = std::max(worst, abs(-state_derivative(o, k, h) - g[k]));
    CHECK(worst <= 50 * h * h * (1 + gmax) * (1 + abs(o.value())));
    // the volume coordinate: H changes by V (P* - P) per unit ln V, a large term at these pressures
    o.evaluate();
    const S c = sqrt(v0);
    const S dh_deta = state_derivative(o, n, h * c);
    o.evaluate();
    CHECK(relative(-dh_deta, g[n]) < S(1e-6));
    const S v = q.scene.box().volume();
    CHECK(relative(o.volume_derivative(), v * (target - o.pressure())) <= 16 * std::numeric_limits<S>::epsilon());
    CHECK(relative(c * dh_deta, o.volume_derivative()) < S(1e-6));
    CHECK(abs(o.volume_derivative()) > S(1e-3) * target * v);  // not at a minimum: the test has something to compare
  }
}

TEST_CASE_TEMPLATE("a target pressure that is not finite and positive is rejected with invalid_input naming it", S, JT_SCALARS) {
  auto p = sheared_packing<S>();
  auto message = [&](S target) {
    try {
      enthalpy_objective o(p.scene, p.x, target);
    } catch (const invalid_input& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK(message(S(-1e-3)).find("target pressure is -0.001") != std::string::npos);
  CHECK(message(S(0)).find("target pressure is 0") != std::string::npos);
  CHECK(message(std::numeric_limits<S>::quiet_NaN()).find("nan") != std::string::npos);
  CHECK(message(std::numeric_limits<S>::infinity()).find("inf") != std::string::npos);
  CHECK(message(S(1e-3)) == "accepted");
  // through the ensemble, as the protocols build it
  CHECK_THROWS_WITH_AS(constant_pressure<double>{-2.5}.objective(p.scene, p.x), doctest::Contains("-2.5"), invalid_input);
  CHECK_THROWS_AS(constant_pressure<double>{0.0}.objective(p.scene, p.x), invalid_input);
}
