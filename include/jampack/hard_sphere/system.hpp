#pragma once
/// \file
/// A system of hard spheres: a periodic box, positions and one diameter per particle. Hard
/// spheres have no energy landscape, so they are not a scene: the protocols (event-driven MD,
/// swap MC, their hybrid) drive this state. The diameters are mutable because swap MC exchanges
/// them and Lubachevsky-Stillinger growth inflates them; scenes that do not swap never see this
/// type. The hand-over to the T = 0 protocols is a configuration record (to_record / from_record).

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "../boundary/periodic_box.hpp"
#include "../core/compensated_sum.hpp"
#include "../core/error.hpp"
#include "../core/vector.hpp"
#include "../io/record.hpp"

namespace jampack {

/// The overlap threshold of every hard-sphere protocol: r_ij / D_ij below 1 - 1e-12 is an error
/// (a bug or a corrupted start), not round-off.
inline constexpr double hard_sphere_overlap_tolerance = 1e-12;

/// N hard spheres of diameters D_i in a periodic box (cube or square), r_ij taken under the
/// minimum image. Valid (no overlap) when r_ij >= D_ij = (D_i + D_j) / 2 for every pair.
template <int Dim, class Scalar = double>
class hard_sphere_system {
 public:
  static constexpr int dim = Dim;
  using scalar_type = Scalar;
  using box_type = periodic_box<Dim, Scalar>;
  using positions_type = positions_t<Dim, Scalar>;
  using vector_type = vector_t<Dim, Scalar>;

  hard_sphere_system() = default;
  /// Throws invalid_input for a size mismatch, N < 2, a diameter <= 0 or a non-finite coordinate.
  hard_sphere_system(const box_type& box, positions_type x, std::vector<Scalar> diameters)
      : m_box(box), m_x(std::move(x)), m_d(std::move(diameters)) {
    using std::isfinite;
    if (static_cast<std::size_t>(m_x.cols()) != m_d.size())
      detail::throw_invalid("hard-sphere system has ", m_x.cols(), " positions but ", m_d.size(), " diameters");
    if (m_d.size() < 2) detail::throw_invalid("hard-sphere system has ", m_d.size(), " particles; it needs N >= 2");
    for (std::size_t i = 0; i < m_d.size(); ++i)
      if (!(m_d[i] > 0) || !isfinite(m_d[i]))
        detail::throw_invalid("diameter of particle ", i, " is ", m_d[i], "; diameters must be finite and > 0");
    for (Eigen::Index i = 0; i < m_x.cols(); ++i)
      for (int k = 0; k < Dim; ++k)
        if (!isfinite(m_x(k, i))) detail::throw_invalid("coordinate ", k, " of particle ", i, " is ", m_x(k, i));
  }

  index_type size() const noexcept { return static_cast<index_type>(m_d.size()); }
  const box_type& box() const noexcept { return m_box; }
  box_type& box() noexcept { return m_box; }
  const positions_type& positions() const noexcept { return m_x; }
  positions_type& positions() noexcept { return m_x; }
  const std::vector<Scalar>& diameters() const noexcept { return m_d; }
  std::vector<Scalar>& diameters() noexcept { return m_d; }
  Scalar diameter(index_type i) const noexcept { return m_d[static_cast<std::size_t>(i)]; }
  Scalar pair_diameter(index_type i, index_type j) const noexcept {
    return Scalar(0.5) * (m_d[static_cast<std::size_t>(i)] + m_d[static_cast<std::size_t>(j)]);
  }
  Scalar max_diameter() const noexcept { return *std::max_element(m_d.begin(), m_d.end()); }
  /// Exchange the diameters of i and j (the swap move).
  void swap(index_type i, index_type j) noexcept {
    std::swap(m_d[static_cast<std::size_t>(i)], m_d[static_cast<std::size_t>(j)]);
  }
  /// D_i -> f D_i for every i (the box stays).
  void scale_diameters(Scalar f) {
    if (!(f > 0)) detail::throw_invalid("diameter scale factor is ", f, "; it must be > 0");
    for (auto& d : m_d) d *= f;
  }
  /// Box, positions and diameters all times f: the same state in another length unit (phi,
  /// every r_ij / D_ij and beta P / rho unchanged).
  void scale_lengths(Scalar f) {
    if (!(f > 0) || !std::isfinite(double(f))) detail::throw_invalid("length scale factor is ", f, "; it must be finite and > 0");
    m_box = box_type((m_box.lengths() * f).eval());
    m_x *= f;
    scale_diameters(f);
  }

  /// phi = (1/V) sum_i v_d(D_i / 2).
  Scalar packing_fraction() const {
    neumaier_sum<Scalar> v;
    const Scalar pi = std::numbers::pi_v<Scalar>;
    for (Scalar d : m_d) v.add(Dim == 3 ? pi / 6 * d * d * d : pi / 4 * d * d);
    return v.value() / m_box.volume();
  }
  /// Number density N / V.
  Scalar number_density() const noexcept { return Scalar(size()) / m_box.volume(); }

  /// Wrap every position into [0, L_k).
  void wrap() noexcept {
    for (Eigen::Index i = 0; i < m_x.cols(); ++i)
      for (int k = 0; k < Dim; ++k) {
        const Scalar l = m_box.lengths()[k];
        m_x(k, i) -= l * std::floor(m_x(k, i) / l);
        if (m_x(k, i) >= l) m_x(k, i) -= l;
      }
  }

  /// The hand-over check of every hard-sphere protocol (EDMD, swap MC): invalid_input if a pair
  /// overlaps beyond hard_sphere_overlap_tolerance, then the positions wrapped into the box.
  void check_and_wrap() {
    const Scalar ratio = min_gap_ratio();
    if (ratio < Scalar(1 - hard_sphere_overlap_tolerance))
      detail::throw_invalid("hard-sphere configuration has an overlap: min r_ij/D_ij = ", ratio);
    wrap();
  }

  /// Smallest r_ij / D_ij over all pairs closer than the largest diameter (cell search, O(N));
  /// +inf when no pair is that close. Below 1 means an overlap.
  Scalar min_gap_ratio() const {
    using std::sqrt;
    const Scalar dmax = max_diameter();
    std::array<int, Dim> n{};
    int total = 1;
    for (int k = 0; k < Dim; ++k) {
      n[k] = std::max(1, static_cast<int>(std::floor(m_box.lengths()[k] / dmax)));
      total *= n[k];
    }
    std::vector<std::vector<index_type>> cells(static_cast<std::size_t>(total));
    std::vector<std::array<int, Dim>> coord(m_d.size());
    auto flat = [&](const std::array<int, Dim>& c) {
      int f = 0;
      for (int k = Dim - 1; k >= 0; --k) f = f * n[k] + c[k];
      return f;
    };
    for (index_type i = 0; i < size(); ++i) {
      auto& c = coord[static_cast<std::size_t>(i)];
      for (int k = 0; k < Dim; ++k) {
        const Scalar l = m_box.lengths()[k];
        Scalar s = m_x(k, i) / l;
        s -= std::floor(s);
        c[k] = std::min(n[k] - 1, std::max(0, static_cast<int>(s * n[k])));
      }
      cells[static_cast<std::size_t>(flat(c))].push_back(i);
    }
    Scalar best = std::numeric_limits<Scalar>::infinity();
    std::vector<int> seen;
    for (index_type i = 0; i < size(); ++i) {
      seen.clear();
      const auto& c = coord[static_cast<std::size_t>(i)];
      const int span = Dim == 3 ? 27 : 9;
      for (int o = 0; o < span; ++o) {
        std::array<int, Dim> c2;
        int rem = o;
        for (int k = 0; k < Dim; ++k) {
          c2[k] = ((c[k] + rem % 3 - 1) % n[k] + n[k]) % n[k];
          rem /= 3;
        }
        const int f = flat(c2);
        if (std::find(seen.begin(), seen.end(), f) != seen.end()) continue;  // few cells: visit once
        seen.push_back(f);
        for (index_type j : cells[static_cast<std::size_t>(f)]) {
          if (j <= i) continue;
          const Scalar r = sqrt(m_box.minimum_image((m_x.col(i) - m_x.col(j)).eval()).squaredNorm());
          best = std::min(best, r / pair_diameter(i, j));
        }
      }
    }
    return best;
  }

 private:
  box_type m_box;
  positions_type m_x;
  std::vector<Scalar> m_d;
};


/// Configuration record of a hard-sphere system (zero strain), readable by jampack-jam --input.
template <int Dim, class S>
configuration_record<S> to_record(const hard_sphere_system<Dim, S>& sys) {
  configuration_record<S> r;
  r.dim = Dim;
  for (int k = 0; k < Dim; ++k) r.lengths[static_cast<std::size_t>(k)] = sys.box().lengths()[k];
  if (Dim == 2) r.lengths[2] = S(1);
  const auto n = sys.size();
  r.coords.resize(static_cast<std::size_t>(Dim * n));
  for (index_type i = 0; i < n; ++i)
    for (int k = 0; k < Dim; ++k) {
      const S l = sys.box().lengths()[k];
      S x = sys.positions()(k, i);
      x -= l * std::floor(x / l);
      if (x >= l) x -= l;
      r.coords[static_cast<std::size_t>(Dim * i + k)] = x;
    }
  r.diameters = sys.diameters();
  r.types = species_of(r.diameters, &r.sizes_label);
  return r;
}

/// Hard-sphere system of a record. Throws invalid_input for a sheared record (hard-sphere
/// protocols run in an orthorhombic box) or a wrong dimension.
template <int Dim, class S>
hard_sphere_system<Dim, S> system_from_record(const configuration_record<S>& r) {
  if (r.dim != Dim) detail::throw_invalid("the configuration is ", r.dim, "D but a ", Dim, "D hard-sphere system was asked for");
  if (r.tilt != S(0) || r.strain != S(0))
    detail::throw_invalid("the configuration is sheared (strain ", r.strain, "); hard-sphere protocols need an unsheared box");
  vector_t<Dim, S> l;
  for (int k = 0; k < Dim; ++k) l[k] = r.lengths[static_cast<std::size_t>(k)];
  return hard_sphere_system<Dim, S>(periodic_box<Dim, S>(l), positions_of<Dim>(r), r.diameters);
}

}  // namespace jampack
