// Hard-sphere Monte Carlo with local moves, in double and long double:
// - it never creates an overlap: 100 BD spheres at phi = 0.363 (the paper's equilibration
//   density), checked by brute force every 100 sweeps and by the soft energy, which is exactly 0
//   without overlaps;
// - an overlapping start, a step <= 0 or a box narrower than two diameters is rejected;
// - detailed balance on two spheres: with every pair separation equally likely outside contact,
//   the minimum-image distance r in [D, L/2] has density proportional to r^(d-1) (the surface of
//   the sphere of radius r, whole inside the cell for r <= L/2); its histogram passes a
//   chi-square test against that law, and fails against a wrong one, in 2D and 3D.

#include <doctest/doctest.h>

#include "support/packings.hpp"

#include <cmath>
#include <limits>
#include <vector>
#include "support/scalars.hpp"

using namespace jt;

// not quad: the MC sampling takes 25-40 s in software arithmetic
TEST_CASE_TEMPLATE("hard-sphere MC at phi = 0.363 never creates an overlap", S, JT_SCALARS_NOT_QUAD) {
  const index_type n = 100;
  auto p = random_bd_packing<S>(n, S(0.363), 4);
  conjugate_gradient cg;
  REQUIRE(remove_overlaps(p.scene, p.x, cg, max_force_below{force_tolerance<S>()}, S(0.363)));
  const positions_t<3, S> x0 = p.x;
  hard_sphere_mc mc(p.scene.box(), p.scene.dispersity(), p.x, 12);
  REQUIRE(mc.min_gap_ratio() >= 1);
  mc.run(100, true);  // tune the step towards 40% acceptance
  mc.reset_statistics();
  for (int block = 0; block < 10; ++block) {
    mc.run(100);
    CAPTURE(block);
    REQUIRE(mc.min_gap_ratio() >= 1);
  }
  CHECK(mc.statistics().trials == 1000 * n);
  CHECK(mc.statistics().acceptance() > 0.2);  // the moves were real, not all refused
  CHECK(mc.statistics().acceptance() < 0.7);
  // the spheres wandered far from the start (mean displacement above a small diameter)
  S mean = 0;
  for (index_type i = 0; i < n; ++i) mean += (p.x.col(i) - x0.col(i)).norm() / S(n);
  CHECK(mean > 1);
  // the soft-sphere energy is exactly 0 without overlaps, and no pair is in contact
  p.scene.neighbors().invalidate();
  CHECK(p.scene.energy(p.x) == 0);
  CHECK(contact_numbers(p.scene, p.x).contacts == 0);
}

TEST_CASE_TEMPLATE("hard-sphere MC rejects an overlapping start, a step <= 0 and a box narrower than two diameters", S,
                   JT_SCALARS) {
  periodic_box<3, S> box = periodic_box<3, S>::cube(125);
  const monodisperse<S> sizes;
  positions_t<3, S> x(3, 2);
  x.col(0) << 1, 1, 1;
  x.col(1) << S(1.5), 1, 1;  // r = 0.5 < D = 1
  CHECK_THROWS_WITH_AS(hard_sphere_mc(box, sizes, x, 1), doctest::Contains("overlap at particle"), invalid_input);
  x(0, 0) = S(0.2);
  x(0, 1) = S(3.9);  // x_1 - x_0 = 3.7, whose minimum image 1.3 (across the boundary) is > D
  CHECK_NOTHROW(hard_sphere_mc(box, sizes, x, 1));
  x(0, 1) = S(4.7);  // minimum image of 4.5 is 0.5: an overlap across the boundary
  CHECK_THROWS_AS(hard_sphere_mc(box, sizes, x, 1), invalid_input);
  x(0, 1) = S(2.5);
  CHECK_THROWS_WITH_AS(hard_sphere_mc(box, sizes, x, 1, S(0)), doctest::Contains("displacement is 0"), invalid_input);
  CHECK_THROWS_WITH_AS(hard_sphere_mc(box, sizes, x, 1, S(-0.1)), doctest::Contains("-0.1"), invalid_input);
  periodic_box<3, S> narrow = periodic_box<3, S>::cube(S(1.9) * S(1.9) * S(1.9));
  positions_t<3, S> y = positions_t<3, S>::Zero(3, 1);
  CHECK_THROWS_WITH_AS(hard_sphere_mc(narrow, sizes, y, 1), doctest::Contains("twice the largest diameter"), invalid_input);
  // an overlapping random BD start at phi = 0.363
  auto p = random_bd_packing<S>(100, S(0.363), 4);
  CHECK_THROWS_AS(hard_sphere_mc(p.scene.box(), p.scene.dispersity(), p.x, 1), invalid_input);
}

namespace {

/// Chi-square statistic of a histogram of r on [lo, hi] in equal bins against the density
/// proportional to r^power.
inline double chi_square(const std::vector<long>& h, double lo, double hi, double power) {
  long total = 0;
  for (long c : h) total += c;
  const double bins = double(h.size());
  auto cdf = [&](double r) { return jt::pow(r, power + 1) - jt::pow(lo, power + 1); };
  double chi2 = 0;
  for (std::size_t b = 0; b < h.size(); ++b) {
    const double a = lo + (hi - lo) * double(b) / bins, c = lo + (hi - lo) * double(b + 1) / bins;
    const double expected = double(total) * (cdf(c) - cdf(a)) / cdf(hi);
    chi2 += (double(h[b]) - expected) * (double(h[b]) - expected) / expected;
  }
  return chi2;
}

/// Upper quantile of the chi-square law with k degrees of freedom at the standard-normal
/// quantile z, by the Wilson-Hilferty cube-root approximation (within 1% for k >= 10).
inline double chi_square_quantile(double k, double z) {
  const double s = 2.0 / (9.0 * k);
  return k * jt::pow(1 - s + z * jt::sqrt(s), 3);
}

template <int Dim, class S>
void check_two_sphere_distance_law(double delta, int thin, long samples, std::uint64_t seed) {
  CAPTURE(Dim);
  CAPTURE(delta);
  const S length = 5, diameter = 1;
  const periodic_box<Dim, S> box(vector_t<Dim, S>::Constant(length));
  const monodisperse<S> sizes;
  positions_t<Dim, S> x = positions_t<Dim, S>::Zero(Dim, 2);
  x(0, 1) = 2;
  hard_sphere_mc mc(box, sizes, x, seed, S(delta));
  const int bins = 20;
  std::vector<long> h(bins, 0);
  for (long s = 0; s < samples; ++s) {
    for (int t = 0; t < thin; ++t) mc.sweep();
    using std::sqrt;
    const S r = sqrt(box.minimum_image((x.col(0) - x.col(1)).eval()).squaredNorm());
    REQUIRE(r >= diameter);
    if (r >= length / 2) continue;
    int b = static_cast<int>(double((r - diameter) / (length / 2 - diameter)) * bins);
    ++h[static_cast<std::size_t>(std::min(b, bins - 1))];
  }
  long inside = 0;
  for (long c : h) inside += c;
  CHECK(inside > samples / 3);  // r <= L/2 holds the bulk of the distribution
  // 19 degrees of freedom; p = 1e-4 (z = 3.719) leaves a fixed-seed test no room for chance
  const double critical = chi_square_quantile(bins - 1, 3.719);
  const double chi2 = chi_square(h, double(diameter), double(length) / 2, Dim - 1);
  CAPTURE(chi2);
  CAPTURE(critical);
  CHECK(chi2 < critical);
  // the test has power: the law of the other dimension is rejected by far
  CHECK(chi_square(h, double(diameter), double(length) / 2, Dim == 3 ? 1 : 2) > 10 * critical);
}

}  // namespace

// not quad: the MC sampling takes 25-40 s in software arithmetic
TEST_CASE_TEMPLATE("two hard spheres sample their distance with density r^(d-1): detailed balance, 2D and 3D", S, JT_SCALARS_NOT_QUAD) {
  // delta = L/2 proposes a point uniform over the whole cell, so successive samples are nearly
  // independent (only refusals repeat a state); delta = 0.6 is a local move, thinned to one
  // sample per 10 sweeps
  check_two_sphere_distance_law<3, S>(2.5, 1, 200000, 1);
  check_two_sphere_distance_law<2, S>(2.5, 1, 200000, 2);
  check_two_sphere_distance_law<3, S>(0.6, 10, 50000, 3);
  check_two_sphere_distance_law<2, S>(0.6, 10, 50000, 4);
}
