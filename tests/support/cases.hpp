#pragma once
// Shared fixtures for the test suite: scenes of every policy combination on random overlapping
// configurations, and finite-difference helpers.

#include "scalars.hpp"
#include <jampack/jampack.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace jt {

using namespace jampack;

enum class sizes_kind { mono, bd, pd };

template <class S, sizes_kind K>
auto make_sizes(index_type n, std::uint64_t seed) {
  if constexpr (K == sizes_kind::mono) return monodisperse<S>{};
  else if constexpr (K == sizes_kind::bd) return bidisperse<S>(n);
  else return paper_polydisperse<S>(n, seed);
}

/// The power law at a run-time exponent that is neither harmonic's nor Hertz's (alpha = 2.7),
/// as a default-constructible potential for scene_case.
template <class S>
struct power_law_2_7 : power_law<S> {
  power_law_2_7() : power_law<S>{S(1), S(2.7)} {}
};

/// The power law at alpha = 7/2 fixed at compile time (products and one square root, no pow).
template <class S>
using power_law_7_2 = half_integer_power_law<S, 7>;

/// A test case: dimension, scalar, potential, dispersity and boundary, as one type.
template <int Dim, class S, template <class> class Pot, sizes_kind K, template <int, class> class Box>
struct scene_case {
  static constexpr int dim = Dim;
  using scalar = S;
  using box_type = Box<Dim, S>;
  using sizes_type = decltype(make_sizes<S, K>(2, 1));
  using potential_type = Pot<S>;
  static constexpr sizes_kind kind = K;
  static constexpr bool shearable = ShearableBoundary<box_type>;
  template <class Nb>
  using scene_type = scene<potential_type, sizes_type, box_type, Nb>;
};

/// Scene and positions of N random particles at packing fraction phi (and strain, if the box
/// shears), with a Verlet list of the given skin unless another neighbor policy is named.
template <class Case, class Nb = verlet_list<Case::dim, typename Case::scalar>>
struct fixture {
  using S = typename Case::scalar;
  using scene_type = typename Case::template scene_type<Nb>;
  scene_type scene;
  positions_t<Case::dim, S> x;

  static scene_type make_scene(index_type n, S phi, std::uint64_t seed, S strain, Nb nb) {
    auto sizes = make_sizes<S, Case::kind>(n, seed);
    auto box = box_for_packing_fraction<typename Case::box_type>(sizes, n, phi);
    if constexpr (Case::shearable) box.set_strain(strain);
    return scene_type(typename Case::potential_type{}, std::move(sizes), std::move(box), std::move(nb));
  }
  fixture(index_type n, S phi, std::uint64_t seed, S strain = 0, Nb nb = Nb{})
      : scene(make_scene(n, phi, seed, strain, std::move(nb))),
        x(random_positions(scene.box(), n, seed + 1000)) {}
};

/// Central difference of f along one coordinate.
template <class F, class X, class S>
S central_difference(F&& energy, X x, Eigen::Index row, Eigen::Index col, S h) {
  const S x0 = x(row, col);
  x(row, col) = x0 + h;
  const S ep = energy(x);
  x(row, col) = x0 - h;
  const S em = energy(x);
  return (ep - em) / (2 * h);
}

/// Step and tolerance for finite differences in each precision: h ~ eps^(1/3) balances the
/// O(h^2) truncation against the O(eps/h) rounding of a central difference.
template <class S>
S fd_step() {
  using std::cbrt;
  return cbrt(std::numeric_limits<S>::epsilon());
}

}  // namespace jt
