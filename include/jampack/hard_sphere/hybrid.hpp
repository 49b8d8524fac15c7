#pragma once
/// \file
/// The hybrid of the paper's PD preparation (Methods (ii)): EDMD segments alternating with swap
/// MC sweeps. Both leave the uniform distribution over allowed configurations (and EDMD with an
/// Andersen thermostat the Maxwell-Boltzmann velocities) invariant, so their alternation does
/// too; the swaps relax the diameter assignment, which EDMD alone never changes, and EDMD moves
/// particles collectively at the cost of one collision instead of many rejected trials.

#include <functional>

#include "edmd.hpp"
#include "swap_mc.hpp"

namespace jampack {

struct hybrid_parameters {
  double md_time = 1.0;    ///< EDMD time per cycle (at T = 1)
  long mc_sweeps = 1;      ///< swap-MC sweeps per cycle
  edmd_parameters md;      ///< default: Andersen rate 0.1, so the whole is canonical
  swap_mc_parameters mc;
  std::function<void()> poll;  ///< when set: in every EDMD segment (edmd_stop::poll) and after every cycle
  hybrid_parameters() { md.andersen_rate = 0.1; }
};

struct hybrid_result {
  edmd_statistics md;
  swap_mc_statistics mc;
  edmd_status md_status = edmd_status::time_reached;  ///< the last segment's (overlap stops)
  long cycles = 0;
  /// Sums a later run's counts into this one (md_status becomes the later one's).
  void add(const hybrid_result& r) noexcept {
    cycles += r.cycles;
    md.collisions += r.md.collisions;
    md.cell_crossings += r.md.cell_crossings;
    md.stale_events += r.md.stale_events;
    md.thermostat_kicks += r.md.thermostat_kicks;
    md.time += r.md.time;
    md.virial += r.md.virial;
    md.kinetic_integral += r.md.kinetic_integral;
    md.wall_seconds += r.md.wall_seconds;
    md.n = r.md.n;
    mc.add(r.mc);
    md_status = r.md_status;
  }
};

/// Owns one EDMD and one swap-MC driver over the same system and alternates them.
template <int Dim, class S = double>
class hybrid {
 public:
  using system_type = hard_sphere_system<Dim, S>;
  hybrid(system_type& sys, const hybrid_parameters& p = {}) : m_p(p), m_md(sys, p.md), m_mc(sys, p.mc) {
    if (!(p.md_time >= 0)) detail::throw_invalid("hybrid md_time is ", p.md_time, "; it must be >= 0");
    if (p.mc_sweeps < 0) detail::throw_invalid("hybrid mc_sweeps is ", p.mc_sweeps, "; it must be >= 0");
  }
  edmd<Dim, S>& md() noexcept { return m_md; }
  swap_mc<Dim, S>& mc() noexcept { return m_mc; }

  /// `cycles` times: EDMD for md_time, then mc_sweeps sweeps. `observe(cycle)` after each.
  template <class Observe>
  hybrid_result run(long cycles, Observe&& observe) {
    hybrid_result out;
    for (long c = 0; c < cycles; ++c) {
      if (m_p.md_time > 0) {
        m_md.load();
        edmd_stop stop;
        stop.time = m_p.md_time;
        stop.poll = m_p.poll;
        const auto r = m_md.run(stop);
        out.md_status = r.status;
        const auto& s = r.run;
        out.md.collisions += s.collisions;
        out.md.cell_crossings += s.cell_crossings;
        out.md.stale_events += s.stale_events;
        out.md.thermostat_kicks += s.thermostat_kicks;
        out.md.time += s.time;
        out.md.virial += s.virial;
        out.md.kinetic_integral += s.kinetic_integral;
        out.md.wall_seconds += s.wall_seconds;
        out.md.n = s.n;
        if (!r.ok()) break;
      }
      if (m_p.mc_sweeps > 0) {
        m_mc.load();
        out.mc.add(m_mc.run(m_p.mc_sweeps));
      }
      ++out.cycles;
      if (m_p.poll) m_p.poll();
      observe(c);
    }
    return out;
  }
  hybrid_result run(long cycles) {
    return run(cycles, [](long) {});
  }

 private:
  hybrid_parameters m_p;
  edmd<Dim, S> m_md;
  swap_mc<Dim, S> m_mc;
};

}  // namespace jampack
