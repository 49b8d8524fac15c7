// Lees-Edwards (sheared periodic) boundaries. The image lattice of a box at strain gamma has the
// tilt vector (gamma L_g) e_x + L_g e_g; subtracting L_x from the tilt maps the lattice onto
// itself, so the physics is periodic in gamma with period L_x / L_g. Pinned here: integer strains
// of a cubic box are the unsheared box, gamma + 1 is gamma, zero strain is periodic_box,
// minimum_image is the nearest image (against a brute-force search over image shifts), the
// reduced tilt lies in [-L_x/2, L_x/2) and is congruent to gamma L_g, and min_width() is the
// narrowest cell width over that whole tilt range.

#include <doctest/doctest.h>

#include "support/cases.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>
#include "support/scalars.hpp"

using namespace jt;

namespace {

template <class S>
S eps() {
  return std::numeric_limits<S>::epsilon();
}

template <int Dim, class S>
std::vector<vector_t<Dim, S>> box_shapes() {
  if constexpr (Dim == 2)
    return {vector_t<2, S>(10, 10), vector_t<2, S>(S(8.25), S(13.5)), vector_t<2, S>(S(13.1), S(6.7))};
  else
    return {vector_t<3, S>(10, 10, 10), vector_t<3, S>(S(7.1), S(9.1), S(11.5)), vector_t<3, S>(S(12.2), S(8), S(6.1))};
}

/// h: its columns are the images of the unit fractional vectors (the reduced cell).
template <class Box>
auto cell_matrix(const Box& box) {
  using S = typename Box::scalar_type;
  matrix_t<Box::dim, S> h;
  for (int k = 0; k < Box::dim; ++k) h.col(k) = box.cartesian(vector_t<Box::dim, S>::Unit(k));
  return h;
}

/// The shortest of v - h n over all integer shifts n in [-2, 2]^Dim.
template <int Dim, class S>
vector_t<Dim, S> brute_force_image(const matrix_t<Dim, S>& h, const vector_t<Dim, S>& v) {
  vector_t<Dim, S> best = v;
  std::array<int, Dim> n;
  n.fill(-2);
  while (true) {
    vector_t<Dim, S> shift = vector_t<Dim, S>::Zero();
    for (int k = 0; k < Dim; ++k) shift += S(n[k]) * h.col(k);
    const vector_t<Dim, S> c = v - shift;
    if (c.squaredNorm() < best.squaredNorm()) best = c;
    int k = 0;
    while (k < Dim && ++n[k] > 2) n[k++] = -2;
    if (k == Dim) break;
  }
  return best;
}

template <int Dim, class S>
vector_t<Dim, S> random_in_ball(rng& gen, S radius) {
  vector_t<Dim, S> u;
  do {
    for (int k = 0; k < Dim; ++k) u[k] = S(2 * gen.uniform() - 1);
  } while (u.squaredNorm() > 1 || u.squaredNorm() == 0);
  return radius * u;
}

/// v - image must be a lattice vector: h^-1 (v - image) has integer entries (to rounding).
template <int Dim, class S>
S distance_from_lattice(const matrix_t<Dim, S>& h, const vector_t<Dim, S>& diff) {
  using std::abs;
  using std::round;
  const vector_t<Dim, S> n = h.inverse() * diff;
  S worst = 0;
  for (int k = 0; k < Dim; ++k) worst = std::max(worst, abs(n[k] - round(n[k])));
  return worst;
}

template <class Box>
void check_minimum_image(const Box& box, std::uint64_t seed) {
  using S = typename Box::scalar_type;
  constexpr int Dim = Box::dim;
  const matrix_t<Dim, S> h = cell_matrix(box);
  const S w = box.min_width();
  const S tol = 64 * eps<S>() * box.lengths().maxCoeff();
  rng gen(seed);
  int mismatches = 0, not_lattice = 0;
  for (int t = 0; t < 1500; ++t) {
    // a separation whose nearest image is shorter than min_width()/2 (some right at the edge),
    // seen through a random image shift of up to two cells in every lattice direction
    const S radius = t % 5 == 0 ? S(0.4999) * w : S(0.5) * w * S(gen.uniform());
    const vector_t<Dim, S> d = random_in_ball<Dim, S>(gen, radius);
    vector_t<Dim, S> v = d;
    for (int k = 0; k < Dim; ++k) v += S(static_cast<int>(gen.below(5)) - 2) * h.col(k);
    const vector_t<Dim, S> mi = box.minimum_image(v);
    const vector_t<Dim, S> bf = brute_force_image<Dim, S>(h, v);
    if ((mi - bf).cwiseAbs().maxCoeff() > tol || (mi - d).cwiseAbs().maxCoeff() > tol) {
      if (++mismatches <= 3) {
        CAPTURE(v.transpose());
        CAPTURE(mi.transpose());
        CAPTURE(bf.transpose());
        CHECK((mi - bf).cwiseAbs().maxCoeff() <= tol);
      }
    }
    // arbitrary separations (any length): the result is always an image of the input
    vector_t<Dim, S> any;
    for (int k = 0; k < Dim; ++k) any[k] = S(6 * gen.uniform() - 3) * box.lengths()[k];
    if (distance_from_lattice<Dim, S>(h, any - box.minimum_image(any)) > 1e-12) ++not_lattice;
  }
  CHECK(mismatches == 0);
  CHECK(not_lattice == 0);
}

}  // namespace

TEST_CASE_TEMPLATE("minimum_image is the nearest image for separations shorter than min_width()/2", S, JT_SCALARS) {
  const std::vector<S> strains = {S(0), S(0.3), S(0.49), S(0.5), S(0.51), S(-0.5), S(-0.49), S(1), S(7.3), S(-7.3)};
  std::uint64_t seed = 1;
  for (const auto& l : box_shapes<2, S>())
    for (S g : strains) {
      CAPTURE(l.transpose());
      CAPTURE(g);
      check_minimum_image(lees_edwards_box<2, S>(l, g), ++seed);
    }
  for (const auto& l : box_shapes<3, S>())
    for (S g : strains) {
      CAPTURE(l.transpose());
      CAPTURE(g);
      check_minimum_image(lees_edwards_box<3, S>(l, g), ++seed);
    }
  for (const auto& l : box_shapes<2, S>()) check_minimum_image(periodic_box<2, S>(l), ++seed);
  for (const auto& l : box_shapes<3, S>()) check_minimum_image(periodic_box<3, S>(l), ++seed);
}

namespace {

template <int Dim, class S>
void check_tilt(const vector_t<Dim, S>& l, S gamma) {
  using std::abs;
  using std::round;
  const lees_edwards_box<Dim, S> box(l, gamma);
  const S lx = l[0], lg = l[Dim - 1];
  const S t = box.tilt();
  CAPTURE(l.transpose());
  CAPTURE(gamma);
  CAPTURE(t / lx);
  CHECK(box.strain() == gamma);  // the accumulated strain is never reduced
  CHECK(t >= -lx / 2);
  CHECK(t < lx / 2);
  // congruent to gamma L_g modulo L_x
  const S n = (gamma * lg - t) / lx;
  CHECK(abs(n - round(n)) <= 64 * eps<S>() * (1 + abs(n)));
  // the unreduced affine matrix carries gamma L_g itself
  CHECK(box.affine_matrix()(0, Dim - 1) == gamma * lg);
  // the reduced cell and the unreduced lattice are the same lattice
  CHECK(distance_from_lattice<Dim, S>(cell_matrix(box), box.affine_matrix().col(Dim - 1)) <= 1e-12);
}

}  // namespace

TEST_CASE_TEMPLATE("the reduced tilt lies in [-L_x/2, L_x/2) and is congruent to gamma L_g", S, JT_SCALARS) {
  for (S g : {S(0), S(1e-3), S(0.3), S(0.49), S(0.5), S(-0.5), S(0.51), S(-0.51), S(3.2), S(7.3), S(-7.3)}) {
    for (const auto& l : box_shapes<2, S>()) check_tilt<2, S>(l, g);
    for (const auto& l : box_shapes<3, S>()) check_tilt<3, S>(l, g);
  }
  // accumulated by small steps, as AQS does: strain() keeps the total, tilt() stays reduced
  lees_edwards_box<3, S> box(vector_t<3, S>(10, 10, 10));
  for (int step = 0; step < 730; ++step) box.shear_by(S(0.01));
  CHECK(box.strain() == doctest::Approx(7.3).epsilon(1e-12));
  CHECK(box.tilt() == doctest::Approx(3.0).epsilon(1e-10));
  // isotropic rescaling keeps the strain and scales the tilt with the lengths
  const S t0 = box.tilt(), g0 = box.strain();
  box.scale_by(S(1.25));
  CHECK(box.strain() == g0);
  CHECK(box.tilt() == doctest::Approx(double(t0 * S(1.25))).epsilon(1e-12));
}

// At gamma = k + 1/2 in a cube the tilt gamma L sits exactly on the edge of the reduction
// interval; the rounding of t / L_x must not push the reduced tilt outside [-L_x/2, L_x/2).
TEST_CASE_TEMPLATE("the reduced tilt stays in [-L_x/2, L_x/2) at half-integer strains", S, JT_SCALARS) {
  int outside = 0, total = 0;
  for (int li = 1; li <= 300; ++li) {
    const S l = S(li) / S(7) + S(3);
    for (int k = -8; k <= 8; ++k) {
      const S g = S(k) + S(0.5);
      const lees_edwards_box<2, S> box(vector_t<2, S>(l, l), g);
      ++total;
      if (!(box.tilt() >= -l / 2 && box.tilt() < l / 2)) {
        if (++outside <= 3) {
          CAPTURE(l);
          CAPTURE(g);
          CAPTURE(box.tilt() / l);
          CAPTURE(box.tilt() + l / 2);  // how far below the lower end (negative: outside)
          CAPTURE(box.tilt() - l / 2);  // how far above the upper end (>= 0: outside)
          CHECK(box.tilt() >= -l / 2);
          CHECK(box.tilt() < l / 2);
        }
      }
    }
  }
  CAPTURE(total);
  CHECK(outside == 0);
}

namespace {

/// Widths of the reduced cell: the distances between opposite faces, 1 / |row k of h^-1|.
template <class Box>
typename Box::scalar_type narrowest_width(const Box& box) {
  using S = typename Box::scalar_type;
  using std::sqrt;
  const matrix_t<Box::dim, S> hinv = cell_matrix(box).inverse();
  S w = std::numeric_limits<S>::max();
  for (int k = 0; k < Box::dim; ++k) w = std::min(w, S(1) / sqrt(hinv.row(k).squaredNorm()));
  return w;
}

template <int Dim, class S>
void check_min_width(const vector_t<Dim, S>& l) {
  const S lx = l[0], lg = l[Dim - 1];
  S narrowest = std::numeric_limits<S>::max();
  const S reported = lees_edwards_box<Dim, S>(l, 0).min_width();
  CAPTURE(l.transpose());
  for (int k = -100; k <= 100; ++k) {
    const S t = lx / 2 * S(k) / 100;  // tilts across [-L_x/2, L_x/2], the end points included
    const lees_edwards_box<Dim, S> box(l, t / lg);
    CHECK(box.min_width() == reported);  // a property of the lengths, not of the strain
    const S w = narrowest_width(box);
    CHECK(w >= reported * (1 - 64 * eps<S>()));
    narrowest = std::min(narrowest, w);
  }
  CHECK(narrowest == doctest::Approx(double(reported)).epsilon(1e-13));
  CHECK(reported <= l.minCoeff());
}

}  // namespace

TEST_CASE_TEMPLATE("min_width is the narrowest cell width over the whole tilt range", S, JT_SCALARS) {
  for (const auto& l : box_shapes<2, S>()) check_min_width<2, S>(l);
  for (const auto& l : box_shapes<3, S>()) check_min_width<3, S>(l);
  // a long flow axis: the tilted width L_x L_g / |(L_x/2, L_g)| is the narrowest
  check_min_width<2, S>(vector_t<2, S>(30, 10));
  check_min_width<3, S>(vector_t<3, S>(30, 20, 10));
}

namespace {

#define JT_LE_CASES(D, S)                                                   \
  scene_case<D, S, harmonic, sizes_kind::bd, lees_edwards_box>,             \
      scene_case<D, S, hertzian, sizes_kind::pd, lees_edwards_box>
#define JT_ALL_LE_CASES \
  JT_LE_CASES(2, double), JT_LE_CASES(3, double) JT_IF_LONG_DOUBLE(JT_LE_CASES(2, long double), JT_LE_CASES(3, long double)) \
      JT_AND_QUAD(JT_LE_CASES, 3)

/// Energy, forces and virial of two scenes at the same positions, and how far apart they are.
template <class SceneA, class SceneB, class X>
void check_same_physics(SceneA& a, SceneB& b, const X& x, typename SceneA::scalar_type rel) {
  using S = typename SceneA::scalar_type;
  X fa, fb;
  const auto ea = a.evaluate(x, fa);
  const auto eb = b.evaluate(x, fb);
  REQUIRE(ea.contacts > 0);
  CHECK(ea.contacts == eb.contacts);
  using std::abs;
  CHECK(abs(ea.energy - eb.energy) <= rel * ea.energy);
  CHECK((fa - fb).cwiseAbs().maxCoeff() <= rel * (1 + fa.cwiseAbs().maxCoeff()));
  const S wscale = ea.virial.cwiseAbs().maxCoeff() + ea.virial.trace();
  CHECK((ea.virial - eb.virial).cwiseAbs().maxCoeff() <= rel * wscale);
}

}  // namespace

TEST_CASE_TEMPLATE("integer strains of a cubic box are the unsheared box: same energy, forces and stress", Case,
                   JT_ALL_LE_CASES) {
  using S = typename Case::scalar;
  const index_type n = Case::dim == 3 ? 120 : 80;
  fixture<Case> ref(n, S(0.8), 21, S(0));
  for (S g : {S(1), S(2), S(-3), S(5)}) {
    CAPTURE(g);
    fixture<Case> sheared(n, S(0.8), 21, g);  // same sizes and box lengths; positions of the strain-0 box
    REQUIRE(sheared.scene.box().lengths() == ref.scene.box().lengths());
    // t = g L_g is rounded; reducing it by n L_x in a fused multiply-add (-march=native) keeps
    // that rounding, so the reduced tilt is zero to an ulp of g L, and exactly zero unfused
    using std::abs;
    CHECK(abs(sheared.scene.box().tilt()) <= abs(g) * sheared.scene.box().lengths()[0] * eps<S>());
#ifndef __FMA__
    CHECK(sheared.scene.box().tilt() == S(0));
#endif
    CHECK(sheared.scene.box().strain() == g);
    check_same_physics(ref.scene, sheared.scene, ref.x, 16 * eps<S>());
    fixture<Case, all_pairs> brute(n, S(0.8), 21, g, all_pairs{});
    check_same_physics(ref.scene, brute.scene, ref.x, 64 * eps<S>());
  }
}

TEST_CASE_TEMPLATE("strain gamma + k equals strain gamma for integer k (cubic box, same positions)", Case,
                   JT_ALL_LE_CASES) {
  using S = typename Case::scalar;
  const index_type n = Case::dim == 3 ? 120 : 80;
  for (S g : {S(0.3), S(-0.45), S(0.5)}) {
    fixture<Case> ref(n, S(0.8), 33, g);
    for (int k : {1, -1, 7, -4}) {
      CAPTURE(g);
      CAPTURE(k);
      fixture<Case> shifted(n, S(0.8), 33, g + S(k));
      using std::abs;
      using std::round;
      // the reduced tilts agree modulo L_x to the rounding of gamma L_g (at gamma = 1/2 they may
      // land on opposite ends of the interval, which is the same lattice)
      const S lx = ref.scene.box().lengths()[0];
      const S dt = (shifted.scene.box().tilt() - ref.scene.box().tilt()) / lx;
      CHECK(abs(dt - round(dt)) <= 16 * eps<S>() * (1 + abs(S(k))));
      check_same_physics(ref.scene, shifted.scene, ref.x, 1e4 * eps<S>());
    }
  }
}

TEST_CASE_TEMPLATE("a Lees-Edwards box at zero strain is the periodic box", S, JT_SCALARS) {
  rng gen(3);
  for (const auto& l : box_shapes<3, S>()) {
    const lees_edwards_box<3, S> le(l);
    const periodic_box<3, S> pb(l);
    CHECK(le.volume() == pb.volume());
    CHECK(le.affine_matrix() == pb.affine_matrix());
    for (int t = 0; t < 500; ++t) {
      vector_t<3, S> v;
      for (int k = 0; k < 3; ++k) v[k] = S(5 * gen.uniform() - 2.5) * l[k];
      CHECK(le.minimum_image(v) == pb.minimum_image(v));
      CHECK(le.fractional(v) == pb.fractional(v));
      CHECK(le.cartesian(v) == pb.cartesian(v));
    }
  }
  for (const auto& l : box_shapes<2, S>()) {
    const lees_edwards_box<2, S> le(l);
    const periodic_box<2, S> pb(l);
    for (int t = 0; t < 500; ++t) {
      vector_t<2, S> v;
      for (int k = 0; k < 2; ++k) v[k] = S(5 * gen.uniform() - 2.5) * l[k];
      CHECK(le.minimum_image(v) == pb.minimum_image(v));
    }
  }
  // the same scene physics, through each neighbor policy
  using le_case = scene_case<3, S, harmonic, sizes_kind::pd, lees_edwards_box>;
  using pb_case = scene_case<3, S, harmonic, sizes_kind::pd, periodic_box>;
  fixture<le_case> a(150, S(0.8), 4);
  fixture<pb_case> b(150, S(0.8), 4);
  REQUIRE(a.x == b.x);
  check_same_physics(a.scene, b.scene, a.x, 16 * eps<S>());
  fixture<pb_case, cell_list<3>> c(150, S(0.8), 4, S(0), cell_list<3>{});
  check_same_physics(a.scene, c.scene, a.x, 64 * eps<S>());
  using le2_case = scene_case<2, S, hertzian, sizes_kind::bd, lees_edwards_box>;
  using pb2_case = scene_case<2, S, hertzian, sizes_kind::bd, periodic_box>;
  fixture<le2_case> a2(100, S(0.8), 5);
  fixture<pb2_case, all_pairs> b2(100, S(0.8), 5, S(0), all_pairs{});
  check_same_physics(a2.scene, b2.scene, a2.x, 64 * eps<S>());
}
