// Random initial configurations: random_packing puts N particles in a cubic (square) box at
// exactly the requested packing fraction phi = (1/V) sum_i v_d(D_i/2), is bit-deterministic for a
// seed, spreads the particles uniformly over the (possibly sheared) cell, and orders them in
// space without separating any particle from its size. Bad requests throw
// jampack::invalid_input naming the value.

#include <doctest/doctest.h>

#include "support/cases.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <tuple>
#include <vector>
#include "support/scalars.hpp"

using namespace jt;

namespace {

template <class S>
S eps() {
  return std::numeric_limits<S>::epsilon();
}

template <int Dim, class S, sizes_kind K>
struct packing_case {
  static constexpr int dim = Dim;
  using scalar = S;
  static constexpr sizes_kind kind = K;
  using box_type = lees_edwards_box<Dim, S>;
};

#define JT_PACKING_CASES(D, S) \
  packing_case<D, S, sizes_kind::mono>, packing_case<D, S, sizes_kind::bd>, packing_case<D, S, sizes_kind::pd>
#define JT_ALL_PACKING_CASES                                                                             \
  JT_PACKING_CASES(2, double), JT_PACKING_CASES(3, double) \
      JT_IF_LONG_DOUBLE(JT_PACKING_CASES(2, long double), JT_PACKING_CASES(3, long double))

/// sum of v_d(D_i/2) written out: pi D^3 / 6 in 3D, pi D^2 / 4 in 2D, in plain long double.
template <int Dim, class Sizes>
long double plain_particle_volume(const Sizes& sizes, index_type n) {
  long double v = 0;
  for (index_type i = 0; i < n; ++i) {
    const long double d = sizes.diameter(i);
    v += Dim == 3 ? std::numbers::pi_v<long double> / 6 * d * d * d : std::numbers::pi_v<long double> / 4 * d * d;
  }
  return v;
}

}  // namespace

TEST_CASE_TEMPLATE("random_packing reaches the requested packing fraction to rounding", Case, JT_ALL_PACKING_CASES) {
  using S = typename Case::scalar;
  using std::abs;
  const index_type n = 500;
  for (S phi : {S(0.05), S(0.363), S(0.64), S(0.84), S(0.9)}) {
    CAPTURE(phi);
    const auto p = random_packing<typename Case::box_type>(make_sizes<S, Case::kind>(n, 7), n, phi, 11);
    const S measured = packing_fraction<Case::dim>(p.sizes, n, p.box.volume());
    CHECK(abs(measured / phi - 1) <= 8 * Case::dim * eps<S>());
    // the same from the diameters and the box lengths, summed independently
    const long double v = p.box.lengths().template cast<long double>().prod();
    CHECK(double(plain_particle_volume<Case::dim>(p.sizes, n) / v) == doctest::Approx(double(phi)).epsilon(1e-13));
    // a cube (square), unsheared
    for (int k = 1; k < Case::dim; ++k) CHECK(p.box.lengths()[k] == p.box.lengths()[0]);
    CHECK(p.box.strain() == S(0));
    CHECK(p.x.cols() == n);
    if constexpr (Case::kind != sizes_kind::mono) CHECK_NOTHROW(p.sizes.check(n));
  }
}

TEST_CASE_TEMPLATE("random_packing is deterministic for a seed", Case, JT_ALL_PACKING_CASES) {
  using S = typename Case::scalar;
  const index_type n = 300;
  const auto a = random_packing<typename Case::box_type>(make_sizes<S, Case::kind>(n, 3), n, S(0.6), 5);
  const auto b = random_packing<typename Case::box_type>(make_sizes<S, Case::kind>(n, 3), n, S(0.6), 5);
  const auto c = random_packing<typename Case::box_type>(make_sizes<S, Case::kind>(n, 3), n, S(0.6), 6);
  CHECK(a.x == b.x);
  CHECK(a.box.lengths() == b.box.lengths());
  CHECK(a.x != c.x);
  for (index_type i = 0; i < n; ++i) CHECK(a.sizes.diameter(i) == b.sizes.diameter(i));
}

TEST_CASE_TEMPLATE("random_packing orders particles in space and keeps every size with its particle", Case,
                   JT_ALL_PACKING_CASES) {
  using S = typename Case::scalar;
  constexpr int Dim = Case::dim;
  const index_type n = 400;
  const std::uint64_t seed = 21;
  const auto sizes = make_sizes<S, Case::kind>(n, 4);
  const auto p = random_packing<typename Case::box_type>(sizes, n, S(0.5), seed);
  // the unordered configuration: the same box, the same draws
  const auto x0 = random_positions(p.box, n, seed);
  // every position of the result is one of the unordered positions, each used once, and
  // carries that particle's size
  std::map<std::vector<S>, index_type> where;
  for (index_type i = 0; i < n; ++i) where[std::vector<S>(x0.col(i).data(), x0.col(i).data() + Dim)] = i;
  REQUIRE(where.size() == static_cast<std::size_t>(n));
  std::vector<int> used(static_cast<std::size_t>(n), 0);
  int lost = 0, wrong_size = 0;
  for (index_type k = 0; k < n; ++k) {
    const auto it = where.find(std::vector<S>(p.x.col(k).data(), p.x.col(k).data() + Dim));
    if (it == where.end()) {
      ++lost;
      continue;
    }
    ++used[static_cast<std::size_t>(it->second)];
    if (p.sizes.diameter(k) != sizes.diameter(it->second)) ++wrong_size;
  }
  CHECK(lost == 0);
  CHECK(wrong_size == 0);
  CHECK(std::count(used.begin(), used.end(), 1) == n);
  // ordered in space: consecutive particles are much closer than random pairs
  const auto mean_step = [&](const positions_t<Dim, S>& x) {
    double sum = 0;
    for (index_type k = 0; k + 1 < n; ++k) sum += double(p.box.minimum_image((x.col(k) - x.col(k + 1)).eval()).norm());
    return sum / (n - 1);
  };
  CHECK(mean_step(p.x) < 0.5 * mean_step(x0));
}

TEST_CASE_TEMPLATE("random_positions are uniform over the sheared cell", S, JT_SCALARS) {
  using std::sqrt;
  const index_type n = 20000;
  for (S strain : {S(0), S(0.3), S(-7.3)}) {
    const lees_edwards_box<3, S> box(vector_t<3, S>(S(8), S(5), S(11)), strain);
    const auto x = random_positions(box, n, 9);
    vector_t<3, S> mean = vector_t<3, S>::Zero();
    int outside = 0;
    for (index_type i = 0; i < n; ++i) {
      const vector_t<3, S> s = box.fractional(x.col(i).eval());
      for (int k = 0; k < 3; ++k) outside += (s[k] < 0 || s[k] >= 1) ? 1 : 0;
      mean += s;
    }
    mean /= S(n);
    CAPTURE(strain);
    CHECK(outside == 0);
    for (int k = 0; k < 3; ++k) CHECK(jt::abs(double(mean[k]) - 0.5) < 4 * jt::sqrt(1.0 / (12.0 * n)));
  }
}

TEST_CASE_TEMPLATE("bad packing requests throw invalid_input naming the value", S, JT_SCALARS) {
  using box3 = lees_edwards_box<3, S>;
  CHECK_THROWS_WITH_AS(random_packing<box3>(bidisperse<S>(1), 1, S(0.5), 1), doctest::Contains("particle count is 1"),
                       invalid_input);
  CHECK_THROWS_WITH_AS(random_packing<box3>(monodisperse<S>{}, 0, S(0.5), 1), doctest::Contains("particle count is 0"),
                       invalid_input);
  for (S phi : {S(0), S(1), S(-0.5), S(1.5)}) {
    CAPTURE(phi);
    CHECK_THROWS_WITH_AS(random_packing<box3>(bidisperse<S>(10), 10, phi, 1), doctest::Contains("packing fraction is"),
                         invalid_input);
  }
  CHECK_THROWS_WITH_AS(random_packing<box3>(bidisperse<S>(10), 10, S(1.5), 1), doctest::Contains("packing fraction is 1.5"),
                       invalid_input);
  CHECK_THROWS_WITH_AS(random_packing<box3>(bidisperse<S>(10), 10, std::numeric_limits<S>::quiet_NaN(), 1),
                       doctest::Contains("packing fraction is nan"), invalid_input);
  CHECK_THROWS_WITH_AS(random_packing<box3>(paper_polydisperse<S>(10, 1), 12, S(0.5), 1),
                       doctest::Contains("hold 10 diameters but the configuration has 12"), invalid_input);
  CHECK_THROWS_WITH_AS(random_positions(box3::cube(S(10)), -2, 1), doctest::Contains("particle count is -2"),
                       invalid_input);
  CHECK_THROWS_WITH_AS(box3::cube(S(-8)), doctest::Contains("box volume is -8"), invalid_input);
  CHECK_THROWS_WITH_AS(box3(vector_t<3, S>(S(1), S(0), S(1))), doctest::Contains("box length along axis 1 is 0"),
                       invalid_input);
  CHECK_THROWS_WITH_AS(box3::cube(S(10), std::numeric_limits<S>::infinity()), doctest::Contains("shear strain is inf"),
                       invalid_input);
}
