#pragma once
/// \file
/// Swap Monte Carlo of hard spheres (Berthier, Coslovich, Ninarello, Ozawa, PRL 116, 238002
/// (2016); Grigera and Parisi 2001). Each trial is, with probability p_swap, the exchange of the
/// diameters of two distinct particles chosen uniformly at random, otherwise a displacement of a
/// particle chosen uniformly by a vector uniform in the cube [-delta, delta]^d. Both proposals
/// are symmetric and a trial is accepted iff it creates no overlap, so detailed balance holds
/// with the uniform distribution over allowed (positions, diameter assignment) pairs. delta is
/// adapted only by `adapt` (equilibration); `run` keeps it fixed.
///
/// Overlap checks go through a neighbour list: particle i lists every j closer than
/// D_max + skin at the last build, which holds any j that can touch i wherever i sits within
/// skin/2 of where it was at the build, whatever diameters a swap gives them (D_ij <= D_max).
/// A displacement beyond skin/2 is checked on the cells and, if accepted, rebuilds the list;
/// where that comes sooner than two sweeps after the last build (a fluid whose particles
/// diffuse past the skin), the list costs more than it saves and the cells alone serve until
/// the next load().
/// Which route checks a trial never changes its outcome, so the chain is the one without the
/// list, draw for draw (tests/hard_sphere/swap_mc.test.cpp).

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
  double skin = 0.3;              ///< neighbour-list skin, in units of D_max (0: cells only)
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
    if (!(p.skin >= 0 && p.skin <= 2)) detail::throw_invalid("neighbour-list skin is ", p.skin, " D_max; it must lie in [0, 2]");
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
    m_skin = S(m_p.skin) * dmax;
    // a list pays only where it holds fewer particles than the cells scanned; it needs every
    // axis at least 2 (D_max + skin) wide, so that no neighbour is listed twice
    bool wide = m_skin > 0;
    for (int k = 0; k < Dim; ++k) wide = wide && l[k] >= 2 * (dmax + m_skin);
    m_use_list = wide;
    if (m_use_list) build_list();
  }
  /// Rebuilds the neighbour list around the present positions (load does it; so does a
  /// displacement past skin/2).
  void build_list() {
    const S rc = m_sys.max_diameter() + m_skin, rc2 = rc * rc;
    const auto n = static_cast<std::size_t>(m_sys.size());
    const auto& x = m_sys.positions();
    const auto& l = m_sys.box().lengths();
    std::array<int, Dim> nc;  // a grid of its own, cells at least rc wide
    int total = 1;
    for (int k = 0; k < Dim; ++k) {
      nc[k] = std::max(1, static_cast<int>(std::floor(l[k] / rc)));
      total *= nc[k];
    }
    auto cell_of = [&](index_type i, std::array<int, Dim>& c) {
      int flat = 0;
      for (int k = Dim - 1; k >= 0; --k) {
        c[k] = std::min(nc[k] - 1, std::max(0, static_cast<int>(x(k, i) / l[k] * S(nc[k]))));
        flat = flat * nc[k] + c[k];
      }
      return flat;
    };
    std::vector<std::vector<index_type>> cells(static_cast<std::size_t>(total));
    std::array<int, Dim> c;
    for (std::size_t i = 0; i < n; ++i) cells[static_cast<std::size_t>(cell_of(static_cast<index_type>(i), c))].push_back(static_cast<index_type>(i));
    m_ref = x;
    m_start.assign(n + 1, 0);
    m_nbr.clear();
    const int span = Dim == 3 ? 27 : 9;
    for (std::size_t i = 0; i < n; ++i) {
      m_start[i] = m_nbr.size();
      const auto ii = static_cast<index_type>(i);
      cell_of(ii, c);
      for (int o = 0; o < span; ++o) {  // the 3^Dim block, each cell once where an axis has < 3
        std::array<int, Dim> off;
        int rem = o, flat = 0;
        bool repeat = false;
        for (int k = 0; k < Dim; ++k) {
          off[k] = rem % 3 - 1;
          rem /= 3;
          if (nc[k] < 3 && off[k] != 0 && (nc[k] == 1 || off[k] == 1)) repeat = true;
        }
        if (repeat) continue;
        for (int k = Dim - 1; k >= 0; --k) flat = flat * nc[k] + (c[k] + off[k] + nc[k]) % nc[k];
        for (index_type j : cells[static_cast<std::size_t>(flat)])
          if (j != ii && min_image_r2(x.col(ii), j) < rc2) m_nbr.push_back(j);
      }
    }
    m_start[n] = m_nbr.size();
    ++m_builds;
    m_built_at = m_trials;
  }
  long list_builds() const noexcept { return m_builds; }
  bool uses_list() const noexcept { return m_use_list; }

  S max_displacement() const noexcept { return m_delta; }
  const swap_mc_statistics& statistics() const noexcept { return m_stats; }
  void reset_statistics() noexcept { m_stats = {}; }

  /// One trial; true if accepted.
  bool trial() noexcept {
    ++m_stats.trials;
    ++m_trials;
    const auto n = static_cast<std::uint64_t>(m_sys.size());
    if (m_p.p_swap > 0 && m_rng.uniform() < m_p.p_swap) {
      ++m_stats.swap_trials;
      const auto i = static_cast<index_type>(m_rng.below(n));
      auto j = static_cast<index_type>(m_rng.below(n - 1));
      if (j >= i) ++j;  // j uniform over the others
      const S di = m_sys.diameter(i), dj = m_sys.diameter(j);
      // D_ij is symmetric, so the pair (i, j) itself cannot start to overlap
      if (di != dj && (any_overlap(i, m_sys.positions().col(i), dj, j) || any_overlap(j, m_sys.positions().col(j), di, i))) return false;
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
    bool far = false;
    if (m_use_list) {
      S r2 = 0;
      for (int k = 0; k < Dim; ++k) {
        const S dk = wrapped(y[k] - m_ref(k, i), k);
        r2 += dk * dk;
      }
      far = 4 * r2 > m_skin * m_skin;
    }
    if ((far || !m_use_list) ? overlaps(i, y, m_sys.diameter(i), i) : list_overlaps(i, y, m_sys.diameter(i), i)) return false;
    m_sys.positions().col(i) = y;
    move_to_cell(i);
    ++m_stats.displacement_accepted;
    if (far) {
      if (m_trials - m_built_at < 2 * long(m_sys.size())) m_use_list = false;
      else build_list();
    }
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
  S wrapped(S dk, int k) const noexcept {  // minimum image of one coordinate difference
    const S l = m_sys.box().lengths()[k];
    if (dk > S(0.5) * l) return dk - l;
    if (dk < -S(0.5) * l) return dk + l;
    return dk;
  }
  S min_image_r2(const vector_type& y, index_type j) const noexcept {
    S r2 = 0;
    for (int k = 0; k < Dim; ++k) {
      const S dk = wrapped(y[k] - m_sys.positions()(k, j), k);
      r2 += dk * dk;
    }
    return r2;
  }
  /// f(j) for every j in the cells around y (stops early when f returns true); true if it did.
  template <class F>
  bool for_each_near(const vector_type& y, F&& f) const noexcept {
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
    auto visit = [&](int cell) {
      for (index_type j : m_cells[static_cast<std::size_t>(cell)])
        if (f(j)) return true;
      return false;
    };
    if constexpr (Dim == 3) {
      for (int a = 0; a < count[2]; ++a)
        for (int b = 0; b < count[1]; ++b)
          for (int e = 0; e < count[0]; ++e)
            if (visit((opts[2][a] * m_nc[1] + opts[1][b]) * m_nc[0] + opts[0][e])) return true;
    } else {
      for (int b = 0; b < count[1]; ++b)
        for (int e = 0; e < count[0]; ++e)
          if (visit(opts[1][b] * m_nc[0] + opts[0][e])) return true;
    }
    return false;
  }
  /// Would particle i at y with diameter d overlap any particle other than i and `skip`? (cells)
  bool overlaps(index_type i, const vector_type& y, S d, index_type skip) const noexcept {
    return for_each_near(y, [&](index_type j) {
      if (j == i || j == skip) return false;
      const S dij = S(0.5) * (d + m_sys.diameter(j));
      return min_image_r2(y, j) < dij * dij;
    });
  }
  /// The same question on i's neighbour list (y within skin/2 of i's reference position).
  bool list_overlaps(index_type i, const vector_type& y, S d, index_type skip) const noexcept {
    const auto ii = static_cast<std::size_t>(i);
    for (std::size_t q = m_start[ii]; q < m_start[ii + 1]; ++q) {
      const index_type j = m_nbr[q];
      if (j == skip) continue;
      const S dij = S(0.5) * (d + m_sys.diameter(j));
      if (min_image_r2(y, j) < dij * dij) return true;
    }
    return false;
  }
  bool any_overlap(index_type i, const vector_type& y, S d, index_type skip) const noexcept {
    return m_use_list ? list_overlaps(i, y, d, skip) : overlaps(i, y, d, skip);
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
  bool m_use_list = false;
  S m_skin = 0;
  positions_t<Dim, S> m_ref;          // positions at the last list build
  std::vector<std::size_t> m_start;   // CSR: neighbours of i are m_nbr[m_start[i], m_start[i + 1])
  std::vector<index_type> m_nbr;
  long m_builds = 0;
  long m_trials = 0;    // trials ever (statistics() can be reset)
  long m_built_at = 0;  // m_trials at the last build
};

}  // namespace jampack
