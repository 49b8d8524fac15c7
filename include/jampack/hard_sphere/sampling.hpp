#pragma once
/// \file
/// Production runs at fixed density with error bars: one call runs local MC, swap MC, EDMD or
/// the hybrid on a hard_sphere_system and measures beta P / rho in blocks (EDMD and hybrid: the
/// collision virial; MC: the contact value, one sample per sweep), with the rates the programs
/// report. The step of MC is adapted first, during `adapt_sweeps`, and then held fixed.

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "../core/error.hpp"
#include "edmd.hpp"
#include "hybrid.hpp"
#include "pressure.hpp"
#include "swap_mc.hpp"

namespace jampack {

enum class hard_sphere_method { mc, swap, edmd, hybrid };

inline constexpr const char* hard_sphere_method_names = "mc, swap, edmd or hybrid";
inline bool is_hard_sphere_method_name(const std::string& s) { return s == "mc" || s == "swap" || s == "edmd" || s == "hybrid"; }

inline hard_sphere_method hard_sphere_method_from(const std::string& s) {
  if (s == "mc") return hard_sphere_method::mc;
  if (s == "swap") return hard_sphere_method::swap;
  if (s == "edmd") return hard_sphere_method::edmd;
  if (s == "hybrid") return hard_sphere_method::hybrid;
  detail::throw_invalid("method is '", s, "'; choose ", hard_sphere_method_names);
}

struct sampling_parameters {
  hard_sphere_method method = hard_sphere_method::edmd;
  long sweeps = 0;            ///< MC sweeps (mc, swap) or hybrid cycles
  double time = 0;            ///< EDMD time (edmd), or total EDMD time of the hybrid when sweeps = 0
  long adapt_sweeps = 100;    ///< MC step adaptation before production (mc, swap, hybrid)
  double p_swap = 0.2;
  double andersen_rate = 0.1; ///< EDMD thermostat (edmd, hybrid)
  double md_time_per_cycle = 1.0;  ///< hybrid: EDMD time between sweeps
  int blocks = 20;
  double equilibration = 0.25;    ///< extra unmeasured run first, as a fraction of sweeps / time
  double contact_window = 0.08;   ///< MC pressure: reduced-gap window and bins of the fit
  int contact_bins = 16;
  std::uint64_t seed = 1;
};

struct sampling_result {
  block_estimate pressure;        ///< beta P / rho, mean and standard error over blocks
  double mean_free_time = std::numeric_limits<double>::quiet_NaN();
  double collisions_per_second = 0;
  double trials_per_second = 0;
  double swap_acceptance = std::numeric_limits<double>::quiet_NaN();
  double displacement_acceptance = std::numeric_limits<double>::quiet_NaN();
  long collisions = 0;
  long trials = 0;
  double min_gap_ratio = 0;
  bool ok = true;  ///< false: an EDMD segment reported an overlap
  std::string status = "done";
};

/// Runs and measures; the system ends in the last state. Throws invalid_input on bad parameters.
template <int Dim, class S>
sampling_result sample_hard_spheres(hard_sphere_system<Dim, S>& sys, const sampling_parameters& p) {
  if (p.blocks < 1) detail::throw_invalid("blocks is ", p.blocks, "; it must be >= 1");
  if (p.sweeps < 0 || !(p.time >= 0)) detail::throw_invalid("sweeps ", p.sweeps, " and time ", p.time, " must be >= 0");
  sampling_result out;
  std::vector<double> z;
  const bool is_mc = p.method == hard_sphere_method::mc || p.method == hard_sphere_method::swap;
  if (is_mc) {
    if (p.sweeps < p.blocks) detail::throw_invalid("--sweeps is ", p.sweeps, "; MC needs at least one sweep per block (", p.blocks, ")");
    swap_mc_parameters mp;
    mp.p_swap = p.method == hard_sphere_method::swap ? p.p_swap : 0.0;
    mp.seed = p.seed;
    swap_mc<Dim, S> mc(sys, mp);
    mc.adapt(p.adapt_sweeps);
    mc.run(static_cast<long>(p.equilibration * double(p.sweeps)));
    mc.reset_statistics();
    const contact_pressure contact(p.contact_window, p.contact_bins);
    const long per_block = p.sweeps / p.blocks;
    swap_mc_statistics total;
    for (int b = 0; b < p.blocks; ++b) {
      double acc = 0;
      for (long s = 0; s < per_block; ++s) {
        total.add(mc.run(1));
        acc += contact.sample(sys);
      }
      z.push_back(acc / double(per_block));
    }
    out.trials = total.trials;
    out.trials_per_second = total.trials_per_second();
    out.swap_acceptance = total.swap_trials ? total.swap_acceptance() : out.swap_acceptance;
    out.displacement_acceptance = total.displacement_acceptance();
  } else if (p.method == hard_sphere_method::edmd) {
    if (!(p.time > 0)) detail::throw_invalid("--time is ", p.time, "; EDMD needs a time > 0");
    edmd_parameters ep;
    ep.andersen_rate = p.andersen_rate;
    ep.seed = p.seed;
    edmd<Dim, S> md(sys, ep);
    if (p.equilibration > 0) {
      edmd_stop eq;
      eq.time = p.equilibration * p.time;
      md.run(eq);
      md.reset_statistics();
    }
    edmd_statistics total;
    for (int b = 0; b < p.blocks; ++b) {
      edmd_stop stop;
      stop.time = p.time / p.blocks;
      const auto r = md.run(stop);
      z.push_back(r.run.reduced_pressure());
      if (!r.ok()) { out.ok = false; out.status = to_string(r.status); break; }
    }
    total = md.statistics();
    out.collisions = total.collisions;
    out.collisions_per_second = total.collisions_per_second();
    out.mean_free_time = total.mean_free_time();
  } else {
    hybrid_parameters hp;
    hp.md.andersen_rate = p.andersen_rate;
    hp.md.seed = p.seed;
    hp.mc.p_swap = p.p_swap;
    hp.mc.seed = p.seed + 1;
    hp.md_time = p.md_time_per_cycle;
    hp.mc_sweeps = 1;
    const long cycles = p.sweeps > 0 ? p.sweeps : static_cast<long>(std::ceil(p.time / p.md_time_per_cycle));
    if (cycles < p.blocks) detail::throw_invalid("hybrid has ", cycles, " cycles; it needs at least one per block (", p.blocks, ")");
    hybrid<Dim, S> h(sys, hp);
    h.mc().adapt(p.adapt_sweeps);
    h.run(static_cast<long>(p.equilibration * double(cycles)));
    const long per_block = cycles / p.blocks;
    hybrid_result total;
    for (int b = 0; b < p.blocks; ++b) {
      const auto r = h.run(per_block);
      z.push_back(r.md.reduced_pressure());
      total.add(r);
      if (r.md_status == edmd_status::overlap) { out.ok = false; out.status = "overlap"; break; }
    }
    out.collisions = total.md.collisions;
    out.collisions_per_second = total.md.collisions_per_second();
    out.mean_free_time = total.md.mean_free_time();
    out.trials = total.mc.trials;
    out.trials_per_second = total.mc.trials_per_second();
    out.swap_acceptance = total.mc.swap_acceptance();
    out.displacement_acceptance = total.mc.displacement_acceptance();
  }
  out.pressure = block_average(z);
  out.min_gap_ratio = double(sys.min_gap_ratio());
  if (out.min_gap_ratio < 1 - hard_sphere_overlap_tolerance) { out.ok = false; out.status = "overlap"; }
  return out;
}

}  // namespace jampack
