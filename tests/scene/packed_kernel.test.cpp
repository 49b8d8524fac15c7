// The packed force kernel (size classes or per-particle diameters, ghost images, SIMD lanes
// where the build has them) computes the same physics as the generic pair loop: energy, every
// force, the virial and the contact count agree to round-off on overlapped packings, across the
// tilt flip, at large strain, after random moves, after affine shear steps and after a volume
// change, all of which it must follow without a stale list; for bidisperse (two classes) and
// polydisperse (per-particle diameters) sizes, and for harmonic, Hertzian and power-law
// (alpha = 2.7, the lanes' own pow; 7/2 fixed at compile time) pairs. Built twice by CMake: portable (one lane, the
// scalar layout forced on below) and with -march=native (AVX2 / AVX-512 lanes).

#define JAMPACK_PACKED_SCALAR 1  // run the packed layout even where no SIMD lanes are compiled

#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <string>

#include "support/cases.hpp"
#include "support/packed_physics.hpp"

using namespace jt;

namespace {

template <int Dim, sizes_kind K = sizes_kind::bd, template <class> class Pot = harmonic>
using lee_case = scene_case<Dim, double, Pot, K, lees_edwards_box>;
template <int Dim>
using bd_case = lee_case<Dim>;
template <int Dim>
using pd_case = lee_case<Dim, sizes_kind::pd>;
// the other batched potentials: Hertz (exponent 5/2 at compile time), the power law at a run-time 2.7
template <int Dim>
using bd_hertz = lee_case<Dim, sizes_kind::bd, hertzian>;
template <int Dim>
using pd_hertz = lee_case<Dim, sizes_kind::pd, hertzian>;
template <int Dim>
using bd_power = lee_case<Dim, sizes_kind::bd, power_law_2_7>;
template <int Dim>
using pd_power = lee_case<Dim, sizes_kind::pd, power_law_2_7>;
template <int Dim>
using pd_power_7_2 = lee_case<Dim, sizes_kind::pd, power_law_7_2>;  // 7/2 at compile time

template <class Case>
void check_strain_series() {
  using S = double;
  constexpr int Dim = Case::dim;
  static_assert(Case::template scene_type<verlet_list<Dim, S>>::packed_kernel,
                "batched potentials with a Verlet list must take the packed kernel");
  const index_type n = Dim == 3 ? 400 : 200;
  for (S strain : {0.0, 0.3, 0.49, 0.51, 7.3}) {
    CAPTURE(strain);
    fixture<Case> fx(n, 0.75, 11, strain);
    require_generic_loop_physics(fx.scene, fx.x);
  }
}

template <class Case>
void check_moves_shear_and_volume() {
  using S = double;
  constexpr int Dim = Case::dim;
  fixture<Case> fx(Dim == 3 ? 400 : 200, 0.72, 5, 0.2);
  std::mt19937_64 rng(3);
  std::normal_distribution<S> kick(0, 0.02);
  for (int round = 0; round < 12; ++round) {
    CAPTURE(round);
    for (Eigen::Index i = 0; i < fx.x.cols(); ++i)
      for (int k = 0; k < Dim; ++k) fx.x(k, i) += kick(rng);  // some beyond half the skin
    affine_shear(fx.scene.box(), fx.x, S(0.07));              // crosses the tilt flip twice
    if (round % 3 == 2) affine_scale(fx.scene.box(), fx.x, S(round % 2 ? 1.01 : 0.985));
    require_generic_loop_physics(fx.scene, fx.x);
  }
}

}  // namespace

TEST_CASE("the packed kernel runs for bidisperse and polydisperse harmonic spheres and names its lanes") {
  using scene3 = bd_case<3>::scene_type<verlet_list<3, double>>;
  const std::string name = scene3::kernel_name();
  CHECK((name == "avx512" || name == "avx2" || name == "scalar"));
  CHECK(std::string(pd_case<3>::scene_type<verlet_list<3, double>>::kernel_name()) == name);
}

TEST_CASE_TEMPLATE("packed kernel equals the generic loop at strains 0, 0.3, 0.49, 0.51, 7.3 (2D and 3D)", Case,
                   bd_case<2>, bd_case<3>, pd_case<2>, pd_case<3>, bd_hertz<2>, bd_hertz<3>, pd_hertz<3>,
                   bd_power<2>, bd_power<3>, pd_power<3>, pd_power_7_2<3>) {
  check_strain_series<Case>();
}

TEST_CASE_TEMPLATE("packed kernel follows random moves, shear steps and volume changes like the generic loop", Case,
                   bd_case<2>, bd_case<3>, pd_case<2>, pd_case<3>, bd_hertz<3>, pd_power<3>) {
  check_moves_shear_and_volume<Case>();
}

TEST_CASE("polydisperse packed kernel follows a swap of two diameters (the list's row diameters are rewritten)") {
  fixture<pd_case<3>> fx(400, 0.75, 13);
  require_generic_loop_physics(fx.scene, fx.x);
  const auto& d = fx.scene.dispersity().diameters();
  const auto big = std::max_element(d.begin(), d.end()) - d.begin();
  const auto small = std::min_element(d.begin(), d.end()) - d.begin();
  fx.scene.mutable_dispersity().swap(big, small);
  require_generic_loop_physics(fx.scene, fx.x);
}
