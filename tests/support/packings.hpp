#pragma once
// Fixtures for the minimizer and protocol tests: bidisperse harmonic packings (the paper's BD
// model) in a Lees-Edwards box with a Verlet list, the force tolerance each precision reaches,
// minimum-image comparisons of configurations that leave rattlers out, and a least-squares line.

#include <doctest/doctest.h>

#include "scalars.hpp"
#include <jampack/jampack.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

namespace jt {

using namespace jampack;

template <class S, int Dim = 3>
using bd_scene = scene<harmonic<S>, bidisperse<S>, lees_edwards_box<Dim, S>, verlet_list<Dim, S>>;

/// A scene and its positions.
template <class S, int Dim = 3>
struct packing {
  bd_scene<S, Dim> scene;
  positions_t<Dim, S> x;
};

/// N BD spheres (50:50, D = 1 and 1.4) placed uniformly at random at packing fraction phi: a
/// heavily overlapping start, not relaxed.
template <class S, int Dim = 3>
packing<S, Dim> random_bd_packing(index_type n, S phi, std::uint64_t seed) {
  auto p = random_packing<lees_edwards_box<Dim, S>>(bidisperse<S>(n), n, phi, seed);
  return {bd_scene<S, Dim>(harmonic<S>{}, std::move(p.sizes), std::move(p.box), verlet_list<Dim, S>(S(0.1))),
          std::move(p.x)};
}

/// The max-force tolerance each precision reaches on N <= 256 packings at phi ~ 0.7: the paper's
/// 1e-14 in double (a few ulps of the largest contact force, ~1e-2, times N), 1e-17 in x87
/// long double, whose epsilon is 2048 times smaller, and 1e-28 in quad (epsilon 1.9e-34).
template <class S>
double force_tolerance() {
  if constexpr (std::is_same_v<S, double>) return 1e-14;
  else if constexpr (std::is_same_v<S, long double>) return 1e-17;
  else return 1e-28;
}

/// A 3D BD packing of n spheres at phi = 0.70, relaxed by CG to the precision's tolerance.
template <class S>
packing<S> relaxed_packing(index_type n, std::uint64_t seed) {
  auto p = random_bd_packing<S>(n, S(0.70), seed);
  conjugate_gradient cg;
  REQUIRE(relax(p.scene, p.x, cg, max_force_below{force_tolerance<S>()}).relaxation.converged());
  return p;
}

/// The positions of 32 BD spheres placed at random at phi = 0.80 with seed k + 100, after at
/// most 2000 FIRE steps toward max |f| < 1e-12: a sample whose bits depend on every operation
/// (the tests of run_samples and run_samples_mpi).
inline std::vector<double> fire_relaxed_positions(int k) {
  auto p = random_bd_packing<double>(32, 0.80, std::uint64_t(k) + 100);
  energy_objective o(p.scene, p.x);
  fire_parameters fp;
  fp.max_iterations = 2000;
  (void)fire(fp).minimize(o, max_force_below{1e-12});
  return {p.x.data(), p.x.data() + p.x.size()};
}

/// A tolerance below the round-off floor of each precision (forces cannot get there).
template <class S>
double unreachable_tolerance() {
  if constexpr (std::is_same_v<S, double>) return 1e-20;
  else if constexpr (std::is_same_v<S, long double>) return 1e-23;
  else return 1e-40;
}

/// Largest minimum-image distance |a_i - b_i| over the particles i that `skip` does not mark.
template <class Box, class X>
typename Box::scalar_type max_displacement(const Box& box, const X& a, const X& b,
                                           const std::vector<bool>& skip = {}) {
  using S = typename Box::scalar_type;
  S worst = 0;
  for (Eigen::Index i = 0; i < a.cols(); ++i) {
    if (!skip.empty() && skip[static_cast<std::size_t>(i)]) continue;
    using std::sqrt;
    worst = std::max(worst, sqrt(box.minimum_image((a.col(i) - b.col(i)).eval()).squaredNorm()));
  }
  return worst;
}

/// Least-squares line y = intercept + slope x, and the largest |residual|.
template <class S>
struct line_fit {
  S slope = 0, intercept = 0, max_residual = 0;
};

template <class S>
line_fit<S> fit_line(const std::vector<S>& x, const std::vector<S>& y) {
  const S n = S(x.size());
  S mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= n;
  my /= n;
  S sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  line_fit<S> f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  for (std::size_t i = 0; i < x.size(); ++i) {
    using std::abs;
    f.max_residual = std::max(f.max_residual, abs(y[i] - f.intercept - f.slope * x[i]));
  }
  return f;
}

/// Relative difference |a - b| / |b|.
template <class S>
S relative(S a, S b) {
  using std::abs;
  return abs(a - b) / abs(b);
}

}  // namespace jt
