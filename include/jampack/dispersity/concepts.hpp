#pragma once
/// \file
/// The dispersity concept: where the diameters live. The scene asks it for the contact distance
/// D_ij = (D_i + D_j)/2 of a pair; nothing else in the library touches per-particle sizes.

#include <concepts>

#include "../core/config.hpp"
#include "../core/scalar.hpp"

namespace jampack {

/// Sizes of the particles. `check(N)` throws `invalid_input` when the policy cannot describe N
/// particles (a list of the wrong length); `max_diameter()` bounds every D_ij from above.
template <class D>
concept Dispersity = RealScalar<typename D::scalar_type> &&
    requires(const D& d, index_type i, index_type n) {
      { d.diameter(i) } -> std::same_as<typename D::scalar_type>;
      { d.pair_diameter(i, i) } -> std::same_as<typename D::scalar_type>;
      { d.max_diameter() } -> std::same_as<typename D::scalar_type>;
      { d.min_diameter() } -> std::same_as<typename D::scalar_type>;
      d.check(n);
      { D::name() } -> std::convertible_to<const char*>;
    };

/// A dispersity of at most two size classes: `size_class(i)` is 0 or 1 (below `class_count`) and
/// the contact distance of a pair depends on the classes only, D_ij =
/// `class_pair_diameter(c_i, c_j)`. The scene's loops then read D_ij, 1/D_ij and the cutoff from
/// tables of class_count^2 entries (one division per evaluation instead of one per pair), and
/// the packed kernel looks them up in registers.
template <class D>
concept ClassedDispersity = Dispersity<D> && requires(const D& d, index_type i, int c) {
  { d.size_class(i) } -> std::convertible_to<int>;
  { D::class_count } -> std::convertible_to<int>;
  { d.class_pair_diameter(c, c) } -> std::same_as<typename D::scalar_type>;
} && (D::class_count >= 1 && D::class_count <= 2);

/// A dispersity whose particles can exchange sizes (swap Monte Carlo).
template <class D>
concept SwappableDispersity = Dispersity<D> && requires(D& d, index_type i, index_type j) {
  d.swap(i, j);
};

}  // namespace jampack
