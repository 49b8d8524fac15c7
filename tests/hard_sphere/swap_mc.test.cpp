// Swap Monte Carlo: detailed balance over diameter assignments, no overlap, bad input.
#include <doctest/doctest.h>

#include <jampack/hard_sphere/preparation.hpp>
#include <jampack/hard_sphere/swap_mc.hpp>
#include <jampack/dispersity/polydisperse.hpp>

#include <algorithm>
#include <map>
#include <numeric>

using namespace jampack;

TEST_CASE("swap moves sample the allowed diameter assignments uniformly (detailed balance)") {
  // four disks on fixed sites (p_swap = 1: only swaps); sites 0-1 are 1.15 apart and 1-2 are
  // 1.30 apart, so some assignments of {0.8, 1.0, 1.2, 1.4} overlap and are forbidden
  positions_t<2, double> x(2, 4);
  x.col(0) << 1.0, 1.0;
  x.col(1) << 2.15, 1.0;
  x.col(2) << 3.45, 1.0;
  x.col(3) << 7.0, 7.0;
  const std::vector<double> d = {0.8, 1.0, 1.2, 1.4};
  // the allowed states, enumerated independently of the MC
  std::vector<int> perm = {0, 1, 2, 3};
  std::map<std::vector<int>, int> allowed;
  do {
    const double d01 = 0.5 * (d[perm[0]] + d[perm[1]]), d12 = 0.5 * (d[perm[1]] + d[perm[2]]);
    if (d01 <= 1.15 && d12 <= 1.30) allowed[perm] = 0;
  } while (std::next_permutation(perm.begin(), perm.end()));
  REQUIRE(allowed.size() > 3);
  REQUIRE(allowed.size() < 24);
  hard_sphere_system<2> sys(periodic_box<2>(Eigen::Vector2d::Constant(10)), x, d);
  swap_mc_parameters p;
  p.p_swap = 1.0;
  p.seed = 5;
  swap_mc<2> mc(sys, p);
  const long samples = 200000, thin = 10;
  long forbidden = 0;
  for (long s = 0; s < samples; ++s) {
    for (long t = 0; t < thin; ++t) mc.trial();
    std::vector<int> state(4);
    for (int i = 0; i < 4; ++i) state[i] = int(std::find(d.begin(), d.end(), sys.diameter(i)) - d.begin());
    auto it = allowed.find(state);
    if (it == allowed.end()) ++forbidden;
    else ++it->second;
  }
  CHECK(forbidden == 0);
  // chi-square against uniform; samples 10 trials apart are nearly independent here
  const double expected = double(samples) / double(allowed.size());
  double chi2 = 0;
  for (const auto& [state, count] : allowed) chi2 += (count - expected) * (count - expected) / expected;
  const double dof = double(allowed.size() - 1);
  MESSAGE(allowed.size() << " allowed states, chi2 = " << chi2 << " for " << dof << " dof; swap acceptance " << mc.statistics().swap_acceptance());
  CHECK(chi2 < dof + 6 * std::sqrt(2 * dof));
  CHECK(mc.statistics().swap_acceptance() < 1.0);  // some swaps were rejected: the test can see a wrong rule
}

TEST_CASE("swap MC at phi = 0.55 never creates an overlap and keeps the diameter multiset") {
  auto d = paper_polydisperse<double>(300, 2).diameters();
  auto sys = random_hard_spheres<3>(d, 0.55, 4);
  swap_mc<3> mc(sys, {});
  mc.adapt(50);
  const auto r = mc.run(200);
  CHECK(r.swap_trials > 0);
  CHECK(r.swap_accepted > 0);
  CHECK(r.displacement_accepted > 0);
  CHECK(sys.min_gap_ratio() >= 1.0);
  auto a = sys.diameters(), b = d;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  CHECK(a == b);
  CHECK(sys.packing_fraction() == doctest::Approx(0.55).epsilon(1e-12));
}

TEST_CASE("bad swap-MC input names the value") {
  auto sys = random_hard_spheres<2>(std::vector<double>(20, 1.0), 0.3, 1);
  swap_mc_parameters p;
  p.p_swap = 1.5;
  CHECK_THROWS_AS(swap_mc<2>(sys, p), invalid_input);
  p.p_swap = 0.2;
  p.max_displacement = 0;
  CHECK_THROWS_AS(swap_mc<2>(sys, p), invalid_input);
}

TEST_CASE("the swap-MC neighbour list changes no trial's outcome: the chain equals the cell-only one draw for draw") {
  const auto d = paper_polydisperse<double>(300, 3).diameters();
  for (double phi : {0.45, 0.58}) {
    CAPTURE(phi);
    const auto start = random_hard_spheres<3>(d, phi, 6);
    auto a = start, b = start;
    swap_mc_parameters p;
    p.seed = 11;
    p.max_displacement = 0.15;  // large steps: many trials leave skin/2 and take the cell route
    swap_mc<3> with_list(a, p);
    p.skin = 0;
    swap_mc<3> cells_only(b, p);
    REQUIRE(with_list.uses_list());
    REQUIRE(!cells_only.uses_list());
    const auto ra = with_list.run(300), rb = cells_only.run(300);
    // displacements past skin/2 took the cell route and rebuilt the list, or (sooner than two
    // sweeps after a build) left the rest of the run to the cells
    CHECK(with_list.list_builds() + (with_list.uses_list() ? 0 : 1) > 1);
    MESSAGE("phi " << phi << ": " << with_list.list_builds() << " builds, list in use at the end: " << with_list.uses_list());
    CHECK(ra.displacement_accepted == rb.displacement_accepted);
    CHECK(ra.swap_accepted == rb.swap_accepted);
    CHECK(ra.swap_accepted > 0);
    CHECK(a.positions() == b.positions());
    CHECK(a.diameters() == b.diameters());
    CHECK(a.min_gap_ratio() >= 1 - 1e-12);
  }
  swap_mc_parameters bad;
  bad.skin = -0.1;
  auto sys = random_hard_spheres<3>(d, 0.3, 1);
  CHECK_THROWS_AS(swap_mc<3>(sys, bad), invalid_input);
}
