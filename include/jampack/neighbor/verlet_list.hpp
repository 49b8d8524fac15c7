#pragma once
/// \file
/// Verlet neighbor list with a skin, rebuilt by itself.

#include <Eigen/LU>
#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

#include "concepts.hpp"
#include "cell_grid.hpp"
#include "detail/packed_pairs.hpp"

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
///
/// Packed form. In double precision each build also records the lattice image of every pair,
/// and the scene's packed kernel asks for the list laid out in sliced rows of W lanes over an
/// internal copy of the positions with ghost images (neighbor/detail/packed_pairs.hpp), made
/// from the half list once per build. The half list stays what `for_each_pair` visits.
template <int Dim, class Scalar = double>
class verlet_list {
 public:
  using scalar_type = Scalar;
  static constexpr int dim = Dim;
  static constexpr const char* name() noexcept { return "verlet-list"; }

  explicit verlet_list(Scalar skin = Scalar(0.1)) : m_skin(skin) {
    if (!(skin >= 0)) detail::throw_invalid("Verlet skin is ", skin, "; it must be >= 0");
  }
  Scalar skin() const noexcept { return m_skin; }
  /// Number of builds since construction (a statistic for benchmarks and tests).
  long builds() const noexcept { return m_builds; }
  std::size_t pair_count() const noexcept { return m_neighbors.size(); }
  /// Forget the list: the next `prepare` rebuilds (after sizes changed, say).
  void invalidate() noexcept {
    m_valid = false;
    m_restore.valid = false;
  }

  /// What a checkpoint keeps of the list: the positions and the box (lengths, strain) of its
  /// last build. The list is a function of them alone, so a list restored from them is the
  /// interrupted run's list, its pairs in the same order, and forces sum to the same bits.
  struct build_record {
    bool valid = false;  ///< false: never built (or invalidated), nothing to restore
    positions_t<Dim, Scalar> x;
    vector_t<Dim, Scalar> lengths = vector_t<Dim, Scalar>::Ones();
    Scalar strain = 0;
  };
  build_record last_build() const {
    if (m_restore.valid) return m_restore;  // restored, not rebuilt yet: still the same list
    return {m_valid, m_x0, m_build_lengths, m_build_strain};
  }
  /// The next `prepare` first rebuilds the list of `r` (in the box of r's lengths and strain),
  /// then applies the rebuild rule to the positions it is given, as the interrupted run did.
  void restore(build_record r) {
    m_valid = false;
    m_restore = std::move(r);
  }

  template <class Box, class Range>
  void prepare(const positions_t<Dim, Scalar>& x, const Box& box, const Range& range) {
    if (m_restore.valid) build_restored<Box>(range);
    if (!m_valid || x.cols() != m_x0.cols() || !still_complete(x, box, range)) build(x, box, range);
  }

  /// `prepare`, then the packed form of the list for a kernel of `Width` lanes (with ghost images
  /// unless `Ghosts` is false), its position rows loaded from x with `tag(i)` the size class of
  /// particle i and, where `diameter` is given (sizes without classes), `diameter(i)` its
  /// diameter in a table by row (`packed().diameter_rows()`). False when the list cannot be packed (more than 255 distinct lattice images,
  /// from positions spread over many periods): the caller then loops over `for_each_pair`.
  /// Double precision only.
  ///
  /// The rebuild test runs inside the row loading, so x is read once per evaluation, and while
  /// the box stays the same it does not read the build positions either: the rows hold the
  /// positions of the previous load, so the loading measures the largest step since then, and
  /// the sum of these steps bounds the displacement since the build (triangle inequality). Only
  /// when that bound exceeds the room left does the exact test run against the build positions,
  /// and its value restarts the bound. The rebuild decisions are exactly those of `prepare`.
  template <int Width, bool Ghosts, class Box, class Range, class Tag, class Diameter = detail::no_diameters>
  bool prepare_packed(const positions_t<Dim, Scalar>& x, const Box& box, const Range& range, Tag&& tag,
                      Diameter&& diameter = {}) {
    static_assert(std::is_same_v<Scalar, double>, "the packed list holds doubles");
    using std::sqrt;
    using measure = typename detail::packed_pairs<Dim>::measure;
    if (m_restore.valid) build_restored<Box>(range);
    const bool packed_now = m_valid && x.cols() == m_x0.cols() && m_packed_build == m_builds &&
                            m_packed.width() == Width && m_packed.ghosts() == Ghosts && m_packed.full() == full_rows() &&
                            !m_images.overflowed();
    if (packed_now) {
      const auto b = budget(box, range);
      const matrix_t<Dim, Scalar> a = box.affine_matrix();
      if (b.room >= 0) {
        if (m_bound >= 0 && a == m_bound_box) {
          m_bound += sqrt(m_packed.load(x, box, m_images.images(), measure::since_load, nullptr,
                                        matrix_t<Dim, double>::Identity(), true, m_threads));
          if (m_bound <= b.room) return true;
          const double u2 = max_displacement2(x, b);
          if (u2 <= b.room * b.room) {
            m_bound = sqrt(u2);
            return true;
          }
        } else {
          const double u2 = m_packed.load(x, box, m_images.images(), measure::since_build, &m_x0, b.deformation,
                                          b.same_box, m_threads);
          if (u2 <= b.room * b.room) {
            m_bound = sqrt(u2);
            m_bound_box = a;
            return true;
          }
        }
      }
      build(x, box, range);
    } else {
      prepare(x, box, range);
    }
    const bool built_now = m_packed_build != m_builds;
    if (m_images.overflowed()) return false;
    if (m_packed_build != m_builds || m_packed.width() != Width || m_packed.ghosts() != Ghosts ||
        m_packed.full() != full_rows()) {
      m_packed.build(Width, Ghosts, static_cast<index_type>(x.cols()), m_grid.particles(), m_begin, m_neighbors,
                     m_codes, m_images, full_rows());
      // packing adds the opposite images of pairs given to their second particle: that too
      // may exceed the 255 codes
      if (m_images.overflowed()) {
        m_packed_build = -1;
        return false;
      }
      m_packed.write_tags(tag, diameter);
      m_packed_build = m_builds;
    }
    m_packed.load(x, box, m_images.images(), measure::nothing, nullptr, matrix_t<Dim, double>::Identity(), true,
                  m_threads);
    // a list built from x has moved by nothing yet; one taken over from `prepare` gets measured
    m_bound = -1;
    if (built_now && x == m_x0) {
      m_bound = 0;
      m_bound_box = box.affine_matrix();
    }
    return true;
  }
  detail::packed_pairs<Dim>& packed() noexcept { return m_packed; }
  const detail::packed_pairs<Dim>& packed() const noexcept { return m_packed; }
  /// Threads of the packed form (scene::set_evaluation_threads): with k >= 1 it lists every
  /// pair in the rows of both its particles (full rows, which the threaded kernel needs; the
  /// next `prepare_packed` repacks when this changes) and loads the positions into its rows on
  /// k threads. 0, the default: half the slots, one thread.
  void set_threads(int k) noexcept { m_threads = k > 0 ? k : 0; }
  int threads() const noexcept { return m_threads; }
  bool full_rows() const noexcept { return m_threads > 0; }
  /// The lattice images of the ghosts, in the basis of the box's affine matrix at the build.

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
  /// What the rebuild rule allows since the build: the deformation F = A A_0^-1 and the largest
  /// non-affine displacement `room` = ((s_min - 1) r + s_min skin) / 2 (negative: rebuild).
  struct displacement_budget {
    matrix_t<Dim, Scalar> deformation;
    bool same_box;
    Scalar room;
  };
  template <class Box, class Range>
  displacement_budget budget(const Box& box, const Range& range) const {
    const matrix_t<Dim, Scalar> a = box.affine_matrix();
    displacement_budget b{matrix_t<Dim, Scalar>::Identity(), a == m_a0, m_skin / 2};
    if (!b.same_box) {
      b.deformation = a * m_a0_inv;
      const Scalar s_min = smallest_singular_value(b.deformation);
      const Scalar r = s_min < 1 ? range.max : range.min;
      b.room = ((s_min - 1) * r + s_min * m_skin) / 2;
    }
    return b;
  }

  /// sqrt of the smallest eigenvalue of F^T F: closed form in 2D, Eigen's QR eigensolver in 3D
  /// (JacobiSVD gives the same, but GCC 12 sees uninitialized reads in its 2x2 path).
  static Scalar smallest_singular_value(const matrix_t<Dim, Scalar>& f) {
    using std::sqrt;
    const matrix_t<Dim, Scalar> g = f.transpose() * f;
    Scalar lambda;
    if constexpr (Dim == 2) {
      const Scalar h = (g(0, 0) + g(1, 1)) / 2, d = (g(0, 0) - g(1, 1)) / 2;
      lambda = h - sqrt(d * d + g(0, 1) * g(0, 1));
    } else {
      const Eigen::SelfAdjointEigenSolver<matrix_t<Dim, Scalar>> es(g, Eigen::EigenvaluesOnly);
      lambda = es.eigenvalues()(0);
    }
    return lambda > 0 ? sqrt(lambda) : Scalar(0);
  }

  template <class Box, class Range>
  bool still_complete(const positions_t<Dim, Scalar>& x, const Box& box, const Range& range) const {
    const displacement_budget b = budget(box, range);
    if (!(b.room >= 0)) return false;
    return max_displacement2(x, b) <= b.room * b.room;
  }

  /// max_i |x_i - F x_i(0)|^2, over raw arrays (an Eigen column loop costs twice as much).
  Scalar max_displacement2(const positions_t<Dim, Scalar>& x, const displacement_budget& b) const {
    Scalar delta2 = 0;
    const auto n = static_cast<std::ptrdiff_t>(x.cols());
    const Scalar* px = x.data();
    const Scalar* p0 = m_x0.data();
    if (b.same_box) {
      for (std::ptrdiff_t k = 0; k < n; ++k) {
        Scalar u2 = 0;
        for (int a = 0; a < Dim; ++a) {
          const Scalar u = px[Dim * k + a] - p0[Dim * k + a];
          u2 += u * u;
        }
        delta2 = u2 > delta2 ? u2 : delta2;
      }
    } else {
      const matrix_t<Dim, Scalar>& f = b.deformation;
      for (std::ptrdiff_t k = 0; k < n; ++k) {
        Scalar u2 = 0;
        for (int a = 0; a < Dim; ++a) {
          Scalar u = px[Dim * k + a];
          for (int c = 0; c < Dim; ++c) u -= f(a, c) * p0[Dim * k + c];
          u2 += u * u;
        }
        delta2 = u2 > delta2 ? u2 : delta2;
      }
    }
    return delta2;
  }

  // The pair search of a build. With three or more cells on every axis the 3^Dim cells around
  // a cell are distinct, and the stencil offset itself says through which face a neighbour cell
  // was reached: positions wrapped into the reduced cell, x' = x - h k (k = floor of the
  // fractional coordinates), give every pair within range as d = x'_i - x'_j - h w, w the wrap
  // of the offset, with no rounding to the nearest image, and its lattice image as
  // h (k_i - k_j + w). Each pair is met once, from the half shell of cells ahead of it (dz > 0,
  // or dz = 0 and dy > 0, or the same row and later in cell order), and the cells of one row of
  // x are contiguous in cell order, so a particle scans 5 runs of particles (7 at a wrap in x)
  // instead of 27 cells; candidates are accepted without a branch (the output index advances
  // by r < cut), then sorted into the half list by counting.
  template <bool Images, class Box, class Range>
  void search_by_stencil(const positions_t<Dim, Scalar>& x, const Box& box, const Range& range) {
    using std::round;
    const auto n = static_cast<index_type>(x.cols());
    const auto& p = m_grid.particles();
    const auto& shape = m_grid.shape();
    const int nx = shape[0];
    matrix_t<Dim, Scalar> h;
    for (int k = 0; k < Dim; ++k) h.col(k) = box.cartesian(vector_t<Dim, Scalar>::Unit(k));
    // reduced-cell image n -> its coordinates in the basis of the unreduced affine matrix
    matrix_t<Dim, Scalar> to_affine = (m_a0_inv * h).eval();
    for (int a = 0; a < Dim; ++a)
      for (int c = 0; c < Dim; ++c) to_affine(a, c) = round(to_affine(a, c));
    m_xw.resize(static_cast<std::size_t>(Dim) * static_cast<std::size_t>(n));
    m_kw.resize(static_cast<std::size_t>(Dim) * static_cast<std::size_t>(n));
    for (index_type q = 0; q < n; ++q) {
      const index_type i = p[static_cast<std::size_t>(q)];
      const vector_t<Dim, Scalar> si = box.fractional(x.col(i).eval());
      vector_t<Dim, Scalar> k;
      for (int a = 0; a < Dim; ++a) k[a] = detail::floor_fast(si[a]);
      const vector_t<Dim, Scalar> xw = x.col(i) - box.cartesian(k);
      for (int a = 0; a < Dim; ++a) {
        m_xw[static_cast<std::size_t>(Dim * q + a)] = xw[a];
        m_kw[static_cast<std::size_t>(Dim * q + a)] = static_cast<int>(k[a]);
      }
    }
    // candidates: (i, j) and the lattice image of x_i - x_j, written for every candidate and
    // kept by advancing `found` when within range
    using found_pair = found_record;
    std::vector<found_pair>& out = m_found;
    std::size_t found = 0;
    auto scan = [&](const Scalar* xi, const int* ki, index_type i, index_type b0, index_type b1,
                    const std::array<int, Dim>& w, const vector_t<Dim, Scalar>& shift) {
      if (b1 <= b0) return;
      if (out.size() < found + static_cast<std::size_t>(b1 - b0)) out.resize(2 * (found + static_cast<std::size_t>(b1 - b0)) + 64);
      for (index_type b = b0; b < b1; ++b) {
        const index_type j = p[static_cast<std::size_t>(b)];
        const Scalar* xj = m_xw.data() + Dim * static_cast<std::size_t>(b);
        const int* kj = m_kw.data() + Dim * static_cast<std::size_t>(b);
        Scalar r2 = 0;
        for (int a = 0; a < Dim; ++a) {
          const Scalar d = xi[a] - xj[a] - shift[a];
          r2 += d * d;
        }
        const Scalar cut = range.pair(i, j) + m_skin;  // unconditionally: a test first would branch
        found_pair& f = out[found];
        f.i = i;
        f.j = j;
        for (int a = 0; a < Dim; ++a) f.image[static_cast<std::size_t>(a)] = ki[a] - kj[a] + w[static_cast<std::size_t>(a)];
        found += r2 < cut * cut ? 1 : 0;
      }
    };
    for (index_type q = 0; q < n; ++q) {
      const index_type i = p[static_cast<std::size_t>(q)];
      const Scalar* xi = m_xw.data() + Dim * static_cast<std::size_t>(q);
      const int* ki = m_kw.data() + Dim * static_cast<std::size_t>(q);
      int c = m_grid.cell_of(i);
      std::array<int, Dim> ck;
      for (int a = 0; a < Dim; ++a) {
        ck[static_cast<std::size_t>(a)] = c % shape[static_cast<std::size_t>(a)];
        c /= shape[static_cast<std::size_t>(a)];
      }
      // one row of x at offsets (dy, dz), cells cx + [lo, hi] (lo >= -1, hi <= 1), from `first`
      auto row = [&](int dy, int dz, int lo, int hi, index_type first) {
        std::array<int, Dim> w{};
        vector_t<Dim, Scalar> shift = vector_t<Dim, Scalar>::Zero();
        int base = 0;
        for (int a = Dim - 1; a >= 1; --a) {
          const int na = shape[static_cast<std::size_t>(a)];
          int v = ck[static_cast<std::size_t>(a)] + (a == 1 ? dy : dz);
          const int wa = v < 0 ? -1 : (v >= na ? 1 : 0);
          v -= wa * na;
          w[static_cast<std::size_t>(a)] = wa;
          if (wa != 0) shift += Scalar(wa) * h.col(a);
          base = base * na + v;
        }
        base *= nx;
        const int cx = ck[0];
        // cells cx+lo .. cx+hi, split where they wrap in x
        int a0 = cx + lo, a1 = cx + hi;
        if (a0 < 0) {  // cell nx - 1 seen through the lower x face
          std::array<int, Dim> wl = w;
          wl[0] = -1;
          scan(xi, ki, i, m_grid.cell_begin(base + nx - 1), m_grid.cell_begin(base + nx), wl, (shift - h.col(0)).eval());
          a0 = 0;
        }
        int a1_in = a1 >= nx ? nx - 1 : a1;
        const index_type b0 = std::max(first, m_grid.cell_begin(base + a0));
        scan(xi, ki, i, b0, m_grid.cell_begin(base + a1_in + 1), w, shift);
        if (a1 >= nx) {  // cell 0 seen through the upper x face
          std::array<int, Dim> wu = w;
          wu[0] = 1;
          scan(xi, ki, i, m_grid.cell_begin(base), m_grid.cell_begin(base + 1), wu, (shift + h.col(0)).eval());
        }
      };
      // the half shell: the own row from the next particle on (own cell, then cx + 1), ...
      row(0, 0, 0, 1, q + 1);
      if constexpr (Dim == 2) {
        row(1, 0, -1, 1, 0);
      } else {
        row(1, 0, -1, 1, 0);
        for (int dy = -1; dy <= 1; ++dy) row(dy, 1, -1, 1, 0);
      }
    }
    // counting sort into the half list: row min(i, j), image of x_min - x_max
    for (std::size_t k = 0; k < found; ++k) {
      const found_pair& f = out[k];
      ++m_begin[static_cast<std::size_t>(std::min(f.i, f.j)) + 1];
    }
    for (index_type i = 0; i < n; ++i) m_begin[static_cast<std::size_t>(i) + 1] += m_begin[static_cast<std::size_t>(i)];
    m_neighbors.resize(found);
    if constexpr (Images) m_codes.resize(found);
    m_fill.assign(m_begin.begin(), m_begin.end() - 1);
    for (std::size_t k = 0; k < found; ++k) {
      const found_pair& f = out[k];
      const bool flip = f.j < f.i;
      const auto at = static_cast<std::size_t>(m_fill[static_cast<std::size_t>(flip ? f.j : f.i)]++);
      m_neighbors[at] = flip ? f.i : f.j;
      if constexpr (Images) {
        std::array<long long, Dim> img{};
        bool zero = true;
        vector_t<Dim, Scalar> nr;
        for (int a = 0; a < Dim; ++a) {
          const int v = flip ? -f.image[static_cast<std::size_t>(a)] : f.image[static_cast<std::size_t>(a)];
          nr[a] = Scalar(v);
          zero = zero && v == 0;
        }
        if (!zero) {
          const vector_t<Dim, Scalar> nu = to_affine * nr;
          for (int a = 0; a < Dim; ++a) img[static_cast<std::size_t>(a)] = static_cast<long long>(round(nu[a]));
        }
        m_codes[at] = m_images.code(img);
      }
    }
  }

  // The pair search for grids of fewer than three cells on some axis (small boxes): every
  // candidate of the adjacent cells through the box's minimum image.
  template <bool Images, class Box, class Range>
  void search_by_minimum_image(const positions_t<Dim, Scalar>& x, const Box& box, const Range& range) {
    using std::round;
    const auto n = static_cast<index_type>(x.cols());
    const auto& p = m_grid.particles();
    for (index_type i = 0; i < n; ++i) {
      const vector_t<Dim, Scalar> xi = x.col(i);
      m_grid.for_each_adjacent(m_grid.cell_of(i), [&](int c2) {
        for (index_type b = m_grid.cell_begin(c2); b < m_grid.cell_begin(c2 + 1); ++b) {
          const index_type j = p[static_cast<std::size_t>(b)];
          if (j <= i) continue;
          const Scalar cut = range.pair(i, j) + m_skin;
          const vector_t<Dim, Scalar> raw = xi - x.col(j);
          const vector_t<Dim, Scalar> d = box.minimum_image(raw);
          if (!(d.squaredNorm() < cut * cut)) continue;
          m_neighbors.push_back(j);
          if constexpr (Images) {
            // the lattice vector raw - d in the basis of the build's affine matrix
            std::array<long long, Dim> img{};
            if (d != raw) {
              const vector_t<Dim, Scalar> nu = m_a0_inv * (raw - d);
              for (int k = 0; k < Dim; ++k) img[static_cast<std::size_t>(k)] = static_cast<long long>(round(nu[k]));
            }
            m_codes.push_back(m_images.code(img));
          }
        }
      });
      m_begin[static_cast<std::size_t>(i) + 1] = static_cast<index_type>(m_neighbors.size());
    }
  }

  template <class Box, class Range>
  void build(const positions_t<Dim, Scalar>& x, const Box& box, const Range& range) {
    using std::round;
    const auto n = static_cast<index_type>(x.cols());
    m_a0 = box.affine_matrix();
    m_a0_inv = m_a0.inverse();
    // lattice images of the pairs, for the ghosts of a packed form (double lists only)
    constexpr bool images = std::is_same_v<Scalar, double>;
    m_images.clear();
    m_codes.clear();
    m_grid.build(x, box, range.max + m_skin);
    m_begin.assign(static_cast<std::size_t>(n) + 1, 0);
    m_neighbors.clear();
    bool stencil = true;
    for (int k = 0; k < Dim; ++k) stencil = stencil && m_grid.shape()[static_cast<std::size_t>(k)] >= 3;
    if (stencil) search_by_stencil<images>(x, box, range);
    else search_by_minimum_image<images>(x, box, range);
    m_x0 = x;
    m_build_lengths = box.lengths();
    if constexpr (ShearableBoundary<Box>) m_build_strain = box.strain();
    m_valid = true;
    ++m_builds;
  }

  template <class Box, class Range>
  void build_restored(const Range& range) {
    const build_record r = std::exchange(m_restore, build_record{});
    if constexpr (ShearableBoundary<Box>) build(r.x, Box(r.lengths, r.strain), range);
    else build(r.x, Box(r.lengths), range);
  }

  Scalar m_skin;
  bool m_valid = false;
  long m_builds = 0;
  cell_grid<Dim> m_grid;
  std::vector<Scalar> m_xw;        // build scratch: wrapped positions in cell order
  std::vector<int> m_kw;           // ... and their cell images k
  struct found_record {
    index_type i, j;
    std::array<int, Dim> image;
  };
  std::vector<found_record> m_found;  // ... the pairs the search met
  std::vector<index_type> m_fill;     // ... and the counting sort's cursors
  std::vector<index_type> m_begin;
  std::vector<index_type> m_neighbors;
  positions_t<Dim, Scalar> m_x0;
  vector_t<Dim, Scalar> m_build_lengths = vector_t<Dim, Scalar>::Ones();  // the box of the build,
  Scalar m_build_strain = 0;                                            // for last_build()
  build_record m_restore;                                               // pending restore()
  matrix_t<Dim, Scalar> m_a0 = matrix_t<Dim, Scalar>::Identity();
  matrix_t<Dim, Scalar> m_a0_inv = matrix_t<Dim, Scalar>::Identity();
  // packed form, laid out from the half list on demand (m_packed_build: the build it holds)
  long m_packed_build = -1;
  int m_threads = 0;  // set_threads
  double m_bound = -1;                  // bound on the displacement since the build (< 0: none)
  matrix_t<Dim, Scalar> m_bound_box = matrix_t<Dim, Scalar>::Identity();  // box it holds for
  std::vector<std::uint8_t> m_codes;  // image code of each half-list entry
  detail::image_codes<Dim> m_images;
  detail::packed_pairs<Dim> m_packed;
};

}  // namespace jampack
