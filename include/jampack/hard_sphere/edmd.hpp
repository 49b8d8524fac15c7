#pragma once
/// \file
/// Event-driven molecular dynamics of hard spheres (Alder and Wainwright 1959; the cell and
/// calendar scheme of Rapaport, "The Art of Molecular Dynamics Simulation", and Isobe 1999),
/// with Lubachevsky-Stillinger growth (Lubachevsky and Stillinger 1990) and an Andersen
/// thermostat (Andersen 1980).
///
/// Units: m = 1, k_B = 1, temperature T (default 1). Particles fly freely between events; each
/// stores its position at its own last event time (lazy update), so an event touches only the
/// particles it involves. Events: pair collisions, crossings of cell walls (cells at least
/// D_max wide, at least 3 per axis, so every pair that can touch before either leaves its cell
/// sits in adjacent cells; from 4 cells the minimum image is the colliding image, along an axis
/// of 3 the image comes from the cells' offset), Andersen kicks and
/// cell rebuilds when growing spheres outgrow the cells. One pending event per particle in an
/// indexed calendar (EventCalendar; bucket_calendar by default); an event whose partner
/// collided since it was predicted is recognised by epochs (a counter of velocity changes: the
/// partner's last change is later than the prediction) and re-predicted.
///
/// Cost per event (issue 10's benchmark, docs/performance.md): a prediction scans 3^Dim cells
/// of about one particle each. The cells are blocks of ids (no linked lists); the particles are
/// renumbered in cell order at every cell build, one 64-byte record each; a prediction first
/// prefetches its neighbourhood, then copies it into columns and computes all pair quadratics
/// and square-root-free lower bounds on the collision times in one vectorized loop; the exact
/// time (one square root) only for the few pairs whose bound beats the best so far. The event
/// sequence is the same as a plain scalar scan's.
///
/// Measured on the fly (edmd_statistics): the reduced pressure from the collision virial,
///   beta P / rho = P V / (N k T) = 1 + sum_coll r_ij . dp_i / (2 integral K dt),
/// with kT = 2 K_mean / (d N) (the kinetic temperature, averaged over the run), r_ij . dp_i = D_ij q
/// >= 0 per collision (q the impulse); the collision rate per particle 2 N_coll / (N t) and the
/// mean free time, its inverse.
///
/// Thermostat: Andersen. At Poisson times of rate nu N a particle chosen at random gets a new
/// velocity from the Maxwell-Boltzmann distribution at T. This samples the canonical ensemble
/// exactly for any nu > 0 (the kicks are a Gibbs step on the momenta); nu = 0 is NVE.
/// Lubachevsky-Stillinger compression heats the system (collisions with growing spheres add
/// kinetic energy q a each), so growing runs also rescale all velocities to T every
/// `rescale_every` collisions per particle: that is a compression protocol, not an ensemble.

#include <algorithm>
#include <array>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "../core/error.hpp"
#include "../core/random.hpp"
#include "bucket_calendar.hpp"
#include "collision.hpp"
#include "event_calendar.hpp"
#include "system.hpp"

namespace jampack {

struct edmd_parameters {
  double temperature = 1;     ///< k_B T of the initial velocities and of the thermostat
  double andersen_rate = 0;   ///< nu: kicks per particle per unit time (0: NVE, no thermostat)
  double growth_rate = 0;     ///< g: D_i(t) = D_i(0) (1 + g t) during run(); 0: fixed sizes
  double rescale_every = 20;  ///< with growth: rescale velocities to T every this many collisions per particle
  std::uint64_t seed = 1;
  bool draw_velocities = true;  ///< Maxwell-Boltzmann at T with zero total momentum; else all zero (set them)
};

/// The fewest cells of the largest diameter EDMD works with along an axis. With 3 the
/// neighbourhood of a cell is the whole axis and the minimum image is not always the image that
/// can collide before either particle leaves its cell; along such an axis the image is taken
/// from the cells' offset instead (edmd::image_shift). With fewer, a pair would be seen twice.
inline constexpr int edmd_min_cells = 3;

enum class edmd_status {
  time_reached,
  collisions_reached,
  packing_fraction_reached,  ///< growth reached stop.packing_fraction
  pressure_reached,          ///< a window's beta P / rho reached stop.reduced_pressure
  overlap,                   ///< r_ij / D_ij fell below 1 - 1e-12: a bug or a corrupted state
  box_too_small,             ///< growing spheres left fewer than edmd_min_cells cells per axis
};

constexpr const char* to_string(edmd_status s) noexcept {
  switch (s) {
    case edmd_status::time_reached: return "time_reached";
    case edmd_status::collisions_reached: return "collisions_reached";
    case edmd_status::packing_fraction_reached: return "packing_fraction_reached";
    case edmd_status::pressure_reached: return "pressure_reached";
    case edmd_status::overlap: return "overlap";
    case edmd_status::box_too_small: return "box_too_small";
  }
  return "unknown";
}

/// When run() stops: the first condition met.
struct edmd_stop {
  double time = std::numeric_limits<double>::infinity();  ///< simulated time of this run
  long collisions = LONG_MAX;                             ///< collisions of this run
  double packing_fraction = std::numeric_limits<double>::infinity();  ///< with growth
  double reduced_pressure = std::numeric_limits<double>::infinity();  ///< window value of beta P / rho
  long pressure_window = 0;  ///< collisions per pressure window (0: 10 N)
  /// Called every 65536 events of run() when set: a long run's way to notice a signal. It may
  /// throw to abandon the run; the driver and its system are then in no defined state (discard
  /// them). Not calling it changes nothing: the event sequence is the same with or without.
  std::function<void()> poll;
};

struct edmd_statistics {
  long collisions = 0;
  long cell_crossings = 0;
  long stale_events = 0;
  long thermostat_kicks = 0;
  double time = 0;              ///< simulated time
  double virial = 0;            ///< sum over collisions of r_ij . dp_i (= D_ij q)
  double kinetic_integral = 0;  ///< integral of K dt
  double wall_seconds = 0;
  index_type n = 0;

  double reduced_pressure() const noexcept { return kinetic_integral > 0 ? 1 + virial / (2 * kinetic_integral) : 1; }
  /// Collisions per particle per unit time (each collision involves two particles).
  double collision_rate() const noexcept { return time > 0 ? 2.0 * double(collisions) / (double(n) * time) : 0; }
  double mean_free_time() const noexcept {
    const double r = collision_rate();
    return r > 0 ? 1 / r : std::numeric_limits<double>::infinity();
  }
  double collisions_per_second() const noexcept { return wall_seconds > 0 ? double(collisions) / wall_seconds : 0; }
  edmd_statistics since(const edmd_statistics& before) const noexcept {
    edmd_statistics d = *this;
    d.collisions -= before.collisions;
    d.cell_crossings -= before.cell_crossings;
    d.stale_events -= before.stale_events;
    d.thermostat_kicks -= before.thermostat_kicks;
    d.time -= before.time;
    d.virial -= before.virial;
    d.kinetic_integral -= before.kinetic_integral;
    d.wall_seconds -= before.wall_seconds;
    return d;
  }
};

struct edmd_result {
  edmd_status status = edmd_status::time_reached;
  edmd_statistics run;              ///< this run only
  double window_pressure = 0;       ///< beta P / rho of the last complete window (0 if none)
  double min_gap_ratio = 0;         ///< smallest r_ij / D_ij at the end (cell search)
  bool ok() const noexcept { return status != edmd_status::overlap && status != edmd_status::box_too_small; }
};

namespace detail {

/// Particle i as the candidate loop sees it: position and velocity at the present time `now`
/// (its own local time already advanced), diameter d (at time 0 of the clock), the box, and
/// the growth factor f = 1 + g now with rate g.
template <int Dim, class S>
struct pair_frame {
  std::array<S, Dim> r, v, l, half;
  S d, f, g, now;
};

/// For m candidates stored as columns of `room` (x.., v.., local time, diameter), the
/// minimum-image quadratic of each pair with i (b = r.v, v2 = v.v, c2 = r.r - sigma^2, r and v
/// relative, j advanced to now) and collision_time_lower_bound, into four columns of `out`.
/// One loop without branches over restrict pointers: the compiler vectorizes it.
template <int Dim, class S>
void pair_quadratics(std::size_t m, std::size_t room, const S* __restrict in, S* __restrict out, const pair_frame<Dim, S>& frame) noexcept {
  const pair_frame<Dim, S> q = frame;
  for (std::size_t c = 0; c < m; ++c) {
    const S dtj = q.now - in[2 * Dim * room + c];
    S b = 0, dr2 = 0, v2 = 0;
    for (int k = 0; k < Dim; ++k) {
      const S xj = in[static_cast<std::size_t>(k) * room + c], vj = in[static_cast<std::size_t>(Dim + k) * room + c];
      S dk = q.r[k] - (xj + vj * dtj);
      // |d| <= L here (both positions lie in [0, L] up to round-off): one shift is the image;
      // both shifts computed, then selected (no branch)
      const S down = dk - q.l[k], up = dk + q.l[k];
      dk = dk > q.half[k] ? down : (dk < -q.half[k] ? up : dk);
      const S u = q.v[k] - vj;
      b += dk * u;
      dr2 += dk * dk;
      v2 += u * u;
    }
    const S sigma0 = S(0.5) * (q.d + in[(2 * Dim + 1) * room + c]);
    const S sigma = sigma0 * q.f;
    const S c2 = dr2 - sigma * sigma;
    out[c] = b;
    out[room + c] = v2;
    out[2 * room + c] = c2;
    out[3 * room + c] = collision_time_lower_bound<S>(b, v2, c2, sigma, sigma0 * q.g);
  }
}

}  // namespace detail

/// EDMD driver over a hard_sphere_system, which it reads at construction (and at load()) and
/// writes back, synchronised, at the end of every run(). Velocities, local times, cells and the
/// calendar live here.
template <int Dim, class S = double, EventCalendar Calendar = bucket_calendar<S>>
class edmd {
 public:
  using system_type = hard_sphere_system<Dim, S>;
  using vector_type = vector_t<Dim, S>;

  /// Throws invalid_input on an overlapping start, a box narrower than edmd_min_cells largest diameters, or
  /// bad parameters.
  edmd(system_type& sys, const edmd_parameters& p = {}) : m_sys(sys), m_p(p), m_rng(p.seed) {
    using std::isfinite;
    if (!(p.temperature > 0) || !isfinite(p.temperature)) detail::throw_invalid("EDMD temperature is ", p.temperature, "; it must be > 0");
    if (!(p.andersen_rate >= 0) || !isfinite(p.andersen_rate)) detail::throw_invalid("Andersen rate is ", p.andersen_rate, "; it must be >= 0");
    if (!(p.growth_rate >= 0) || !isfinite(p.growth_rate)) detail::throw_invalid("growth rate is ", p.growth_rate, "; it must be >= 0");
    if (!(p.rescale_every > 0)) detail::throw_invalid("rescale_every is ", p.rescale_every, "; it must be > 0");
    const auto n = static_cast<std::size_t>(sys.size());
    m_p_.resize(n);
    m_order.resize(n);
    for (std::size_t i = 0; i < n; ++i) m_order[i] = static_cast<index_type>(i);
    for (auto& q : m_p_) q.v.fill(S(0));
    if (p.draw_velocities) {
      std::array<double, Dim> mean{};
      for (auto& q : m_p_)
        for (int k = 0; k < Dim; ++k) { q.v[k] = S(m_rng.normal()); mean[k] += double(q.v[k]) / double(n); }
      double k2 = 0;
      for (auto& q : m_p_)
        for (int k = 0; k < Dim; ++k) { q.v[k] -= S(mean[k]); k2 += double(q.v[k] * q.v[k]); }
      // K = d N T / 2 exactly: the run starts at its target temperature
      const S f = S(std::sqrt(double(Dim) * double(n) * p.temperature / k2));
      for (auto& q : m_p_) for (int k = 0; k < Dim; ++k) q.v[k] *= f;
    }
    load();
  }

  /// Re-read positions and diameters from the system (after MC moved or swapped them), keeping
  /// the velocities. Throws invalid_input on an overlap or a box too small for the cells.
  void load() {
    m_sys.check_and_wrap();
    for (std::size_t p = 0; p < m_p_.size(); ++p) {
      auto& q = m_p_[p];
      const index_type i = m_order[p];
      for (int k = 0; k < Dim; ++k) q.r[k] = m_sys.positions()(k, i);
      q.t = 0;
      q.d0 = m_sys.diameter(i);
    }
    m_dmax0 = m_sys.max_diameter();
    m_now = 0;
    m_scale_rate = 0;
    m_min_ratio = std::numeric_limits<S>::infinity();
    m_K = kinetic_energy_now();
    if (!build_cells())
      detail::throw_invalid("box width ", m_sys.box().min_width(), " holds fewer than ", edmd_min_cells, " cells of the largest diameter ", m_dmax0);
  }

  const edmd_parameters& parameters() const noexcept { return m_p; }
  void set_andersen_rate(double nu) {
    if (!(nu >= 0)) detail::throw_invalid("Andersen rate is ", nu, "; it must be >= 0");
    m_p.andersen_rate = nu;
  }
  void set_growth_rate(double g) {
    if (!(g >= 0)) detail::throw_invalid("growth rate is ", g, "; it must be >= 0");
    m_p.growth_rate = g;
  }
  const edmd_statistics& statistics() const noexcept { return m_stats; }
  void reset_statistics() noexcept { m_stats = {}; m_stats.n = m_sys.size(); }
  system_type& system() noexcept { return m_sys; }

  /// Velocities (Dim x N) and their replacement (e.g. reversed, for time reversal). Valid between runs.
  positions_t<Dim, S> velocities() const {
    positions_t<Dim, S> v(Dim, m_sys.size());
    for (std::size_t p = 0; p < m_p_.size(); ++p)
      for (int k = 0; k < Dim; ++k) v(k, m_order[p]) = m_p_[p].v[k];
    return v;
  }
  void set_velocities(const positions_t<Dim, S>& v) {
    if (v.cols() != m_sys.size()) detail::throw_invalid("velocities hold ", v.cols(), " particles, the system ", m_sys.size());
    for (std::size_t p = 0; p < m_p_.size(); ++p)
      for (int k = 0; k < Dim; ++k) m_p_[p].v[k] = v(k, m_order[p]);
    load();
  }
  S kinetic_energy() const noexcept { return kinetic_energy_now(); }
  vector_type total_momentum() const noexcept {
    vector_type p = vector_type::Zero();
    for (const auto& q : m_p_) for (int k = 0; k < Dim; ++k) p[k] += q.v[k];
    return p;
  }

  /// Run until the first stop condition; afterwards the system holds the synchronised positions
  /// and (grown) diameters.
  edmd_result run(const edmd_stop& stop) {
    using clock = std::chrono::steady_clock;
    const auto wall0 = clock::now();
    const edmd_statistics before = m_stats;
    m_stats.n = m_sys.size();
    const index_type n = m_sys.size();
    edmd_result out;
    // growth: dD_i/dt = g D_i(start of run), i.e. D_i(t) = d0_i (1 + m_scale_rate t) from here;
    // the pending predictions were made for the previous rate
    if (m_scale_rate != S(m_p.growth_rate) || !m_cells_ok) {
      m_scale_rate = S(m_p.growth_rate);
      if (!build_cells()) {
        out.status = edmd_status::box_too_small;
        return finish(out, before, wall0);
      }
    }
    S t_end = S(stop.time);
    bool phi_goal = false;
    if (m_scale_rate > 0 && std::isfinite(stop.packing_fraction)) {
      const S phi0 = m_sys.packing_fraction();
      if (!(S(stop.packing_fraction) > phi0)) {
        out.status = edmd_status::packing_fraction_reached;
        return finish(out, before, wall0);
      }
      const S t_phi = (std::pow(S(stop.packing_fraction) / phi0, S(1) / S(Dim)) - 1) / m_scale_rate;
      if (t_phi <= t_end) { t_end = t_phi; phi_goal = true; }
    }
    const long window = stop.pressure_window > 0 ? stop.pressure_window : 10L * n;
    edmd_statistics window_start = m_stats;
    const long rescale_collisions = m_scale_rate > 0 ? std::max(1L, static_cast<long>(m_p.rescale_every * double(n) / 2)) : LONG_MAX;
    long next_rescale = rescale_collisions == LONG_MAX ? LONG_MAX : m_stats.collisions + rescale_collisions;
    schedule_thermostat();
    schedule_rebuild();
    const long collisions_end = stop.collisions == LONG_MAX ? LONG_MAX : before.collisions + stop.collisions;
    const bool polling = static_cast<bool>(stop.poll);
    unsigned polls = 0;
    for (;;) {
      if (polling && (++polls & 0xffffu) == 0) stop.poll();
      const index_type i = m_cal.top();
      const S t_ev = m_cal.top_time();
      const S t_special = std::min({t_end, m_t_thermo, m_t_rebuild});
      if (t_special <= t_ev) {
        if (t_special == t_end) {
          advance_clock(t_end);
          out.status = phi_goal ? edmd_status::packing_fraction_reached : edmd_status::time_reached;
          break;
        }
        if (t_special == m_t_rebuild) {
          advance_clock(m_t_rebuild);
          t_end -= m_now;  // rebase() moves the time origin to now
          m_t_thermo -= m_now;
          rebase();
          if (!build_cells()) { out.status = edmd_status::box_too_small; break; }
          schedule_rebuild();
          continue;
        }
        advance_clock(m_t_thermo);
        kick(static_cast<index_type>(m_rng.below(static_cast<std::uint64_t>(n))));
        schedule_thermostat();
        continue;
      }
      advance_clock(t_ev);
      auto& pi = m_p_[static_cast<std::size_t>(i)];
      auto& ev = m_b[static_cast<std::size_t>(i)];
      if (ev.t_coll <= ev.t_cross) {
        const index_type j = ev.partner;
        if (m_b[static_cast<std::size_t>(j)].epoch > ev.predicted) {
          ++m_stats.stale_events;
          move_to_now(pi);
          predict_all(i);
          continue;
        }
        collide_pair(i, j);
        if (m_min_ratio < S(1 - hard_sphere_overlap_tolerance)) { out.status = edmd_status::overlap; break; }
        if (m_stats.collisions >= collisions_end) { out.status = edmd_status::collisions_reached; break; }
        if (m_stats.collisions - window_start.collisions >= window) {
          out.window_pressure = m_stats.since(window_start).reduced_pressure();
          window_start = m_stats;
          if (out.window_pressure >= stop.reduced_pressure) { out.status = edmd_status::pressure_reached; break; }
        }
        if (m_stats.collisions >= next_rescale) {
          rescale_velocities();
          next_rescale = m_stats.collisions + rescale_collisions;  // only with growth: no overflow
        }
      } else {
        cross(i);
      }
    }
    synchronize();
    out.min_gap_ratio = double(m_sys.min_gap_ratio());
    if (out.min_gap_ratio < 1 - hard_sphere_overlap_tolerance) out.status = edmd_status::overlap;
    return finish(out, before, wall0);
  }

  /// Advance every particle to the present, write positions and current diameters into the
  /// system and restart the clock there (all local times 0). Called by run().
  void synchronize() {
    rebase();
    for (std::size_t p = 0; p < m_p_.size(); ++p) {
      const auto& q = m_p_[p];
      const index_type i = m_order[p];
      for (int k = 0; k < Dim; ++k) m_sys.positions()(k, i) = q.r[k];
      m_sys.diameters()[static_cast<std::size_t>(i)] = q.d0;
    }
    build_cells();  // false (box too small for grown spheres): the next run() says box_too_small
  }

 private:
  /// One cache line per particle (3D doubles): a candidate's data is one load.
  struct alignas(64) particle {
    std::array<S, Dim> r;  ///< position at local time t
    S t;
    std::array<S, Dim> v;
    S d0;                  ///< diameter at time 0 of the clock
  };
  /// Everything an event reads and writes about particle i besides its trajectory, in one
  /// cache line (3D doubles) instead of five arrays. Measured (docs/performance.md): no change
  /// of the rate beyond the machine's noise; kept because one record is simpler to keep right.
  struct alignas(64) book {
    S t_coll;                     ///< predicted collision (absolute time; +inf: none)
    S t_cross;                    ///< next cell-wall crossing
    std::uint64_t predicted;      ///< the epoch at which t_coll was predicted
    std::uint64_t epoch;          ///< the epoch of this particle's last change of velocity
    index_type partner;
    int cross;                    ///< 2 axis + (1 if moving up)
    int cell;                     ///< flat cell index
    int slot;                     ///< place in its cell block
    std::array<int, Dim> cc;      ///< cell coordinates
  };

  edmd_result finish(edmd_result& out, const edmd_statistics& before, std::chrono::steady_clock::time_point wall0) {
    m_stats.wall_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    out.run = m_stats.since(before);
    if (out.min_gap_ratio == 0) out.min_gap_ratio = double(m_sys.min_gap_ratio());
    return out;
  }

  S kinetic_energy_now() const noexcept {
    S k2 = 0;
    for (const auto& q : m_p_) for (int k = 0; k < Dim; ++k) k2 += q.v[k] * q.v[k];
    return k2 / 2;
  }
  S growth_factor(S t) const noexcept { return S(1) + m_scale_rate * t; }

  void advance_clock(S t) noexcept {
    const S dt = t - m_now;
    m_stats.time += double(dt);
    m_stats.kinetic_integral += double(m_K * dt);
    m_now = t;
  }
  void move_to_now(particle& q) const noexcept {
    const S dt = m_now - q.t;
    for (int k = 0; k < Dim; ++k) q.r[k] += q.v[k] * dt;
    q.t = m_now;
  }

  /// All particles to now, diameters grown to now, clock origin moved to now.
  void rebase() {
    const S f = growth_factor(m_now);
    for (auto& q : m_p_) {
      move_to_now(q);
      q.t = 0;
      q.d0 *= f;
    }
    // keep dD/dt constant: D = d0' (1 + g' t') with g' = g / (1 + g t_now)
    m_scale_rate = m_scale_rate / f;
    m_dmax0 *= f;
    m_now = 0;
  }

  // ---- cells -------------------------------------------------------------------------------
  bool build_cells() {
    const auto& l = m_sys.box().lengths();
    int total = 1;
    // cells at least D_max (1 + 1e-6) wide; the rebuild fires when D_max (1 + 1e-9) reaches the
    // width, so a rebuild always drops a cell (no rebuild loop) and no pair ever outgrows a cell
    const S width_needed = m_dmax0 * growth_factor(m_now) * S(1 + 1e-6);
    for (int k = 0; k < Dim; ++k) {
      m_nc[k] = static_cast<int>(std::floor(l[k] / width_needed));
      if (m_nc[k] < edmd_min_cells) return m_cells_ok = false;
      m_w[k] = l[k] / S(m_nc[k]);
      m_l[k] = l[k];
      total *= m_nc[k];
    }
    m_cell_images = std::any_of(m_nc.begin(), m_nc.end(), [](int c) { return c < 4; });
    const auto n = m_p_.size();
    m_n_cells = static_cast<std::size_t>(total);
    m_cap = 8;  // a count and 7 ids; grows (doubles) the first time a cell overflows
    m_cells.assign(m_n_cells * m_cap, -1);
    for (std::size_t c = 0; c < m_n_cells; ++c) m_cells[c * m_cap] = 0;
    m_b.assign(n, book{});
    for (auto& q : m_p_) {
      move_to_now(q);
      for (int k = 0; k < Dim; ++k) {
        q.r[k] -= m_l[k] * std::floor(q.r[k] / m_l[k]);
        if (q.r[k] >= m_l[k]) q.r[k] -= m_l[k];
      }
    }
    sort_by_cell();
    for (std::size_t i = 0; i < n; ++i) {
      for (int k = 0; k < Dim; ++k) m_b[i].cc[k] = cell_coordinate(m_p_[i], k);
      insert(static_cast<index_type>(i), flat(m_b[i].cc));
    }
    size_candidates();
    m_cal.reset(static_cast<index_type>(n));
    for (std::size_t i = 0; i < n; ++i) predict_all(static_cast<index_type>(i));
    return m_cells_ok = true;
  }
  int cell_coordinate(const particle& q, int k) const noexcept {
    return std::min(m_nc[k] - 1, std::max(0, static_cast<int>(q.r[k] / m_w[k])));
  }
  /// Renumber the particles in the order of their cells (x fastest), so that the candidates
  /// of a scan, three cells along x at a time, lie next to each other in memory; the system's
  /// own numbering is kept in m_order (internal -> system index). Only at a cell build (each
  /// load(), each growth rebuild): a rebuild re-predicts every event anyway.
  void sort_by_cell() {
    const std::size_t n = m_p_.size();
    std::vector<int> cell(n);
    for (std::size_t i = 0; i < n; ++i) {
      std::array<int, Dim> c;
      for (int k = 0; k < Dim; ++k) c[k] = cell_coordinate(m_p_[i], k);
      cell[i] = flat(c);
    }
    std::vector<std::size_t> start(m_n_cells + 1, 0);
    for (int c : cell) ++start[static_cast<std::size_t>(c) + 1];
    for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    std::vector<particle> p(n);
    std::vector<index_type> order(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t to = start[static_cast<std::size_t>(cell[i])]++;
      p[to] = m_p_[i];
      order[to] = m_order[i];
    }
    m_p_.swap(p);
    m_order.swap(order);
  }
  int flat(const std::array<int, Dim>& c) const noexcept {
    int f = c[Dim - 1];
    for (int k = Dim - 2; k >= 0; --k) f = f * m_nc[k] + c[k];
    return f;
  }
  /// Cell c is the block m_cells[c m_cap, (c + 1) m_cap): its count, then that many particle
  /// ids. A scan reads a cell in one cache line (count and ids together) and issues its
  /// particle loads independently (no pointer chase, as a linked list would).
  index_type* cell_block(int c) noexcept { return m_cells.data() + static_cast<std::size_t>(c) * m_cap; }
  const index_type* cell_block(int c) const noexcept { return m_cells.data() + static_cast<std::size_t>(c) * m_cap; }
  void insert(index_type i, int c) {
    if (static_cast<std::size_t>(cell_block(c)[0]) + 1 == m_cap) grow_cells();
    index_type* block = cell_block(c);
    const auto si = static_cast<std::size_t>(i);
    m_b[si].cell = c;
    m_b[si].slot = block[0];
    block[1 + block[0]++] = i;
  }
  void remove(index_type i) noexcept {
    const auto si = static_cast<std::size_t>(i);
    index_type* block = cell_block(m_b[si].cell);
    const index_type last = block[block[0]--];
    block[1 + m_b[si].slot] = last;
    m_b[static_cast<std::size_t>(last)].slot = m_b[si].slot;
  }
  /// A cell is full: every cell gets twice the room (rare: at most log2 of the densest cell).
  void grow_cells() {
    const std::size_t cap = 2 * m_cap;
    std::vector<index_type> cells(m_n_cells * cap, -1);
    for (std::size_t c = 0; c < m_n_cells; ++c)
      std::copy_n(m_cells.begin() + static_cast<std::ptrdiff_t>(c * m_cap), m_cells[c * m_cap] + 1, cells.begin() + static_cast<std::ptrdiff_t>(c * cap));
    m_cells.swap(cells);
    m_cap = cap;
  }
  /// The candidate buffers, allocated once (no allocation per event).
  void size_candidates() {
    if (!m_candidates.empty()) return;
    m_candidates.assign(static_cast<std::size_t>(candidate_fields) * candidate_room, S(0));
    m_candidate_id.assign(candidate_room, -1);
    m_quadratics.assign(4 * candidate_room, S(0));
  }

  // Candidates: the particles of the scanned cells, copied field by field into contiguous
  // columns (positions, velocities, local times, diameters), so that the collision times of all
  // of them are computed in one branch-free loop the compiler vectorizes. The columns have a
  // fixed length, so that one base pointer addresses them all; a scan that finds more
  // candidates than that evaluates them in batches.
  static constexpr int candidate_fields = 2 * Dim + 2;
  static constexpr std::size_t candidate_room = 256;
  const S* column(int f) const noexcept { return m_candidates.data() + static_cast<std::size_t>(f) * candidate_room; }

  /// Ask the memory for the particles of cell c before gathering them: issued for a whole
  /// neighbourhood first, the cache misses overlap instead of queueing behind the gather loop
  /// (at N = 32000 the particle loads were half of the run time).
  void prefetch(int c) const noexcept {
#if defined(__GNUC__)
    const index_type* block = cell_block(c);
    for (index_type s = 1; s <= block[0]; ++s) __builtin_prefetch(m_p_.data() + block[s]);
#else
    (void)c;
#endif
  }
  /// Append the particles of cell c other than i to the candidates (evaluating a full batch
  /// into best/partner first).
  void gather(index_type i, int c, S& best, index_type& partner) noexcept {
    if (m_cell_images) gather_from<true>(i, c, best, partner);
    else gather_from<false>(i, c, best, partner);  // the hot path: no shift at all
  }
  template <bool Shifted>
  void gather_from(index_type i, int c, S& best, index_type& partner) noexcept {
    const index_type* block = cell_block(c);
    const index_type* ids = block + 1;
    const index_type count = block[0];
    std::array<S, Dim> shift{};
    if constexpr (Shifted) shift = image_shift(i, c);
    S* const base = m_candidates.data();
    std::size_t m = m_n_candidates;
    for (int s = 0; s < count; ++s) {
      const index_type j = ids[s];
      if (j == i) continue;
      if (m == candidate_room) {
        m_n_candidates = m;
        earliest(i, best, partner);
        m = 0;
      }
      const particle& q = m_p_[static_cast<std::size_t>(j)];
      S* const out = base + m;
      for (int k = 0; k < Dim; ++k) {
        if constexpr (Shifted) out[static_cast<std::size_t>(k) * candidate_room] = q.r[k] + shift[k];
        else out[static_cast<std::size_t>(k) * candidate_room] = q.r[k];
        out[static_cast<std::size_t>(Dim + k) * candidate_room] = q.v[k];
      }
      out[2 * Dim * candidate_room] = q.t;
      out[(2 * Dim + 1) * candidate_room] = q.d0;
      m_candidate_id[m++] = j;
    }
    m_n_candidates = m;
  }
  /// The image of cell c's particles seen from i's cell, as a shift of their coordinates: along
  /// an axis of 3 cells both other cells neighbour i's, a pair in neighbouring cells can be up
  /// to 2 widths apart (more than L / 2) and the image that can collide before either leaves
  /// its cell is the one at cell offset -1, 0 or +1. Zero along axes of 4 cells or more, where
  /// that image is the minimum image (pair_quadratics takes it there).
  std::array<S, Dim> image_shift(index_type i, int c) const noexcept {
    std::array<S, Dim> shift{};
    const auto& ci = m_b[static_cast<std::size_t>(i)].cc;
    for (int k = 0; k < Dim; ++k) {
      const int ck = c % m_nc[k];
      c /= m_nc[k];
      if (m_nc[k] >= 4) continue;
      const int offset = ck - ci[k];
      shift[k] = offset > 1 ? -m_l[k] : (offset < -1 ? m_l[k] : S(0));
    }
    return shift;
  }
  /// Earliest collision of i (at now) with the candidates; updates best/partner (absolute time),
  /// and the smallest r_ij / D_ij of any overlapping candidate. First pass, vectorized: the
  /// quadratic of every pair and a lower bound on its time; second pass: the exact time
  /// (collision_time) only where the bound beats the best so far.
  void earliest(index_type i, S& best, index_type& partner) noexcept {
    const particle& pi = m_p_[static_cast<std::size_t>(i)];
    detail::pair_frame<Dim, S> fr;
    for (int k = 0; k < Dim; ++k) {
      fr.r[k] = pi.r[k];
      fr.v[k] = pi.v[k];
      fr.l[k] = m_l[k];
      // an axis of 3 cells has its images from image_shift: no minimum image on top
      fr.half[k] = m_nc[k] < 4 ? std::numeric_limits<S>::infinity() : S(0.5) * m_l[k];
    }
    fr.d = pi.d0;
    fr.f = growth_factor(m_now);
    fr.g = m_scale_rate;
    fr.now = m_now;
    const std::size_t m = m_n_candidates, room = candidate_room;
    detail::pair_quadratics<Dim, S>(m, room, m_candidates.data(), m_quadratics.data(), fr);
    const S* d = column(2 * Dim + 1);
    const S* bs = m_quadratics.data();
    const S* v2s = bs + room;
    const S* c2s = v2s + room;
    const S* bound = c2s + room;
    for (std::size_t c = 0; c < m; ++c) {
      if (fr.now + bound[c] < best) {
        const S sigma0 = S(0.5) * (fr.d + d[c]);
        const S tau = collision_time<S>(bs[c], v2s[c], c2s[c], sigma0 * fr.f, sigma0 * fr.g);
        if (fr.now + tau < best) { best = fr.now + tau; partner = m_candidate_id[c]; }
      }
      if (c2s[c] < S(0)) {
        using std::sqrt;
        const S sigma = S(0.5) * (fr.d + d[c]) * fr.f;
        m_min_ratio = std::min(m_min_ratio, sqrt(c2s[c] + sigma * sigma) / sigma);
      }
    }
    m_n_candidates = 0;
  }
  S crossing_time(index_type i, int& which) const noexcept {
    const particle& q = m_p_[static_cast<std::size_t>(i)];
    const auto& c = m_b[static_cast<std::size_t>(i)].cc;
    S best = std::numeric_limits<S>::infinity();
    which = 0;
    for (int k = 0; k < Dim; ++k) {
      S t;
      if (q.v[k] > 0) t = (S(c[k] + 1) * m_w[k] - q.r[k]) / q.v[k];
      else if (q.v[k] < 0) t = (S(c[k]) * m_w[k] - q.r[k]) / q.v[k];
      else continue;
      if (t < 0) t = 0;
      if (t < best) { best = t; which = 2 * k + (q.v[k] > 0 ? 1 : 0); }
    }
    return q.t + best;
  }
  /// Visits the 3^Dim cells around i's cell (with `layer` >= 0: only the slab of them on side
  /// `layer` = 2 axis + up, the cells just entered by a crossing).
  template <class Visit>
  void for_each_neighbor_cell(index_type i, int layer, Visit&& visit) const noexcept {
    const auto& c = m_b[static_cast<std::size_t>(i)].cc;
    std::array<std::array<int, 3>, Dim> opts;
    std::array<int, Dim> count;
    for (int k = 0; k < Dim; ++k) {
      if (layer >= 0 && layer / 2 == k) {
        const int ck = c[k] + ((layer & 1) ? 1 : -1);
        opts[k][0] = (ck + m_nc[k]) % m_nc[k];
        count[k] = 1;
      } else {
        opts[k][0] = (c[k] - 1 + m_nc[k]) % m_nc[k];
        opts[k][1] = c[k];
        opts[k][2] = (c[k] + 1) % m_nc[k];
        count[k] = 3;
      }
    }
    if constexpr (Dim == 3) {
      for (int a = 0; a < count[2]; ++a)
        for (int b = 0; b < count[1]; ++b)
          for (int e = 0; e < count[0]; ++e) visit((opts[2][a] * m_nc[1] + opts[1][b]) * m_nc[0] + opts[0][e]);
    } else {
      for (int b = 0; b < count[1]; ++b)
        for (int e = 0; e < count[0]; ++e) visit(opts[1][b] * m_nc[0] + opts[0][e]);
    }
  }
  void predict_all(index_type i) noexcept {
    auto& ev = m_b[static_cast<std::size_t>(i)];
    S best = std::numeric_limits<S>::infinity();
    index_type partner = -1;
    for_each_neighbor_cell(i, -1, [&](int c) { prefetch(c); });
    for_each_neighbor_cell(i, -1, [&](int c) { gather(i, c, best, partner); });
    earliest(i, best, partner);
    set_event(i, best, partner);
    ev.t_cross = crossing_time(i, ev.cross);
    m_cal.update(i, std::min(ev.t_coll, ev.t_cross));
  }
  void set_event(index_type i, S t, index_type partner) noexcept {
    auto& ev = m_b[static_cast<std::size_t>(i)];
    ev.t_coll = t;
    ev.partner = partner;
    ev.predicted = m_epoch;
  }

  // ---- events ------------------------------------------------------------------------------
  void collide_pair(index_type i, index_type j) noexcept {
    auto& pi = m_p_[static_cast<std::size_t>(i)];
    auto& pj = m_p_[static_cast<std::size_t>(j)];
    move_to_now(pi);
    move_to_now(pj);
    const S sigma0 = S(0.5) * (pi.d0 + pj.d0);
    const S sigma = sigma0 * growth_factor(m_now), a = sigma0 * m_scale_rate;
    S dr[Dim], vn = 0, r2 = 0;
    for (int k = 0; k < Dim; ++k) {
      S d = pi.r[k] - pj.r[k];
      if (d > S(0.5) * m_l[k]) d -= m_l[k];
      else if (d < S(-0.5) * m_l[k]) d += m_l[k];
      dr[k] = d;
      r2 += d * d;
    }
    using std::sqrt;
    const S r = sqrt(r2);  // = sigma up to round-off; the true normal uses r
    m_min_ratio = std::min(m_min_ratio, r / sigma);
    for (int k = 0; k < Dim; ++k) vn += (pi.v[k] - pj.v[k]) * dr[k] / r;
    const S q = a - vn;  // impulse on i along n = r_ij / r (>= 0 for an approaching pair)
    for (int k = 0; k < Dim; ++k) {
      pi.v[k] += q * dr[k] / r;
      pj.v[k] -= q * dr[k] / r;
    }
    m_K += q * a;  // exact: 0.5 (|v_i'|^2 + |v_j'|^2 - |v_i|^2 - |v_j|^2) = q (vn + q) = q a
    m_stats.virial += double(sigma * q);
    ++m_stats.collisions;
    m_b[static_cast<std::size_t>(i)].epoch = m_b[static_cast<std::size_t>(j)].epoch = ++m_epoch;
    predict_all(i);
    predict_all(j);
  }
  void cross(index_type i) {
    ++m_stats.cell_crossings;
    auto& q = m_p_[static_cast<std::size_t>(i)];
    auto& ev = m_b[static_cast<std::size_t>(i)];
    move_to_now(q);
    const int k = ev.cross / 2;
    const bool up = (ev.cross & 1) != 0;
    auto& c = m_b[static_cast<std::size_t>(i)].cc;
    remove(i);
    if (up) {
      if (++c[k] == m_nc[k]) { c[k] = 0; q.r[k] -= m_l[k]; }
    } else {
      if (--c[k] < 0) { c[k] = m_nc[k] - 1; q.r[k] += m_l[k]; }
    }
    insert(i, flat(c));
    // The stored collision stays exact if its partner has not collided since (its trajectory is
    // unchanged); then only the slab of newly adjacent cells can hold an earlier one.
    const bool keep = ev.partner < 0 || m_b[static_cast<std::size_t>(ev.partner)].epoch <= ev.predicted;
    if (keep) {
      S best = ev.t_coll;
      index_type partner = ev.partner;
      for_each_neighbor_cell(i, ev.cross, [&](int cell) { prefetch(cell); });
      for_each_neighbor_cell(i, ev.cross, [&](int cell) { gather(i, cell, best, partner); });
      earliest(i, best, partner);
      set_event(i, best, partner);
      ev.t_cross = crossing_time(i, ev.cross);
      m_cal.update(i, std::min(ev.t_coll, ev.t_cross));
    } else {
      predict_all(i);
    }
  }
  void kick(index_type i) noexcept {
    ++m_stats.thermostat_kicks;
    auto& q = m_p_[static_cast<std::size_t>(i)];
    move_to_now(q);
    const S sd = S(std::sqrt(m_p.temperature));
    for (int k = 0; k < Dim; ++k) {
      m_K -= q.v[k] * q.v[k] / 2;
      q.v[k] = sd * S(m_rng.normal());
      m_K += q.v[k] * q.v[k] / 2;
    }
    m_b[static_cast<std::size_t>(i)].epoch = ++m_epoch;
    predict_all(i);
  }
  void rescale_velocities() {
    const S target = S(0.5 * Dim * double(m_p_.size()) * m_p.temperature);
    const S f = std::sqrt(target / m_K);
    for (auto& q : m_p_) {
      move_to_now(q);
      for (int k = 0; k < Dim; ++k) q.v[k] *= f;
    }
    m_K = kinetic_energy_now();
    ++m_epoch;
    for (auto& b : m_b) b.epoch = m_epoch;
    for (std::size_t i = 0; i < m_p_.size(); ++i) predict_all(static_cast<index_type>(i));
  }
  void schedule_thermostat() noexcept {
    const double rate = m_p.andersen_rate * double(m_p_.size());
    m_t_thermo = rate > 0 ? m_now + S(-std::log(1 - m_rng.uniform()) / rate) : std::numeric_limits<S>::infinity();
  }
  void schedule_rebuild() noexcept {
    // growing spheres outgrow the cells when D_max (1 + g t) exceeds the narrowest cell
    if (!(m_scale_rate > 0)) { m_t_rebuild = std::numeric_limits<S>::infinity(); return; }
    const S w = *std::min_element(m_w.begin(), m_w.end());
    m_t_rebuild = (w / (m_dmax0 * S(1 + 1e-9)) - 1) / m_scale_rate;
  }

  system_type& m_sys;
  edmd_parameters m_p;
  rng m_rng;
  std::vector<particle> m_p_;         ///< in cell order (sort_by_cell)
  std::vector<index_type> m_order;     ///< system index of each internal particle
  std::vector<book> m_b;               ///< per internal particle: events, counts, cell place
  std::array<int, Dim> m_nc{};
  std::array<S, Dim> m_w{}, m_l{};
  std::vector<index_type> m_cells;     ///< cell blocks of m_cap: count, then ids (cell_block)
  std::size_t m_n_cells = 0;
  std::size_t m_cap = 8;
  std::vector<S> m_candidates;         ///< candidate_fields columns of candidate_room
  std::vector<index_type> m_candidate_id;
  std::vector<S> m_quadratics;         ///< b, v2, c2 and the time bound of each candidate (4 columns)
  std::size_t m_n_candidates = 0;
  Calendar m_cal;
  S m_now = 0;
  S m_scale_rate = 0;
  S m_dmax0 = 1;
  S m_K = 0;
  S m_t_thermo = std::numeric_limits<S>::infinity();
  S m_t_rebuild = std::numeric_limits<S>::infinity();
  S m_min_ratio = std::numeric_limits<S>::infinity();
  bool m_cells_ok = false;
  bool m_cell_images = false;  ///< some axis has fewer than 4 cells: images by cell offset (image_shift)
  /// Counts the changes of velocity (collisions, kicks, rescales): a prediction is stale when
  /// its partner's last change is later than the prediction, which is read from the predicting
  /// particle's own record and the partner's (no load of the partner at prediction time).
  std::uint64_t m_epoch = 0;
  edmd_statistics m_stats;
};

}  // namespace jampack
