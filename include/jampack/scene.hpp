#pragma once
/// \file
/// The scene: the energy landscape U(x) of N soft spheres, composed at compile time from a pair
/// potential, a dispersity, a boundary and a neighbor policy. Positions are not part of it: they
/// are a `Dim x N` matrix owned by the caller and passed to every evaluation, as states are kept
/// apart from systems in Boost.Odeint.

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "boundary/concepts.hpp"
#include "core/compensated_sum.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/simd.hpp"
#include "core/vector.hpp"
#include "dispersity/concepts.hpp"
#include "neighbor/concepts.hpp"
#include "neighbor/detail/packed_pairs.hpp"
#include "scene/detail/packed_kernel.hpp"
#include "scene/detail/threaded_pass.hpp"
#include "scene/evaluation.hpp"
#include "potential/concepts.hpp"

namespace jampack {

/// Energy landscape of frictionless soft spheres:
///   U = sum_{i<j} V(|r_ij|; D_ij),  D_ij = (D_i + D_j)/2,  r_ij the minimum image of r_i - r_j.
/// Units: the potential's epsilon for energy, the dispersity's diameters for length, mass 1.
template <PairPotential Potential, Dispersity Sizes, Boundary Box, class Neighbors>
class scene {
 public:
  using potential_type = Potential;
  using dispersity_type = Sizes;
  using boundary_type = Box;
  using neighbor_type = Neighbors;
  using scalar_type = typename Box::scalar_type;
  static constexpr int dim = Box::dim;
  using vector_type = vector_t<dim, scalar_type>;
  using matrix_type = matrix_t<dim, scalar_type>;
  using positions_type = positions_t<dim, scalar_type>;
  using evaluation_type = evaluation<dim, scalar_type>;

  static_assert(std::is_same_v<typename Potential::scalar_type, scalar_type>,
                "the potential's scalar must be the box's scalar: use e.g. harmonic<long double> with "
                "lees_edwards_box<3, long double>");
  static_assert(std::is_same_v<typename Sizes::scalar_type, scalar_type>,
                "the dispersity's scalar must be the box's scalar: use e.g. bidisperse<long double> "
                "with lees_edwards_box<3, long double>");
  static_assert(NeighborMatchesBox<Neighbors, Box>,
                "the neighbor list's dimension must be the box's: use e.g. verlet_list<3> with lees_edwards_box<3>");
  static_assert(NeighborScalarMatchesBox<Neighbors, Box>,
                "the neighbor list's scalar must be the box's: use e.g. verlet_list<3, long double> with "
                "lees_edwards_box<3, long double>");
  static_assert(NeighborPolicy<Neighbors, Box>,
                "Neighbors must be a neighbor policy for this box: all_pairs, cell_list<Dim> or "
                "verlet_list<Dim, Scalar>");

  scene(Potential potential, Sizes sizes, Box box, Neighbors neighbors = {})
      : m_box(std::move(box)),
        m_potential(potential),
        m_sizes(std::move(sizes)),
        m_neighbors(std::move(neighbors)) {}

  const Potential& potential() const noexcept { return m_potential; }
  const Sizes& dispersity() const noexcept { return m_sizes; }
  /// Mutable sizes (swap moves, inflation): forgets the neighbor list, whose ranges used them.
  Sizes& mutable_dispersity() noexcept {
    m_neighbors.invalidate();
    return m_sizes;
  }
  const Box& box() const noexcept { return m_box; }
  /// Mutable box (shear, rescaling). Neighbor lists follow box changes by themselves.
  Box& box() noexcept { return m_box; }
  const Neighbors& neighbors() const noexcept { return m_neighbors; }
  Neighbors& neighbors() noexcept { return m_neighbors; }

  /// Largest and smallest interaction range over all pairs, and the range of one pair.
  scalar_type max_range() const noexcept { return m_potential.cutoff(m_sizes.max_diameter()); }
  scalar_type min_range() const noexcept { return m_potential.cutoff(m_sizes.min_diameter()); }
  auto range() const noexcept {
    auto pair = [this](index_type i, index_type j) {
      return m_potential.cutoff(m_sizes.pair_diameter(i, j));
    };
    return interaction_range<scalar_type, decltype(pair)>{min_range(), max_range(), pair};
  }

  /// Throws `invalid_input` unless x can be simulated here: N >= 2, sizes for N particles,
  /// finite coordinates, and a box at least twice the interaction range plus skin wide.
  void check(const positions_type& x) const {
    using std::isfinite;
    const auto n = particle_count(x);
    if (n < 2) detail::throw_invalid("particle count is ", n, "; a scene needs N >= 2");
    m_sizes.check(n);
    for (index_type i = 0; i < n; ++i)
      for (int k = 0; k < dim; ++k)
        if (!isfinite(x(k, i)))
          detail::throw_invalid("coordinate ", k, " of particle ", i, " is ", x(k, i), "; coordinates must be finite");
    check_box();
  }
  void check_box() const {
    const scalar_type reach = max_range() + scalar_type(m_neighbors.skin());
    if (!(m_box.min_width() > 2 * reach))
      detail::throw_invalid("box width ", m_box.min_width(), " is not larger than 2 x (interaction range + skin) = ",
                            2 * reach, " (range ", max_range(), ", skin ", m_neighbors.skin(),
                            "; the width is the narrowest across the cell, at the largest tilt for a sheared box): "
                            "use more particles or a larger box");
  }
  /// Throws `invalid_input` naming the first pair whose minimum-image separation squared is
  /// below the scalar's smallest normal number (coincident particles): its force has no
  /// direction, and 1/r would turn every sum into NaN. One pass over the neighbor list; the
  /// programs call it on every configuration they read, after `check`.
  void check_distinct(const positions_type& x) {
    check(x);
    for_each_interacting_pair(x, [](index_type i, index_type j, const vector_type&, scalar_type r2, scalar_type) {
      using std::sqrt;
      if (r2 < std::numeric_limits<scalar_type>::min())
        detail::throw_invalid("particles ", i, " and ", j, " coincide (separation ", sqrt(r2),
                              "): the force between them has no direction; move one of them");
    });
  }

  /// Calls visit(i, j, d, r2, D_ij) for every pair within its interaction range, d = r_i - r_j
  /// the minimum image and r2 = |d|^2.
  template <class Visit>
  void for_each_interacting_pair(const positions_type& x, Visit&& visit) {
    check_box();
    m_neighbors.prepare(x, m_box, range());
    m_neighbors.for_each_pair(x, m_box, [&](index_type i, index_type j, const vector_type& d) {
      const scalar_type dij = m_sizes.pair_diameter(i, j);
      const scalar_type rc = m_potential.cutoff(dij);
      const scalar_type r2 = d.squaredNorm();
      if (r2 < rc * rc) visit(i, j, d, r2, dij);
    });
  }

  /// Whether `compute` runs the packed kernel (double, a batched contact potential, a packable
  /// neighbor list, and SIMD lanes at compile time: AVX2 + FMA or AVX-512; sizes in at most two
  /// classes, or per-particle diameters, which the kernel reads along with the positions)
  /// rather than the generic loop over `for_each_interacting_pair`. Without SIMD the one-lane
  /// packed kernel computes the generic loop's very bits but about 15% slower (it copies the
  /// positions and evaluates every listed pair), so it only runs where JAMPACK_PACKED_SCALAR is
  /// defined: to exercise the packed layout in a build without SIMD (docs/performance.md).
  static constexpr bool packed_kernel =
      std::is_same_v<scalar_type, double> && BatchedPairPotential<Potential> && !PairPotentialWithContact<Potential> &&
      PackedNeighborPolicy<Neighbors, Box> && (detail::native_lanes::width > 1 || detail::packed_scalar_enabled);
  /// The lanes the packed kernel runs on: avx512, avx2 or scalar (core/simd.hpp).
  static constexpr const char* kernel_name() noexcept {
    if constexpr (packed_kernel) return detail::native_lanes::name();
    else return "generic";
  }

  /// Threads inside one evaluation of the packed kernel (issue 17 item 4; for single large
  /// systems, N of 10^5 and more): 0, the default, runs the half-list kernel on the caller's
  /// thread; k >= 1 lays the list out in full rows (every pair in the rows of both its
  /// particles) and runs it on k threads (scene/detail/threaded_pass.hpp). Results for any
  /// k >= 1 are the same to the bit; they agree with k = 0 to round-off. The count is kept by
  /// the neighbor list (verlet_list::set_threads), so a scene holds no byte for it; where the
  /// packed kernel does not run (the generic loop: no SIMD, long double, cell lists, all
  /// pairs) this does nothing and evaluation_threads() stays 0.
  void set_evaluation_threads(int threads) {
    if (threads < 0) detail::throw_invalid("evaluation threads is ", threads, "; it must be >= 0 (0: the serial kernel)");
    if constexpr (packed_kernel && requires { m_neighbors.set_threads(1); }) m_neighbors.set_threads(threads);
  }
  int evaluation_threads() const noexcept {
    if constexpr (packed_kernel && requires { m_neighbors.threads(); }) return m_neighbors.threads();
    else return 0;
  }

  /// One evaluation of what `What` asks for. Forces (if asked) are written to `forces`, resized
  /// to Dim x N. Energy and virial use blocked compensated sums (core/compensated_sum.hpp; the
  /// packed kernel keeps the same blocks lane by lane, core/simd.hpp).
  template <unsigned What>
  evaluation_type compute(const positions_type& x, positions_type* forces = nullptr) {
    if constexpr (packed_kernel) {
      evaluation_type out;
      if (compute_packed<What>(x, forces, out)) return out;
    }
    return compute_generic<What>(x, forces);
  }

  /// `compute` through the generic loop, whatever the policies (the reference for the packed one).
  template <unsigned What>
  evaluation_type compute_generic(const positions_type& x, positions_type* forces = nullptr) {
    constexpr bool e_on = (What & want_energy) != 0;
    constexpr bool f_on = (What & want_forces) != 0;
    constexpr bool w_on = (What & want_virial) != 0;
    constexpr int n_w = w_on ? dim * (dim + 1) / 2 : 0;
    if constexpr (f_on) forces->setZero(dim, x.cols());
    scalar_type* pf = f_on ? forces->data() : nullptr;
    blocked_sum<scalar_type, 1 + n_w> acc;
    index_type contacts = 0;
    for_each_interacting_pair(x, [&](index_type i, index_type j, const vector_type& d, scalar_type r2, scalar_type dij) {
      using std::sqrt;
      pair_eval<scalar_type> pe;
      if constexpr (BatchedPairPotential<Potential>) {
        // one square root and two divisions (1/r, 1/D) instead of the evaluate(r, D) route's
        // square root and three; the packed kernel computes the same arithmetic
        pe = m_potential.evaluate_rinv(r2, scalar_type(1) / sqrt(r2), scalar_type(1) / dij);
      } else {
        pe = m_potential.evaluate(sqrt(r2), dij);
      }
      if constexpr (PairPotentialWithContact<Potential>) {
        const scalar_type c = m_potential.contact(dij);
        contacts += r2 < c * c ? 1 : 0;
      } else {
        ++contacts;  // within the cutoff is in contact
      }
      if constexpr (e_on) acc.add(0, pe.energy);
      if constexpr (f_on || w_on) {
        const vector_type fij = pe.force_over_r * d;
        if constexpr (f_on) {
          for (int k = 0; k < dim; ++k) {
            pf[dim * i + k] += fij[k];
            pf[dim * j + k] -= fij[k];
          }
        }
        if constexpr (w_on) {
          int c = 1;
          for (int a = 0; a < dim; ++a)
            for (int b = a; b < dim; ++b) acc.add(c++, fij[a] * d[b]);
        }
      }
      acc.tick();
    });
    const auto sums = acc.value();
    evaluation_type out;
    out.energy = sums[0];
    out.contacts = contacts;
    if constexpr (w_on) detail::unpack_virial<dim>(sums, out.virial);
    return out;
  }

  scalar_type energy(const positions_type& x) { return compute<want_energy>(x).energy; }
  scalar_type energy_and_forces(const positions_type& x, positions_type& f) {
    return compute<want_energy | want_forces>(x, &f).energy;
  }
  evaluation_type evaluate(const positions_type& x, positions_type& f) { return compute<want_all>(x, &f); }
  evaluation_type energy_and_virial(const positions_type& x) { return compute<want_energy | want_virial>(x); }

 private:
  template <unsigned What>
  bool compute_packed(const positions_type& x, positions_type* forces, evaluation_type& out) {
    using L = detail::native_lanes;
    constexpr bool ghosts = L::width > 1;
    constexpr bool f_on = (What & want_forces) != 0;
    constexpr bool w_on = (What & want_virial) != 0;
    check_box();
    auto size_class = [this](index_type i) -> std::uint64_t {
      if constexpr (ClassedDispersity<Sizes>) return static_cast<std::uint64_t>(m_sizes.size_class(i));
      else return 0;
    };
    bool packed;
    if constexpr (ClassedDispersity<Sizes>) {
      packed = m_neighbors.template prepare_packed<L::width, ghosts>(x, m_box, range(), size_class);
    } else {
      // the per-particle kernel takes r_c = D_ij: a potential with another range runs the generic loop
      if (m_potential.cutoff(m_sizes.max_diameter()) != m_sizes.max_diameter() ||
          m_potential.cutoff(m_sizes.min_diameter()) != m_sizes.min_diameter())
        return false;
      packed = m_neighbors.template prepare_packed<L::width, ghosts>(
          x, m_box, range(), size_class, [this](index_type i) { return double(m_sizes.diameter(i)); });
    }
    if (!packed) return false;
    if constexpr (f_on) forces->setZero(dim, x.cols());
    double* pf = f_on ? forces->data() : nullptr;
    const detail::packed_totals t =
        m_neighbors.packed().full()
            ? detail::threaded_pass<What, L, dim, ghosts>(m_neighbors.packed(), m_potential, m_box, packed_sizes<L>(), pf,
                                                          evaluation_threads())
            : detail::packed_pass<What, L, dim, ghosts>(m_neighbors.packed(), m_potential, m_box, packed_sizes<L>(), pf);
    out = evaluation_type{};
    out.energy = t.sums[0];
    out.contacts = t.contacts;
    if constexpr (w_on) detail::unpack_virial<dim>(t.sums, out.virial);
    return true;
  }

  /// The pair sizes of the packed kernel: tables of the pair classes c_i K + c_j (squared cutoff
  /// and 1/D, computed once here: the same doubles the generic loop divides out per pair; unused
  /// entries never match), or the list's row diameters where the sizes have no classes.
  template <class L>
  auto packed_sizes() const {
    if constexpr (ClassedDispersity<Sizes>) {
      constexpr int k = Sizes::class_count;
      double rc2[8], inv_d[8];
      for (int c = 0; c < 8; ++c) {
        rc2[c] = -1;
        inv_d[c] = 0;
      }
      for (int a = 0; a < k; ++a)
        for (int b = 0; b < k; ++b) {
          const double d = m_sizes.class_pair_diameter(a, b), rc = m_potential.cutoff(d);
          rc2[a * k + b] = rc * rc;
          inv_d[a * k + b] = 1.0 / d;
        }
      return detail::class_pair_sizes<L>(rc2, inv_d, static_cast<std::uint64_t>(k));
    } else {
      return detail::particle_pair_sizes<L>{m_neighbors.packed().diameter_rows()};
    }
  }

  // Box first: it carries the strictest alignment, so empty policies add no padding.
  Box m_box;
  Potential m_potential;
  JAMPACK_NO_UNIQUE_ADDRESS Sizes m_sizes;
  JAMPACK_NO_UNIQUE_ADDRESS Neighbors m_neighbors;
};

}  // namespace jampack
