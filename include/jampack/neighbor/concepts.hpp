#pragma once
/// \file
/// The neighbor concept. A neighbor policy visits every pair (i < j) whose minimum-image
/// separation may be shorter than the pair's interaction range, handing the visitor the
/// separation r_i - r_j. It may visit more pairs (the scene tests the range itself), never fewer.
/// `prepare` runs before each evaluation and rebuilds whatever the policy keeps (nothing, bins,
/// or a Verlet list when the particles or the box have moved too far).

#include <concepts>
#include <cstdint>
#include <type_traits>

#include "../boundary/concepts.hpp"
#include "../core/config.hpp"
#include "../core/vector.hpp"

namespace jampack {

/// The interaction range of every pair, as the scene sees it: `pair(i, j)` (the potential's
/// cutoff of D_ij) never exceeds `max`, and never falls below `min`.
template <class S, class PairFn>
struct interaction_range {
  S min;
  S max;
  PairFn pair;
};

namespace detail {
struct probe_visitor {
  template <class V>
  void operator()(index_type, index_type, const V&) const noexcept {}
};
template <class S>
struct probe_range {
  S operator()(index_type, index_type) const noexcept { return S(1); }
};
struct probe_tag {
  std::uint64_t operator()(index_type) const noexcept { return 0; }
};
}  // namespace detail

template <class N, class Box>
concept NeighborPolicy =
    Boundary<Box> &&
    requires(N& nb, const N& cnb, const positions_t<Box::dim, typename Box::scalar_type>& x,
             const Box& box,
             const interaction_range<typename Box::scalar_type,
                                     detail::probe_range<typename Box::scalar_type>>& range) {
      nb.prepare(x, box, range);
      cnb.for_each_pair(x, box, detail::probe_visitor{});
      nb.invalidate();
      { cnb.skin() } -> std::convertible_to<typename Box::scalar_type>;
      { N::name() } -> std::convertible_to<const char*>;
    };

/// A policy built for one dimension (and scalar) states them as `dim` (and `scalar_type`); they
/// must be the box's. all_pairs states neither and serves every box.
template <class N, class Box>
concept NeighborMatchesBox = (!requires { N::dim; }) || (N::dim == Box::dim);

template <class N, class Box>
concept NeighborScalarMatchesBox =
    (!requires { typename N::scalar_type; }) || std::is_same_v<typename N::scalar_type, typename Box::scalar_type>;

/// A neighbor policy that can also hand its list, in double precision, to the scene's packed
/// kernel: `prepare_packed<W, Ghosts>(x, box, range, tag)` prepares, lays the list out in slices
/// of W lanes and loads an internal copy of the positions tagged with `tag(i)`, the size class of
/// particle i (neighbor/detail/packed_pairs.hpp), or returns false when it cannot; `packed()`
/// gives the layout. verlet_list<Dim, double> is one.
template <class N, class Box>
concept PackedNeighborPolicy =
    NeighborPolicy<N, Box> && std::is_same_v<typename Box::scalar_type, double> &&
    requires(N& nb, const positions_t<Box::dim, double>& x, const Box& box,
             const interaction_range<double, detail::probe_range<double>>& range) {
      { nb.template prepare_packed<1, false>(x, box, range, detail::probe_tag{}) } -> std::same_as<bool>;
      nb.packed();
    };

}  // namespace jampack
