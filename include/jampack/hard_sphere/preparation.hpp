#pragma once
/// \file
/// Hard-sphere starts and the paper's thermal preparations (Methods (i) and (ii)).
///
/// - random_hard_spheres: random sequential insertion at a dilute density (no overlap by
///   construction), then Lubachevsky-Stillinger growth by EDMD up to the requested phi.
/// - compress_hard_spheres: LS growth until a packing fraction or a reduced pressure.
/// - prepare_bd_thermal (Methods (i), after Chaudhuri, Berthier, Sastry 2010): MC at
///   phi = 0.363, then LS compression until beta P / rho = 1000.
/// - prepare_pd_swap (Methods (ii)): swap-assisted compression to phi_g (LS steps with
///   EDMD/swap-MC hybrid rungs between), then the hybrid at phi_g.
/// - jam_from_hard_spheres: the hand-over to T = 0, the record of a hard-sphere state relaxed
///   with the harmonic potential and fed to the jamming search (protocol/jamming_search.hpp).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include "../core/error.hpp"
#include "../configuration/random.hpp"
#include "../core/random.hpp"
#include "../minimize/fire.hpp"
#include "../neighbor/verlet_list.hpp"
#include "../potential/harmonic.hpp"
#include "../protocol/jamming_search.hpp"
#include "../scene.hpp"
#include "edmd.hpp"
#include "hybrid.hpp"
#include "pressure.hpp"
#include "swap_mc.hpp"
#include "system.hpp"

namespace jampack {

struct random_start_parameters {
  double insertion_phi = 0;       ///< density of the random insertion (0: 0.25 in 3D, 0.40 in 2D)
  double growth_rate = 1e-2;      ///< LS growth rate g up to phi (per unit time at T = 1); fast LS
                                  ///< jams near phi ~ 0.64 (3D), so this is fine up to ~0.58
  long max_attempts_per_particle = 100000;
  std::function<void()> poll;  ///< when set: during the growth (edmd_stop::poll)
};

/// N = diameters.size() non-overlapping spheres with these diameters (permuted: particles come
/// ordered in space) in a cube (square) at packing fraction phi, from `seed`. Throws invalid_input if phi is not in (0, 1), if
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
    stop.poll = p.poll;
    const auto res = md.run(stop);
    if (res.status != edmd_status::packing_fraction_reached)
      detail::throw_invalid("Lubachevsky-Stillinger growth to phi ", phi, " stopped: ", to_string(res.status),
                            res.status == edmd_status::box_too_small
                                ? " (the box, of width " + std::to_string(double(sys.box().min_width())) +
                                      ", holds fewer than " + std::to_string(edmd_min_cells) + " cells of the grown largest diameter " +
                                      std::to_string(double(sys.max_diameter())) + ": more particles make it wider)"
                                : std::string());
  }
  // Order the particles in space (cells of about one diameter), so that neighbours are close
  // in memory: EDMD at N = 1e5 runs ~2x faster than on the random insertion order. The grown
  // diameters equal the requested ones up to round-off; particle k gets diameters[spatial[k]].
  const auto spatial = spatial_order(sys.box(), sys.positions(), sys.max_diameter());
  positions_t<Dim, S> xs(Dim, n);
  std::vector<S> ds(static_cast<std::size_t>(n));
  for (std::size_t k = 0; k < spatial.size(); ++k) {
    xs.col(static_cast<Eigen::Index>(k)) = sys.positions().col(spatial[k]);
    ds[k] = diameters[static_cast<std::size_t>(spatial[k])];
  }
  return hard_sphere_system<Dim, S>(sys.box(), std::move(xs), std::move(ds));
}

struct compression_goal {
  double packing_fraction = std::numeric_limits<double>::infinity();
  double reduced_pressure = std::numeric_limits<double>::infinity();
  double growth_rate = 1e-3;        ///< LS rate g (dD/dt = g D at the start)
  long max_collisions = 2000000000;  ///< budget; reaching it is a failure
  double rescale_every = 20;        ///< velocity rescaling to T, collisions per particle
  std::function<void()> poll;       ///< when set: during the compression (edmd_stop::poll)
};

struct compression_result {
  edmd_status status = edmd_status::collisions_reached;
  double packing_fraction = 0;
  double reduced_pressure = 0;  ///< last window's
  long collisions = 0;
  double wall_seconds = 0;
  bool reached() const noexcept {
    return status == edmd_status::packing_fraction_reached || status == edmd_status::pressure_reached;
  }
};

/// Lubachevsky-Stillinger compression of sys until the first goal (phi or beta P / rho). The
/// diameters grow during LS; at the end box and positions are scaled instead
/// (hard_sphere_system::scale_lengths), so the diameters keep their unit (BD: 1.0 and 1.4).
template <int Dim, class S>
compression_result compress_hard_spheres(hard_sphere_system<Dim, S>& sys, const compression_goal& goal, std::uint64_t seed) {
  if (!(goal.growth_rate > 0)) detail::throw_invalid("growth rate is ", goal.growth_rate, "; compression needs > 0");
  if (!std::isfinite(goal.packing_fraction) && !std::isfinite(goal.reduced_pressure))
    detail::throw_invalid("compression needs a packing fraction or a reduced pressure to stop at");
  if (std::isfinite(goal.packing_fraction) && !(goal.packing_fraction > 0 && goal.packing_fraction < 1))
    detail::throw_invalid("target packing fraction is ", goal.packing_fraction, "; it must lie in (0, 1)");
  edmd_parameters ep;
  ep.growth_rate = goal.growth_rate;
  ep.rescale_every = goal.rescale_every;
  ep.seed = seed;
  const S size_before = std::accumulate(sys.diameters().begin(), sys.diameters().end(), S(0));
  edmd_result r;
  {
    edmd<Dim, S> md(sys, ep);
    edmd_stop stop;
    stop.packing_fraction = goal.packing_fraction;
    stop.reduced_pressure = goal.reduced_pressure;
    stop.collisions = goal.max_collisions;
    stop.poll = goal.poll;
    r = md.run(stop);
  }
  sys.scale_lengths(size_before / std::accumulate(sys.diameters().begin(), sys.diameters().end(), S(0)));
  compression_result out;
  out.status = r.status;
  out.packing_fraction = double(sys.packing_fraction());
  out.reduced_pressure = r.window_pressure;
  out.collisions = r.run.collisions;
  out.wall_seconds = r.run.wall_seconds;
  return out;
}

struct bd_thermal_parameters {
  long adapt_sweeps = 200;
  long sweeps = 2000;             ///< MC at the start density (0.363 in the paper)
  double target_pressure = 1000;  ///< beta P / rho where the thermal compression stops
  double growth_rate = 1e-3;
  long max_collisions = 2000000000;
  std::function<void()> poll;  ///< when set: during the compression (edmd_stop::poll)
};

/// Methods (i): MC (local moves, fixed step after adaptation) at the system's density, then LS
/// compression until beta P / rho = target_pressure. The result's reached() says if it got there.
template <int Dim, class S>
compression_result prepare_bd_thermal(hard_sphere_system<Dim, S>& sys, const bd_thermal_parameters& p, std::uint64_t seed) {
  {
    swap_mc_parameters mp;
    mp.p_swap = 0;
    mp.seed = seed;
    swap_mc<Dim, S> mc(sys, mp);
    mc.adapt(p.adapt_sweeps);
    mc.run(p.sweeps);
  }
  compression_goal g;
  g.reduced_pressure = p.target_pressure;
  g.growth_rate = p.growth_rate;
  g.max_collisions = p.max_collisions;
  g.poll = p.poll;
  return compress_hard_spheres(sys, g, seed + 1);
}

struct pd_swap_parameters {
  double growth_rate = 1e-3;      ///< LS rate between rungs (and up to ladder_from)
  double stall_pressure = 1000;   ///< a compression fails if beta P / rho reaches this first
  double ladder_from = 0.55;      ///< LS straight up to min(phi_g, this): the fluid needs no help
  double ladder_step = 0.01;      ///< rungs from ladder_from to phi_g this far apart (0: no rungs)
  long rung_cycles = 1000;        ///< hybrid cycles at each rung below phi_g
  long cycles = 400;              ///< hybrid cycles at phi_g, measured in two halves
  long max_collisions = 2000000000;  ///< budget of each compression
  hybrid_parameters hybrid;       ///< its two seeds are replaced by ones drawn from the call's seed
  std::function<void()> poll;     ///< when set: in every compression and hybrid cycle (edmd_stop::poll)
  /// Per cycle 0.1 time units of EDMD and 50 swap sweeps: near phi = 0.62 the two cost about
  /// the same (~6 M swap trials and ~0.6 M collisions per CPU second), where the hybrid's own
  /// default of 1 time unit and 1 sweep spends ~99% of its time in EDMD (docs/hard_spheres.md).
  pd_swap_parameters() {
    hybrid.md_time = 0.1;
    hybrid.mc_sweeps = 50;
  }
};

struct pd_swap_result {
  compression_result compression;  ///< the last compression's status; collisions and wall summed
  hybrid_result ladder;            ///< the rungs' hybrid cycles, summed
  long rungs = 0;                  ///< rungs run below phi_g
  hybrid_result equilibration;     ///< at phi_g
  block_estimate pressure_first_half, pressure_second_half;  ///< stationarity check
};

/// Methods (ii), as a swap-assisted compression: LS to min(phi_g, ladder_from), then rungs
/// ladder_step apart up to phi_g, each rung_cycles hybrid cycles followed by LS to the next;
/// then `cycles` hybrid cycles at phi_g. The swaps at every rung let the diameters rearrange
/// while the density rises, which LS alone cannot: at N = 1000 the rungs end within a few per
/// cent of BMCSL at phi_g = 0.62 where LS at 1e-3 plus the hybrid at phi_g stayed 19% above.
/// Stationary when the two halves' pressures at phi_g agree. A compression that stops on
/// anything but its phi (stall_pressure first: LS jammed below phi_g) ends the call there,
/// with out.compression saying so. ladder_step = 0 is the plain route (LS straight to phi_g).
template <int Dim, class S>
pd_swap_result prepare_pd_swap(hard_sphere_system<Dim, S>& sys, double phi_g, const pd_swap_parameters& p, std::uint64_t seed) {
  if (!(phi_g > 0 && phi_g < 1)) detail::throw_invalid("phi_g is ", phi_g, "; it must lie in (0, 1)");
  if (p.cycles < 2) detail::throw_invalid("hybrid cycles are ", p.cycles, "; the stationarity check needs >= 2");
  if (!(p.ladder_step >= 0 && p.ladder_step < 0.2)) detail::throw_invalid("ladder step is ", p.ladder_step, "; it must lie in [0, 0.2)");
  if (p.rung_cycles < 0) detail::throw_invalid("rung cycles are ", p.rung_cycles, "; they must be >= 0");
  pd_swap_result out;
  out.compression.status = edmd_status::packing_fraction_reached;
  out.compression.packing_fraction = double(sys.packing_fraction());
  auto compress_to = [&](double phi, std::uint64_t s) {
    if (!(phi > double(sys.packing_fraction()) * (1 + 1e-12))) return true;
    compression_goal g;
    g.packing_fraction = phi;
    g.reduced_pressure = p.stall_pressure;
    g.growth_rate = p.growth_rate;
    g.max_collisions = p.max_collisions;
    g.poll = p.poll;
    const auto c = compress_hard_spheres(sys, g, s);
    out.compression.status = c.status;
    out.compression.packing_fraction = c.packing_fraction;
    out.compression.reduced_pressure = c.reduced_pressure;
    out.compression.collisions += c.collisions;
    out.compression.wall_seconds += c.wall_seconds;
    return c.status == edmd_status::packing_fraction_reached;
  };
  const double first = p.ladder_step > 0 ? std::min(phi_g, p.ladder_from) : phi_g;
  if (!compress_to(first, seed)) return out;
  hybrid_parameters hp = p.hybrid;
  hp.md.seed = seed + 0x51ed;
  hp.mc.seed = seed + 0x5a4b;
  hp.poll = p.poll;
  hybrid<Dim, S> h(sys, hp);
  for (long k = 1; p.ladder_step > 0 && double(sys.packing_fraction()) < phi_g * (1 - 1e-12); ++k) {
    h.mc().load();
    h.mc().adapt(50);
    out.ladder.add(h.run(p.rung_cycles));
    ++out.rungs;
    if (!compress_to(std::min(phi_g, first + double(k) * p.ladder_step), seed + std::uint64_t(k))) return out;
  }
  h.mc().load();
  h.mc().adapt(50);
  std::vector<double> z1, z2;
  const long half = std::max(1L, p.cycles / 2), block = std::max(1L, half / 10);
  for (long c = 0; c < 2 * half; c += block) {
    const auto r = h.run(block);
    (c < half ? z1 : z2).push_back(r.md.reduced_pressure());
    out.equilibration.add(r);
  }
  out.pressure_first_half = block_average(z1);
  out.pressure_second_half = block_average(z2);
  return out;
}

/// The T = 0 hand-over: the hard-sphere state as a harmonic soft-sphere scene (per-particle
/// diameters, Verlet list), relaxed and compressed/decompressed by the jamming search from
/// its own density (rapid quench from phi_g, then the bracket). Returns the search's result and
/// leaves the jammed record in `out_record` when given.
template <int Dim, class S, class Minimizer, class Conv>
jamming_result<S> jam_from_hard_spheres(const configuration_record<S>& r, Minimizer& minimizer, const Conv& conv,
                                        const jamming_parameters& p = {}, configuration_record<S>* out_record = nullptr) {
  using scene_type = scene<harmonic<S>, polydisperse<S>, lees_edwards_box<Dim, S>, verlet_list<Dim, S>>;
  scene_type sc(harmonic<S>{}, sizes_of(r), box_of<Dim>(r), verlet_list<Dim, S>(S(0.1)));
  auto x = positions_of<Dim>(r);
  auto res = jamming_search(sc, x, minimizer, conv, p);
  if (out_record) *out_record = make_record(sc.box(), sc.dispersity(), x);
  return res;
}

}  // namespace jampack
