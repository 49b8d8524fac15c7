// The force on every particle is minus the gradient of the energy: central differences of U in
// every coordinate, for each potential x dimension x dispersity x boundary, at strains 0, 0.3,
// 0.49, 0.51 (either side of the tilt flip at 1/2) and 7.3, in double and long double, and in quad
// in 3D (2D too would double the 17 s quad takes in software arithmetic). Built again with
// -march=native, where the double cases of harmonic, Hertzian and the power law (alpha 2 and 2.7
// at run time, 7/2 at compile time), two classes or per-particle diameters, run the packed SIMD
// kernel.

#include <doctest/doctest.h>

#include "support/cases.hpp"
#include "support/scalars.hpp"

using namespace jt;

#define JT_CASES_FOR(D, S)                                                                              \
  scene_case<D, S, harmonic, sizes_kind::mono, lees_edwards_box>,                                       \
      scene_case<D, S, harmonic, sizes_kind::bd, lees_edwards_box>,                                     \
      scene_case<D, S, harmonic, sizes_kind::pd, lees_edwards_box>,                                     \
      scene_case<D, S, hertzian, sizes_kind::bd, lees_edwards_box>,                                     \
      scene_case<D, S, hertzian, sizes_kind::pd, lees_edwards_box>,                                     \
      scene_case<D, S, power_law, sizes_kind::bd, lees_edwards_box>,                                    \
      scene_case<D, S, power_law_2_7, sizes_kind::pd, lees_edwards_box>,                                \
      scene_case<D, S, power_law_7_2, sizes_kind::bd, lees_edwards_box>,                                \
      scene_case<D, S, harmonic, sizes_kind::bd, periodic_box>,                                         \
      scene_case<D, S, hertzian, sizes_kind::mono, periodic_box>

template <class Case>
void check_forces_against_energy(typename Case::scalar strain) {
  using S = typename Case::scalar;
  const index_type n = Case::dim == 3 ? 64 : 32;
  fixture<Case> fx(n, S(0.72), 7, strain);
  positions_t<Case::dim, S> f;
  fx.scene.energy_and_forces(fx.x, f);
  const S h = fd_step<S>();
  auto energy = [&](const positions_t<Case::dim, S>& y) { return fx.scene.energy(y); };
  const S fmax = f.cwiseAbs().maxCoeff();
  REQUIRE(fmax > S(1e-3));  // the configuration is overlapped: forces are not trivially zero
  S worst = 0;
  for (index_type i = 0; i < n; ++i)
    for (int k = 0; k < Case::dim; ++k) {
      const S fd = -central_difference(energy, fx.x, k, i, h);
      using std::abs;
      worst = std::max(worst, abs(fd - f(k, i)));
    }
  // truncation h^2 |V'''| and rounding eps |U| / h, both ~ eps^(2/3)
  const S tol = 50 * h * h;
  CHECK(worst <= tol * (1 + fmax));
}

TEST_CASE_TEMPLATE("force equals minus the central-difference gradient of the energy", Case,
                   JT_CASES_FOR(2, double), JT_CASES_FOR(3, double)
                       JT_IF_LONG_DOUBLE(JT_CASES_FOR(2, long double), JT_CASES_FOR(3, long double))
                           JT_AND_QUAD(JT_CASES_FOR, 3)) {
  using S = typename Case::scalar;
  if constexpr (Case::shearable) {
    for (S strain : {S(0), S(0.3), S(0.49), S(0.51), S(7.3)}) {
      CAPTURE(strain);
      check_forces_against_energy<Case>(strain);
    }
  } else {
    check_forces_against_energy<Case>(S(0));
  }
}

TEST_CASE_TEMPLATE("forces sum to zero (Newton's third law, compensated to round-off)", Case,
                   JT_CASES_FOR(3, double) JT_IF_LONG_DOUBLE(JT_CASES_FOR(2, long double)) JT_AND_QUAD(JT_CASES_FOR, 3)) {
  using S = typename Case::scalar;
  fixture<Case> fx(128, S(0.8), 3, S(0.37));
  positions_t<Case::dim, S> f;
  fx.scene.energy_and_forces(fx.x, f);
  const S scale = f.cwiseAbs().sum();
  CHECK(f.rowwise().sum().cwiseAbs().maxCoeff() <= 128 * std::numeric_limits<S>::epsilon() * scale);
}
