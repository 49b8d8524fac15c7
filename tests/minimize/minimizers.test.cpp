// FIRE, FIRE 2.0 and Polak-Ribiere conjugate gradient, each against the others and against
// minima solved by hand, in double and long double:
// - from one slightly perturbed jammed packing (3D BD, phi = 0.70, N = 64, 128, 256) all three
//   reach the force tolerance and the same minimum: energies within 1e-12, every non-rattler
//   within 1e-8 (minimum image);
// - an unjammed packing (phi = 0.50) ends converged with E = 0, P = 0, sigma = 0, no overlap;
// - two overlapping spheres end at their contact distance, moved apart along their line of
//   centres about a fixed midpoint; three collinear spheres keep the middle one exactly in
//   place; a compressed 2D triangular crystal returns to its lattice, whose energy
//   3N/2 (1 - a/D)^2 and pressure sqrt(3) (1 - a/D) / a are known in closed form;
// - every result's fields agree with the objective and with forces recomputed from scratch.

#include <doctest/doctest.h>

#include "support/packings.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>
#include "support/scalars.hpp"

using namespace jt;

namespace {

/// Calls f(minimizer) for FIRE, FIRE 2.0 and CG with their default parameters.
template <class F>
void for_each_minimizer(F&& f) {
  f(fire{});
  f(fire2{});
  f(conjugate_gradient{});
}

/// The result's fields agree with the objective and with a fresh evaluation at the final x.
template <class Scene, class Result, class Objective>
void check_result_fields(Scene& sc, const typename Scene::positions_type& x, const Result& r, const Objective& o,
                         double threshold) {
  using S = typename Scene::scalar_type;
  using std::abs;
  using std::sqrt;
  CHECK(r.iterations > 0);
  CHECK(r.force_evaluations > 0);
  CHECK(r.force_evaluations == o.evaluations());
  CHECK(r.force_evaluations >= r.iterations);  // each iteration evaluates at least once
  CHECK(r.value == o.value());
  typename Scene::positions_type f;
  const S e = sc.energy_and_forces(x, f);
  const S eps = std::numeric_limits<S>::epsilon();
  CHECK(abs(r.value - e) <= 64 * eps * (abs(e) + std::numeric_limits<S>::min()));
  const S fmax = f.size() ? f.cwiseAbs().maxCoeff() : S(0);
  const S scale = 64 * eps * (1 + f.cwiseAbs().sum());  // forces sum compensated contributions
  CHECK(abs(r.max_force - fmax) <= scale);
  CHECK(abs(r.rms_force - sqrt(f.squaredNorm() / S(f.size()))) <= scale);
  long balanced = 0;
  for (Eigen::Index i = 0; i < f.cols(); ++i) balanced += f.col(i).norm() <= S(threshold) ? 1 : 0;
  CHECK(r.balanced_fraction == doctest::Approx(double(balanced) / double(f.cols())).epsilon(1e-12));
  CHECK(r.pressure_error == 0);  // energy objectives have no pressure target
}

}  // namespace

// not quad: three relaxations of N = 128 to quad's tolerance take over three minutes
TEST_CASE_TEMPLATE("fire, fire2 and cg bring one perturbed jammed packing to tolerance and to the same minimum", S,
                   JT_SCALARS_NOT_QUAD) {
  const double tol = force_tolerance<S>();
  for (index_type n : {64, 128, 256}) {
    CAPTURE(n);
    auto p = random_bd_packing<S>(n, S(0.70), 5);
    {
      conjugate_gradient cg;
      energy_objective o(p.scene, p.x);
      REQUIRE(cg.minimize(o, max_force_below{tol}).converged());
    }
    // the common start: the relaxed packing, every coordinate moved by up to 1e-3
    positions_t<3, S> x0 = p.x;
    rng gen(17);
    for (Eigen::Index k = 0; k < x0.size(); ++k) x0.data()[k] += S(1e-3) * S(2 * gen.uniform() - 1);

    std::vector<positions_t<3, S>> finals;
    std::vector<S> energies;
    std::vector<const char*> names;
    for_each_minimizer([&](auto minimizer) {
      const std::string name = minimizer.name();
    CAPTURE(name);
      auto sc = p.scene;
      positions_t<3, S> x = x0;
      energy_objective o(sc, x);
      const auto r = minimizer.minimize(o, max_force_below{tol});
      CHECK(r.status == minimize_status::converged);
      CHECK(r.max_force <= S(tol));
      CHECK(r.value / S(n) > S(1e-6));  // jammed: the minimum carries energy
      check_result_fields(sc, x, r, o, tol);
      finals.push_back(x);
      energies.push_back(r.value);
      names.push_back(minimizer.name());
    });
    REQUIRE(finals.size() == 3);
    // rattlers sit anywhere in their cages (no force holds them): compare the others only
    auto sc = p.scene;
    const auto contacts = contact_numbers(sc, finals[2]);
    REQUIRE(contacts.non_rattlers > n / 2);
    // the perturbation has to be undone for the comparison to mean anything
    CHECK(max_displacement(sc.box(), x0, finals[2], contacts.is_rattler) > S(1e-5));
    for (std::size_t a = 0; a < 2; ++a) {
      CAPTURE(names[a]);
      CHECK(relative(energies[a], energies[2]) < S(1e-12));
      CHECK(max_displacement(sc.box(), finals[a], finals[2], contacts.is_rattler) < S(1e-8));
    }
  }
}

TEST_CASE_TEMPLATE("an unjammed packing relaxes to zero energy, pressure and shear stress and ends converged", S, JT_SCALARS) {
  const index_type n = 64;
  const auto start = random_bd_packing<S>(n, S(0.50), 5);
  for_each_minimizer([&](auto minimizer) {
    const std::string name = minimizer.name();
    CAPTURE(name);
    auto p = start;
    energy_objective o(p.scene, p.x);
    const auto r = minimizer.minimize(o, max_force_below{force_tolerance<S>()});
    CHECK(r.status == minimize_status::converged);  // not stalled: zero forces are reached exactly
    CHECK(r.value == 0);
    CHECK(r.max_force == 0);
    check_result_fields(p.scene, p.x, r, o, force_tolerance<S>());
    const auto m = measure(p.scene, p.x);
    CHECK(m.energy == 0);
    CHECK(m.pressure == 0);
    CHECK(m.shear_stress == 0);
    CHECK(m.contacts.contacts == 0);
    // brute force over all pairs: no two spheres overlap
    S closest = std::numeric_limits<S>::infinity();
    for (index_type i = 0; i < n; ++i)
      for (index_type j = i + 1; j < n; ++j) {
        using std::sqrt;
        const S r_ij = sqrt(p.scene.box().minimum_image((p.x.col(i) - p.x.col(j)).eval()).squaredNorm());
        closest = std::min(closest, r_ij / p.scene.dispersity().pair_diameter(i, j));
      }
    CHECK(closest >= 1);
  });
}

namespace {

template <int Dim, class S>
using mono_scene = scene<harmonic<S>, monodisperse<S>, periodic_box<Dim, S>, all_pairs>;

}  // namespace

TEST_CASE_TEMPLATE("two overlapping spheres end at contact, apart along their line of centres about a fixed midpoint", S,
                   JT_SCALARS) {
  using std::abs;
  using std::sqrt;
  const S tol = S(force_tolerance<S>());
  for_each_minimizer([&](auto minimizer) {
    const std::string name = minimizer.name();
    CAPTURE(name);
    mono_scene<3, S> sc(harmonic<S>{}, {}, periodic_box<3, S>::cube(1000));
    positions_t<3, S> x(3, 2);
    x.col(0) << 5, 5, 5;
    x.col(1) << S(5.3), S(5.4), 5;  // r = 0.5 along (0.6, 0.8, 0): overlap 1/2
    const vector_t<3, S> mid0 = (x.col(0) + x.col(1)) / 2;
    energy_objective o(sc, x);
    const auto r = minimizer.minimize(o, max_force_below{double(tol)});
    CHECK(r.status == minimize_status::converged);
    check_result_fields(sc, x, r, o, double(tol));
    const vector_t<3, S> d = x.col(1) - x.col(0);
    const S dist = d.norm();
    // |f| = eps/D (1 - r/D) with eps = D = 1; its largest component is 0.8 |f| <= tol
    CHECK(dist >= 1 - tol / S(0.8) * (1 + S(1e-6)));
    CHECK(dist < 2);  // they may coast past contact (nothing pulls them back), but not run away
    CHECK(abs(r.value - (dist < 1 ? (1 - dist) * (1 - dist) / 2 : S(0))) <= 8 * std::numeric_limits<S>::epsilon());
    CHECK(abs(r.max_force - (dist < 1 ? S(0.8) * (1 - dist) : S(0))) <= 8 * std::numeric_limits<S>::epsilon());
    // equal and opposite forces: the midpoint stays, the motion is along the line of centres
    CHECK(((x.col(0) + x.col(1)) / 2 - mid0).cwiseAbs().maxCoeff() <= S(1e-12));
    CHECK(abs(d[0] / dist - S(0.6)) <= S(1e-12));
    CHECK(abs(d[1] / dist - S(0.8)) <= S(1e-12));
    CHECK(d[2] == 0);
  });
}

TEST_CASE_TEMPLATE("three collinear overlapping spheres: the middle one stays exactly in place, both gaps open to contact",
                   S, JT_SCALARS) {
  const S tol = S(force_tolerance<S>());
  for_each_minimizer([&](auto minimizer) {
    const std::string name = minimizer.name();
    CAPTURE(name);
    mono_scene<3, S> sc(harmonic<S>{}, {}, periodic_box<3, S>::cube(1000));
    positions_t<3, S> x(3, 3);
    // x = 6 -/+ 0.8 and every position the outer spheres reach lie in [4, 8), one binade whose
    // grid is symmetric about 6: the two overlaps stay equal to the bit, the forces on the middle
    // sphere cancel exactly at every step, and it must not move by a single ulp
    x.col(0) << S(6) - S(0.8), 5, 5;
    x.col(1) << 6, 5, 5;
    x.col(2) << S(6) + S(0.8), 5, 5;
    energy_objective o(sc, x);
    const auto r = minimizer.minimize(o, max_force_below{double(tol)});
    CHECK(r.status == minimize_status::converged);
    check_result_fields(sc, x, r, o, double(tol));
    CHECK(x(0, 1) == 6);
    CHECK(x.row(1).cwiseEqual(S(5)).all());
    CHECK(x.row(2).cwiseEqual(S(5)).all());
    const S left = x(0, 1) - x(0, 0), right = x(0, 2) - x(0, 1);
    CHECK(left == right);
    CHECK(left >= 1 - tol * (1 + S(1e-6)));
    CHECK(left < S(1.9));  // coasting past contact is allowed; the outer spheres stay in [4, 8)
    const S expected = left < 1 ? (1 - left) * (1 - left) : S(0);  // two pairs of (1 - r)^2 / 2
    using std::abs;
    CHECK(abs(r.value - expected) <= 8 * std::numeric_limits<S>::epsilon());
  });
}

TEST_CASE_TEMPLATE("a perturbed compressed triangular crystal returns to the lattice energy and pressure known in closed form",
                   S, JT_SCALARS) {
  // nx x ny triangular lattice of unit disks at spacing a = 0.9 in a periodic box of
  // nx a by ny a sqrt(3)/2: each disk overlaps its six neighbours by 1 - a, so
  //   U = 3N (1 - a)^2 / 2,   P = (1 / 2V) sum_pairs f r = sqrt(3) (1 - a) / a,
  // and second neighbours (a sqrt(3) = 1.56) do not touch. The lattice is the stable minimum
  // of the compressed crystal; a small perturbation must relax back to it (up to a translation).
  using std::abs;
  using std::sqrt;
  const int nx = 6, ny = 6;
  const index_type n = nx * ny;
  const S a = S(0.9), h = a * sqrt(S(3)) / 2;
  periodic_box<2, S> box(vector_t<2, S>(nx * a, ny * h));
  positions_t<2, S> lattice(2, n);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) lattice.col(j * nx + i) << (S(i) + S(j % 2) / 2) * a, S(j) * h;
  const S u_exact = S(3 * n) * (1 - a) * (1 - a) / 2;
  const S p_exact = sqrt(S(3)) * (1 - a) / a;
  for_each_minimizer([&](auto minimizer) {
    const std::string name = minimizer.name();
    CAPTURE(name);
    mono_scene<2, S> sc(harmonic<S>{}, {}, box);
    positions_t<2, S> x = lattice;
    rng gen(3);
    for (Eigen::Index k = 0; k < x.size(); ++k) x.data()[k] += S(0.02) * S(2 * gen.uniform() - 1);
    REQUIRE(sc.energy(x) > u_exact * (1 + S(1e-4)));  // the perturbation costs energy
    energy_objective o(sc, x);
    const double tol = force_tolerance<S>();
    const auto r = minimizer.minimize(o, max_force_below{tol});
    CHECK(r.status == minimize_status::converged);
    check_result_fields(sc, x, r, o, tol);
    CHECK(relative(r.value, u_exact) < S(1e-12));
    CHECK(relative(measure(sc, x).pressure, p_exact) < S(1e-12));
    // every disk back on the lattice after removing the mean displacement
    const vector_t<2, S> shift = (x - lattice).rowwise().mean();
    positions_t<2, S> back = x;
    back.colwise() -= shift;
    CHECK(max_displacement(box, back, lattice) < S(1e-10));
  });
}
