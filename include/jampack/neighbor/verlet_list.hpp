#pragma once
/// \file
/// Verlet neighbor list with a skin, rebuilt by itself.

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <vector>

#include "concepts.hpp"
#include "detail/cell_grid.hpp"

namespace jampack {

/// Half Verlet list (each pair once, i < j) of the pairs closer than their range plus `skin`,
/// built through a cell grid and stored in compressed rows.
///
/// Rebuild rule. Between builds the particles move and the box deforms affinely by
/// F = A A_0^-1 (A the box's affine matrix with the unreduced tilt; it captures shear and volume
/// changes exactly). With u_i = x_i - F x_i(0) the non-affine displacement and
/// delta = max_i |u_i|, a pair that was farther than r + skin is now at least
/// s_min(F) (r + skin) - 2 delta away, s_min the smallest singular value of F. So the list is
/// complete while (s_min - 1) r + s_min skin - 2 delta >= 0 for every pair range r in
/// [r_min, r_max]; `prepare` rebuilds when that fails. At fixed box this is the textbook rule
/// "rebuild when a particle has moved more than half the skin"; an AQS strain step of 1e-4 or an
/// enthalpy volume step consumes only its share of the skin instead of forcing a rebuild.
template <int Dim, class Scalar = double>
class verlet_list {
 public:
  using scalar_type = Scalar;
  static constexpr const char* name() noexcept { return "verlet-list"; }

  explicit verlet_list(Scalar skin = Scalar(0.1)) : m_skin(skin) {
    if (!(skin >= 0)) detail::throw_invalid("Verlet skin is ", skin, "; it must be >= 0");
  }
  Scalar skin() const noexcept { return m_skin; }
  /// Number of builds since construction (a statistic for benchmarks and tests).
  long builds() const noexcept { return m_builds; }
  std::size_t pair_count() const noexcept { return m_neighbors.size(); }
  /// Forget the list: the next `prepare` rebuilds (after sizes changed, say).
  void invalidate() noexcept { m_valid = false; }

  template <class Box, class Range>
  void prepare(const positions_t<Dim, Scalar>& x, const Box& box, const Range& range) {
    if (!m_valid || x.cols() != m_x0.cols() || !still_complete(x, box, range)) build(x, box, range);
  }

  template <class Box, class Visit>
  void for_each_pair(const positions_t<Dim, Scalar>& x, const Box& box, Visit&& visit) const {
    const auto n = static_cast<index_type>(x.cols());
    const Scalar* px = x.data();
    const index_type* nb = m_neighbors.data();
    for (index_type i = 0; i < n; ++i) {
      const vector_t<Dim, Scalar> xi = Eigen::Map<const vector_t<Dim, Scalar>>(px + Dim * i);
      const index_type end = m_begin[static_cast<std::size_t>(i) + 1];
      for (index_type k = m_begin[static_cast<std::size_t>(i)]; k < end; ++k) {
        const index_type j = nb[k];
        const vector_t<Dim, Scalar> d =
            box.minimum_image((xi - Eigen::Map<const vector_t<Dim, Scalar>>(px + Dim * j)).eval());
        visit(i, j, d);
      }
    }
  }

 private:
  template <class Box, class Range>
  bool still_complete(const positions_t<Dim, Scalar>& x, const Box& box, const Range& range) const {
    using std::sqrt;
    const matrix_t<Dim, Scalar> a = box.affine_matrix();
    const bool same_box = (a == m_a0);
    const matrix_t<Dim, Scalar> f = same_box ? matrix_t<Dim, Scalar>::Identity() : (a * m_a0_inv).eval();
    const Scalar s_min =
        same_box ? Scalar(1) : Eigen::JacobiSVD<matrix_t<Dim, Scalar>>(f).singularValues().minCoeff();
    Scalar delta2 = 0;
    const auto n = x.cols();
    for (Eigen::Index i = 0; i < n; ++i) {
      const Scalar u2 = same_box ? (x.col(i) - m_x0.col(i)).squaredNorm()
                                 : (x.col(i) - f * m_x0.col(i)).squaredNorm();
      delta2 = u2 > delta2 ? u2 : delta2;
    }
    const Scalar two_delta = 2 * sqrt(delta2);
    const Scalar r = s_min < 1 ? range.max : range.min;
    return (s_min - 1) * r + s_min * m_skin - two_delta >= 0;
  }

  template <class Box, class Range>
  void build(const positions_t<Dim, Scalar>& x, const Box& box, const Range& range) {
    const auto n = static_cast<index_type>(x.cols());
    m_grid.build(x, box, range.max + m_skin);
    const auto& p = m_grid.particles();
    m_begin.assign(static_cast<std::size_t>(n) + 1, 0);
    m_neighbors.clear();
    for (index_type i = 0; i < n; ++i) {
      const vector_t<Dim, Scalar> xi = x.col(i);
      m_grid.for_each_adjacent(m_grid.cell_of(i), [&](int c2) {
        for (index_type b = m_grid.cell_begin(c2); b < m_grid.cell_begin(c2 + 1); ++b) {
          const index_type j = p[static_cast<std::size_t>(b)];
          if (j <= i) continue;
          const Scalar cut = range.pair(i, j) + m_skin;
          if (box.minimum_image((xi - x.col(j)).eval()).squaredNorm() < cut * cut)
            m_neighbors.push_back(j);
        }
      });
      m_begin[static_cast<std::size_t>(i) + 1] = static_cast<index_type>(m_neighbors.size());
    }
    m_x0 = x;
    m_a0 = box.affine_matrix();
    m_a0_inv = m_a0.inverse();
    m_valid = true;
    ++m_builds;
  }

  Scalar m_skin;
  bool m_valid = false;
  long m_builds = 0;
  detail::cell_grid<Dim> m_grid;
  std::vector<index_type> m_begin;
  std::vector<index_type> m_neighbors;
  positions_t<Dim, Scalar> m_x0;
  matrix_t<Dim, Scalar> m_a0 = matrix_t<Dim, Scalar>::Identity();
  matrix_t<Dim, Scalar> m_a0_inv = matrix_t<Dim, Scalar>::Identity();
};

}  // namespace jampack
