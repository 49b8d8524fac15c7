// Progress of a minimization (minimize/progress.hpp) and the round-off floor of the force
// residual (observables/force_floor.hpp).
//
// Reporting is an observation only: a minimizer wrapped by with_progress follows the same
// trajectory, bit for bit, as the bare one, and its observer sees every iteration once, in order,
// from the evaluated start to the last, with the residual the result reports. The printer stays
// silent on minimizations shorter than its interval. The floor estimate 2 k ulp(L) matches the
// lowest max force a long FIRE run reaches when asked for the impossible, in double and in long
// double, whose floor is smaller by the ratio of the epsilons.

#include <doctest/doctest.h>

#include "support/packings.hpp"

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace jt;

namespace {

template <class S>
struct recorder {
  std::vector<long> iterations, evaluations;
  std::vector<S> residuals;
  void operator()(const minimize_progress<S>& p) {
    iterations.push_back(p.iteration);
    evaluations.push_back(p.evaluations);
    residuals.push_back(p.residual);
  }
};

static_assert(Minimizer<progress_reporting<fire, recorder<double>>>);
static_assert(Minimizer<progress_reporting<conjugate_gradient, progress_printer>>);

template <class X>
bool same_bits(const X& a, const X& b) {
  return std::memcmp(a.data(), b.data(), sizeof(typename X::Scalar) * std::size_t(a.size())) == 0;
}

}  // namespace

TEST_CASE("reporting progress leaves every minimizer's trajectory bit-identical and shows each iteration once") {
  const auto start = random_bd_packing<double>(128, 0.80, 5);
  auto check = [&](auto minimizer) {
    CAPTURE(std::string(minimizer.name()));
    auto bare = start, watched = start;
    const auto r0 = relax(bare.scene, bare.x, minimizer, max_force_below{1e-13});
    recorder<double> rec;
    const auto r1 = relax(watched.scene, watched.x, with_progress(minimizer, rec), max_force_below{1e-13});
    REQUIRE(r0.relaxation.converged());
    CHECK(r1.relaxation.converged());
    CHECK(same_bits(bare.x, watched.x));
    CHECK(r1.relaxation.iterations == r0.relaxation.iterations);
    CHECK(r1.relaxation.force_evaluations == r0.relaxation.force_evaluations);
    REQUIRE(rec.iterations.size() == std::size_t(r1.relaxation.iterations + 1));
    for (std::size_t i = 0; i < rec.iterations.size(); ++i) CHECK(rec.iterations[i] == long(i));
    CHECK(rec.evaluations.front() == 1);
    CHECK(std::is_sorted(rec.evaluations.begin(), rec.evaluations.end()));
    CHECK(rec.evaluations.back() == r1.relaxation.force_evaluations);
    CHECK(rec.residuals.back() == r1.relaxation.max_force);  // energy objective: generalized = particle forces
  };
  check(fire());
  check(fire2());
  check(conjugate_gradient());
}

TEST_CASE("the progress printer prints on long minimizations only, with the iteration and residual") {
  const auto start = random_bd_packing<double>(128, 0.80, 6);
  auto run = [&](double every_s) {
    std::FILE* out = std::tmpfile();
    REQUIRE(out != nullptr);
    progress_printer print(out, 1e-13, every_s, "test");
    auto p = start;
    const auto r = relax(p.scene, p.x, with_progress(fire(), print), max_force_below{1e-13});
    CHECK(r.relaxation.converged());
    std::rewind(out);
    std::string text(4096, '\0');
    text.resize(std::fread(text.data(), 1, text.size(), out));
    std::fclose(out);
    return text;
  };
  CHECK(run(3600).empty());  // a relaxation of milliseconds: silent
  const std::string every = run(0);  // every 16th iteration
  CHECK(every.find("[test fire ") == 0);
  CHECK(every.find("iteration 16 ") != std::string::npos);
  CHECK(every.find("max|f| ") != std::string::npos);
}

TEST_CASE_TEMPLATE("the force floor estimate is the lowest max force FIRE reaches, in double and long double", S, double,
                   long double) {
  auto p = random_bd_packing<S>(256, S(0.80), 7);
  const auto floor = force_floor(p.scene, p.x);
  CHECK(floor.stiffness == doctest::Approx(1.0));  // harmonic, smallest contact distance 1
  CHECK(floor.box_ulp == ulp_at(S(p.scene.box().lengths().maxCoeff())));
  fire_parameters fp;
  fp.stall_window = 20000;
  recorder<S> rec;
  const auto r = relax(p.scene, p.x, with_progress(fire(fp), rec), max_force_below{unreachable_tolerance<S>()});
  CHECK(r.relaxation.status == minimize_status::stalled);
  const S lowest = *std::min_element(rec.residuals.begin(), rec.residuals.end());
  const double ratio = double(lowest / floor.floor);
  MESSAGE("lowest max force ", double(lowest), " floor estimate ", double(floor.floor), " ratio ", ratio);
  CHECK(ratio > 0.1);
  CHECK(ratio < 2.0);
}

TEST_CASE_TEMPLATE("a random start's harmonic force floor needs no pair pass and equals the pass's estimate", S, double,
                   long double) {
  // the overlapping start of the programs: some pair of the two smallest particles touches, so
  // epsilon / D_min^2 is the stiffest contact, as the pass over the pairs finds
  auto p = random_bd_packing<S>(512, S(0.66), 9);
  const auto pass = force_floor(p.scene, p.x);
  const auto bound = force_floor_of_overlapping_start(p.scene, p.x);
  CHECK(bound.stiffness == pass.stiffness);
  CHECK(bound.box_ulp == pass.box_ulp);
  CHECK(bound.floor == pass.floor);
  // Hertzian stiffness depends on the overlaps: the pass itself
  scene hz(hertzian<S>{}, p.scene.dispersity(), p.scene.box(), verlet_list<3, S>(S(0.1)));
  const auto h = force_floor_of_overlapping_start(hz, p.x);
  CHECK(h.floor == force_floor(hz, p.x).floor);
  CHECK(h.stiffness < S(1.5));
}
