#pragma once
/// \file
/// Hard-sphere Monte Carlo with local moves (Metropolis et al. 1953): a particle chosen at
/// random is displaced uniformly within a cube of half-width delta; the move is accepted iff it
/// creates no overlap (r_ij >= D_ij for every j). The Boltzmann weight of hard spheres is 1 on
/// non-overlapping configurations and 0 elsewhere, so this satisfies detailed balance with the
/// uniform distribution over allowed configurations.

#include <cmath>
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "../boundary/concepts.hpp"
#include "../core/error.hpp"
#include "../core/random.hpp"
#include "../core/vector.hpp"
#include "../dispersity/concepts.hpp"
#include "../neighbor/cell_grid.hpp"

namespace jampack {

struct hard_sphere_mc_statistics {
  long trials = 0;
  long accepted = 0;
  double acceptance() const noexcept { return trials ? double(accepted) / double(trials) : 0.0; }
};

/// Hard-sphere MC on positions x (held by reference) in a box with given sizes. Overlaps are
/// found through cells no narrower than D_max, kept current move by move.
template <Boundary Box, Dispersity Sizes>
class hard_sphere_mc {
 public:
  using S = typename Box::scalar_type;
  static constexpr int dim = Box::dim;
  using positions_type = positions_t<dim, S>;

  /// Throws invalid_input if x has an overlap or the box is too small for the cells.
  hard_sphere_mc(const Box& box, const Sizes& sizes, positions_type& x, std::uint64_t seed, S max_displacement = S(0.1))
      : m_box(box), m_sizes(sizes), m_x(x), m_rng(seed), m_delta(max_displacement) {
    if (!(max_displacement > 0)) detail::throw_invalid("MC displacement is ", max_displacement, "; it must be > 0");
    if (!(box.min_width() > 2 * sizes.max_diameter()))
      detail::throw_invalid("box width ", box.min_width(), " is not larger than twice the largest diameter ", sizes.max_diameter());
    rebuild();
    const auto n = static_cast<index_type>(x.cols());
    for (index_type i = 0; i < n; ++i)
      if (overlaps(i, x.col(i)))
        detail::throw_invalid("hard-sphere start has an overlap at particle ", i, "; relax or dilute the configuration first");
  }

  S max_displacement() const noexcept { return m_delta; }
  const hard_sphere_mc_statistics& statistics() const noexcept { return m_stats; }
  void reset_statistics() noexcept { m_stats = {}; }

  /// One trial move of a particle chosen uniformly at random; true if accepted.
  bool trial() {
    const auto n = static_cast<std::uint64_t>(m_x.cols());
    const auto i = static_cast<index_type>(m_rng.below(n));
    vector_t<dim, S> y = m_x.col(i);
    for (int k = 0; k < dim; ++k) y[k] += m_delta * S(2 * m_rng.uniform() - 1);
    ++m_stats.trials;
    if (overlaps(i, y)) return false;
    m_x.col(i) = y;
    move_to_cell(i);
    ++m_stats.accepted;
    return true;
  }

  /// N trial moves.
  void sweep() {
    for (Eigen::Index k = 0; k < m_x.cols(); ++k) trial();
  }

  /// `sweeps` sweeps; with `adapt`, after each sweep delta is scaled towards an acceptance
  /// of `target` (adapt only while equilibrating: a changing delta breaks detailed balance).
  hard_sphere_mc_statistics run(long sweeps, bool adapt = false, double target = 0.4) {
    hard_sphere_mc_statistics total;
    for (long s = 0; s < sweeps; ++s) {
      const auto before = m_stats;
      sweep();
      const long tr = m_stats.trials - before.trials, ac = m_stats.accepted - before.accepted;
      total.trials += tr;
      total.accepted += ac;
      if (adapt && tr > 0) {
        const double a = double(ac) / double(tr);
        m_delta *= S(a > target ? 1.05 : 0.95);
        const S cap = m_box.min_width() / 4;
        if (m_delta > cap) m_delta = cap;
      }
    }
    return total;
  }

  /// Smallest r_ij / D_ij over all pairs, by brute force (a check, O(N^2)).
  S min_gap_ratio() const {
    using std::sqrt;
    S best = std::numeric_limits<S>::infinity();
    for (Eigen::Index i = 0; i < m_x.cols(); ++i)
      for (Eigen::Index j = i + 1; j < m_x.cols(); ++j) {
        const S r = sqrt(m_box.minimum_image((m_x.col(i) - m_x.col(j)).eval()).squaredNorm());
        best = std::min(best, r / m_sizes.pair_diameter(index_type(i), index_type(j)));
      }
    return best;
  }

 private:
  int cell_index(const vector_t<dim, S>& y) const { return m_grid.cell_of_point(m_box, y); }
  void rebuild() {
    m_grid.build(m_x, m_box, m_sizes.max_diameter());
    m_cells.assign(static_cast<std::size_t>(m_grid.cell_count()), {});
    m_cell_of.resize(static_cast<std::size_t>(m_x.cols()));
    for (index_type i = 0; i < static_cast<index_type>(m_x.cols()); ++i) {
      const int c = m_grid.cell_of(i);
      m_cell_of[static_cast<std::size_t>(i)] = c;
      m_cells[static_cast<std::size_t>(c)].push_back(i);
    }
  }
  void move_to_cell(index_type i) {
    const int c = cell_index(m_x.col(i));
    int& old = m_cell_of[static_cast<std::size_t>(i)];
    if (c == old) return;
    auto& from = m_cells[static_cast<std::size_t>(old)];
    for (auto& p : from)
      if (p == i) { p = from.back(); from.pop_back(); break; }
    m_cells[static_cast<std::size_t>(c)].push_back(i);
    old = c;
  }
  bool overlaps(index_type i, const vector_t<dim, S>& y) const {
    bool hit = false;
    m_grid.for_each_adjacent(cell_index(y), [&](int c2) {
      if (hit) return;
      for (index_type j : m_cells[static_cast<std::size_t>(c2)]) {
        if (j == i) continue;
        const S dij = m_sizes.pair_diameter(i, j);
        if (m_box.minimum_image((y - m_x.col(j)).eval()).squaredNorm() < dij * dij) { hit = true; return; }
      }
    });
    return hit;
  }

  const Box& m_box;
  const Sizes& m_sizes;
  positions_type& m_x;
  rng m_rng;
  S m_delta;
  hard_sphere_mc_statistics m_stats;
  cell_grid<dim> m_grid;
  std::vector<std::vector<index_type>> m_cells;
  std::vector<int> m_cell_of;
};

}  // namespace jampack
