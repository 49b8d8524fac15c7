#pragma once
/// \file
/// The cell grid shared by the neighbor lists, the hard-sphere Monte Carlo and the random
/// configurations: binning of particles into cells of the (possibly sheared) periodic cell, in fractional
/// coordinates. A pair closer than `range` differs by at most one cell along each axis because
/// each axis gets n_k = floor(w_k / range) cells, w_k the width of the cell across axis k
/// (w_k = 1 / |row k of h^-1|). Axes with fewer than 3 cells are scanned whole, so no pair is
/// visited twice.

#include <Eigen/LU>
#include <array>
#include <cmath>
#include <vector>

#include "../boundary/concepts.hpp"
#include "../core/config.hpp"
#include "../core/scalar.hpp"
#include "../core/vector.hpp"

namespace jampack {

template <int Dim>
class cell_grid {
 public:
  /// Bin x. Afterwards `cell_begin(c)..cell_begin(c+1)` index `particles()` for cell c.
  template <class Box, class S>
  void build(const positions_t<Dim, S>& x, const Box& box, S range) {
    using std::floor;
    using std::sqrt;
    // widths of the reduced cell: h columns are the images of the unit vectors
    matrix_t<Dim, S> h;
    for (int k = 0; k < Dim; ++k) h.col(k) = box.cartesian(vector_t<Dim, S>::Unit(k));
    const matrix_t<Dim, S> hinv = h.inverse();
    m_total = 1;
    for (int k = 0; k < Dim; ++k) {
      const S width = S(1) / sqrt(hinv.row(k).squaredNorm());
      const auto n = static_cast<int>(floor(width / range));
      m_n[k] = n < 1 ? 1 : (n > 1024 ? 1024 : n);
      m_total *= m_n[k];
    }
    const auto np = static_cast<index_type>(x.cols());
    m_cell_of.resize(static_cast<std::size_t>(np));
    m_begin.assign(static_cast<std::size_t>(m_total) + 1, 0);
    for (index_type i = 0; i < np; ++i) {
      const int c = cell_of_point(box, x.col(i).eval());
      m_cell_of[static_cast<std::size_t>(i)] = c;
      ++m_begin[static_cast<std::size_t>(c) + 1];
    }
    for (int c = 0; c < m_total; ++c) m_begin[c + 1] += m_begin[c];
    m_particles.resize(static_cast<std::size_t>(np));
    std::vector<index_type> fill(m_begin.begin(), m_begin.end() - 1);
    for (index_type i = 0; i < np; ++i)
      m_particles[static_cast<std::size_t>(fill[m_cell_of[static_cast<std::size_t>(i)]]++)] = i;
  }

  /// The cell of any point y (wrapped into the periodic cell): the rule build() bins by.
  template <class Box, class S>
  int cell_of_point(const Box& box, const vector_t<Dim, S>& y) const {
    const vector_t<Dim, S> s = box.fractional(y);
    int c = 0;
    for (int k = Dim - 1; k >= 0; --k) {
      const S w = s[k] - detail::floor_fast(s[k]);  // wrapped into [0, 1)
      int ck = static_cast<int>(w * m_n[k]);
      ck = ck >= m_n[k] ? m_n[k] - 1 : (ck < 0 ? 0 : ck);
      c = c * m_n[k] + ck;
    }
    return c;
  }

  int cell_count() const noexcept { return m_total; }
  const std::array<int, Dim>& shape() const noexcept { return m_n; }
  index_type cell_begin(int c) const noexcept { return m_begin[static_cast<std::size_t>(c)]; }
  const std::vector<index_type>& particles() const noexcept { return m_particles; }
  int cell_of(index_type i) const noexcept { return m_cell_of[static_cast<std::size_t>(i)]; }

  /// Calls visit(c2) for every cell c2 adjacent to (or equal to) c, each exactly once.
  template <class Visit>
  void for_each_adjacent(int c, Visit&& visit) const {
    std::array<int, Dim> ck;
    for (int k = 0; k < Dim; ++k) {
      ck[k] = c % m_n[k];
      c /= m_n[k];
    }
    std::array<int, Dim> lo, hi;
    for (int k = 0; k < Dim; ++k) {
      if (m_n[k] >= 3) { lo[k] = ck[k] - 1; hi[k] = ck[k] + 1; }
      else { lo[k] = 0; hi[k] = m_n[k] - 1; }
    }
    std::array<int, Dim> o = lo;
    while (true) {
      int c2 = 0;
      for (int k = Dim - 1; k >= 0; --k) {
        const int w = (o[k] + m_n[k]) % m_n[k];
        c2 = c2 * m_n[k] + w;
      }
      visit(c2);
      int k = 0;
      while (k < Dim && ++o[k] > hi[k]) { o[k] = lo[k]; ++k; }
      if (k == Dim) break;
    }
  }

 private:
  std::array<int, Dim> m_n{};
  int m_total = 0;
  std::vector<int> m_cell_of;
  std::vector<index_type> m_begin;
  std::vector<index_type> m_particles;
};

}  // namespace jampack
