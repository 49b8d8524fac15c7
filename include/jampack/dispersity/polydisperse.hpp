#pragma once
/// \file
/// Continuous size distributions: one diameter per particle.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "../core/assert.hpp"
#include "../core/error.hpp"
#include "../core/random.hpp"
#include "concepts.hpp"

namespace jampack {

/// One diameter per particle, D_ij = (D_i + D_j)/2. Holds any list; `paper_polydisperse` draws
/// the paper's PD model.
template <class Scalar = double>
class polydisperse {
 public:
  using scalar_type = Scalar;
  static constexpr const char* name() noexcept { return "pd"; }

  polydisperse() = default;
  explicit polydisperse(std::vector<Scalar> diameters) : m_d(std::move(diameters)) {
    using std::isfinite;
    for (std::size_t i = 0; i < m_d.size(); ++i)
      if (!(m_d[i] > 0) || !isfinite(m_d[i]))
        detail::throw_invalid("diameter of particle ", i, " is ", m_d[i], "; diameters must be finite and > 0");
    if (!m_d.empty()) {
      const auto [lo, hi] = std::minmax_element(m_d.begin(), m_d.end());
      m_min = *lo;
      m_max = *hi;
    }
  }

  // Indices below size() are the caller's invariant: every entry point checks the sizes against
  // N with check(n) (scene::check, make_record, box_for_packing_fraction), so these stay loads.
  Scalar diameter(index_type i) const noexcept {
    JAMPACK_ASSERT(i >= 0 && static_cast<std::size_t>(i) < m_d.size() && "polydisperse: particle index beyond the size list (call check(n))");
    return m_d[static_cast<std::size_t>(i)];
  }
  Scalar pair_diameter(index_type i, index_type j) const noexcept {
    JAMPACK_ASSERT(i >= 0 && j >= 0 && static_cast<std::size_t>(std::max(i, j)) < m_d.size() &&
                   "polydisperse: particle index beyond the size list (call check(n))");
    return Scalar(0.5) * (m_d[static_cast<std::size_t>(i)] + m_d[static_cast<std::size_t>(j)]);
  }
  Scalar max_diameter() const noexcept { return m_max; }
  Scalar min_diameter() const noexcept { return m_min; }
  const std::vector<Scalar>& diameters() const noexcept { return m_d; }
  void swap(index_type i, index_type j) noexcept {
    std::swap(m_d[static_cast<std::size_t>(i)], m_d[static_cast<std::size_t>(j)]);
  }
  void check(index_type n) const {
    if (static_cast<std::size_t>(n) != m_d.size())
      detail::throw_invalid("polydisperse sizes hold ", m_d.size(), " diameters but the configuration has ", n);
  }

 private:
  std::vector<Scalar> m_d;
  Scalar m_min{1};
  Scalar m_max{1};
};
static_assert(SwappableDispersity<polydisperse<>>);

/// Diameters drawn from P(D) ~ D^-3 on [D_min, D_min / ratio], by inversion of the cumulative
/// distribution: D = (D_min^-2 - u (D_min^-2 - D_max^-2))^(-1/2), u uniform in [0, 1).
/// The mean of this distribution is 2 D_min D_max / (D_min + D_max); `paper_polydisperse`
/// chooses D_min so that it is 1. Deterministic for a seed (jampack's own generator).
template <class Scalar = double>
std::vector<Scalar> inverse_cube_diameters(index_type n, Scalar d_min, Scalar ratio, std::uint64_t seed) {
  using std::sqrt;
  if (n < 0) detail::throw_invalid("particle count is ", n, "; it must be >= 0");
  if (!(d_min > 0)) detail::throw_invalid("minimum diameter is ", d_min, "; it must be > 0");
  if (!(ratio > 0 && ratio <= 1)) detail::throw_invalid("size ratio D_min/D_max is ", ratio, "; it must lie in (0, 1]");
  const Scalar d_max = d_min / ratio;
  const Scalar a = Scalar(1) / (d_min * d_min), b = Scalar(1) / (d_max * d_max);
  rng gen(seed);
  std::vector<Scalar> d(static_cast<std::size_t>(n));
  for (auto& di : d) di = Scalar(1) / sqrt(a - Scalar(gen.uniform()) * (a - b));
  return d;
}

/// The paper's PD model: P(D) ~ D^-3 on [D_min, D_min/0.45] with mean diameter 1, which fixes
/// D_min = 1.45 / 2 = 0.725 (D_max = 1.6111...).
template <class Scalar = double>
polydisperse<Scalar> paper_polydisperse(index_type n, std::uint64_t seed) {
  const Scalar ratio = Scalar(45) / Scalar(100);
  const Scalar d_min = (Scalar(1) + ratio) / Scalar(2);  // mean 2 a b/(a+b) = 1 with b = a/ratio
  return polydisperse<Scalar>(inverse_cube_diameters<Scalar>(n, d_min, ratio, seed));
}

}  // namespace jampack
