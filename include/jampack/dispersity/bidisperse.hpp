#pragma once
/// \file
/// Binary mixtures.

#include <cmath>
#include <cstdint>
#include <vector>

#include "../core/error.hpp"
#include "concepts.hpp"

namespace jampack {

/// Two species with diameters D_small and D_large; one byte a particle says which. Default: the
/// paper's BD model, D_large / D_small = 1.4 at 50:50 (D_small = 1 is the length unit).
/// Contact distances are looked up in a 3-entry table indexed by type_i + type_j.
template <class Scalar = double>
class bidisperse {
 public:
  using scalar_type = Scalar;
  static constexpr const char* name() noexcept { return "bd"; }

  bidisperse() = default;
  /// N particles, the first N - round(N * fraction_large) small, the rest large.
  bidisperse(index_type n, Scalar d_small = 1, Scalar d_large = Scalar(7) / Scalar(5),
             double fraction_large = 0.5)
      : bidisperse(make_types(n, fraction_large), d_small, d_large) {}
  /// Explicit types: 0 small, 1 large.
  bidisperse(std::vector<std::uint8_t> types, Scalar d_small, Scalar d_large)
      : m_types(std::move(types)) {
    using std::isfinite;
    if (!(d_small > 0) || !isfinite(d_small)) detail::throw_invalid("small diameter is ", d_small, "; diameters must be finite and > 0");
    if (!(d_large > 0) || !isfinite(d_large)) detail::throw_invalid("large diameter is ", d_large, "; diameters must be finite and > 0");
    for (std::size_t i = 0; i < m_types.size(); ++i)
      if (m_types[i] > 1) detail::throw_invalid("type of particle ", i, " is ", int(m_types[i]), "; bidisperse types are 0 (small) or 1 (large)");
    m_table[0] = d_small;
    m_table[1] = (d_small + d_large) / 2;
    m_table[2] = d_large;
  }

  Scalar diameter(index_type i) const noexcept { return m_table[2 * m_types[i]]; }
  /// Size classes are the types: D_ij = class_pair_diameter(type_i, type_j).
  static constexpr int class_count = 2;
  int size_class(index_type i) const noexcept { return m_types[static_cast<std::size_t>(i)]; }
  Scalar class_pair_diameter(int a, int b) const noexcept { return m_table[a + b]; }
  Scalar pair_diameter(index_type i, index_type j) const noexcept {
    return m_table[m_types[i] + m_types[j]];
  }
  Scalar max_diameter() const noexcept { return m_table[2] > m_table[0] ? m_table[2] : m_table[0]; }
  Scalar min_diameter() const noexcept { return m_table[2] < m_table[0] ? m_table[2] : m_table[0]; }
  Scalar small_diameter() const noexcept { return m_table[0]; }
  Scalar large_diameter() const noexcept { return m_table[2]; }
  std::uint8_t type(index_type i) const noexcept { return m_types[i]; }
  void swap(index_type i, index_type j) noexcept { std::swap(m_types[i], m_types[j]); }
  void check(index_type n) const {
    if (static_cast<std::size_t>(n) != m_types.size())
      detail::throw_invalid("bidisperse sizes hold ", m_types.size(), " particles but the configuration has ", n);
  }

 private:
  static std::vector<std::uint8_t> make_types(index_type n, double fraction_large) {
    if (n < 0) detail::throw_invalid("particle count is ", n, "; it must be >= 0");
    if (!(fraction_large >= 0 && fraction_large <= 1))
      detail::throw_invalid("fraction of large particles is ", fraction_large, "; it must lie in [0, 1]");
    const auto n_large = static_cast<index_type>(std::llround(fraction_large * n));
    std::vector<std::uint8_t> t(static_cast<std::size_t>(n), 0);
    for (index_type i = n - n_large; i < n; ++i) t[static_cast<std::size_t>(i)] = 1;
    return t;
  }
  std::vector<std::uint8_t> m_types;
  Scalar m_table[3] = {1, Scalar(6) / Scalar(5), Scalar(7) / Scalar(5)};
};
static_assert(SwappableDispersity<bidisperse<>> && ClassedDispersity<bidisperse<>>);

}  // namespace jampack
