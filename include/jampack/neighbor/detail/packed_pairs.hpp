#pragma once
/// \file
/// The Verlet list in the layout of the packed pair kernel (scene.hpp): sliced ELLPACK rows of
/// W lanes over an internal, padded copy of the positions, with ghost images for the pairs
/// that cross the periodic boundary.
///
/// Layout. Every pair of the half list is given to one of its two particles, the one with fewer
/// pairs so far (a greedy balance: row lengths stay near half the coordination number, instead of
/// the 0..2z spread of "j > i"). Rows are taken in the order of the cell grid of the build, so
/// that neighbours in space are neighbours in memory whatever the caller's particle order, then
/// sorted by length within windows of 8 W rows (SELL-C-sigma, Kreutzer et al., SIAM J. Sci.
/// Comput. 36, C401, 2014), and cut into slices of W consecutive rows. A slice stores its
/// columns lane by lane: column c holds entry c of each of its W rows, padded with a dummy slot
/// up to the longest row of the slice. For 3D BD packings this pads the 4.4 pairs per particle
/// of a relaxed packing (skin 0.1) to about 4.6 slots.
///
/// Rows. Slot s of the internal position table is a row of four doubles (x, y, z, w): real
/// particles first (`rows()` of them, a multiple of W, the last few empty), then ghosts, then
/// 8 W dummies that pad the columns. `w` is an integer bit pattern (core/simd.hpp): the size
/// class of the particle in the low byte and, in the high 32 bits, the offset of its force in
/// the caller's Dim x N force matrix, so the kernel adds forces on a ghost straight to the
/// particle it images and there is no internal force table to clear and copy back. Empty rows
/// sit at -1e300 and the dummies at +1e300, so that no padding slot is ever within range of
/// anything (the squared distance overflows to infinity; the kernel masks out-of-range lanes
/// before it multiplies by a separation); they add exact zeros to the forces of particles
/// 0..8W-1, each dummy to its own, so that the zeros do not queue on one row.
///
/// Ghosts. A pair whose minimum image at the build was x_i - x_j - A_0 n (A_0 the box's affine
/// matrix with the unreduced tilt, n integer) refers to a ghost of j at x_j + A n, A the current
/// affine matrix: the separation is then F d_0 + (u_i - u_j) with F = A A_0^-1, which is what the
/// Verlet rebuild rule assumes, so a listed pair within range always gets its unique nearest
/// image, across any shear, tilt flip or rescaling, with no rounding to the nearest image in the
/// loop. A n is evaluated in the current reduced cell (n' = M n, M = round(h^-1 A), h the reduced
/// cell matrix), so that a strain of 7.3 costs no digits in the shift. A rewrap of a particle by
/// the caller moves it by a lattice vector, which the displacement check sees as a large move
/// and answers with a rebuild.
///
/// Without ghosts (the one-lane scalar backend) entries refer to real slots and the kernel takes
/// the box's own minimum image of every separation, exactly as the generic loop does.
///
/// Full rows. Built with `full`, every pair is listed in the rows of both its particles (the
/// second at the opposite image), about twice the slots: a kernel then adds forces to its own
/// rows only and writes nothing to partners, so disjoint ranges of slices can run on threads
/// with no shared writes, and each particle's force is summed in the order of its own row
/// whatever the ranges (scene/detail/threaded_pass.hpp).

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include "../../core/config.hpp"
#include "../../core/error.hpp"
#include "../../core/vector.hpp"

namespace jampack::detail {

/// std::allocator with 64-byte alignment (one cache line; full AVX-512 registers).
template <class T>
struct cache_aligned_allocator {
  using value_type = T;
  cache_aligned_allocator() = default;
  template <class U>
  cache_aligned_allocator(const cache_aligned_allocator<U>&) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t{64})); }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, std::align_val_t{64}); }
  template <class U>
  bool operator==(const cache_aligned_allocator<U>&) const noexcept {
    return true;
  }
};

/// Lattice images met by a build, as integer vectors in the basis of the unreduced affine
/// matrix; code 0 is the zero image. At most 255 codes fit a byte; a build that meets more
/// (positions spread over many periods) is not packed, and the scene takes the generic loop.
template <int Dim>
class image_codes {
 public:
  using image = std::array<long long, Dim>;
  image_codes() { clear(); }
  void clear() {
    m_images.assign(1, image{});
    m_overflow = false;
  }
  /// Code of n, added if new; 0 on overflow (and overflowed() turns true).
  std::uint8_t code(const image& n) {
    for (std::size_t c = 0; c < m_images.size(); ++c) {
      bool same = true;
      for (int k = 0; k < Dim; ++k) same = same && m_images[c][static_cast<std::size_t>(k)] == n[static_cast<std::size_t>(k)];
      if (same) return static_cast<std::uint8_t>(c);
    }
    if (m_images.size() == 255) {
      m_overflow = true;
      return 0;
    }
    m_images.push_back(n);
    return static_cast<std::uint8_t>(m_images.size() - 1);
  }
  std::uint8_t negated(std::uint8_t c) {
    image n = m_images[c];
    for (auto& v : n) v = -v;
    return code(n);
  }
  bool overflowed() const noexcept { return m_overflow; }
  const std::vector<image>& images() const noexcept { return m_images; }

 private:
  std::vector<image> m_images;
  bool m_overflow = false;
};

/// The `diameter` argument of `packed_pairs::write_tags` where sizes come in classes.
struct no_diameters {};

template <int Dim>
class packed_pairs {
 public:
  static constexpr double far_away = 1e300;

  int width() const noexcept { return m_width; }
  bool ghosts() const noexcept { return m_ghosts; }
  /// Whether every pair is in the rows of both its particles (see the file comment).
  bool full() const noexcept { return m_full; }
  index_type rows() const noexcept { return m_rows; }
  index_type ghost_count() const noexcept { return static_cast<index_type>(m_ghost_particle.size()); }
  index_type slices() const noexcept { return m_rows / (m_width > 0 ? m_width : 1); }
  index_type dummies() const noexcept { return 8 * m_width; }
  const index_type* slice_begin() const noexcept { return m_slice_begin.data(); }
  /// Offsets (in doubles, 4 per row) of the partner rows, W per column.
  const std::int32_t* columns() const noexcept { return m_columns.data(); }
  /// Slots in all columns, padding included (a statistic: slots per particle).
  std::size_t slot_count() const noexcept {
    return m_columns.size() - static_cast<std::size_t>(prefetch_distance * m_width);
  }
  const double* position_rows() const noexcept { return m_x.data(); }
  /// One diameter per row (real, ghost and padding rows alike), where `write_tags` was given
  /// the particles' diameters; empty otherwise.
  const double* diameter_rows() const noexcept { return m_d.data(); }

  /// Packs the half list `begin`/`neighbors` (row i: partners j > i, `codes` their images) of
  /// n particles, rows taken in `order`; with `full`, each pair in both rows.
  void build(int width, bool ghosts, index_type n, const std::vector<index_type>& order,
             const std::vector<index_type>& begin, const std::vector<index_type>& neighbors,
             const std::vector<std::uint8_t>& codes, image_codes<Dim>& images, bool full = false) {
    m_width = width;
    m_ghosts = ghosts;
    m_full = full;
    const auto un = static_cast<std::size_t>(n);
    orient(n, order, begin, neighbors);
    // 2. rows in grid order, sorted by length (longest first) within windows of 8 W
    m_rows = static_cast<index_type>((n + width - 1) / width * width);
    m_particle.assign(static_cast<std::size_t>(m_rows), -1);
    std::copy(order.begin(), order.end(), m_particle.begin());
    const index_type window = 8 * width;
    if (width > 1)
      for (index_type w0 = 0; w0 < n; w0 += window) {  // stable insertion sort of a short window
        const index_type w1 = std::min(n, w0 + window);
        for (index_type a = w0 + 1; a < w1; ++a) {
          const index_type v = m_particle[static_cast<std::size_t>(a)];
          const index_type lv = m_load[static_cast<std::size_t>(v)];
          index_type b = a;
          for (; b > w0 && m_load[static_cast<std::size_t>(m_particle[static_cast<std::size_t>(b - 1)])] < lv; --b)
            m_particle[static_cast<std::size_t>(b)] = m_particle[static_cast<std::size_t>(b - 1)];
          m_particle[static_cast<std::size_t>(b)] = v;
        }
      }
    m_slot.resize(un);
    for (index_type s = 0; s < n; ++s) m_slot[static_cast<std::size_t>(m_particle[static_cast<std::size_t>(s)])] = s;
    // 3. entries of each row (partner particle and image), grouped by row
    m_entry_begin.assign(un + 1, 0);
    for (std::size_t p = 0; p < un; ++p) m_entry_begin[p + 1] = m_entry_begin[p] + m_load[p];
    const auto entries = static_cast<std::size_t>(m_entry_begin[un]);
    m_entry_partner.resize(entries);
    m_entry_code.resize(entries);
    m_fill.assign(m_entry_begin.begin(), m_entry_begin.end() - 1);
    for (index_type i = 0; i < n; ++i)
      for (index_type k = begin[static_cast<std::size_t>(i)]; k < begin[static_cast<std::size_t>(i) + 1]; ++k) {
        const index_type j = neighbors[static_cast<std::size_t>(k)];
        const std::uint8_t c = codes.empty() ? std::uint8_t(0) : codes[static_cast<std::size_t>(k)];
        if (full || m_owner_is_i[static_cast<std::size_t>(k)]) {
          const auto e = static_cast<std::size_t>(m_fill[static_cast<std::size_t>(i)]++);
          m_entry_partner[e] = j;
          m_entry_code[e] = c;
        }
        if (full || !m_owner_is_i[static_cast<std::size_t>(k)]) {
          // the row of j sees i at the opposite image: x_j - x_i + A n = x_j - (x_i + A (-n))
          const auto e = static_cast<std::size_t>(m_fill[static_cast<std::size_t>(j)]++);
          m_entry_partner[e] = i;
          m_entry_code[e] = c == 0 ? std::uint8_t(0) : images.negated(c);
        }
      }
    // 4. ghosts: one per (particle, nonzero image) met, numbered in key order
    m_ghost_particle.clear();
    m_ghost_code.clear();
    m_ghost_keys.clear();
    m_entry_slot.resize(entries);
    for (std::size_t e = 0; e < m_entry_partner.size(); ++e) {
      const index_type q = m_entry_partner[e];
      m_entry_slot[e] = m_slot[static_cast<std::size_t>(q)];
      if (ghosts && m_entry_code[e] != 0)
        m_ghost_keys.push_back({static_cast<std::uint64_t>(q) << 8 | m_entry_code[e], e});
    }
    std::sort(m_ghost_keys.begin(), m_ghost_keys.end());
    for (std::size_t k = 0; k < m_ghost_keys.size(); ++k) {
      const std::uint64_t key = m_ghost_keys[k].first;
      if (k == 0 || key != m_ghost_keys[k - 1].first) {
        m_ghost_particle.push_back(static_cast<index_type>(key >> 8));
        m_ghost_code.push_back(static_cast<std::uint8_t>(key & 0xff));
      }
      m_entry_slot[m_ghost_keys[k].second] = m_rows + ghost_count() - 1;
    }
    const auto dummy = static_cast<std::int32_t>(m_rows + ghost_count());  // first of 8 W dummies
    // 5. slices
    const index_type n_slices = m_rows / width;
    m_slice_begin.assign(static_cast<std::size_t>(n_slices) + 1, 0);
    for (index_type sl = 0; sl < n_slices; ++sl) {
      index_type longest = 0;
      for (int l = 0; l < width; ++l) {
        const index_type p = m_particle[static_cast<std::size_t>(sl * width + l)];
        if (p >= 0) longest = std::max(longest, m_load[static_cast<std::size_t>(p)]);
      }
      m_slice_begin[static_cast<std::size_t>(sl) + 1] = m_slice_begin[static_cast<std::size_t>(sl)] + longest;
    }
    // and a few columns of dummies past the end, so that the kernel may prefetch ahead unchecked
    const auto n_columns = static_cast<std::size_t>(m_slice_begin.back());
    m_columns.assign((n_columns + prefetch_distance) * static_cast<std::size_t>(width), 4 * dummy);
    for (index_type sl = 0; sl < n_slices; ++sl)
      for (int l = 0; l < width; ++l) {
        const index_type p = m_particle[static_cast<std::size_t>(sl * width + l)];
        const index_type len = p >= 0 ? m_load[static_cast<std::size_t>(p)] : 0;
        const index_type c0 = m_slice_begin[static_cast<std::size_t>(sl)], c1 = m_slice_begin[static_cast<std::size_t>(sl) + 1];
        const std::int32_t pad = 4 * (dummy + static_cast<std::int32_t>((sl % 8) * width + l));
        const std::int32_t* slots = len > 0 ? m_entry_slot.data() + m_entry_begin[static_cast<std::size_t>(p)] : nullptr;
        std::int32_t* col = m_columns.data() + static_cast<std::size_t>(width) * static_cast<std::size_t>(c0) + l;
        for (index_type c = 0; c < c1 - c0; ++c) col[static_cast<std::size_t>(width) * static_cast<std::size_t>(c)] = c < len ? 4 * slots[c] : pad;
      }
    const auto total_rows = static_cast<std::size_t>(dummy) + static_cast<std::size_t>(dummies());
    if (total_rows > static_cast<std::size_t>(INT32_MAX / 4) || static_cast<std::size_t>(Dim) * un > UINT32_MAX)
      detail::throw_invalid("packed list of ", total_rows, " rows overflows its 32-bit offsets");
    m_x.resize(4 * total_rows);
    m_n = n;
  }

  /// Columns the kernel prefetches ahead (their rows are far apart in memory at large N).
  static constexpr int prefetch_distance = 16;

 private:
  /// Step 1 of `build`, the row lengths (m_load): in full rows every pair counts for both its
  /// particles; otherwise each pair goes to the endpoint with the shorter row so far
  /// (m_owner_is_i).
  void orient(index_type n, const std::vector<index_type>& order, const std::vector<index_type>& begin,
              const std::vector<index_type>& neighbors) {
    m_load.assign(static_cast<std::size_t>(n), 0);
    m_owner_is_i.resize(neighbors.size());
    for (index_type i : order)
      for (index_type k = begin[static_cast<std::size_t>(i)]; k < begin[static_cast<std::size_t>(i) + 1]; ++k) {
        const index_type j = neighbors[static_cast<std::size_t>(k)];
        if (m_full) {
          ++m_load[static_cast<std::size_t>(i)];
          ++m_load[static_cast<std::size_t>(j)];
          continue;
        }
        const bool to_i = m_load[static_cast<std::size_t>(i)] <= m_load[static_cast<std::size_t>(j)];
        m_owner_is_i[static_cast<std::size_t>(k)] = to_i;
        ++m_load[static_cast<std::size_t>(to_i ? i : j)];
      }
  }

 public:
  /// Writes what stays fixed until the next build: the w column of every row (`tag(i)`, the
  /// size class of particle i, and the force offset), the positions of the padding rows and,
  /// unless `diameter` is `no_diameters`, the table of row diameters (`diameter(i)` for the
  /// rows of particle i and its ghosts, 1 for the padding rows).
  template <class Tag, class Diameter = no_diameters>
  void write_tags(Tag&& tag, Diameter&& diameter = {}) {
    write_diameters(diameter);
    double* xr = m_x.data();
    auto w_of = [&](index_type p) {
      return std::bit_cast<double>((static_cast<std::uint64_t>(Dim * static_cast<std::uint64_t>(p)) << 32) |
                                   static_cast<std::uint64_t>(tag(p)));
    };
    for (index_type s = 0; s < m_n; ++s) xr[4 * s + 3] = w_of(m_particle[static_cast<std::size_t>(s)]);
    for (index_type s = m_n; s < m_rows; ++s) {
      double* row = xr + 4 * s;
      row[0] = row[1] = -far_away;
      row[2] = Dim == 3 ? -far_away : 0.0;
      row[3] = w_of((s - m_n) % m_n);
    }
    for (std::size_t g = 0; g < m_ghost_particle.size(); ++g)
      xr[4 * (m_rows + static_cast<index_type>(g)) + 3] = w_of(m_ghost_particle[g]);
    for (index_type k = 0; k < dummies(); ++k) {
      double* row = xr + 4 * (m_rows + ghost_count() + k);
      row[0] = row[1] = far_away;
      row[2] = Dim == 3 ? far_away : 0.0;
      row[3] = w_of(k % m_n);
    }
  }

  /// The table of row diameters (see write_tags); cleared for `no_diameters`.
  template <class Diameter>
  void write_diameters(const Diameter& diameter) {
    if constexpr (std::is_same_v<std::remove_cvref_t<Diameter>, no_diameters>) {
      m_d.clear();
    } else {
      m_d.assign(m_x.size() / 4, 1.0);
      for (index_type s = 0; s < m_n; ++s) m_d[static_cast<std::size_t>(s)] = diameter(m_particle[static_cast<std::size_t>(s)]);
      for (std::size_t g = 0; g < m_ghost_particle.size(); ++g)
        m_d[static_cast<std::size_t>(m_rows) + g] = diameter(m_ghost_particle[g]);
    }
  }

  /// What `load` measures while it copies x into the rows.
  enum class measure {
    nothing,
    since_build,  ///< max_i |x_i - F x0_i|^2 (x0 the positions of the build)
    since_load,   ///< max_i |x_i - x_i(previous load)|^2, read from the rows being overwritten
  };

  /// Fills the position rows from x and the ghosts from the current box (write_tags first), and
  /// returns the displacement that `what` asks for (0 for nothing). With since_build, F is
  /// `deformation` (the identity when `same_box`). Either is the Verlet rebuild test, or its
  /// cheap bound, done in the same pass over x. The real rows are filled on `threads` threads
  /// in contiguous ranges where there are enough of them (a maximum does not depend on the
  /// order it is taken in, so neither does the result).
  template <class Box>
  double load(const positions_t<Dim, double>& x, const Box& box, const std::vector<std::array<long long, Dim>>& images,
              measure what = measure::nothing, const positions_t<Dim, double>* x0 = nullptr,
              const matrix_t<Dim, double>& deformation = matrix_t<Dim, double>::Identity(), bool same_box = true,
              int threads = 1) {
    double delta2 = 0;
    const index_type t = threads > 1 && m_n >= 2 * load_rows_per_thread ? static_cast<index_type>(threads) : 1;
    if (t == 1) {
      delta2 = load_rows(0, m_n, x, what, x0, deformation, same_box);
    } else {
      std::vector<double> part(static_cast<std::size_t>(t), 0.0);
      {
        std::vector<std::jthread> pool;
        for (index_type k = 1; k < t; ++k)
          pool.emplace_back([&, k] {
            part[static_cast<std::size_t>(k)] = load_rows(m_n * k / t, m_n * (k + 1) / t, x, what, x0, deformation, same_box);
          });
        part[0] = load_rows(0, m_n / t, x, what, x0, deformation, same_box);
      }
      for (double d : part) delta2 = d > delta2 ? d : delta2;
    }
    load_ghosts(x, box, images);
    return delta2;
  }

  /// Rows below which `load` stays on one thread.
  static constexpr index_type load_rows_per_thread = 16384;

 private:
  /// `load`'s pass over the real rows [s0, s1): copies x into them and returns what `what`
  /// measures over them.
  double load_rows(index_type s0, index_type s1, const positions_t<Dim, double>& x, measure what,
                   const positions_t<Dim, double>* x0, const matrix_t<Dim, double>& deformation, bool same_box) {
    double* xr = m_x.data();
    const double* px = x.data();
    const index_type* particle = m_particle.data();
    double delta2 = 0;
    if (what == measure::nothing) {
      for (index_type s = s0; s < s1; ++s) {
        const double* xp = px + Dim * static_cast<std::ptrdiff_t>(particle[s]);
        for (int a = 0; a < Dim; ++a) xr[4 * s + a] = xp[a];
      }
    } else if (what == measure::since_load) {
      for (index_type s = s0; s < s1; ++s) {
        const double* xp = px + Dim * static_cast<std::ptrdiff_t>(particle[s]);
        double u2 = 0;
        for (int a = 0; a < Dim; ++a) {
          const double u = xp[a] - xr[4 * s + a];
          xr[4 * s + a] = xp[a];
          u2 += u * u;
        }
        delta2 = u2 > delta2 ? u2 : delta2;
      }
    } else if (same_box) {
      const double* p0 = x0->data();
      for (index_type s = s0; s < s1; ++s) {
        const std::ptrdiff_t o = Dim * static_cast<std::ptrdiff_t>(particle[s]);
        double u2 = 0;
        for (int a = 0; a < Dim; ++a) {
          const double v = px[o + a];
          xr[4 * s + a] = v;
          const double u = v - p0[o + a];
          u2 += u * u;
        }
        delta2 = u2 > delta2 ? u2 : delta2;
      }
    } else {
      const double* p0 = x0->data();
      for (index_type s = s0; s < s1; ++s) {
        const std::ptrdiff_t o = Dim * static_cast<std::ptrdiff_t>(particle[s]);
        double u2 = 0;
        for (int a = 0; a < Dim; ++a) {
          const double v = px[o + a];
          xr[4 * s + a] = v;
          double u = v;
          for (int c = 0; c < Dim; ++c) u -= deformation(a, c) * p0[o + c];
          u2 += u * u;
        }
        delta2 = u2 > delta2 ? u2 : delta2;
      }
    }
    return delta2;
  }

  /// `load`'s ghost rows: the particles' positions shifted by their images in the current box.
  template <class Box>
  void load_ghosts(const positions_t<Dim, double>& x, const Box& box, const std::vector<std::array<long long, Dim>>& images) {
    double* xr = m_x.data();
    const double* px = x.data();
    if (!m_ghost_particle.empty()) {
      // shifts of the images met, in the current reduced cell (see the file comment)
      matrix_t<Dim, double> h;
      for (int k = 0; k < Dim; ++k) h.col(k) = box.cartesian(vector_t<Dim, double>::Unit(k));
      const matrix_t<Dim, double> m = (h.inverse() * box.affine_matrix()).array().round().matrix();
      m_shift.resize(images.size());
      for (std::size_t c = 0; c < images.size(); ++c) {
        vector_t<Dim, double> n;
        for (int k = 0; k < Dim; ++k) n[k] = static_cast<double>(images[c][static_cast<std::size_t>(k)]);
        m_shift[c] = box.cartesian((m * n).eval());
      }
      for (std::size_t g = 0; g < m_ghost_particle.size(); ++g) {
        const index_type p = m_ghost_particle[g];
        double* row = xr + 4 * (m_rows + static_cast<index_type>(g));
        const double* xp = px + Dim * static_cast<std::ptrdiff_t>(p);
        const vector_t<Dim, double>& s = m_shift[m_ghost_code[g]];
        row[0] = xp[0] + s[0];
        row[1] = xp[1] + s[1];
        if constexpr (Dim == 3) row[2] = xp[2] + s[2];
      }
    }
  }

  int m_width = 0;
  bool m_ghosts = false;
  bool m_full = false;
  index_type m_rows = 0;
  std::vector<index_type> m_particle;         // slot -> particle
  std::vector<index_type> m_slot;             // particle -> slot
  std::vector<index_type> m_ghost_particle;   // ghost -> particle
  std::vector<std::uint8_t> m_ghost_code;     // ghost -> image code
  std::vector<index_type> m_slice_begin;      // slice -> first column
  std::vector<std::int32_t> m_columns;        // width slots per column
  index_type m_n = 0;
  std::vector<double, cache_aligned_allocator<double>> m_x;
  std::vector<double, cache_aligned_allocator<double>> m_d;  // row -> diameter (per-particle sizes)
  std::vector<vector_t<Dim, double>> m_shift;
  // build scratch, kept to avoid reallocations
  std::vector<index_type> m_load, m_entry_begin, m_fill, m_entry_partner, m_entry_slot;
  std::vector<std::uint8_t> m_entry_code;
  std::vector<std::uint8_t> m_owner_is_i;
  std::vector<std::pair<std::uint64_t, std::size_t>> m_ghost_keys;  // ((particle, code), entry)
};

}  // namespace jampack::detail
