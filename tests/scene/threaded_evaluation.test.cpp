// Threads inside one evaluation (scene::set_evaluation_threads, scene/detail/threaded_pass.hpp):
// - the full-row kernel computes the generic loop's physics (energy, every force, the virial,
//   the contact count) to round-off, for bidisperse and polydisperse harmonic spheres, Hertzian
//   pairs, 2D and 3D, across shear steps, random moves and volume changes;
// - its results on 1, 2, 3 and 5 threads are the same to the bit, so are the rebuild decisions
//   of positions loaded into the rows on 2 threads, and a FIRE relaxation on 2 threads
//   retraces the one on 1 thread step for step (same evaluations, same final positions);
// - switching back to 0 threads repacks the half list and gives its very bits again;
// - a negative thread count is refused, naming the value.
// Built twice by CMake, like packed_kernel.test.cpp: portable (one lane, the packed layout
// forced on) and with -march=native (AVX2 / AVX-512 lanes).

#define JAMPACK_PACKED_SCALAR 1  // run the packed layout even where no SIMD lanes are compiled

#include <doctest/doctest.h>

#include <random>
#include <string>

#include "support/cases.hpp"
#include "support/packed_physics.hpp"

using namespace jt;

namespace {

template <int Dim, sizes_kind K = sizes_kind::bd, template <class> class Pot = harmonic>
using lee_case = scene_case<Dim, double, Pot, K, lees_edwards_box>;

/// Enough particles for several chunks of slices on any lane width (128 slices of 8 rows).
template <int Dim>
constexpr index_type many = Dim == 3 ? 3000 : 2400;

template <class Scene, class X>
auto evaluate_all(Scene& scene, const X& x) {
  positions_t<Scene::dim, double> f;
  const auto e = scene.template compute<want_all>(x, &f);
  return std::pair{e, f};
}

template <class Scene, class X>
void require_same_bits_on_any_thread_count(Scene& scene, const X& x) {
  scene.set_evaluation_threads(1);
  const auto [e1, f1] = evaluate_all(scene, x);
  for (int t : {2, 3, 5}) {
    CAPTURE(t);
    scene.set_evaluation_threads(t);
    const auto [et, ft] = evaluate_all(scene, x);
    CHECK(et.energy == e1.energy);
    CHECK(et.contacts == e1.contacts);
    CHECK(et.virial == e1.virial);
    CHECK(ft == f1);
  }
}

template <class Case>
void check_physics_and_bits() {
  constexpr int Dim = Case::dim;
  fixture<Case> fx(many<Dim>, 0.72, 5, 0.2);
  fx.scene.set_evaluation_threads(2);
  require_generic_loop_physics(fx.scene, fx.x);
  require_same_bits_on_any_thread_count(fx.scene, fx.x);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> kick(0, 0.02);
  for (int round = 0; round < 6; ++round) {
    CAPTURE(round);
    for (Eigen::Index i = 0; i < fx.x.cols(); ++i)
      for (int k = 0; k < Dim; ++k) fx.x(k, i) += kick(rng);  // some beyond half the skin: rebuilds
    affine_shear(fx.scene.box(), fx.x, 0.07);                 // crosses the tilt flip
    if (round % 3 == 2) affine_scale(fx.scene.box(), fx.x, round % 2 ? 1.01 : 0.985);
    fx.scene.set_evaluation_threads(2);
    require_generic_loop_physics(fx.scene, fx.x);
  }
  require_same_bits_on_any_thread_count(fx.scene, fx.x);
}

}  // namespace

TEST_CASE_TEMPLATE("threaded evaluation equals the generic loop and gives the same bits on 1, 2, 3 and 5 threads",
                   Case, lee_case<2>, lee_case<3>, lee_case<3, sizes_kind::pd>, lee_case<3, sizes_kind::bd, hertzian>) {
  check_physics_and_bits<Case>();
}

TEST_CASE("rows loaded on 1 and 2 threads (N = 40,000) give the same bits and the same rebuilds in lockstep") {
  using Case = lee_case<3>;
  fixture<Case> a(40000, 0.72, 17, 0.1), b(40000, 0.72, 17, 0.1);
  a.scene.set_evaluation_threads(1);
  b.scene.set_evaluation_threads(2);
  require_generic_loop_physics(a.scene, a.x);  // both lists built from the same positions
  require_generic_loop_physics(b.scene, b.x);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> kick(0, 0.006);
  for (int round = 0; round < 8; ++round) {  // small moves add up past half the skin: bound, exact test, rebuild
    CAPTURE(round);
    for (Eigen::Index i = 0; i < a.x.cols(); ++i)
      for (int k = 0; k < 3; ++k) a.x(k, i) += kick(rng);
    if (round == 5) affine_shear(a.scene.box(), a.x, 0.002);  // another box: measured against the build
    b.x = a.x;
    b.scene.box() = a.scene.box();
    const auto [ea, fa] = evaluate_all(a.scene, a.x);
    const auto [eb, fb] = evaluate_all(b.scene, b.x);
    CHECK(eb.energy == ea.energy);
    CHECK(eb.virial == ea.virial);
    CHECK(fb == fa);
    CHECK(b.scene.neighbors().builds() == a.scene.neighbors().builds());
  }
  CHECK(a.scene.neighbors().builds() > 1);  // the moves did force rebuilds
  require_generic_loop_physics(b.scene, b.x);
}

TEST_CASE("a FIRE relaxation on 2 evaluation threads retraces the one on 1 thread to the bit") {
  using Case = lee_case<3>;
  fixture<Case> a(many<3>, 0.70, 21), b(many<3>, 0.70, 21);
  a.scene.set_evaluation_threads(1);
  b.scene.set_evaluation_threads(2);
  const auto ra = relax(a.scene, a.x, fire{}, max_force_below{1e-12});
  const auto rb = relax(b.scene, b.x, fire{}, max_force_below{1e-12});
  REQUIRE(ra.relaxation.converged());
  CHECK(rb.relaxation.converged());
  CHECK(ra.relaxation.force_evaluations == rb.relaxation.force_evaluations);
  CHECK(a.x == b.x);
}

TEST_CASE("back on 0 evaluation threads the scene repacks its half list and gives the serial kernel's bits") {
  using Case = lee_case<3>;
  fixture<Case> fx(many<3>, 0.72, 8), fresh(many<3>, 0.72, 8);
  const auto [e0, f0] = evaluate_all(fresh.scene, fresh.x);
  fx.scene.set_evaluation_threads(2);
  evaluate_all(fx.scene, fx.x);
  REQUIRE(fx.scene.neighbors().packed().full());
  fx.scene.set_evaluation_threads(0);
  const auto [e, f] = evaluate_all(fx.scene, fx.x);
  CHECK_FALSE(fx.scene.neighbors().packed().full());
  CHECK(e.energy == e0.energy);
  CHECK(e.virial == e0.virial);
  CHECK(f == f0);
}

TEST_CASE("a negative evaluation thread count is refused, naming the value") {
  fixture<lee_case<3>> fx(200, 0.7, 1);
  CHECK_THROWS_WITH_AS(fx.scene.set_evaluation_threads(-2), doctest::Contains("evaluation threads is -2"), invalid_input);
  CHECK(fx.scene.evaluation_threads() == 0);
}
