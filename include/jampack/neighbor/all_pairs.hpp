#pragma once
/// \file
/// Brute force: every pair, every time.

#include "concepts.hpp"

namespace jampack {

/// Visits all N(N-1)/2 pairs. Stores nothing; the oracle the other policies are tested against,
/// and the right choice for a handful of particles.
struct all_pairs {
  static constexpr const char* name() noexcept { return "all-pairs"; }
  static constexpr double skin() noexcept { return 0; }
  template <class X, class Box, class Range>
  void prepare(const X&, const Box&, const Range&) noexcept {}
  void invalidate() noexcept {}

  template <class X, class Box, class Visit>
  void for_each_pair(const X& x, const Box& box, Visit&& visit) const {
    const auto n = static_cast<index_type>(x.cols());
    for (index_type i = 0; i + 1 < n; ++i) {
      const auto xi = x.col(i).eval();
      for (index_type j = i + 1; j < n; ++j) {
        const auto d = box.minimum_image((xi - x.col(j)).eval());
        visit(i, j, d);
      }
    }
  }
};
static_assert(std::is_empty_v<all_pairs>);

}  // namespace jampack
