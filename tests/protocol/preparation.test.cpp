// The BD preparation pipeline (the paper's Methods i) end to end on 64 spheres, in double:
// prepare_at_jamming relaxes a random start's overlaps away at phi = 0.363, equilibrates hard
// spheres by MC with a tuned step (acceptance near 40%), compresses and searches phi_J, leaving
// the packing unjammed at phi_J in the range of random close packing. Too dense a hard-sphere
// density, and an annealing density below the start, are refused naming the value.

#include <doctest/doctest.h>

#include "support/packings.hpp"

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
