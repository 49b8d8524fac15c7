#pragma once
/// \file
/// Equal spheres.

#include "concepts.hpp"

namespace jampack {

/// All diameters equal to 1: the diameter is the length unit. Stores nothing, so a scene of
/// monodisperse spheres has no per-particle size array and no loads for it in the pair loop.
template <class Scalar = double>
struct monodisperse {
  using scalar_type = Scalar;
  static constexpr const char* name() noexcept { return "mono"; }
  static constexpr Scalar diameter(index_type) noexcept { return Scalar(1); }
  static constexpr Scalar pair_diameter(index_type, index_type) noexcept { return Scalar(1); }
  static constexpr Scalar max_diameter() noexcept { return Scalar(1); }
  static constexpr Scalar min_diameter() noexcept { return Scalar(1); }
  static constexpr void check(index_type) noexcept {}
  /// One size class.
  static constexpr int class_count = 1;
  static constexpr int size_class(index_type) noexcept { return 0; }
  static constexpr Scalar class_pair_diameter(int, int) noexcept { return Scalar(1); }
};
static_assert(Dispersity<monodisperse<>> && ClassedDispersity<monodisperse<>>);
static_assert(sizeof(monodisperse<>) == 1 && std::is_empty_v<monodisperse<>>);

}  // namespace jampack
