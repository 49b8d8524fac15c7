// Pair potentials V(r; D) = (epsilon/alpha) (1 - r/D)^alpha for r < D, else 0: zero at and
// beyond contact (and the scene never sees a pair there), force_over_r = -(1/r) dV/dr and
// stiffness = d2V/dr2 against finite differences of energy(), E ~ delta^alpha, and power_law at
// alpha = 2 and 5/2 against harmonic and hertzian, half_integer_power_law (alpha fixed at compile
// time) against power_law, and the batched form evaluate_rinv against evaluate. Every check in
// double and long double.

#include <doctest/doctest.h>

#include <jampack/boundary.hpp>
#include <jampack/dispersity.hpp>
#include <jampack/neighbor.hpp>
#include <jampack/potential.hpp>
#include <jampack/scene.hpp>

#include <cmath>
#include <limits>
#include <vector>
#include "support/scalars.hpp"

using namespace jampack;

namespace {

/// A potential model with the energy scale and exponent it was built with.
template <class S>
struct harmonic_case {
  using scalar = S;
  static harmonic<S> make() { return harmonic<S>{S(1)}; }
  static S alpha() { return S(2); }
};
template <class S>
struct harmonic_eps3_case {  // epsilon != 1: every relation below must carry it through
  using scalar = S;
  static harmonic<S> make() { return harmonic<S>{S(3)}; }
  static S alpha() { return S(2); }
};
template <class S>
struct hertzian_case {
  using scalar = S;
  static hertzian<S> make() { return hertzian<S>{S(2)}; }
  static S alpha() { return S(5) / S(2); }
};
template <class S>
struct power_law_17_case {
  using scalar = S;
  static power_law<S> make() { return power_law<S>{S(1) / S(2), S(17) / S(10)}; }
  static S alpha() { return S(17) / S(10); }
};
template <class S>
struct power_law_3_case {
  using scalar = S;
  static power_law<S> make() { return power_law<S>{S(1), S(3)}; }
  static S alpha() { return S(3); }
};

template <class S>
struct half_integer_7_case {  // alpha = 7/2 fixed at compile time
  using scalar = S;
  static half_integer_power_law<S, 7> make() { return {S(2)}; }
  static S alpha() { return S(7) / S(2); }
};
template <class S>
struct half_integer_6_case {  // alpha = 3: products only
  using scalar = S;
  static half_integer_power_law<S, 6> make() { return {S(1)}; }
  static S alpha() { return S(3); }
};

#define JT_POTENTIALS(S)                                                                                       \
  harmonic_case<S>, harmonic_eps3_case<S>, hertzian_case<S>, power_law_17_case<S>, power_law_3_case<S>, \
      half_integer_7_case<S>, half_integer_6_case<S>
#define JT_ALL_POTENTIALS JT_POTENTIALS(double) JT_IF_LONG_DOUBLE(JT_POTENTIALS(long double))

template <class S>
S eps() {
  return std::numeric_limits<S>::epsilon();
}

template <class S>
S rel_err(S a, S b) {
  using std::abs;
  using std::max;
  const S scale = max(abs(a), abs(b));
  return scale == 0 ? S(0) : abs(a - b) / scale;
}

// contact distances of the paper's size sets: BD small, mixed, large; PD extremes
template <class S>
std::vector<S> contact_distances() {
  return {S(1), S(6) / S(5), S(7) / S(5), S(29) / S(40), S(29) / S(18)};
}

// overlaps delta = 1 - r/D from deep to grazing
template <class S>
std::vector<S> overlaps() {
  return {S(0.4), S(0.2), S(0.1), S(0.03), S(0.01), S(1e-3), S(1e-5)};
}

}  // namespace

// evaluate() forms delta = 1 - r (1/D): at r = D that is zero unless the product is fused
// (-march=native contracts it to an FMA, which keeps the rounding of 1/D, |delta| <= eps). The
// bound is the pair's own value at an overlap of 2 eps, and exact zero where nothing is fused.
TEST_CASE_TEMPLATE("pair energy and force vanish at contact, r = D, to the rounding of 1/D", P, JT_ALL_POTENTIALS) {
  using S = typename P::scalar;
  using std::abs;
  const auto pot = P::make();
  for (S d : contact_distances<S>()) {
    CAPTURE(d);
    CHECK(pot.cutoff(d) == d);
    CHECK(pot.energy(d, d) == S(0));
    const auto pe = pot.evaluate(d, d);
    const auto bound = pot.evaluate(d * (1 - 2 * eps<S>()), d);
    CHECK(abs(pe.energy) <= bound.energy);
    CHECK(abs(pe.force_over_r) <= bound.force_over_r);
#ifndef __FMA__
    CHECK(pe.energy == S(0));
    CHECK(pe.force_over_r == S(0));
#endif
  }
}

// The class comments promise V = 0 for r >= D; energy() is a public function (the concept's
// "only called inside the range" covers evaluate() and stiffness() only).
TEST_CASE_TEMPLATE("pair energy() is zero beyond contact, r > D", P, JT_ALL_POTENTIALS) {
  using S = typename P::scalar;
  const auto pot = P::make();
  for (S d : contact_distances<S>())
    for (S stretch : {S(1) + 64 * eps<S>(), S(1.0001), S(1.5), S(3)}) {
      CAPTURE(d);
      CAPTURE(stretch);
      CHECK(pot.energy(stretch * d, d) == S(0));
    }
}

namespace {

// Two particles on the x axis of a large periodic box, separated by exactly r.
template <int Dim, class S>
positions_t<Dim, S> two_particles(S r) {
  positions_t<Dim, S> x = positions_t<Dim, S>::Zero(Dim, 2);
  x(0, 1) = r;  // x_0 = 0: the separation is r exactly
  for (int k = 1; k < Dim; ++k) x(k, 0) = x(k, 1) = S(2);
  return x;
}

template <int Dim, class P>
void check_scene_skips_beyond_contact() {
  using S = typename P::scalar;
  // types 0 and 1: the pair diameter is the BD table's mixed entry (1 + 1.4)/2
  bidisperse<S> sizes(std::vector<std::uint8_t>{0, 1}, S(1), S(7) / S(5));
  const S dij = sizes.pair_diameter(0, 1);
  REQUIRE(dij == (S(1) + S(7) / S(5)) / 2);
  scene s(P::make(), sizes, periodic_box<Dim, S>::cube(S(1000)), all_pairs{});
  positions_t<Dim, S> f;
  using std::nextafter;
  // exactly at contact, one ulp beyond, and well beyond
  for (S r : {dij, nextafter(dij, S(2)), dij * S(1.5)}) {
    CAPTURE(r);
    const auto x = two_particles<Dim, S>(r);
    REQUIRE(x(0, 1) - x(0, 0) == r);
    int visited = 0;
    s.for_each_interacting_pair(x, [&](auto...) { ++visited; });
    CHECK(visited == 0);
    const auto e = s.evaluate(x, f);
    CHECK(e.energy == S(0));
    CHECK(e.contacts == 0);
    CHECK(f.cwiseAbs().maxCoeff() == S(0));
    CHECK(e.virial.cwiseAbs().maxCoeff() == S(0));
  }
  // just inside: one contact, positive energy, repulsion (force on particle 0 points away from 1)
  const auto x = two_particles<Dim, S>(dij * (1 - S(1e-3)));
  const auto e = s.evaluate(x, f);
  CHECK(e.contacts == 1);
  CHECK(e.energy > S(0));
  CHECK(e.energy == doctest::Approx(double(P::make().energy(x(0, 1) - x(0, 0), dij))).epsilon(1e-10));
  CHECK(f(0, 0) < S(0));
  CHECK(f(0, 1) == -f(0, 0));
}

}  // namespace

TEST_CASE_TEMPLATE("the scene skips pairs at and beyond contact, r >= D_ij", P, JT_ALL_POTENTIALS) {
  check_scene_skips_beyond_contact<2, P>();
  check_scene_skips_beyond_contact<3, P>();
}

TEST_CASE_TEMPLATE("force_over_r is -(1/r) dV/dr: central differences of energy()", P, JT_ALL_POTENTIALS) {
  using S = typename P::scalar;
  using std::cbrt;
  const auto pot = P::make();
  // delta = 1 - r/D carries an absolute rounding error ~eps, so V(r) is known to a relative
  // eps/delta. The step h = (eps)^(1/3) (delta D)^(2/3) balances the relative truncation
  // (h / delta D)^2 against the rounding eps D / h: both ~ (eps/delta)^(2/3). The stencil stays
  // inside the overlap (h << delta D).
  for (S d : contact_distances<S>())
    for (S delta : overlaps<S>()) {
      const S r = d * (1 - delta);
      const S h = cbrt(eps<S>() * delta * delta) * d;
      const S dvdr = (pot.energy(r + h, d) - pot.energy(r - h, d)) / (2 * h);
      const auto pe = pot.evaluate(r, d);
      const S noise = cbrt(eps<S>() / delta);
      CAPTURE(d);
      CAPTURE(delta);
      CHECK(pe.force_over_r > S(0));  // repulsive inside contact
      CHECK(rel_err(pe.force_over_r, -dvdr / r) <= 50 * noise * noise);
      // evaluate() and energy() agree to the rounding of delta
      CHECK(rel_err(pe.energy, pot.energy(r, d)) <= 4 * P::alpha() * eps<S>() / delta);
    }
}

TEST_CASE_TEMPLATE("stiffness is d2V/dr2: second central differences of energy()", P, JT_ALL_POTENTIALS) {
  using S = typename P::scalar;
  using std::sqrt;
  const auto pot = P::make();
  // second difference: h = eps^(1/4) (delta D)^(3/4) balances truncation (h / delta D)^2
  // against rounding eps delta D^2 / h^2; both ~ sqrt(eps / delta)
  for (S d : contact_distances<S>())
    for (S delta : overlaps<S>()) {
      const S r = d * (1 - delta);
      const S h = sqrt(sqrt(eps<S>() * delta * delta * delta)) * d;
      const S d2 = (pot.energy(r + h, d) - 2 * pot.energy(r, d) + pot.energy(r - h, d)) / (h * h);
      CAPTURE(d);
      CAPTURE(delta);
      CHECK(rel_err(pot.stiffness(r, d), d2) <= 50 * sqrt(eps<S>() / delta));
    }
}

TEST_CASE_TEMPLATE("E ~ delta^alpha: energies at two overlaps are in the ratio (delta1/delta2)^alpha", P,
                   JT_ALL_POTENTIALS) {
  using S = typename P::scalar;
  using std::log;
  using std::pow;
  const auto pot = P::make();
  // delta = 2^-k with D = 1: r and 1 - r/D are exact, so only pow/sqrt round
  const S d1 = S(1) / 16, d2 = S(1) / 128;
  const S ratio = pot.energy(1 - d1, S(1)) / pot.energy(1 - d2, S(1));
  CHECK(rel_err(ratio, pow(d1 / d2, P::alpha())) <= 16 * eps<S>());
  CHECK(log(ratio) / log(d1 / d2) == doctest::Approx(double(P::alpha())).epsilon(1e-13));
  // the same law at any contact distance, where delta carries the rounding of r/D
  for (S d : contact_distances<S>()) {
    const S ra = d * (1 - S(0.2)), rb = d * (1 - S(0.05));
    const S da = 1 - ra / d, db = 1 - rb / d;
    CAPTURE(d);
    CHECK(rel_err(pot.energy(ra, d) / pot.energy(rb, d), pow(da / db, P::alpha())) <= 64 * eps<S>());
    // the force law follows: f r D ~ delta^(alpha - 1)
    const S fa = pot.evaluate(ra, d).force_over_r * ra, fb = pot.evaluate(rb, d).force_over_r * rb;
    CHECK(rel_err(fa / fb, pow(da / db, P::alpha() - 1)) <= 64 * eps<S>());
  }
}

/// Two potentials give the same law: exponent, energy, force and stiffness at every contact
/// distance and overlap, to tol relative.
template <class A, class B, class S>
void check_same_law(const A& a, const B& b, S tol) {
  CHECK(a.exponent() == b.exponent());
  for (S d : contact_distances<S>())
    for (S delta : overlaps<S>()) {
      const S r = d * (1 - delta);
      CAPTURE(d);
      CAPTURE(delta);
      CHECK(rel_err(a.energy(r, d), b.energy(r, d)) <= tol);
      CHECK(rel_err(a.evaluate(r, d).energy, b.evaluate(r, d).energy) <= tol);
      CHECK(rel_err(a.evaluate(r, d).force_over_r, b.evaluate(r, d).force_over_r) <= tol);
      CHECK(rel_err(a.stiffness(r, d), b.stiffness(r, d)) <= tol);
    }
}

TEST_CASE_TEMPLATE("power_law with alpha = 2 is harmonic and with alpha = 5/2 is hertzian", S, JT_SCALARS) {
  // the energy prefactor epsilon / alpha: 1/2 and 2/5 in the scalar's own precision
  check_same_law(harmonic<S>{S(3)}, power_law<S>{S(3), S(2)}, 16 * eps<S>());
  check_same_law(hertzian<S>{S(3)}, power_law<S>{S(3), S(5) / S(2)}, 16 * eps<S>());
}

TEST_CASE_TEMPLATE("half_integer_power_law at alpha = 3 and 7/2 is power_law at the same alpha", S, double, long double) {
  check_same_law(half_integer_power_law<S, 6>{S(3)}, power_law<S>{S(3), S(3)}, 64 * eps<S>());
  check_same_law(half_integer_power_law<S, 7>{S(3)}, power_law<S>{S(3), S(7) / S(2)}, 64 * eps<S>());
}

TEST_CASE_TEMPLATE("evaluate_rinv(r^2, 1/r, 1/D), the batched form the loops call, is evaluate(r, D) to rounding", P,
                   JT_ALL_POTENTIALS) {
  using S = typename P::scalar;
  const auto pot = P::make();
  static_assert(BatchedPairPotential<decltype(pot)>);
  using std::sqrt;
  for (S d : contact_distances<S>())
    for (S delta : overlaps<S>()) {
      const S r = d * (1 - delta), r2 = r * r;
      CAPTURE(d);
      CAPTURE(delta);
      const auto ref = pot.evaluate(r, d);
      const auto batched = pot.evaluate_rinv(r2, S(1) / sqrt(r2), S(1) / d);
      // delta = 1 - r/D is formed from rounded operands: its relative error is eps / delta,
      // raised to the power alpha in the energy
      const S tol = 32 * eps<S>() * P::alpha() / delta;
      CHECK(rel_err(batched.energy, ref.energy) <= tol);
      CHECK(rel_err(batched.force_over_r, ref.force_over_r) <= tol);
    }
}
