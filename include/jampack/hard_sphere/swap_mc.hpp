#pragma once
/// \file
/// Swap Monte Carlo of hard spheres (Berthier, Coslovich, Ninarello, Ozawa, PRL 116, 238002
/// (2016); Grigera and Parisi 2001). Each trial is, with probability p_swap, the exchange of the
/// diameters of two distinct particles chosen uniformly at random, otherwise a displacement of a
/// particle chosen uniformly by a vector uniform in the cube [-delta, delta]^d. Both proposals
/// are symmetric and a trial is accepted iff it creates no overlap, so detailed balance holds
/// with the uniform distribution over allowed (positions, diameter assignment) pairs. delta is
/// adapted only by `adapt` (equilibration); `run` keeps it fixed.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <vector>

#include "../core/error.hpp"
#include "../core/random.hpp"
#include "system.hpp"

namespace jampack {

struct swap_mc_parameters {
  double p_swap = 0.2;            ///< probability that a trial is a swap (0: plain local MC)
  double max_displacement = 0.1;  ///< delta, half-width of the displacement cube
  std::uint64_t seed = 1;
};

struct swap_mc_statistics {
  long trials = 0;
  long displacement_trials = 0;
  long displacement_accepted = 0;
  long swap_trials = 0;
  long swap_accepted = 0;
  double wall_seconds = 0;
  double displacement_acceptance() const noexcept { return displacement_trials ? double(displacement_accepted) / double(displacement_trials) : 0; }
  double swap_acceptance() const noexcept { return swap_trials ? double(swap_accepted) / double(swap_trials) : 0; }
  double trials_per_second() const noexcept { return wall_seconds > 0 ? double(trials) / wall_seconds : 0; }
  void add(const swap_mc_statistics& o) noexcept {
    trials += o.trials;
    displacement_trials += o.displacement_trials;
    displacement_accepted += o.displacement_accepted;
    swap_trials += o.swap_trials;
    swap_accepted += o.swap_accepted;
    wall_seconds += o.wall_seconds;
  }
};

/// Swap MC on a hard_sphere_system (positions and diameters changed in place). Cells are at
/// least D_max wide (swaps keep D_max); axes with fewer than 3 cells are scanned whole.
template <int Dim, class S = double>
class swap_mc {
 public:
  using system_type = hard_sphere_system<Dim, S>;
  using vector_type = vector_t<Dim, S>;

  swap_mc(system_type& sys, const swap_mc_parameters& p = {}) : m_sys(sys), m_p(p), m_rng(p.seed), m_delta(S(p.max_displacement)) {
    if (!(p.p_swap >= 0 && p.p_swap <= 1)) detail::throw_invalid("p_swap is ", p.p_swap, "; it must lie in [0, 1]");
    if (!(p.max_displacement > 0)) detail::throw_invalid("MC displacement is ", p.max_displacement, "; it must be > 0");
    load();
  }

  /// Re-read the system (after EDMD moved it). Throws invalid_input on an overlap.
  void load() {
    m_sys.check_and_wrap();
    const auto& l = m_sys.box().lengths();
    const S dmax = m_sys.max_diameter();
    for (int k = 0; k < Dim; ++k) {
      m_nc[k] = std::max(1, static_cast<int>(std::floor(l[k] / dmax)));
      m_w[k] = l[k] / S(m_nc[k]);
    }
    int total = 1;
    for (int k = 0; k < Dim; ++k) total *= m_nc[k];
    m_cells.assign(static_cast<std::size_t>(total), {});
    m_cell_of.assign(static_cast<std::size_t>(m_sys.size()), 0);
    for (index_type i = 0; i < m_sys.size(); ++i) {
      const int c = cell_index(m_sys.positions().col(i));
      m_cell_of[static_cast<std::size_t>(i)] = c;
      m_cells[static_cast<std::size_t>(c)].push_back(i);
    }
  }

  S max_displacement() const noexcept { return m_delta; }
  const swap_mc_statistics& statistics() const noexcept { return m_stats; }
  void reset_statistics() noexcept { m_stats = {}; }

  /// One trial; true if accepted.
  bool trial() noexcept {
    ++m_stats.trials;
    const auto n = static_cast<std::uint64_t>(m_sys.size());
    if (m_p.p_swap > 0 && m_rng.uniform() < m_p.p_swap) {
      ++m_stats.swap_trials;
      const auto i = static_cast<index_type>(m_rng.below(n));
      auto j = static_cast<index_type>(m_rng.below(n - 1));
      if (j >= i) ++j;  // j uniform over the others
      const S di = m_sys.diameter(i), dj = m_sys.diameter(j);
      // D_ij is symmetric, so the pair (i, j) itself cannot start to overlap
      if (di != dj && (overlaps(i, m_sys.positions().col(i), dj, j) || overlaps(j, m_sys.positions().col(j), di, i))) return false;
      m_sys.swap(i, j);
      ++m_stats.swap_accepted;
      return true;
    }
    ++m_stats.displacement_trials;
    const auto i = static_cast<index_type>(m_rng.below(n));
    vector_type y = m_sys.positions().col(i);
    for (int k = 0; k < Dim; ++k) {
      y[k] += m_delta * S(2 * m_rng.uniform() - 1);
      const S l = m_sys.box().lengths()[k];
      if (y[k] >= l) y[k] -= l;
      else if (y[k] < 0) y[k] += l;
    }
    if (overlaps(i, y, m_sys.diameter(i), i)) return false;
    m_sys.positions().col(i) = y;
    move_to_cell(i);
    ++m_stats.displacement_accepted;
    return true;
  }
  void sweep() noexcept {
    for (index_type k = 0; k < m_sys.size(); ++k) trial();
  }
  /// `sweeps` sweeps at fixed delta (production: detailed balance exact). Statistics of this call.
  swap_mc_statistics run(long sweeps) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto before = m_stats;
    for (long s = 0; s < sweeps; ++s) sweep();
    m_stats.wall_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    swap_mc_statistics d = m_stats;
    d.trials -= before.trials;
    d.displacement_trials -= before.displacement_trials;
    d.displacement_accepted -= before.displacement_accepted;
    d.swap_trials -= before.swap_trials;
    d.swap_accepted -= before.swap_accepted;
    d.wall_seconds -= before.wall_seconds;
    return d;
  }
  /// Equilibration only: `sweeps` sweeps, after each delta scaled towards a displacement
  /// acceptance `target` (capped at a quarter of the box). Breaks detailed balance while it runs.
  void adapt(long sweeps, double target = 0.4) {
    for (long s = 0; s < sweeps; ++s) {
      const auto r = run(1);
      if (r.displacement_trials == 0) continue;
      m_delta *= S(r.displacement_acceptance() > target ? 1.05 : 0.95);
      m_delta = std::min(m_delta, m_sys.box().min_width() / 4);
    }
  }

 private:
  int cell_index(const vector_type& y) const noexcept {
    int c = 0;
    for (int k = Dim - 1; k >= 0; --k) {
      int ck = static_cast<int>(y[k] / m_w[k]);
      ck = ck >= m_nc[k] ? m_nc[k] - 1 : (ck < 0 ? 0 : ck);
      c = c * m_nc[k] + ck;
    }
    return c;
  }
  void move_to_cell(index_type i) {
    const int c = cell_index(m_sys.positions().col(i));
    int& old = m_cell_of[static_cast<std::size_t>(i)];
    if (c == old) return;
    auto& from = m_cells[static_cast<std::size_t>(old)];
    for (auto& q : from)
      if (q == i) { q = from.back(); from.pop_back(); break; }
    m_cells[static_cast<std::size_t>(c)].push_back(i);
    old = c;
  }
  /// Would particle i at y with diameter d overlap any particle other than i and `skip`?
  bool overlaps(index_type i, const vector_type& y, S d, index_type skip) const noexcept {
    std::array<std::array<int, 3>, Dim> opts;
    std::array<int, Dim> count;
    int c = cell_index(y);
    for (int k = 0; k < Dim; ++k) {
      const int ck = c % m_nc[k];
      c /= m_nc[k];
      if (m_nc[k] >= 3) {
        opts[k] = {(ck - 1 + m_nc[k]) % m_nc[k], ck, (ck + 1) % m_nc[k]};
        count[k] = 3;
      } else {
        for (int q = 0; q < m_nc[k]; ++q) opts[k][static_cast<std::size_t>(q)] = q;
        count[k] = m_nc[k];
      }
    }
    const auto& l = m_sys.box().lengths();
    const auto& x = m_sys.positions();
    auto check_cell = [&](int cell) {
      for (index_type j : m_cells[static_cast<std::size_t>(cell)]) {
        if (j == i || j == skip) continue;
        const S dij = S(0.5) * (d + m_sys.diameter(j));
        S r2 = 0;
        for (int k = 0; k < Dim; ++k) {
          S dk = y[k] - x(k, j);
          dk -= l[k] * std::round(dk / l[k]);
          r2 += dk * dk;
        }
        if (r2 < dij * dij) return true;
      }
      return false;
    };
    if constexpr (Dim == 3) {
      for (int a = 0; a < count[2]; ++a)
        for (int b = 0; b < count[1]; ++b)
          for (int e = 0; e < count[0]; ++e)
            if (check_cell((opts[2][a] * m_nc[1] + opts[1][b]) * m_nc[0] + opts[0][e])) return true;
    } else {
      for (int b = 0; b < count[1]; ++b)
        for (int e = 0; e < count[0]; ++e)
          if (check_cell(opts[1][b] * m_nc[0] + opts[0][e])) return true;
    }
    return false;
  }

  system_type& m_sys;
  swap_mc_parameters m_p;
  rng m_rng;
  S m_delta;
  swap_mc_statistics m_stats;
  std::array<int, Dim> m_nc{};
  std::array<S, Dim> m_w{};
  std::vector<std::vector<index_type>> m_cells;
  std::vector<int> m_cell_of;
};

}  // namespace jampack
