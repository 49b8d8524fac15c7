// Preparations: the record hand-over round trip, the thermal BD compression to a pressure,
// the PD swap equilibration at phi_g, and the T = 0 jamming search from a hard-sphere state.
#include <doctest/doctest.h>

#include <jampack/hard_sphere.hpp>
#include <jampack/io.hpp>
#include <jampack/minimize/convergence.hpp>
#include <jampack/minimize/fire.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

using namespace jampack;

TEST_CASE("a hard-sphere state survives the record round trip through a LAMMPS data file") {
  auto sys = random_hard_spheres<3>(paper_polydisperse<double>(300, 1).diameters(), 0.50, 2);
  const auto path = (std::filesystem::temp_directory_path() / "jampack_hs_roundtrip.data").string();
  write_configuration(path, to_record(sys));
  auto back = system_from_record<3>(read_configuration<double>(path));
  std::remove(path.c_str());
  CHECK(back.size() == sys.size());
  CHECK(back.packing_fraction() == doctest::Approx(sys.packing_fraction()).epsilon(1e-12));
  CHECK(back.min_gap_ratio() >= 1 - 1e-12);
}

TEST_CASE("the BD thermal compression stops when beta P / rho reaches its target, still without overlap") {
  std::vector<double> d(200, 1.0);
  for (std::size_t i = 100; i < 200; ++i) d[i] = 1.4;
  auto sys = random_hard_spheres<3>(d, 0.363, 3);
  bd_thermal_parameters p;
  p.adapt_sweeps = 50;
  p.sweeps = 100;
  p.target_pressure = 30;  // the paper's 1000 takes minutes; the stopping rule is the same
  p.growth_rate = 1e-2;
  const auto r = prepare_bd_thermal(sys, p, 4);
  CHECK(r.reached());
  CHECK(r.status == edmd_status::pressure_reached);
  CHECK(r.reduced_pressure >= 30);
  CHECK(r.packing_fraction > 0.55);  // Z = 30 lies well above the fluid's Z(0.55) ~ 19
  CHECK(sys.min_gap_ratio() >= 1 - 1e-12);
  for (double di : sys.diameters()) REQUIRE((di == doctest::Approx(1.0).epsilon(1e-12) || di == doctest::Approx(1.4).epsilon(1e-12)));
}

TEST_CASE("the soft hand-over: the jamming search from a hard-sphere state finds phi_J above phi_g") {
  auto sys = random_hard_spheres<3>(paper_polydisperse<double>(300, 5).diameters(), 0.55, 6);
  fire_parameters fp;
  fp.max_iterations = 200000;
  fire minimizer(fp);
  jamming_parameters jp;
  jp.dphi_start = 5e-3;
  jp.dphi_min = 1e-4;
  jp.final_cycle = false;
  const auto res = jam_from_hard_spheres<3>(to_record(sys), minimizer, max_force_below{1e-12}, jp);
  CHECK(res.status == jamming_status::converged);
  CHECK(res.phi_j > 0.6);
  CHECK(res.phi_j < 0.7);
}

/// What a PD swap preparation must leave: the diameters as a set (swaps permute them among the
/// particles; LS keeps their unit), no overlap, and at phi_g the equilibrium pressure in the
/// second half: BMCSL within 4 sigma plus its 1% bias at N = 300.
static void check_swap_state(const hard_sphere_system<3>& sys, const std::vector<double>& d0, const pd_swap_result& r, double phi_g) {
  auto a = d0, b = sys.diameters();
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  for (std::size_t i = 0; i < a.size(); ++i) REQUIRE(b[i] == doctest::Approx(a[i]).epsilon(1e-12));
  CHECK(sys.min_gap_ratio() >= 1 - 1e-12);
  const double z = bmcsl_reduced_pressure(sys.diameters(), phi_g);
  const auto& h = r.pressure_second_half;
  CHECK(std::abs(h.mean - z) < 4 * h.error + 0.01 * z);
}

TEST_CASE("the PD swap preparation reaches phi_g exactly, keeps the diameters as a set, and samples the BMCSL pressure") {
  const auto d0 = paper_polydisperse<double>(300, 7).diameters();
  auto sys = random_hard_spheres<3>(d0, 0.40, 8);
  pd_swap_parameters p;
  p.growth_rate = 1e-2;
  p.ladder_step = 0;  // the plain route: LS straight to phi_g, then 1 time unit + 1 sweep per cycle
  p.hybrid.md_time = 1;
  p.hybrid.mc_sweeps = 1;
  p.cycles = 40;
  const auto r = prepare_pd_swap(sys, 0.45, p, 9);
  CHECK(r.rungs == 0);
  CHECK(r.compression.status == edmd_status::packing_fraction_reached);
  CHECK(double(sys.packing_fraction()) == doctest::Approx(0.45).epsilon(1e-9));
  CHECK(r.equilibration.cycles == 40);
  CHECK(r.equilibration.mc.swap_accepted > 0);
  check_swap_state(sys, d0, r, 0.45);
  CHECK(std::abs(r.pressure_first_half.mean - r.pressure_second_half.mean) <
        4 * std::hypot(r.pressure_first_half.error, r.pressure_second_half.error) + 0.01 * bmcsl_reduced_pressure(d0, 0.45));
}

TEST_CASE("the PD swap ladder climbs to phi_g in rungs of swap-assisted compression and samples the BMCSL pressure there") {
  const auto d0 = paper_polydisperse<double>(300, 7).diameters();
  auto sys = random_hard_spheres<3>(d0, 0.38, 8);
  pd_swap_parameters p;
  p.growth_rate = 1e-2;
  p.ladder_from = 0.40;
  p.ladder_step = 0.02;  // rungs at 0.40, 0.42, 0.44, then phi_g = 0.45
  p.rung_cycles = 6;
  p.cycles = 200;
  p.hybrid.mc_sweeps = 10;  // (the default is 50)
  const auto r = prepare_pd_swap(sys, 0.45, p, 9);
  CHECK(r.compression.status == edmd_status::packing_fraction_reached);
  CHECK(r.rungs == 3);
  CHECK(r.ladder.cycles == 18);
  CHECK(r.ladder.mc.trials == 18 * 10 * 300);
  CHECK(r.ladder.mc.swap_accepted > 0);
  CHECK(r.equilibration.cycles == 200);
  CHECK(double(sys.packing_fraction()) == doctest::Approx(0.45).epsilon(1e-9));
  check_swap_state(sys, d0, r, 0.45);
  pd_swap_parameters bad = p;
  bad.ladder_step = -0.01;
  CHECK_THROWS_AS(prepare_pd_swap(sys, 0.46, bad, 1), invalid_input);
  bad.ladder_step = 0.01;
  bad.rung_cycles = -1;
  CHECK_THROWS_AS(prepare_pd_swap(sys, 0.46, bad, 1), invalid_input);
}

TEST_CASE("the PD swap preparation reports an LS compression that jams below phi_g instead of running on") {
  auto sys = random_hard_spheres<3>(paper_polydisperse<double>(500, 10).diameters(), 0.50, 11);
  pd_swap_parameters p;
  p.growth_rate = 0.1;       // far too fast: the packing jams long before phi_g = 0.74
  p.stall_pressure = 200;
  p.ladder_step = 0;         // LS straight up, no rungs: the stall itself is under test
  const auto r = prepare_pd_swap(sys, 0.74, p, 12);
  CHECK(r.compression.status == edmd_status::pressure_reached);
  CHECK(r.compression.packing_fraction < 0.74);
  CHECK(r.equilibration.cycles == 0);
  CHECK(sys.min_gap_ratio() >= 1 - 1e-12);
  CHECK_THROWS_AS(prepare_pd_swap(sys, 1.2, p, 12), invalid_input);
}
