#pragma once
/// \file
/// Hard-sphere starts and the paper's thermal preparations (Methods (i) and (ii)).
///
/// - random_hard_spheres: random sequential insertion at a dilute density (no overlap by
///   construction), then Lubachevsky-Stillinger growth by EDMD up to the requested phi.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "../core/error.hpp"
#include "../core/random.hpp"
#include "edmd.hpp"
#include "system.hpp"

namespace jampack {

struct random_start_parameters {
  double insertion_phi = 0;       ///< density of the random insertion (0: 0.25 in 3D, 0.40 in 2D)
  double growth_rate = 1e-2;      ///< LS growth rate g up to phi (per unit time at T = 1); fast LS
                                  ///< jams near phi ~ 0.64 (3D), so this is fine up to ~0.58
  long max_attempts_per_particle = 100000;
};

/// N = diameters.size() non-overlapping spheres with exactly these diameters in a cube (square)
/// at packing fraction phi, from `seed`. Throws invalid_input if phi is not in (0, 1), if
/// insertion fails, or if growth stops before phi (too dense for LS at this rate).
template <int Dim, class S = double>
hard_sphere_system<Dim, S> random_hard_spheres(const std::vector<S>& diameters, double phi, std::uint64_t seed,
                                               const random_start_parameters& p = {}) {
  using std::pow;
  if (!(phi > 0 && phi < 1)) detail::throw_invalid("packing fraction is ", phi, "; it must lie in (0, 1)");
  const auto n = static_cast<index_type>(diameters.size());
  if (n < 2) detail::throw_invalid("particle count is ", n, "; hard spheres need N >= 2");
  S vol = 0;
  const S pi = std::numbers::pi_v<S>;
  for (S d : diameters) {
    if (!(d > 0)) detail::throw_invalid("diameter ", d, " must be > 0");
    vol += Dim == 3 ? pi / 6 * d * d * d : pi / 4 * d * d;
  }
  const S box_l = pow(vol / S(phi), S(1) / S(Dim));
  const double phi_ins = std::min(phi, p.insertion_phi > 0 ? p.insertion_phi : (Dim == 3 ? 0.25 : 0.40));
  const S f = pow(S(phi_ins / phi), S(1) / S(Dim));  // insertion diameters f D_i
  std::vector<S> d(diameters);
  for (auto& di : d) di *= f;
  // insert the largest first (they are the hardest to place), into cells one D_max wide
  std::vector<index_type> order(static_cast<std::size_t>(n));
  for (index_type i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
  std::stable_sort(order.begin(), order.end(), [&](index_type a, index_type b) { return d[static_cast<std::size_t>(a)] > d[static_cast<std::size_t>(b)]; });
  const S dmax = *std::max_element(d.begin(), d.end());
  const int nc = std::max(1, static_cast<int>(std::floor(box_l / dmax)));
  const S w = box_l / S(nc);
  int total = 1;
  for (int k = 0; k < Dim; ++k) total *= nc;
  std::vector<std::vector<index_type>> cells(static_cast<std::size_t>(total));
  positions_t<Dim, S> x(Dim, n);
  rng gen(seed);
  auto cell_of = [&](const vector_t<Dim, S>& y, std::array<int, Dim>& c) {
    int fl = 0;
    for (int k = Dim - 1; k >= 0; --k) {
      c[k] = std::min(nc - 1, static_cast<int>(y[k] / w));
      fl = fl * nc + c[k];
    }
    return fl;
  };
  const periodic_box<Dim, S> box(vector_t<Dim, S>::Constant(box_l));
  for (index_type i : order) {
    bool placed = false;
    for (long attempt = 0; attempt < p.max_attempts_per_particle && !placed; ++attempt) {
      vector_t<Dim, S> y;
      for (int k = 0; k < Dim; ++k) y[k] = S(gen.uniform()) * box_l;
      std::array<int, Dim> c;
      cell_of(y, c);
      bool hit = false;
      const int span = Dim == 3 ? 27 : 9;
      for (int o = 0; o < span && !hit; ++o) {
        int rem = o, fl = 0;
        std::array<int, Dim> c2;
        for (int k = 0; k < Dim; ++k) { c2[k] = ((c[k] + rem % 3 - 1) % nc + nc) % nc; rem /= 3; }
        for (int k = Dim - 1; k >= 0; --k) fl = fl * nc + c2[k];
        for (index_type j : cells[static_cast<std::size_t>(fl)]) {
          const S dij = S(0.5) * (d[static_cast<std::size_t>(i)] + d[static_cast<std::size_t>(j)]);
          if (box.minimum_image((y - x.col(j)).eval()).squaredNorm() < dij * dij) { hit = true; break; }
        }
      }
      if (hit) continue;
      x.col(i) = y;
      std::array<int, Dim> c3;
      cells[static_cast<std::size_t>(cell_of(y, c3))].push_back(i);
      placed = true;
    }
    if (!placed) detail::throw_invalid("random insertion at phi ", phi_ins, " failed for particle ", i, "; lower insertion_phi");
  }
  hard_sphere_system<Dim, S> sys(box, std::move(x), std::move(d));
  if (phi_ins < phi) {
    edmd_parameters ep;
    ep.growth_rate = p.growth_rate;
    ep.seed = seed ^ 0x9e3779b97f4a7c15ULL;
    edmd<Dim, S> md(sys, ep);
    edmd_stop stop;
    stop.packing_fraction = phi;
    const auto res = md.run(stop);
    if (res.status != edmd_status::packing_fraction_reached)
      detail::throw_invalid("Lubachevsky-Stillinger growth to phi ", phi, " stopped: ", to_string(res.status));
  }
  sys.diameters() = diameters;  // the grown diameters equal these up to round-off
  return sys;
}

}  // namespace jampack
