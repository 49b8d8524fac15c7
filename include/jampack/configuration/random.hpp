#pragma once
/// \file
/// Random initial configurations: uniform positions in a cubic (square) box whose volume gives
/// the requested packing fraction, reproducible for a seed, ordered in space.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

#include "../boundary/concepts.hpp"
#include "../core/error.hpp"
#include "../core/random.hpp"
#include "../core/vector.hpp"
#include "../dispersity/concepts.hpp"
#include "../observables/packing_fraction.hpp"
#include "../neighbor/cell_grid.hpp"

namespace jampack {

/// Positions uniform in the cell of `box` (uniform fractional coordinates, hence uniform in
/// space for any tilt), from jampack's generator seeded with `seed`.
template <Boundary Box>
positions_t<Box::dim, typename Box::scalar_type> random_positions(const Box& box, index_type n,
                                                                  std::uint64_t seed) {
  using S = typename Box::scalar_type;
  if (n < 0) detail::throw_invalid("particle count is ", n, "; it must be >= 0");
  rng gen(seed);
  positions_t<Box::dim, S> x(Box::dim, n);
  for (index_type i = 0; i < n; ++i) {
    vector_t<Box::dim, S> s;
    for (int k = 0; k < Box::dim; ++k) s[k] = S(gen.uniform());
    x.col(i) = box.cartesian(s);
  }
  return x;
}

/// Cubic (square) box holding N particles of `sizes` at packing fraction phi.
template <class Box, Dispersity Sizes>
Box box_for_packing_fraction(const Sizes& sizes, index_type n, typename Box::scalar_type phi) {
  if (n < 2) detail::throw_invalid("particle count is ", n, "; a packing needs N >= 2");
  if (!(phi > 0 && phi < 1)) detail::throw_invalid("packing fraction is ", phi, "; it must lie in (0, 1)");
  sizes.check(n);
  return Box::cube(particle_volume<Box::dim>(sizes, n) / phi);
}

/// Permutation that orders particles by cell of a grid with cells about one `cell_size` wide,
/// so that neighbors in space are neighbors in memory (flat per-particle cost up to 10^6).
template <Boundary Box>
std::vector<index_type> spatial_order(const Box& box, const positions_t<Box::dim, typename Box::scalar_type>& x,
                                      typename Box::scalar_type cell_size) {
  cell_grid<Box::dim> grid;
  grid.build(x, box, cell_size);
  return grid.particles();
}

/// Reorder positions and sizes by `order` (new particle k is old particle order[k]).
template <class X, class Sizes>
void apply_order(X& x, Sizes& sizes, const std::vector<index_type>& order) {
  const X old = x;
  for (std::size_t k = 0; k < order.size(); ++k) x.col(static_cast<Eigen::Index>(k)) = old.col(order[k]);
  if constexpr (SwappableDispersity<Sizes>) {
    // follow the permutation cycles with swaps: position k must receive old order[k]
    std::vector<index_type> where(order.size()), at(order.size());
    std::iota(where.begin(), where.end(), 0);  // where[p]: current slot of old particle p
    std::iota(at.begin(), at.end(), 0);        // at[s]: old particle now in slot s
    for (std::size_t k = 0; k < order.size(); ++k) {
      const index_type from = where[static_cast<std::size_t>(order[k])];
      if (from == static_cast<index_type>(k)) continue;
      sizes.swap(static_cast<index_type>(k), from);
      const index_type displaced = at[k];
      at[static_cast<std::size_t>(from)] = displaced;
      where[static_cast<std::size_t>(displaced)] = from;
      at[k] = order[k];
      where[static_cast<std::size_t>(order[k])] = static_cast<index_type>(k);
    }
  }
}

/// A random packing: box at phi, uniform positions, spatially ordered with the sizes.
template <class Box, class Sizes>
struct random_packing_result {
  Box box;
  Sizes sizes;
  positions_t<Box::dim, typename Box::scalar_type> x;
};

template <class Box, Dispersity Sizes>
random_packing_result<Box, Sizes> random_packing(Sizes sizes, index_type n, typename Box::scalar_type phi,
                                                 std::uint64_t seed) {
  Box box = box_for_packing_fraction<Box>(sizes, n, phi);
  auto x = random_positions(box, n, seed);
  apply_order(x, sizes, spatial_order(box, x, sizes.max_diameter()));
  return {std::move(box), std::move(sizes), std::move(x)};
}

}  // namespace jampack
