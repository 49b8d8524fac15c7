// The BD preparation pipeline (the paper's Methods i) end to end on 64 spheres, in double:
// prepare_at_jamming relaxes a random start's overlaps away at phi = 0.363, equilibrates hard
// spheres by MC with a tuned step (acceptance near 40%), compresses and searches phi_J, leaving
// the packing unjammed at phi_J in the range of random close packing. Too dense a hard-sphere
// density, and an annealing density below the start, are refused naming the value.
// mechanical_annealing (64 BD spheres, a few short cycles) calls its on_annealed hook exactly
// once, after the annealing and before the search: the hook sees the packing at the annealing
// density, the very configuration anneal_by_cyclic_shear alone leaves (bit for bit) and a result
// without a search yet; the search then starts from it (a search from the hook's copy finds the
// same phi_j) and leaves x at the result's phi_j.

#include <doctest/doctest.h>

#include "support/packings.hpp"

#include <cmath>
#include <cstring>
#include <optional>

using namespace jt;

TEST_CASE("prepare_at_jamming equilibrates hard spheres, then leaves the packing at its phi_J") {
  auto p = random_bd_packing<double>(64, 0.50, 3);
  fire minimizer;
  const max_force_below conv{1e-14};
  preparation_parameters pp;
  pp.adapt_sweeps = 100;
  pp.sweeps = 300;
  pp.search.dphi_min = 1e-5;
  pp.search.final_compress_energy = 1e-10;
  const auto r = prepare_at_jamming(p.scene, p.x, minimizer, conv, pp, 5);
  CHECK(r.mc.trials == 300 * 64);  // the statistics of the fixed-step sweeps only
  CHECK(r.mc.acceptance() > 0.25);
  CHECK(r.mc.acceptance() < 0.6);
  CHECK(r.mc_displacement > 0);
  REQUIRE(r.jamming.status == jamming_status::converged);
  CAPTURE(r.jamming.phi_j);
  CHECK(r.jamming.phi_j > 0.60);
  CHECK(r.jamming.phi_j < 0.67);
  CHECK(relative(packing_fraction(p.scene, p.x), r.jamming.phi_j) < 1e-14);
  CHECK(measure(p.scene, p.x).energy_per_particle <= 1e-16);
}

TEST_CASE("preparation refuses a hard-sphere density too dense to clear and an annealing density below the start") {
  auto p = random_bd_packing<double>(64, 0.50, 3);
  fire minimizer;
  const max_force_below conv{1e-14};
  preparation_parameters pp;
  pp.phi_hard_spheres = 0.75;  // far above jamming: overlaps cannot all be removed
  CHECK_THROWS_WITH_AS((void)prepare_at_jamming(p.scene, p.x, minimizer, conv, pp, 5), doctest::Contains("0.75"), invalid_input);
  annealing_parameters ap;
  ap.phi = 0.40;  // below the start (0.50, or 0.75 where the refused preparation left it)
  CHECK_THROWS_WITH_AS((void)anneal_by_cyclic_shear(p.scene, p.x, minimizer, conv, ap), doctest::Contains("annealing density 0.4"),
                       invalid_input);
}

namespace {

/// Short annealing and search parameters that keep a 64-sphere annealing under a second.
annealing_parameters quick_annealing() {
  annealing_parameters ap;
  ap.phi = 0.66;
  ap.compress_step = 0.01;
  ap.amplitude = 0.02;
  ap.dgamma = 0.005;
  ap.max_cycles = 3;
  ap.search.dphi_min = 1e-4;
  ap.search.final_cycle = false;
  return ap;
}

}  // namespace

TEST_CASE("mechanical_annealing calls on_annealed once, at the annealing density, before the search moves x") {
  const auto start = random_bd_packing<double>(64, 0.60, 8);
  fire minimizer;
  const max_force_below conv{1e-14};
  const auto ap = quick_annealing();

  auto alone = start;  // the oracle: the annealing half on its own
  const auto annealed_alone = anneal_by_cyclic_shear(alone.scene, alone.x, minimizer, conv, ap);

  auto p = start;
  int calls = 0;
  double hook_phi = 0;
  long hook_cycles = -1;
  bool hook_searched = true;
  positions_t<3, double> hook_x;
  std::optional<bd_scene<double>> hook_scene;
  const auto r = mechanical_annealing(p.scene, p.x, minimizer, conv, ap, [&](const auto& scene, const auto& x, const auto& result) {
    ++calls;
    hook_phi = packing_fraction(scene, x);
    hook_x = x;
    hook_scene.emplace(scene);
    hook_cycles = result.cycles;
    using std::isnan;
    hook_searched = !isnan(result.jamming.phi_j);
  });
  CHECK(calls == 1);
  CHECK(relative(hook_phi, ap.phi) < 1e-14);
  CHECK_FALSE(hook_searched);  // the result it sees has no search yet
  CHECK(hook_cycles == r.cycles);
  CHECK(r.cycles == annealed_alone.cycles);
  REQUIRE(hook_x.size() == alone.x.size());
  CHECK(std::memcmp(hook_x.data(), alone.x.data(), sizeof(double) * std::size_t(alone.x.size())) == 0);

  REQUIRE(r.jamming.status == jamming_status::converged);
  CHECK(relative(packing_fraction(p.scene, p.x), r.jamming.phi_j) < 1e-14);  // x is left at phi_j
  CAPTURE(r.jamming.phi_j);
  CAPTURE(r.cycles);
  CHECK(std::fabs(r.jamming.phi_j - ap.phi) > 1e-3);  // the search did move it
  // the search started from the hooked packing: the same search from its copy finds the same phi_j
  auto copy_x = hook_x;
  const auto again = jamming_search(*hook_scene, copy_x, minimizer, conv, ap.search);
  CHECK(again.phi_j == r.jamming.phi_j);
  CHECK(r.jamming.phi_j > 0.6);
  CHECK(r.jamming.phi_j < 0.68);
}
