// Event-driven MD: exact collision times, conservation laws, time reversibility, no overlap.
#include <doctest/doctest.h>

#include <jampack/hard_sphere/collision.hpp>
#include <jampack/hard_sphere/edmd.hpp>
#include <jampack/hard_sphere/event_calendar.hpp>
#include <jampack/hard_sphere/preparation.hpp>
#include <jampack/dispersity/polydisperse.hpp>

#include <cmath>
#include <limits>

using namespace jampack;

namespace {

/// First contact time by brute force: the gap g(t) = |r + v t| - (sigma + a t) sampled on a fine
/// grid up to t_max, then bisection on the first sign change. +inf if none.
double brute_contact(const Eigen::Vector3d& r, const Eigen::Vector3d& v, double sigma, double a, double t_max) {
  auto gap = [&](double t) { return (r + v * t).norm() - (sigma + a * t); };
  if (gap(0) <= 0) return (r.dot(v) - sigma * a < 0) ? 0.0 : std::numeric_limits<double>::infinity();
  const int steps = 200000;
  double t0 = 0;
  for (int s = 1; s <= steps; ++s) {
    const double t1 = t_max * s / steps;
    if (gap(t1) <= 0) {
      double lo = t0, hi = t1;
      for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        (gap(mid) > 0 ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    }
    t0 = t1;
  }
  return std::numeric_limits<double>::infinity();
}

std::vector<double> pd_diameters(index_type n, std::uint64_t seed) { return paper_polydisperse<double>(n, seed).diameters(); }

}  // namespace

TEST_CASE("pair collision time equals the brute-force first contact (random, grazing, growing pairs)") {
  rng gen(7);
  int hits = 0, misses = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Eigen::Vector3d r, v;
    for (int k = 0; k < 3; ++k) { r[k] = 4 * gen.uniform() - 2; v[k] = 2 * gen.uniform() - 1; }
    if (trial % 2 == 0) v -= r / r.norm();  // aim half of them roughly at each other
    const double sigma = 0.8 + 0.4 * gen.uniform();
    if (r.norm() <= sigma) continue;
    const double a = trial % 3 == 0 ? 0.3 * gen.uniform() : 0.0;
    const double t = collision_time(r, v, sigma, a);
    const double t_ref = brute_contact(r, v, sigma, a, 50.0);
    if (std::isinf(t_ref)) {
      // no contact within 50: the prediction must be later or never
      CHECK((std::isinf(t) || t > 49.9));
      ++misses;
    } else {
      CHECK(t == doctest::Approx(t_ref).epsilon(1e-9));
      ++hits;
    }
  }
  CHECK(hits > 50);
  CHECK(misses > 50);
  // grazing: impact parameter b = sigma (1 - eps) hits, b = sigma (1 + eps) misses
  for (double eps : {1e-4, 1e-7}) {
    const Eigen::Vector3d v(-1, 0, 0);
    const Eigen::Vector3d r_hit(5, 1 - eps, 0), r_miss(5, 1 + eps, 0);
    const double t_hit = collision_time(r_hit, v, 1.0, 0.0);
    CHECK(t_hit == doctest::Approx(5 - std::sqrt(1 - (1 - eps) * (1 - eps))).epsilon(1e-12));
    CHECK(std::isinf(collision_time(r_miss, v, 1.0, 0.0)));
  }
  // in contact (or overlapping by round-off): collide now if approaching, never if receding
  CHECK(collision_time(Eigen::Vector3d(1 - 1e-15, 0, 0), Eigen::Vector3d(-1, 0, 0), 1.0, 0.0) == 0.0);
  CHECK(std::isinf(collision_time(Eigen::Vector3d(1 - 1e-15, 0, 0), Eigen::Vector3d(1, 0, 0), 1.0, 0.0)));
  // growing spheres that separate slower than they grow meet again after -2B/A
  const double t_again = collision_time(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0.1, 0, 0), 1.0, 0.2);
  CHECK(t_again == doctest::Approx(brute_contact(Eigen::Vector3d(1 + 1e-9, 0, 0), Eigen::Vector3d(0.1, 0, 0), 1.0 + 1e-9, 0.2, 50)).epsilon(1e-6));
}

TEST_CASE("two spheres across the periodic boundary collide at the predicted time and bounce elastically") {
  // box 10 x 10 x 10; sphere 0 at x = 0.4 moving -x, sphere 1 at x = 9.6 moving +x: their
  // minimum-image gap is 0.8 - 1 ... start at separation 2.0 across the wall instead
  periodic_box<3> box(Eigen::Vector3d::Constant(10));
  positions_t<3, double> x(3, 2);
  x.col(0) << 1.0, 5, 5;
  x.col(1) << 9.0, 5.3, 5;
  hard_sphere_system<3> sys(box, x, {1.0, 1.0});
  edmd_parameters p;
  p.draw_velocities = false;
  edmd<3> md(sys, p);
  positions_t<3, double> v(3, 2);
  v.col(0) << -0.5, 0, 0;
  v.col(1) << 0.5, 0, 0;
  md.set_velocities(v);
  // r_01 = (2, -0.3, 0) under the minimum image, v_01 = (-1, 0, 0)
  const double t_expected = collision_time(Eigen::Vector3d(2, -0.3, 0), Eigen::Vector3d(-1, 0, 0), 1.0, 0.0);
  edmd_stop stop;
  stop.collisions = 1;
  const auto res = md.run(stop);
  CHECK(res.status == edmd_status::collisions_reached);
  CHECK(res.run.time == doctest::Approx(t_expected).epsilon(1e-13));
  const auto vel = md.velocities();
  CHECK(md.kinetic_energy() == doctest::Approx(0.25).epsilon(1e-14));
  CHECK(vel.rowwise().sum().norm() < 1e-15);
  CHECK(vel(0, 0) > 0);  // sphere 0 bounced back towards +x (through the wall)
}

TEST_CASE_TEMPLATE("NVE EDMD conserves energy and momentum to round-off over 1e5 collisions, never overlapping", T,
                   std::integral_constant<int, 2>, std::integral_constant<int, 3>) {
  constexpr int Dim = T::value;
  auto sys = random_hard_spheres<Dim>(pd_diameters(400, 3), Dim == 3 ? 0.45 : 0.65, 11);
  edmd<Dim> md(sys, {});
  const double k0 = md.kinetic_energy();
  const auto p0 = md.total_momentum();
  CHECK(p0.norm() < 1e-12);
  edmd_stop stop;
  stop.collisions = 100000;
  const auto res = md.run(stop);
  CHECK(res.status == edmd_status::collisions_reached);
  CHECK(std::abs(md.kinetic_energy() - k0) / k0 < 1e-12);
  CHECK(md.total_momentum().norm() < 1e-11);
  CHECK(res.min_gap_ratio >= 1 - 1e-12);
  CHECK(sys.min_gap_ratio() >= 1 - 1e-12);
  CHECK(res.run.cell_crossings > 0);
}

TEST_CASE("EDMD is time-reversible: reversed velocities after 5 collisions per particle bring every sphere back") {
  auto sys = random_hard_spheres<3>(pd_diameters(250, 5), 0.35, 21);
  edmd_parameters p;
  p.seed = 4;
  edmd<3> md(sys, p);
  const positions_t<3, double> x0 = sys.positions();
  edmd_stop stop;
  stop.collisions = 5 * 250 / 2;
  const auto fwd = md.run(stop);
  REQUIRE(fwd.status == edmd_status::collisions_reached);
  md.set_velocities(-md.velocities());
  edmd_stop back;
  back.time = fwd.run.time;
  const auto bwd = md.run(back);
  CHECK(bwd.status == edmd_status::time_reached);
  double worst = 0;
  for (index_type i = 0; i < sys.size(); ++i)
    worst = std::max(worst, sys.box().minimum_image((sys.positions().col(i) - x0.col(i)).eval()).norm());
  MESSAGE("max |x_back - x0| = " << worst << " after " << fwd.run.collisions << " collisions each way");
  CHECK(worst < 1e-8);
  CHECK(std::abs(double(bwd.run.collisions) - double(fwd.run.collisions)) <= 0);
}

namespace {

/// Runs `small` (3 cells per axis) and its 2x2x2 tiling (6 cells, minimum images) from the
/// same velocities for `time`; returns the largest distance between a sphere and its 8 copies.
double three_cells_against_tiling(hard_sphere_system<3> small, double time) {
  const double l = small.box().lengths()[0];
  REQUIRE(int(std::floor(l / (small.max_diameter() * (1 + 1e-6)))) == 3);
  const index_type n = small.size();
  positions_t<3, double> xt(3, 8 * n);
  std::vector<double> dt;
  for (int t = 0; t < 8; ++t) {
    const Eigen::Vector3d offset(l * (t & 1), l * ((t >> 1) & 1), l * ((t >> 2) & 1));
    for (index_type i = 0; i < n; ++i) xt.col(t * n + i) = small.positions().col(i) + offset;
    dt.insert(dt.end(), small.diameters().begin(), small.diameters().end());
  }
  hard_sphere_system<3> tiled(periodic_box<3>(Eigen::Vector3d::Constant(2 * l)), xt, dt);
  edmd<3> md_small(small, {});
  edmd_parameters still;
  still.draw_velocities = false;
  edmd<3> md_tiled(tiled, still);
  const positions_t<3, double> v = md_small.velocities();
  positions_t<3, double> vt(3, 8 * n);
  for (int t = 0; t < 8; ++t) vt.middleCols(t * n, n) = v;
  md_tiled.set_velocities(vt);
  edmd_stop stop;
  stop.time = time;
  const auto rs = md_small.run(stop), rt = md_tiled.run(stop);
  REQUIRE(rs.status == edmd_status::time_reached);
  REQUIRE(rt.status == edmd_status::time_reached);
  CHECK(rs.run.collisions > 2 * n);  // a few collisions per sphere
  CHECK(rt.run.collisions == 8 * rs.run.collisions);
  CHECK(rs.min_gap_ratio >= 1 - 1e-12);
  double worst = 0;
  for (int t = 0; t < 8; ++t)
    for (index_type i = 0; i < n; ++i)
      worst = std::max(worst, small.box().minimum_image((tiled.positions().col(t * n + i) - small.positions().col(i)).eval()).norm());
  MESSAGE("3-cell box against its 2x2x2 tiling: max |dx| = " << worst << " after " << rs.run.collisions << " collisions");
  return worst;
}

}  // namespace

TEST_CASE("EDMD in a box of 3 cells per axis follows the same spheres tiled 2x2x2 (6 cells, minimum images)") {
  // Along an axis of 3 cells the image of a neighbour comes from the cell offset, not from the
  // minimum image; the tiled box, 6 cells wide, takes minimum images. Periodic images move
  // alike, so the 8 copies of the small system must follow it collision for collision: dense PD
  // (short flights), and a dilute monodisperse gas, whose long flights are where the minimum
  // image would miss the collision of a pair up to 2 cell widths apart (the minimum image alone
  // lets the first of these gases overlap within 12 collisions). Flights of a few collisions
  // per sphere: beyond, chaos amplifies the round-off of the images' coordinates (1e-13 after
  // 2 collisions a sphere, 1e-10 after 5, 1e-6 after 12).
  CHECK(three_cells_against_tiling(random_hard_spheres<3>(pd_diameters(100, 9), 0.40, 17), 1.0) < 1e-9);
  for (std::uint64_t seed = 5; seed <= 8; ++seed) {
    CAPTURE(seed);
    CHECK(three_cells_against_tiling(random_hard_spheres<3>(std::vector<double>(8, 1.0), 0.0977, seed), 4.0) < 1e-8);
  }
}

TEST_CASE("Lubachevsky-Stillinger growth reaches the target packing fraction without overlap, in 2D and 3D") {
  auto s3 = random_hard_spheres<3>(pd_diameters(300, 8), 0.55, 3);
  CHECK(s3.packing_fraction() == doctest::Approx(0.55).epsilon(1e-12));
  CHECK(s3.min_gap_ratio() >= 1 - 1e-12);
  auto s2 = random_hard_spheres<2>(std::vector<double>(300, 1.0), 0.68, 3);
  CHECK(s2.packing_fraction() == doctest::Approx(0.68).epsilon(1e-12));
  CHECK(s2.min_gap_ratio() >= 1 - 1e-12);
}

TEST_CASE("the event calendar keeps heap order through random updates") {
  binary_heap_calendar<> cal;
  cal.reset(200);
  rng gen(2);
  for (int s = 0; s < 5000; ++s) {
    cal.update(static_cast<index_type>(gen.below(200)), gen.uniform());
    if (s % 97 == 0) REQUIRE(cal.valid());
  }
  double smallest = 2;
  for (index_type i = 0; i < 200; ++i) smallest = std::min(smallest, cal.time_of(i));
  CHECK(cal.top_time() == smallest);
}

TEST_CASE("bad EDMD input names the value") {
  positions_t<3, double> x(3, 2);
  x.col(0) << 1, 1, 1;
  x.col(1) << 1.5, 1, 1;
  hard_sphere_system<3> sys(periodic_box<3>(Eigen::Vector3d::Constant(10)), x, {1.0, 1.0});
  CHECK_THROWS_AS(edmd<3>(sys, {}), invalid_input);  // overlap
  x.col(1) << 5, 5, 5;
  hard_sphere_system<3> small(periodic_box<3>(Eigen::Vector3d::Constant(3)), x, {1.0, 1.0});
  CHECK_THROWS_WITH_AS(edmd<3>(small, {}), doctest::Contains("fewer than 3 cells"), invalid_input);  // 2 cells
  edmd_parameters bad;
  bad.temperature = -1;
  hard_sphere_system<3> ok(periodic_box<3>(Eigen::Vector3d::Constant(10)), x, {1.0, 1.0});
  CHECK_THROWS_AS(edmd<3>(ok, bad), invalid_input);
}
