// Degenerate and extreme geometry (issue 14, item 4), in double, long double and quad:
// - a pair within 1e-15 (and within a few ulps) of contact: energy and force finite and within
//   the round-off of delta = 1 - r/D of the closed form, for harmonic, Hertzian and the power law
//   (run-time alpha 2.7, compile-time 7/2); beyond contact no force at all;
// - coincident particles: refused by scene::check_distinct naming the pair (their force has no
//   direction), and a relaxation started from them says non_finite, never "converged";
// - N = 2 and N = 3 overlapping spheres relax to touching, every pair at r >= D (1 - ftol);
// - a box just wider than 2 x (interaction range + skin): energy and forces equal a brute-force
//   sum over every periodic image, at rest and at a strain of 0.49;
// - size ratio 1:10 (a few D = 10 spheres among many D = 1): cell and Verlet lists give the
//   all-pairs energy and forces, and a 2D packing of it relaxes to the force tolerance.

#include <doctest/doctest.h>

#include "support/packings.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>
#include "support/scalars.hpp"

using namespace jt;

namespace {

template <class S>
S eps() {
  return std::numeric_limits<S>::epsilon();
}

/// The closed-form force magnitude of each potential at overlap delta (epsilon = D = 1).
template <class S, class Pot>
S force_at(S delta) {
  if constexpr (std::is_same_v<Pot, harmonic<S>>) return delta;  // linear: a rounded delta <= 0 pulls, by ulps
  if (!(delta > 0)) return 0;  // the others clamp delta at 0 before the root or pow
  else if constexpr (std::is_same_v<Pot, hertzian<S>>) return delta * sqrt(delta);
  else if constexpr (std::is_same_v<Pot, half_integer_power_law<S, 7>>) return delta * delta * sqrt(delta);
  else return pow(delta, S(27) / S(10) - 1);
}

template <class S, class Pot>
Pot make_potential() {
  if constexpr (std::is_same_v<Pot, power_law<S>>) return power_law<S>{S(1), S(27) / S(10)};
  else return Pot{};
}

/// Two unit spheres a distance r apart along x; the force on particle 0 against the closed form
/// at the delta the positions actually hold (1 - (x_1 - x_0), exact in S), within the spread of
/// the force over delta +- 4 ulps (the rounding of r^2, its root and 1/r in the pair loop).
template <class S, class Pot>
void check_pair_near_contact(S r) {
  scene s(make_potential<S, Pot>(), monodisperse<S>{}, periodic_box<3, S>::cube(S(125)), verlet_list<3, S>(S(0.1)));
  positions_t<3, S> x = positions_t<3, S>::Constant(3, 2, S(1));
  x(0, 1) = S(1) + r;
  const S delta = S(1) - (x(0, 1) - x(0, 0));
  positions_t<3, S> f;
  const auto e = s.evaluate(x, f);
  CAPTURE(double(r - 1));
  REQUIRE(isfinite(e.energy));
  REQUIRE(f.allFinite());
  CHECK(f(0, 1) == -f(0, 0));  // Newton's third law, bit for bit
  CHECK(f(1, 0) == 0);
  CHECK(f(2, 0) == 0);
  if (delta > 0) {
    const S lo = force_at<S, Pot>(delta - 4 * eps<S>()), hi = force_at<S, Pot>(delta + 4 * eps<S>());
    CHECK(-f(0, 0) >= lo);
    CHECK(-f(0, 0) <= hi);
  } else {  // at or beyond contact (r^2 >= D^2): not a contact, nothing at all
    CHECK(e.energy == 0);
    CHECK(f(0, 0) == 0);
    CHECK(e.contacts == 0);
  }
}

/// Every image n of the lattice within |n_k| <= 2 for every pair: the energy and forces that the
/// minimum image must give when the box is wider than twice the range.
template <class Scene>
std::pair<typename Scene::scalar_type, typename Scene::positions_type> brute_force_all_images(
    const Scene& sc, const typename Scene::positions_type& x) {
  using S = typename Scene::scalar_type;
  constexpr int d = Scene::dim;
  using V = vector_t<d, S>;
  matrix_t<d, S> h;
  for (int k = 0; k < d; ++k) h.col(k) = sc.box().cartesian(V::Unit(k));
  typename Scene::positions_type f = Scene::positions_type::Zero(d, x.cols());
  S energy = 0;
  const int images = d == 3 ? 125 : 25;
  for (index_type i = 0; i < x.cols(); ++i)
    for (index_type j = i + 1; j < x.cols(); ++j)
      for (int m = 0; m < images; ++m) {
        V n;
        int q = m;
        for (int k = 0; k < d; ++k, q /= 5) n[k] = S(q % 5 - 2);
        const V dij = x.col(i) - x.col(j) + h * n;
        const S r = sqrt(dij.squaredNorm()), dd = sc.dispersity().pair_diameter(i, j);
        if (!(r < dd)) continue;
        const auto pe = sc.potential().evaluate(r, dd);
        energy += pe.energy;
        f.col(i) += pe.force_over_r * dij;
        f.col(j) -= pe.force_over_r * dij;
      }
  return {energy, f};
}

template <class S, class Box>
void check_narrow_box(S side, S strain) {
  const index_type n = 12;
  Box box(vector_t<Box::dim, S>::Constant(side));
  if constexpr (ShearableBoundary<Box>) box.set_strain(strain);
  scene s(harmonic<S>{}, monodisperse<S>{}, box, verlet_list<Box::dim, S>(S(0.1)));
  const auto x = random_positions(s.box(), n, 9);
  REQUIRE_NOTHROW(s.check_distinct(x));
  positions_t<Box::dim, S> f;
  const S e = s.energy_and_forces(x, f);
  const auto [e_ref, f_ref] = brute_force_all_images(s, x);
  REQUIRE(e_ref > 0);  // 12 unit spheres in a box of side ~2.2: overlapped
  CHECK(abs(e - e_ref) <= 64 * eps<S>() * e_ref);
  CHECK((f - f_ref).cwiseAbs().maxCoeff() <= 64 * eps<S>() * f_ref.cwiseAbs().maxCoeff());
}

}  // namespace

TEST_CASE_TEMPLATE("a pair within 1e-15 of contact has the closed-form force to round-off, and none beyond contact", S,
                   JT_SCALARS) {
  std::vector<S> rs = {S(1) - S(1e-15), S(1) + S(1e-15), S(1), S(1) - eps<S>(), S(1) - 2 * eps<S>(),
                       S(1) - 8 * eps<S>(), S(1) + eps<S>()};
  for (S r : rs) {
    check_pair_near_contact<S, harmonic<S>>(r);
    check_pair_near_contact<S, hertzian<S>>(r);
    check_pair_near_contact<S, power_law<S>>(r);
    check_pair_near_contact<S, half_integer_power_law<S, 7>>(r);
  }
}

TEST_CASE_TEMPLATE("coincident particles are refused naming the pair, and a relaxation from them is non_finite", S,
                   JT_SCALARS) {
  scene s(harmonic<S>{}, bidisperse<S>(40), periodic_box<3, S>::cube(S(80)), verlet_list<3, S>(S(0.1)));
  auto x = random_positions(s.box(), 40, 4);
  CHECK_NOTHROW(s.check_distinct(x));
  x.col(17) = x.col(5);
  CHECK_THROWS_WITH_AS(s.check_distinct(x), doctest::Contains("particles 5 and 17 coincide (separation 0)"), invalid_input);
  // one period apart is the same point
  x.col(17) = x.col(5) + vector_t<3, S>(s.box().lengths()[0], 0, 0);
  CHECK_THROWS_WITH_AS(s.check_distinct(x), doctest::Contains("coincide"), invalid_input);
  // relax does not pay for that pass; the non-finite force of r = 0 then stops it, said as such
  auto y = x;
  y.col(17) = y.col(5);
  const auto rec = relax(s, y, fire{}, max_force_below{force_tolerance<S>()});
  CHECK(rec.relaxation.status == minimize_status::non_finite);
  CHECK_FALSE(rec.relaxation.converged());
  // One period apart, the generic loop's minimum image is exactly 0 again. The packed kernel
  // (a -march=native build) subtracts a ghost image fixed at the list build, x_j - L, whose
  // rounding leaves r ~ 1e-15: a finite force along that residual. Either the relaxation stops
  // as non_finite, or it converges with the pair pushed apart to contact.
  s.neighbors().invalidate();  // y's list saw no move of 17 (a period is no displacement)
  const auto rec2 = relax(s, x, fire{}, max_force_below{force_tolerance<S>()});
  if (std::string(s.kernel_name()) == "generic") {
    CHECK(rec2.relaxation.status == minimize_status::non_finite);
  } else if (rec2.relaxation.converged()) {
    CHECK(s.box().minimum_image((x.col(17) - x.col(5)).eval()).norm() >=
          (s.dispersity().diameter(5) + s.dispersity().diameter(17)) / 2 * (1 - S(1e-6)));
  } else {
    CHECK(rec2.relaxation.status == minimize_status::non_finite);
  }
}

TEST_CASE_TEMPLATE("two and three overlapping spheres relax to touching: converged, every pair at r >= D (1 - ftol)", S,
                   JT_SCALARS) {
  for (int n : {2, 3}) {
    CAPTURE(n);
    scene s(harmonic<S>{}, bidisperse<S>(n), periodic_box<3, S>::cube(S(64)), verlet_list<3, S>(S(0.1)));
    positions_t<3, S> x(3, n);
    x.col(0) << S(1), S(1), S(1);
    x.col(1) << S(1.9), S(1.2), S(1);  // overlaps the first
    if (n == 3) x.col(2) << S(1.5), S(1.8), S(1.3);
    const double ftol = force_tolerance<S>();
    const auto rec = relax(s, x, fire{}, max_force_below{ftol});
    CHECK(rec.relaxation.converged());
    CHECK(rec.relaxation.max_force <= S(ftol));
    for (index_type i = 0; i < n; ++i)
      for (index_type j = i + 1; j < n; ++j) {
        const S r = sqrt(s.box().minimum_image((x.col(i) - x.col(j)).eval()).squaredNorm());
        CHECK(r >= s.dispersity().pair_diameter(i, j) * (1 - S(ftol)));
      }
    CHECK(rec.observed.energy <= S(ftol) * S(ftol));
  }
}

TEST_CASE_TEMPLATE("a box just wider than 2 x (range + skin) gives the brute-force sum over all images", S, JT_SCALARS) {
  using std::sqrt;
  const S limit = 2 * (S(1) + S(0.1));
  check_narrow_box<S, periodic_box<3, S>>(limit * (1 + S(1e-9)), S(0));
  check_narrow_box<S, periodic_box<2, S>>(limit * (1 + S(1e-9)), S(0));
  // sheared: the narrowest width over all tilts is L / sqrt(5/4)
  check_narrow_box<S, lees_edwards_box<3, S>>(limit * sqrt(S(5) / S(4)) * (1 + S(1e-9)), S(0.49));
  check_narrow_box<S, lees_edwards_box<2, S>>(limit * sqrt(S(5) / S(4)) * (1 + S(1e-9)), S(-0.37));
}

TEST_CASE_TEMPLATE("size ratio 1:10: cell and Verlet lists give the all-pairs energy and forces", S, JT_SCALARS) {
  const index_type n = 1500;  // 1496 of D = 1, 4 of D = 10 (the last ones), phi = 0.31
  const bidisperse<S> sizes(n, S(1), S(10), 4.0 / 1500.0);
  REQUIRE(sizes.large_diameter() == 10);
  const periodic_box<3, S> box(vector_t<3, S>::Constant(S(21)));  // just above 2 x (10 + 0.1)
  scene all(harmonic<S>{}, sizes, box, all_pairs{});
  scene cells(harmonic<S>{}, sizes, box, cell_list<3>{});
  scene verlet(harmonic<S>{}, sizes, box, verlet_list<3, S>(S(0.1)));
  const auto x = random_positions(box, n, 21);
  positions_t<3, S> fa, fc, fv;
  const auto ea = all.evaluate(x, fa), ec = cells.evaluate(x, fc), ev = verlet.evaluate(x, fv);
  REQUIRE(ea.energy > 0);
  const S tol = 256 * eps<S>();
  CHECK(abs(ec.energy - ea.energy) <= tol * ea.energy);
  CHECK(abs(ev.energy - ea.energy) <= tol * ea.energy);
  CHECK(ec.contacts == ea.contacts);
  CHECK(ev.contacts == ea.contacts);
  const S fscale = fa.cwiseAbs().maxCoeff();
  CHECK((fc - fa).cwiseAbs().maxCoeff() <= tol * fscale);
  CHECK((fv - fa).cwiseAbs().maxCoeff() <= tol * fscale);
  CHECK(abs(ev.virial.trace() - ea.virial.trace()) <= tol * abs(ea.virial.trace()));
}

// not quad: a few thousand FIRE iterations of 294 disks, minutes in software arithmetic
TEST_CASE_TEMPLATE("size ratio 1:10 in 2D: two D = 10 disks among 292 D = 1 disks relax to the force tolerance", S,
                   JT_SCALARS_NOT_QUAD) {
  const index_type n = 294;
  const bidisperse<S> sizes(n, S(1), S(10), 2.0 / 294.0);
  const periodic_box<2, S> box(vector_t<2, S>::Constant(S(20.5)));  // phi = 0.92
  scene s(harmonic<S>{}, sizes, box, verlet_list<2, S>(S(0.1)));
  auto x = random_positions(box, n, 8);
  const double ftol = force_tolerance<S>();
  const auto rec = relax(s, x, fire{}, max_force_below{ftol});
  CHECK(rec.relaxation.converged());
  CHECK(rec.relaxation.max_force <= S(ftol));
  CHECK(rec.observed.energy > 0);  // above jamming at this ratio and phi
  CHECK(isfinite(rec.observed.pressure));
  // each large disk touches many small ones: about pi (10 + 1) / 1 of them at contact
  const auto pairs = contact_pairs(s, x);
  index_type large_contacts = 0;
  for (const auto& [i, j] : pairs) large_contacts += (i >= n - 2) + (j >= n - 2);
  CHECK(large_contacts >= 2 * 20);
}
