// Stress and pressure against the energy they come from (the paper's Methods convention):
//   sigma = -(1/V) sum_{i<j} f_ij (outer) r_ij,  P = (1/(d V)) sum_{i<j} f_ij . r_ij,
// so that sigma_ab = (1/V) dU/d(epsilon_ab) under the affine map x_a -> x_a + epsilon_ab x_b.
// Each identity is checked by central differences of U under the deformation applied to copies
// of the box and the positions: simple shear (sigma_xz in 3D, sigma_xy in 2D) at strains on both
// sides of the tilt flip and far beyond it, isotropic scaling (P = -dU/dV, tr sigma = -d P),
// uniaxial stretches (each normal stress), and for an isolated cluster every component, which
// pins the symmetry of sigma. All pairs are visited (all_pairs), so no neighbor list is involved.

#include <doctest/doctest.h>

#include "support/cases.hpp"

#include <algorithm>
#include <cmath>
#include <vector>
#include "support/scalars.hpp"

using namespace jt;

namespace {

#define JT_STRESS_CASES(D, S)                                                \
  scene_case<D, S, harmonic, sizes_kind::bd, lees_edwards_box>,              \
      scene_case<D, S, hertzian, sizes_kind::pd, lees_edwards_box>,          \
      scene_case<D, S, harmonic, sizes_kind::mono, lees_edwards_box>,        \
      scene_case<D, S, hertzian, sizes_kind::bd, periodic_box>,              \
      scene_case<D, S, harmonic, sizes_kind::pd, periodic_box>
#define JT_SHEAR_CASES(D, S)                                                 \
  scene_case<D, S, harmonic, sizes_kind::bd, lees_edwards_box>,              \
      scene_case<D, S, hertzian, sizes_kind::pd, lees_edwards_box>,          \
      scene_case<D, S, harmonic, sizes_kind::mono, lees_edwards_box>
#define JT_ALL_SHEAR_CASES                                                                   \
  JT_SHEAR_CASES(2, double), JT_SHEAR_CASES(3, double) \
      JT_IF_LONG_DOUBLE(JT_SHEAR_CASES(2, long double), JT_SHEAR_CASES(3, long double))
#define JT_ALL_STRESS_CASES                                                                    \
  JT_STRESS_CASES(2, double), JT_STRESS_CASES(3, double) \
      JT_IF_LONG_DOUBLE(JT_STRESS_CASES(2, long double), JT_STRESS_CASES(3, long double))

template <class Case>
using all_pairs_fixture = fixture<Case, all_pairs>;

template <class Case>
all_pairs_fixture<Case> make_fixture(typename Case::scalar strain) {
  using S = typename Case::scalar;
  const index_type n = Case::dim == 3 ? 64 : 40;
  return all_pairs_fixture<Case>(n, S(0.78), 11, strain, all_pairs{});
}

/// U of the fixture's scene for another box and positions (the scene's own box is restored).
template <class Fx, class Box, class X>
auto energy_with(Fx& fx, const Box& box, const X& x) {
  const Box keep = fx.scene.box();
  fx.scene.box() = box;
  const auto u = fx.scene.energy(x);
  fx.scene.box() = keep;
  return u;
}

/// sum over interacting pairs of |f_ij| |r_ij|: the size of the virial before cancellations,
/// which sets the rounding floor of every stress component.
template <class Fx>
auto virial_scale(Fx& fx) {
  using S = typename Fx::S;
  S scale = 0;
  const auto pot = fx.scene.potential();
  fx.scene.for_each_interacting_pair(fx.x, [&](index_type, index_type, const auto&, S r2, S dij) {
    using std::sqrt;
    const S r = sqrt(r2);
    scale += pot.evaluate(r, dij).force_over_r * r2;
  });
  return scale;
}

/// Uniaxial stretch x_a -> f x_a of a box and positions. For the sheared box the tilt vector
/// (gamma L_g along x, L_g along g) is stretched too, which changes the strain when a is the
/// flow or the gradient axis.
template <int Dim, class S, class X>
void stretch(periodic_box<Dim, S>& box, X& x, int a, S f) {
  vector_t<Dim, S> l = box.lengths();
  l[a] *= f;
  box = periodic_box<Dim, S>(l);
  x.row(a) *= f;
}
template <int Dim, class S, class X>
void stretch(lees_edwards_box<Dim, S>& box, X& x, int a, S f) {
  vector_t<Dim, S> l = box.lengths();
  S strain = box.strain();
  if (a == 0) strain *= f;
  if (a == Dim - 1) strain /= f;
  l[a] *= f;
  box = lees_edwards_box<Dim, S>(l, strain);
  x.row(a) *= f;
}

template <class S>
std::vector<S> strains() {
  // 0.5 sits on the tilt flip (the stencil straddles it), 0.51 just past it, 7.3 far beyond
  return {S(0), S(0.3), S(0.5), S(0.51), S(7.3), S(-0.8)};
}

template <class Case>
void check_shear_stress(typename Case::scalar strain) {
  using S = typename Case::scalar;
  constexpr int g = Case::dim - 1;
  auto fx = make_fixture<Case>(strain);
  positions_t<Case::dim, S> f;
  const auto e = fx.scene.evaluate(fx.x, f);
  const S v = fx.scene.box().volume();
  REQUIRE(e.contacts > 10);
  const S h = fd_step<S>();
  auto bp = fx.scene.box();
  auto xp = fx.x;
  affine_shear(bp, xp, h);
  auto bm = fx.scene.box();
  auto xm = fx.x;
  affine_shear(bm, xm, -h);
  const S du_dgamma = (energy_with(fx, bp, xp) - energy_with(fx, bm, xm)) / (2 * h);
  const S sxz = shear_stress(e, v);
  CHECK(stress_tensor(e, v)(0, g) == sxz);
  CAPTURE(du_dgamma);
  CAPTURE(sxz * v);
  using std::abs;
  CHECK(abs(v * sxz - du_dgamma) <= 20 * h * h * (1 + virial_scale(fx)));
}

}  // namespace

TEST_CASE_TEMPLATE("shear stress sigma_xg is (1/V) dU/dgamma under affine simple shear", Case, JT_ALL_SHEAR_CASES) {
  using S = typename Case::scalar;
  for (S strain : strains<S>()) {
    CAPTURE(strain);
    check_shear_stress<Case>(strain);
  }
}

TEST_CASE_TEMPLATE("pressure is -dU/dV under affine isotropic scaling and tr(sigma) = -d P", Case,
                   JT_ALL_STRESS_CASES) {
  using S = typename Case::scalar;
  using std::abs;
  const std::vector<S> list = Case::shearable ? strains<S>() : std::vector<S>{S(0)};
  for (S strain : list) {
    CAPTURE(strain);
    auto fx = make_fixture<Case>(strain);
    positions_t<Case::dim, S> f;
    const auto e = fx.scene.evaluate(fx.x, f);
    const S v = fx.scene.box().volume();
    const S h = fd_step<S>();
    auto bp = fx.scene.box();
    auto xp = fx.x;
    affine_scale(bp, xp, 1 + h);
    auto bm = fx.scene.box();
    auto xm = fx.x;
    affine_scale(bm, xm, 1 - h);
    CHECK(bp.volume() > v);
    CHECK(bm.volume() < v);
    const S du = energy_with(fx, bp, xp) - energy_with(fx, bm, xm);
    const S dv = bp.volume() - bm.volume();
    const S p_fd = -du / dv;
    const S p = pressure(e, v);
    CAPTURE(p);
    CAPTURE(p_fd);
    CHECK(p > S(0));  // a compressed packing pushes outward
    // dV = d V (2h) to O(h^3): compare the work P dV with dU on the scale of the virial
    const S tol = 20 * h * h * (1 + virial_scale(fx)) / (Case::dim * v);
    CHECK(abs(p - p_fd) <= tol);
    const matrix_t<Case::dim, S> sigma = stress_tensor(e, v);
    CHECK(abs(-sigma.trace() / Case::dim - p_fd) <= tol);
    CHECK(abs(sigma.trace() + Case::dim * p) <= 8 * std::numeric_limits<S>::epsilon() * Case::dim * p);
    for (int a = 0; a < Case::dim; ++a) CHECK(sigma(a, a) < S(0));
  }
}

TEST_CASE_TEMPLATE("each normal stress sigma_aa is (1/V) dU/d(epsilon_aa) under a uniaxial stretch", Case,
                   JT_ALL_STRESS_CASES) {
  using S = typename Case::scalar;
  using std::abs;
  const std::vector<S> list = Case::shearable ? std::vector<S>{S(0), S(0.3), S(7.3)} : std::vector<S>{S(0)};
  for (S strain : list) {
    CAPTURE(strain);
    auto fx = make_fixture<Case>(strain);
    positions_t<Case::dim, S> f;
    const auto e = fx.scene.evaluate(fx.x, f);
    const S v = fx.scene.box().volume();
    const S h = fd_step<S>();
    const matrix_t<Case::dim, S> sigma = stress_tensor(e, v);
    const S scale = virial_scale(fx);
    for (int a = 0; a < Case::dim; ++a) {
      CAPTURE(a);
      auto bp = fx.scene.box();
      auto xp = fx.x;
      stretch(bp, xp, a, 1 + h);
      auto bm = fx.scene.box();
      auto xm = fx.x;
      stretch(bm, xm, a, 1 - h);
      const S du_de = (energy_with(fx, bp, xp) - energy_with(fx, bm, xm)) / (2 * h);
      CHECK(abs(v * sigma(a, a) - du_de) <= 20 * h * h * (1 + scale));
    }
  }
}

namespace {

// A compressed cluster of n spheres around the middle of a periodic box far larger than the
// cluster, so no pair interacts through the boundary and any affine map of the positions alone
// is a deformation of the whole system.
template <int Dim, class S>
positions_t<Dim, S> cluster(index_type n, std::uint64_t seed, S box_length) {
  rng gen(seed);
  positions_t<Dim, S> x(Dim, n);
  using std::cbrt;
  using std::sqrt;
  const S radius = Dim == 3 ? S(0.75) * cbrt(S(n)) / 2 : S(0.8) * sqrt(S(n)) / 2;  // overlapped
  for (index_type i = 0; i < n; ++i) {
    vector_t<Dim, S> u;
    do {
      for (int k = 0; k < Dim; ++k) u[k] = S(2 * gen.uniform() - 1);
    } while (u.squaredNorm() > 1);
    x.col(i) = vector_t<Dim, S>::Constant(box_length / 2) + radius * u;
  }
  return x;
}

template <int Dim, class S>
void check_cluster_stress() {
  using std::abs;
  const index_type n = Dim == 3 ? 24 : 16;
  const S box_length = 40;
  scene s(harmonic<S>{}, bidisperse<S>(n), periodic_box<Dim, S>::cube(S(jt::pow(40.0, Dim))), all_pairs{});
  REQUIRE(s.box().lengths()[0] == doctest::Approx(40.0));
  const positions_t<Dim, S> x = cluster<Dim, S>(n, 5, box_length);
  positions_t<Dim, S> f;
  const auto e = s.evaluate(x, f);
  REQUIRE(e.contacts > n);
  const S v = s.box().volume();
  const matrix_t<Dim, S> sigma = stress_tensor(e, v);
  // off-diagonal components of a random cluster are not small: the check is not vacuous
  S offdiag = 0;
  for (int a = 0; a < Dim; ++a)
    for (int b = 0; b < Dim; ++b)
      if (a != b) offdiag = std::max(offdiag, abs(v * sigma(a, b)));
  REQUIRE(offdiag > S(1e-3));
  S scale = 0;
  s.for_each_interacting_pair(x, [&](index_type, index_type, const auto&, S r2, S dij) {
    using std::sqrt;
    scale += s.potential().evaluate(sqrt(r2), dij).force_over_r * r2;
  });
  const S h = fd_step<S>();
  const vector_t<Dim, S> centre = vector_t<Dim, S>::Constant(box_length / 2);
  matrix_t<Dim, S> du_de;
  for (int a = 0; a < Dim; ++a)
    for (int b = 0; b < Dim; ++b) {
      // x_a -> x_a + epsilon (x_b - c_b): the affine map F = 1 + epsilon e_a e_b^T about the centre
      positions_t<Dim, S> xp = x, xm = x;
      xp.row(a) += h * (x.row(b).array() - centre[b]).matrix();
      xm.row(a) -= h * (x.row(b).array() - centre[b]).matrix();
      du_de(a, b) = (s.energy(xp) - s.energy(xm)) / (2 * h);
    }
  for (int a = 0; a < Dim; ++a)
    for (int b = 0; b < Dim; ++b) {
      CAPTURE(a);
      CAPTURE(b);
      CHECK(abs(v * sigma(a, b) - du_de(a, b)) <= 20 * h * h * (1 + scale));
      // the independent derivatives along e_a e_b^T and e_b e_a^T agree: sigma is symmetric
      CHECK(abs(du_de(a, b) - du_de(b, a)) <= 40 * h * h * (1 + scale));
      CHECK(sigma(a, b) == sigma(b, a));
    }
}

}  // namespace

TEST_CASE_TEMPLATE("every stress component of an isolated cluster is (1/V) dU/d(epsilon_ab): sigma is symmetric", S,
                   JT_SCALARS) {
  check_cluster_stress<2, S>();
  check_cluster_stress<3, S>();
}
