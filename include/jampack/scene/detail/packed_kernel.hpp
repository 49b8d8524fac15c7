#pragma once
/// \file
/// The packed SIMD pair kernel of the scene: one pass over a packed Verlet list in SIMD lanes.

#include <cstddef>
#include <cstdint>

#include "../../core/compensated_sum.hpp"
#include "../../core/config.hpp"
#include "../../core/simd.hpp"
#include "../../core/vector.hpp"
#include "../../neighbor/detail/packed_pairs.hpp"
#include "../../potential/concepts.hpp"
#include "../evaluation.hpp"

namespace jampack {

namespace detail {

#if defined(JAMPACK_PACKED_SCALAR)
inline constexpr bool packed_scalar_enabled = true;
#else
inline constexpr bool packed_scalar_enabled = false;
#endif

/// Sums of one packed pass: energy, then the virial's upper triangle row by row.
struct packed_totals {
  double sums[7] = {};
  index_type contacts = 0;
};

/// Squared cutoff and 1/D_ij of the pairs of one column, one lane each.
template <class L>
struct lane_pair_sizes {
  typename L::vec rc2, inv_d;
};

/// Pair sizes of the packed kernel from size classes (ClassedDispersity): the pair class
/// c_i K + c_j of the w columns indexes register tables of r_c^2 and 1/D_ij, filled once per
/// evaluation; no arithmetic per pair.
template <class L>
struct class_pair_sizes {
  typename L::table rc2_t, inv_d_t;
  std::uint64_t classes;  // K
  class_pair_sizes(const double (&rc2)[8], const double (&inv_d)[8], std::uint64_t k) noexcept
      : rc2_t(L::make_table(rc2)), inv_d_t(L::make_table(inv_d)), classes(k) {}
  /// What the pairs of slice s need of its own rows (wi their w column): c_i K.
  typename L::tag rows(index_type, typename L::tag wi) const noexcept { return L::scale_tag(wi, classes); }
  lane_pair_sizes<L> pair(typename L::tag ti, typename L::tag tj, const std::int32_t*) const noexcept {
    const typename L::tag c = L::add_tags(ti, tj);
    return {L::lookup(rc2_t, c), L::lookup(inv_d_t, c)};
  }
};

/// Pair sizes of the packed kernel from per-particle diameters (any other dispersity): D_i read
/// from the list's table of row diameters (packed_pairs::diameter_rows, by the same slots as
/// the positions), D_ij = (D_i + D_j)/2, r_c = D_ij (contact potentials: the scene checks
/// cutoff(D) = D) and one division 1/D_ij per pair: the generic loop's very doubles.
template <class L>
struct particle_pair_sizes {
  const double* d;  // one diameter per row
  typename L::vec rows(index_type s, typename L::tag) const noexcept {
    return L::load(d + L::width * static_cast<std::ptrdiff_t>(s));
  }
  lane_pair_sizes<L> pair(typename L::vec di, typename L::tag, const std::int32_t* slot) const noexcept {
    using vec = typename L::vec;
    const vec dij = vec(0.5) * (di + L::gather_rows(d, slot));
    return {dij * dij, vec(1.0) / dij};
  }
};

/// The packed pair kernel: one pass over the sliced rows of a packed Verlet list
/// (neighbor/detail/packed_pairs.hpp) in lanes of `L` (core/simd.hpp). A slice holds W rows i in
/// W lanes; each column brings one partner j per lane. Per column: the separations
/// (x_i - x_ghost_j: images were fixed at the build), r^2, the lane mask r^2 < r_c^2 with r_c^2
/// and 1/D_ij from `Sizes` (class_pair_sizes or particle_pair_sizes), one full-precision 1/r, the potential's
/// batched formula, and the masked results: no branch depends on data, so nothing mispredicts
/// on the contact test. Forces on i stay in registers for the whole slice; forces on j are
/// subtracted from the caller's force matrix lane after lane (at the offset carried by the row:
/// a ghost's force lands on the particle it images), so repeated partners in one column are
/// safe.
/// Energy and virial are summed lane by lane in compensated blocks (detail::lane_sums).
/// Without ghosts (one lane, the portable backend) the separation takes the box's own minimum
/// image and r^2 its squaredNorm, which makes the result agree with the generic loop to the bit
/// pair by pair.
///
/// `packed_slices` is the pass over slices [s_begin, s_end) (`packed_pass`: all of them). With
/// `Full`, for a list of full rows (packed_pairs::full), forces go to the slices' own rows and
/// never to partners, and every pair is met twice: the sums returned (energy, virial,
/// contacts) count each pair twice.
template <unsigned What, class L, int Dim, bool Ghosts, bool Full, class Potential, class Box, class Sizes>
packed_totals packed_slices(const packed_pairs<Dim>& pk, const Potential& potential, const Box& box, const Sizes& sizes,
                            double* forces, index_type s_begin, index_type s_end) {
  static_assert(Ghosts || L::width == 1, "only the one-lane backend takes minimum images in the loop");
  using vec = typename L::vec;
  using tag = typename L::tag;
  constexpr int W = L::width;
  constexpr bool e_on = (What & want_energy) != 0;
  constexpr bool f_on = (What & want_forces) != 0;
  constexpr bool w_on = (What & want_virial) != 0;
  constexpr int n_w = w_on ? Dim * (Dim + 1) / 2 : 0;
  const Potential pot = potential;  // local copies: stores to the force rows cannot alias them
  const Sizes sz = sizes;
  lane_sums<L, 1 + n_w> acc;
  long contacts = 0;
  // Forces on partners go out `defer` columns late: each partner update is a load and a store
  // on the caller's matrix, and a partner met again a column later would otherwise wait for
  // the whole arithmetic of the previous column before its load could read the stored value.
  constexpr int defer = W > 1 && !Full ? 4 : 1;
  [[maybe_unused]] tag ring_w[defer];
  [[maybe_unused]] vec ring_x[defer], ring_y[defer], ring_z[defer];
  [[maybe_unused]] long queued = 0;
  const double* xr = pk.position_rows();
  const index_type* first = pk.slice_begin();
  const std::int32_t* columns = pk.columns();
  for (index_type s = s_begin; s < s_end; ++s) {
    vec xi, yi, zi;
    tag wi;
    L::load_rows(xr + 4 * W * static_cast<std::ptrdiff_t>(s), xi, yi, zi, wi);
    const auto ti = sz.rows(s, wi);
    vec fxi = L::zero(), fyi = L::zero(), fzi = L::zero();
    const index_type end = first[s + 1];
    for (index_type c = first[s]; c < end; ++c) {
      const std::int32_t* slot = columns + W * static_cast<std::ptrdiff_t>(c);
      if constexpr (W > 1) {
        // partner rows lie far apart in memory at large N: fetch those a few columns ahead
        const std::int32_t* ahead = slot + W * packed_pairs<Dim>::prefetch_distance;
        for (int l = 0; l < W; ++l) __builtin_prefetch(xr + ahead[l], 0, 3);
      }
      vec xj, yj, zj;
      tag tj;
      L::load_rows(xr, slot, xj, yj, zj, tj);
      vec dx = xi - xj, dy = yi - yj, dz = L::zero(), r2;
      if constexpr (!Ghosts) {
        vector_t<Dim, double> d;
        d[0] = dx;
        d[1] = dy;
        if constexpr (Dim == 3) d[2] = zi - zj;
        d = box.minimum_image(d);
        dx = d[0];
        dy = d[1];
        if constexpr (Dim == 3) dz = d[2];
        r2 = d.squaredNorm();
      } else if constexpr (Dim == 3) {
        dz = zi - zj;
        r2 = L::fma(dz, dz, L::fma(dy, dy, dx * dx));
      } else {
        r2 = L::fma(dy, dy, dx * dx);
      }
      const lane_pair_sizes<L> ps = sz.pair(ti, tj, slot);
      const typename L::mask in = L::less(r2, ps.rc2);
      contacts += L::count(in);
      const vec rinv = L::rsqrt(r2);
      const pair_eval<vec> pe = pot.evaluate_rinv(r2, rinv, ps.inv_d);
      if constexpr (e_on) acc[0] = acc[0] + L::select(in, pe.energy);
      if constexpr (f_on || w_on) {
        const vec f = L::select(in, pe.force_over_r);
        const vec gx = f * dx, gy = f * dy;
        const vec gz = Dim == 3 ? f * dz : L::zero();
        if constexpr (f_on) {
          fxi = fxi + gx;
          fyi = fyi + gy;
          if constexpr (Dim == 3) fzi = fzi + gz;
          if constexpr (Full) {
            // the partner's row holds the same pair: its force is summed there
          } else if constexpr (defer == 1) {
            L::template sub_at<Dim>(forces, tj, gx, gy, gz);
          } else {
            const int q = static_cast<int>(queued++ % defer);
            if (queued > defer) L::template sub_at<Dim>(forces, ring_w[q], ring_x[q], ring_y[q], ring_z[q]);
            ring_w[q] = tj;
            ring_x[q] = gx;
            ring_y[q] = gy;
            ring_z[q] = gz;
          }
        }
        if constexpr (w_on) {
          acc[1] = L::fma(gx, dx, acc[1]);
          acc[2] = L::fma(gx, dy, acc[2]);
          if constexpr (Dim == 3) {
            acc[3] = L::fma(gx, dz, acc[3]);
            acc[4] = L::fma(gy, dy, acc[4]);
            acc[5] = L::fma(gy, dz, acc[5]);
            acc[6] = L::fma(gz, dz, acc[6]);
          } else {
            acc[3] = L::fma(gy, dy, acc[3]);
          }
        }
      }
      acc.tick();
    }
    if constexpr (f_on) L::template add_at<Dim>(forces, wi, fxi, fyi, fzi);
  }
  if constexpr (f_on && defer > 1)
    for (long k = queued > defer ? queued - defer : 0; k < queued; ++k) {
      const int q = static_cast<int>(k % defer);
      L::template sub_at<Dim>(forces, ring_w[q], ring_x[q], ring_y[q], ring_z[q]);
    }
  packed_totals out;
  acc.value(out.sums);
  out.contacts = static_cast<index_type>(contacts);
  return out;
}

template <unsigned What, class L, int Dim, bool Ghosts, class Potential, class Box, class Sizes>
packed_totals packed_pass(const packed_pairs<Dim>& pk, const Potential& potential, const Box& box, const Sizes& sizes,
                          double* forces) {
  return packed_slices<What, L, Dim, Ghosts, false>(pk, potential, box, sizes, forces, 0, pk.slices());
}

}  // namespace detail

}  // namespace jampack
