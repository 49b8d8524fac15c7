// Neighbor policies against brute force. A neighbor policy may visit extra pairs but never miss
// one: through scene::for_each_interacting_pair, cell_list and verlet_list (skins 0, 0.1, 0.4)
// must give exactly the set of pairs (i, j) with r_ij < D_ij that all_pairs gives, and the same
// energy, forces and virial to rounding. Checked on pairs built at D_ij (1 -/+ 1e-12) across
// periodic and sheared boundaries, and on dense random packings after random moves smaller and
// larger than half the skin, affine shear steps that carry the tilt through its flip at
// gamma = 1/2, and isotropic compression and expansion; in 2D and 3D, double and long double.
// The Verlet list's bookkeeping is pinned too: it rebuilds once a particle has moved more than
// half the skin, not for smaller moves, and after invalidate() or a change of sizes.

#include <doctest/doctest.h>

#include "support/cases.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string_view>
#include <utility>
#include <vector>

using namespace jt;

namespace {

template <int Dim, class S, sizes_kind K>
struct nb_case {
  static constexpr int dim = Dim;
  using scalar = S;
  static constexpr sizes_kind kind = K;
};

#define JT_NB_CASES(D, S) nb_case<D, S, sizes_kind::bd>, nb_case<D, S, sizes_kind::pd>
#define JT_ALL_NB_CASES                                                                              \
  JT_NB_CASES(2, double), JT_NB_CASES(3, double), JT_NB_CASES(2, long double), JT_NB_CASES(3, long double), \
      nb_case<2, double, sizes_kind::mono>, nb_case<3, long double, sizes_kind::mono>

template <class S>
S eps() {
  return std::numeric_limits<S>::epsilon();
}

/// Sizes with species (BD) or diameters (PD) in random order, so that pairs of every kind occur
/// everywhere in the box.
template <class S, sizes_kind K>
auto shuffled_sizes(index_type n, std::uint64_t seed) {
  if constexpr (K == sizes_kind::mono) return monodisperse<S>{};
  else if constexpr (K == sizes_kind::bd) {
    rng gen(seed);
    std::vector<std::uint8_t> t(static_cast<std::size_t>(n));
    for (auto& ti : t) ti = static_cast<std::uint8_t>(gen.below(2));
    return bidisperse<S>(std::move(t), S(1), S(7) / S(5));
  } else {
    return paper_polydisperse<S>(n, seed);
  }
}

using pair_key = std::pair<index_type, index_type>;

/// The pairs a scene reports as interacting (r < D_ij), with their separations.
template <class Scene, class X>
std::map<pair_key, typename Scene::vector_type> interacting_pairs(Scene& s, const X& x) {
  std::map<pair_key, typename Scene::vector_type> out;
  int repeated = 0;
  s.for_each_interacting_pair(x, [&](index_type i, index_type j, const auto& d, auto, auto) {
    if (!out.emplace(pair_key{std::min(i, j), std::max(i, j)}, d).second) ++repeated;
  });
  CHECK(repeated == 0);  // each pair once
  return out;
}

/// What a total energy is known to, for comparing two correct loops that round differently (the
/// SIMD kernel's ghosts and rsqrt against all_pairs' nearest images): positions carry an ulp of
/// their magnitude X (the largest |coordinate| or box length; sheared positions are never
/// wrapped here), so a
/// separation r_ij is known to about 4 sqrt(Dim) eps X, a pair energy to |f_ij| times that, and
/// sum_ij |f_ij| <= tr(W) / r_min for central repulsive pairs (tr W = sum_ij f_ij r_ij). Plus the
/// summation's 64 eps E. For typical overlaps this is ~1e-12 of E; for pairs placed at an overlap
/// of 1e-12 it is ~1e-3 of E, their energy's true conditioning (docs/performance.md).
template <class S, int Dim, class Pairs>
S energy_tolerance(S energy, S virial_trace, const positions_t<Dim, S>& x, S box_length, const Pairs& pairs) {
  using std::abs, std::max, std::min, std::sqrt;
  S r_min = std::numeric_limits<S>::infinity();
  for (const auto& kd : pairs) r_min = min(r_min, S(kd.second.norm()));
  const S summation = 64 * eps<S>() * energy;
  if (pairs.empty()) return summation;
  const S extent = max(box_length, S(x.cwiseAbs().maxCoeff()));
  return summation + 4 * sqrt(S(Dim)) * eps<S>() * extent * abs(virial_trace) / r_min;
}

/// Every pair and every separation of `got` equals `want`; the first few differences are shown.
template <class M>
void check_same_pairs(const M& want, const M& got, const char* policy) {
  CAPTURE(policy);
  int missing = 0, extra = 0, moved = 0;
  for (const auto& [k, d] : want) {
    const auto it = got.find(k);
    if (it == got.end()) {
      if (++missing <= 3) {
        CAPTURE(k.first);
        CAPTURE(k.second);
        CAPTURE(d.norm());
        CHECK_MESSAGE(false, "pair within range not visited");
      }
    } else if ((it->second - d).cwiseAbs().maxCoeff() > 64 * eps<typename M::mapped_type::Scalar>() * (1 + d.norm())) {
      ++moved;
    }
  }
  for (const auto& [k, d] : got)
    if (!want.count(k) && ++extra <= 3) {
      CAPTURE(k.first);
      CAPTURE(k.second);
      CAPTURE(d.norm());
      CHECK_MESSAGE(false, "pair reported that all_pairs does not report");
    }
  CHECK(missing == 0);
  CHECK(extra == 0);
  CHECK(moved == 0);
  CHECK(got.size() == want.size());
}

/// One configuration seen through all_pairs, cell_list and Verlet lists of several skins; every
/// deformation is applied to every scene's box and to the one set of positions.
template <class Case>
struct bench {
  static constexpr int Dim = Case::dim;
  using S = typename Case::scalar;
  using box_type = lees_edwards_box<Dim, S>;
  using sizes_type = decltype(shuffled_sizes<S, Case::kind>(2, 1));
  template <class Nb>
  using scene_t = scene<harmonic<S>, sizes_type, box_type, Nb>;
  using verlet_t = verlet_list<Dim, S>;

  scene_t<all_pairs> brute;
  scene_t<cell_list<Dim>> cells;
  std::vector<scene_t<verlet_t>> verlets;
  positions_t<Dim, S> x;
  int evaluations = 0;

  bench(const sizes_type& sizes, const box_type& box, positions_t<Dim, S> x0, std::vector<S> skins)
      : brute(harmonic<S>{}, sizes, box), cells(harmonic<S>{}, sizes, box), x(std::move(x0)) {
    for (S skin : skins) verlets.emplace_back(harmonic<S>{}, sizes, box, verlet_t(skin));
  }

  template <class F>
  void each_box(F&& f) {
    f(brute.box());
    f(cells.box());
    for (auto& v : verlets) f(v.box());
  }
  void shear(S dgamma) {
    x.row(0) += dgamma * x.row(Dim - 1);  // affine_shear, once for the positions
    each_box([&](box_type& b) { b.shear_by(dgamma); });
  }
  void scale(S f) {
    x *= f;  // affine_scale, once for the positions
    each_box([&](box_type& b) { b.scale_by(f); });
  }
  void jiggle(rng& gen, S magnitude) {
    for (index_type i = 0; i < x.cols(); ++i) {
      vector_t<Dim, S> u;
      do {
        for (int k = 0; k < Dim; ++k) u[k] = S(2 * gen.uniform() - 1);
      } while (u.squaredNorm() > 1);
      x.col(i) += magnitude * u;
    }
  }

  /// Pair sets, energy, forces and virial of every policy against all_pairs.
  void compare() {
    ++evaluations;
    const auto want = interacting_pairs(brute, x);
    check_same_pairs(want, interacting_pairs(cells, x), "cell_list");
    for (auto& v : verlets) {
      CAPTURE(v.neighbors().skin());
      check_same_pairs(want, interacting_pairs(v, x), "verlet_list");
    }
    positions_t<Dim, S> f0, f;
    const auto e0 = brute.evaluate(x, f0);
    REQUIRE(e0.contacts == static_cast<index_type>(want.size()));
    const auto check_eval = [&](auto& s) {
      const auto e = s.evaluate(x, f);
      using std::abs;
      CHECK(e.contacts == e0.contacts);
      // The generic loop (and the one-lane packed layout, which computes its bits) rounds as
      // all_pairs does: the summation's 64 eps E. The SIMD kernel (ghost images, its rsqrt)
      // rounds otherwise, so it is held to the energy's conditioning (energy_tolerance).
      using scene_type = std::remove_reference_t<decltype(s)>;
      const std::string_view loop = scene_type::kernel_name();
      const S tolerance = loop == "generic" || loop == "scalar"
                              ? 64 * eps<S>() * e0.energy
                              : energy_tolerance(e0.energy, S(e0.virial.trace()), x, S(brute.box().lengths().maxCoeff()), want);
      CAPTURE(loop);
      CHECK(abs(e.energy - e0.energy) <= tolerance);
      CHECK((f - f0).cwiseAbs().maxCoeff() <= 64 * eps<S>() * (1 + f0.cwiseAbs().maxCoeff()));
      CHECK((e.virial - e0.virial).cwiseAbs().maxCoeff() <= 64 * eps<S>() * (1 + e0.virial.trace()));
    };
    check_eval(cells);
    for (auto& v : verlets) check_eval(v);
  }
};

template <class Case>
bench<Case> random_bench(index_type n, typename Case::scalar phi, typename Case::scalar strain, std::uint64_t seed) {
  using B = bench<Case>;
  using S = typename Case::scalar;
  auto sizes = shuffled_sizes<S, Case::kind>(n, seed);
  auto box = box_for_packing_fraction<typename B::box_type>(sizes, n, phi);
  box.set_strain(strain);
  auto x = random_positions(box, n, seed + 17);
  return B(sizes, box, std::move(x), {S(0), S(0.1), S(0.4)});
}

}  // namespace

// Pairs placed at D_ij (1 - 1e-12), inside, and D_ij (1 + 1e-12), outside, each straddling a
// face (or an edge or corner) of the periodic cell, including the sheared face where images are
// offset by the tilt. The pairs are far apart, so the expected set is known by construction.
TEST_CASE_TEMPLATE("neighbor policies find pairs just inside the cutoff across boundaries and skip those just outside",
                   Case, JT_ALL_NB_CASES) {
  using S = typename Case::scalar;
  constexpr int Dim = Case::dim;
  using B = bench<Case>;
  const index_type n_pairs = Dim == 3 ? 24 : 14;
  const index_type n = 2 * n_pairs;
  const auto sizes = shuffled_sizes<S, Case::kind>(n, 99);
  const vector_t<Dim, S> lengths = Dim == 3 ? vector_t<Dim, S>::Constant(S(13.5)) : vector_t<Dim, S>::Constant(S(36));
  for (S strain : {S(0), S(0.3), S(0.5), S(-0.7), S(7.3)}) {
    CAPTURE(strain);
    const typename B::box_type box(lengths, strain);
    rng gen(static_cast<std::uint64_t>(1000 * (strain + 10)));
    positions_t<Dim, S> x(Dim, n);
    std::map<pair_key, bool> expect_inside;
    index_type placed = 0;
    for (int attempt = 0; attempt < 20000 && placed < n_pairs; ++attempt) {
      const index_type i = 2 * placed, j = i + 1;
      // i just inside the lower face of a random non-empty set of axes
      vector_t<Dim, S> s;
      for (int k = 0; k < Dim; ++k) s[k] = S(gen.uniform());
      const auto mask = 1 + gen.below((1u << Dim) - 1);
      for (int k = 0; k < Dim; ++k)
        if (mask & (1u << k)) s[k] = S(0.002 + 0.03 * gen.uniform());
      const vector_t<Dim, S> xi = box.cartesian(s);
      // j at distance r, displaced towards the lower faces so that it wraps to the far side
      vector_t<Dim, S> u;
      for (int k = 0; k < Dim; ++k) u[k] = S(2 * gen.uniform() - 1);
      for (int k = 0; k < Dim; ++k)
        if (mask & (1u << k)) u[k] = -(S(0.5) + S(gen.uniform()));
      u.normalize();
      const S dij = sizes.pair_diameter(i, j);
      const bool inside = placed % 2 == 0;
      const S r = dij * (inside ? 1 - S(1e-12) : 1 + S(1e-12));
      vector_t<Dim, S> sj = box.fractional((xi + r * u).eval());
      using std::floor;
      for (int k = 0; k < Dim; ++k) sj[k] -= floor(sj[k]);
      const vector_t<Dim, S> xj = box.cartesian(sj);
      if (!((xi - xj).norm() > r * (1 + S(1e-9)))) continue;  // wrapped: the raw difference is not the image
      // out of range of every particle placed so far (through the boundaries): D_max < 1.62
      bool clear = true;
      for (index_type q = 0; q < i && clear; ++q)
        clear = box.minimum_image((xi - x.col(q)).eval()).norm() > S(2) &&
                box.minimum_image((xj - x.col(q)).eval()).norm() > S(2);
      if (!clear) continue;
      x.col(i) = xi;
      x.col(j) = xj;
      const S measured = box.minimum_image((xi - xj).eval()).norm();
      REQUIRE((measured < dij) == inside);  // the 1e-12 margin survives rounding
      expect_inside[pair_key{i, j}] = inside;
      ++placed;
    }
    REQUIRE(placed == n_pairs);
    B b(sizes, box, x, {S(0), S(0.1), S(0.4)});
    std::map<pair_key, vector_t<Dim, S>> want;
    for (const auto& [k, in] : expect_inside)
      if (in) want.emplace(k, box.minimum_image((x.col(k.first) - x.col(k.second)).eval()));
    REQUIRE(want.size() == static_cast<std::size_t>(n_pairs / 2));
    check_same_pairs(want, interacting_pairs(b.brute, b.x), "all_pairs");
    b.compare();
  }
}

TEST_CASE_TEMPLATE("neighbor policies match all_pairs after random moves smaller and larger than half the skin", Case,
                   JT_ALL_NB_CASES) {
  using S = typename Case::scalar;
  for (index_type n : {Case::dim == 3 ? 150 : 60, Case::dim == 3 ? 250 : 220}) {
    CAPTURE(n);
    auto b = random_bench<Case>(n, S(0.72), S(0.2), 5);
    rng gen(8);
    b.compare();
    for (int step = 0; step < 4; ++step) {  // 0.02 a step: below half of every nonzero skin
      b.jiggle(gen, S(0.02));
      b.compare();
    }
    for (int step = 0; step < 3; ++step) {  // 0.3 a step: beyond half of every skin
      b.jiggle(gen, S(0.3));
      b.compare();
    }
    // the largest skin kept its list through the small moves: the stale-list path was exercised
    CHECK(b.verlets.back().neighbors().builds() < b.evaluations);
    CHECK(b.verlets.front().neighbors().builds() >= 1);
  }
}

TEST_CASE_TEMPLATE("neighbor policies match all_pairs through affine shear steps across the tilt flip", Case,
                   JT_ALL_NB_CASES) {
  using S = typename Case::scalar;
  for (index_type n : {Case::dim == 3 ? 150 : 60, Case::dim == 3 ? 250 : 220}) {
    CAPTURE(n);
    auto b = random_bench<Case>(n, S(0.72), S(0), 6);
    rng gen(9);
    b.compare();
    for (int step = 0; step < 8; ++step) {  // to gamma = 0.8, through the flip at 1/2
      b.shear(S(0.1));
      if (step % 3 == 2) b.jiggle(gen, S(0.01));
      b.compare();
    }
    CHECK(b.brute.box().strain() > S(0.5));
    for (int step = 0; step < 6; ++step) {  // back to -0.4, through the flip again
      b.shear(S(-0.2));
      b.compare();
    }
    b.shear(S(0.9));  // one large step
    b.compare();
    for (int step = 0; step < 5; ++step) {  // AQS-sized steps: the lists should survive several
      b.shear(S(1e-3));
      b.compare();
    }
    CHECK(b.verlets.back().neighbors().builds() < b.evaluations);
  }
}

TEST_CASE_TEMPLATE("neighbor policies match all_pairs through isotropic compression and expansion", Case,
                   JT_ALL_NB_CASES) {
  using S = typename Case::scalar;
  for (index_type n : {Case::dim == 3 ? 150 : 60, Case::dim == 3 ? 250 : 220}) {
    CAPTURE(n);
    auto b = random_bench<Case>(n, S(0.7), S(0.35), 7);
    rng gen(10);
    b.compare();
    for (int step = 0; step < 4; ++step) {
      b.scale(S(0.985));
      b.compare();
    }
    for (int step = 0; step < 4; ++step) {
      b.scale(S(1.02));
      if (step % 2 == 1) b.jiggle(gen, S(0.01));
      b.compare();
    }
    for (int step = 0; step < 6; ++step) {  // small steps, as a constant-pressure run takes
      b.scale(step % 2 == 0 ? S(0.9995) : S(1.0004));
      b.compare();
    }
    b.shear(S(0.3));  // and mixed with shear
    b.scale(S(0.98));
    b.compare();
    CHECK(b.verlets.back().neighbors().builds() < b.evaluations);
  }
}

// Positions are never wrapped by the library: after long shear runs, or when read from a file
// with image flags, particles sit many periods away from the primary cell. The physics is the
// same, and so must be the pairs every policy finds.
TEST_CASE_TEMPLATE("neighbor policies match all_pairs for positions spread over many periods", Case, JT_ALL_NB_CASES) {
  using S = typename Case::scalar;
  constexpr int Dim = Case::dim;
  auto b = random_bench<Case>(Case::dim == 3 ? 200 : 150, S(0.72), S(0.3), 12);
  b.compare();
  const auto& box = b.brute.box();
  rng gen(13);
  for (index_type i = 0; i < b.x.cols(); ++i)  // a random lattice vector of up to 40 periods per axis
    for (int k = 0; k < Dim; ++k)
      b.x.col(i) += S(static_cast<int>(gen.below(81)) - 40) * box.cartesian(vector_t<Dim, S>::Unit(k));
  b.compare();
  b.jiggle(gen, S(0.01));
  b.compare();
  b.shear(S(0.05));
  b.compare();
  b.scale(S(0.995));
  b.compare();
  // and wrapped back into the cell (each particle jumps by a lattice vector)
  wrap_into_box(box, b.x);
  b.compare();
}

namespace {

template <class Case>
struct verlet_fixture {
  static constexpr int Dim = Case::dim;
  using S = typename Case::scalar;
  using sizes_type = decltype(shuffled_sizes<S, Case::kind>(2, 1));
  using box_type = lees_edwards_box<Dim, S>;
  scene<harmonic<S>, sizes_type, box_type, verlet_list<Dim, S>> s;
  scene<harmonic<S>, sizes_type, box_type, all_pairs> brute;
  positions_t<Dim, S> x;
  double skin;

  static box_type make_box(const sizes_type& sizes, index_type n) {
    auto box = box_for_packing_fraction<box_type>(sizes, n, S(0.75));
    box.set_strain(S(0.1));
    return box;
  }
  verlet_fixture(index_type n, const sizes_type& sizes, double skin_)
      : s(harmonic<S>{}, sizes, make_box(sizes, n), verlet_list<Dim, S>(S(skin_))),
        brute(harmonic<S>{}, sizes, make_box(sizes, n)),
        x(random_positions(s.box(), n, 3)),
        skin(skin_) {}
  verlet_fixture(index_type n, double skin_) : verlet_fixture(n, shuffled_sizes<S, Case::kind>(n, 12), skin_) {}

  long builds() const { return s.neighbors().builds(); }
  void same_as_brute() { check_same_pairs(interacting_pairs(brute, x), interacting_pairs(s, x), "verlet_list"); }
  /// Both ways a scene uses its list (the pair visitor and the energy evaluation, which may run
  /// a kernel of its own over the list), each checked against all_pairs.
  void evaluate_both() {
    same_as_brute();
    using std::abs;
    const S e = s.energy(x), e0 = brute.energy(x);
    CHECK(abs(e - e0) <= 64 * std::numeric_limits<S>::epsilon() * e0);
  }
};

}  // namespace

TEST_CASE_TEMPLATE("verlet_list rebuilds once a particle has moved more than half the skin, not before", Case,
                   JT_ALL_NB_CASES) {
  using S = typename Case::scalar;
  constexpr int Dim = Case::dim;
  verlet_fixture<Case> v(120, 0.3);
  const S skin = S(v.skin);
  CHECK(v.builds() == 0);
  v.evaluate_both();
  const long b0 = v.builds();
  CHECK(b0 >= 1);
  v.evaluate_both();
  CHECK(v.builds() == b0);  // nothing moved
  const vector_t<Dim, S> x7 = v.x.col(7);
  vector_t<Dim, S> u = vector_t<Dim, S>::Ones();
  u.normalize();
  v.x.col(7) = x7 + S(0.49) * skin * u;
  v.evaluate_both();
  CHECK(v.builds() == b0);
  v.x.col(7) = x7 + S(0.51) * skin * u;  // now more than half the skin from where the list was built
  v.evaluate_both();
  CHECK(v.builds() == b0 + 1);
  // many tiny moves that stay within half the skin of the new reference
  rng gen(4);
  for (int step = 0; step < 10; ++step) {
    for (index_type i = 0; i < v.x.cols(); ++i)
      for (int k = 0; k < Dim; ++k) v.x(k, i) += S(1e-3) * S(2 * gen.uniform() - 1);
    v.evaluate_both();
  }
  CHECK(v.builds() == b0 + 1);
  // a tiny affine shear step is absorbed by the skin; a large one is not
  affine_shear(v.s.box(), v.x, S(1e-4));
  v.brute.box().shear_by(S(1e-4));
  v.evaluate_both();
  CHECK(v.builds() == b0 + 1);
  affine_shear(v.s.box(), v.x, S(0.6));
  v.brute.box().shear_by(S(0.6));
  v.evaluate_both();
  CHECK(v.builds() == b0 + 2);
  // likewise a tiny isotropic compression
  affine_scale(v.s.box(), v.x, S(0.9999));
  v.brute.box().scale_by(S(0.9999));
  v.evaluate_both();
  CHECK(v.builds() == b0 + 2);
  // invalidate() forgets the list
  v.s.neighbors().invalidate();
  v.evaluate_both();
  CHECK(v.builds() == b0 + 3);
}

TEST_CASE_TEMPLATE("changing sizes through mutable_dispersity() invalidates the Verlet list", Case,
                   nb_case<2, double, sizes_kind::bd>, nb_case<3, double, sizes_kind::bd>,
                   nb_case<2, long double, sizes_kind::bd>, nb_case<3, long double, sizes_kind::bd>,
                   nb_case<2, double, sizes_kind::pd>, nb_case<3, double, sizes_kind::pd>,
                   nb_case<2, long double, sizes_kind::pd>, nb_case<3, long double, sizes_kind::pd>) {
  using S = typename Case::scalar;
  verlet_fixture<Case> v(150, 0.05);
  v.evaluate_both();
  const long before = v.builds();
  const auto pairs_before = interacting_pairs(v.brute, v.x);
  if constexpr (Case::kind == sizes_kind::bd) {
    // swap species of many small-large pairs: pair ranges change by 0.2, beyond the 0.05 skin
    const index_type n = static_cast<index_type>(v.x.cols());
    for (index_type i = 0; i + 1 < n; i += 2)
      if (v.s.dispersity().type(i) != v.s.dispersity().type(i + 1)) {
        v.s.mutable_dispersity().swap(i, i + 1);
        v.brute.mutable_dispersity().swap(i, i + 1);
      }
  } else {
    // inflate every diameter by 10%: every pair range grows by more than the 0.05 skin
    std::vector<S> d = v.s.dispersity().diameters();
    for (auto& di : d) di *= S(1.1);
    v.s.mutable_dispersity() = polydisperse<S>(d);
    v.brute.mutable_dispersity() = polydisperse<S>(d);
  }
  v.evaluate_both();
  CHECK(v.builds() == before + 1);
  // the change mattered: pairs came into range (or left it) that the old list did not hold
  const auto pairs_after = interacting_pairs(v.brute, v.x);
  int changed = 0;
  for (const auto& kv : pairs_after) changed += pairs_before.count(kv.first) ? 0 : 1;
  for (const auto& kv : pairs_before) changed += pairs_after.count(kv.first) ? 0 : 1;
  CHECK(changed > 0);
}
