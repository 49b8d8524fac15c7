#pragma once
/// \file
/// Cell list rebuilt at every evaluation.

#include "concepts.hpp"
#include "cell_grid.hpp"

namespace jampack {

/// Bins the particles into cells no narrower than the largest interaction range at every
/// `prepare`, then visits the pairs of adjacent cells. O(N) per evaluation with no memory of
/// earlier steps: the policy for configurations that change wholesale between evaluations.
template <int Dim>
class cell_list {
 public:
  static constexpr int dim = Dim;
  static constexpr const char* name() noexcept { return "cell-list"; }
  static constexpr double skin() noexcept { return 0; }

  template <class S, class Box, class Range>
  void prepare(const positions_t<Dim, S>& x, const Box& box, const Range& range) {
    m_grid.build(x, box, range.max);
  }
  void invalidate() noexcept {}

  template <class S, class Box, class Visit>
  void for_each_pair(const positions_t<Dim, S>& x, const Box& box, Visit&& visit) const {
    const auto& p = m_grid.particles();
    for (int c = 0; c < m_grid.cell_count(); ++c) {
      for (index_type a = m_grid.cell_begin(c); a < m_grid.cell_begin(c + 1); ++a) {
        const index_type i = p[static_cast<std::size_t>(a)];
        const vector_t<Dim, S> xi = x.col(i);
        m_grid.for_each_adjacent(c, [&](int c2) {
          for (index_type b = m_grid.cell_begin(c2); b < m_grid.cell_begin(c2 + 1); ++b) {
            const index_type j = p[static_cast<std::size_t>(b)];
            if (j <= i) continue;
            visit(i, j, box.minimum_image((xi - x.col(j)).eval()));
          }
        });
      }
    }
  }


 private:
  cell_grid<Dim> m_grid;
};

}  // namespace jampack
