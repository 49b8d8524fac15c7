// The packed force kernel (size classes, ghost images, SIMD lanes where the build has them)
// computes the same physics as the generic pair loop: energy, every force, the virial and the
// contact count agree to round-off on overlapped packings, across the tilt flip, at large
// strain, after random moves, after affine shear steps and after a volume change, all of which
// it must follow without a stale list. Built twice by CMake: portable (one lane, the scalar
// layout forced on below) and with -march=native (AVX2 / AVX-512 lanes).

#define JAMPACK_PACKED_SCALAR 1  // run the packed layout even where no SIMD lanes are compiled

#include <doctest/doctest.h>

#include <random>
#include <string>

#include "support/cases.hpp"

using namespace jt;

namespace {

template <int Dim>
using bd_case = scene_case<Dim, double, harmonic, sizes_kind::bd, lees_edwards_box>;

/// Largest difference between the two loops, each against its own scale: eps times the box
/// length (ghost images and rounded nearest images both lose an ulp of L per separation) times
/// the sum of pair force magnitudes that enter the quantity.
template <class Scene, class X>
void require_same_physics(Scene& scene, const X& x) {
  using S = double;
  positions_t<Scene::dim, S> fp, fg;
  const auto ep = scene.template compute<want_all>(x, &fp);
  const auto eg = scene.template compute_generic<want_all>(x, &fg);
  const S eps = std::numeric_limits<S>::epsilon();
  const S length = scene.box().lengths().maxCoeff();
  const S fscale = fg.cwiseAbs().sum() + 1;
  REQUIRE(eg.contacts > 0);
  CHECK(ep.contacts == eg.contacts);
  CHECK(std::abs(ep.energy - eg.energy) <= 64 * eps * (std::abs(eg.energy) + length * fscale));
  CHECK((fp - fg).cwiseAbs().maxCoeff() <= 64 * eps * length * (1 + fg.cwiseAbs().maxCoeff()) * 12);
  CHECK((ep.virial - eg.virial).cwiseAbs().maxCoeff() <= 64 * eps * length * length * fscale);
}

template <int Dim>
void check_strain_series() {
  using S = double;
  static_assert(bd_case<Dim>::template scene_type<verlet_list<Dim, S>>::packed_kernel,
                "bidisperse harmonic with a Verlet list must take the packed kernel");
  const index_type n = Dim == 3 ? 400 : 200;
  for (S strain : {0.0, 0.3, 0.49, 0.51, 7.3}) {
    CAPTURE(strain);
    fixture<bd_case<Dim>> fx(n, 0.75, 11, strain);
    require_same_physics(fx.scene, fx.x);
  }
}

template <int Dim>
void check_moves_shear_and_volume() {
  using S = double;
  fixture<bd_case<Dim>> fx(Dim == 3 ? 400 : 200, 0.72, 5, 0.2);
  std::mt19937_64 rng(3);
  std::normal_distribution<S> kick(0, 0.02);
  for (int round = 0; round < 12; ++round) {
    CAPTURE(round);
    for (Eigen::Index i = 0; i < fx.x.cols(); ++i)
      for (int k = 0; k < Dim; ++k) fx.x(k, i) += kick(rng);  // some beyond half the skin
    affine_shear(fx.scene.box(), fx.x, S(0.07));              // crosses the tilt flip twice
    if (round % 3 == 2) affine_scale(fx.scene.box(), fx.x, S(round % 2 ? 1.01 : 0.985));
    require_same_physics(fx.scene, fx.x);
  }
}

}  // namespace

TEST_CASE("the packed kernel runs for bidisperse harmonic spheres and names its lanes") {
  using scene3 = bd_case<3>::scene_type<verlet_list<3, double>>;
  const std::string name = scene3::kernel_name();
  CHECK((name == "avx512" || name == "avx2" || name == "scalar"));
}

TEST_CASE("packed kernel equals the generic loop at strains 0, 0.3, 0.49, 0.51, 7.3 (2D and 3D)") {
  check_strain_series<2>();
  check_strain_series<3>();
}

TEST_CASE("packed kernel follows random moves, shear steps and volume changes like the generic loop") {
  check_moves_shear_and_volume<2>();
  check_moves_shear_and_volume<3>();
}
