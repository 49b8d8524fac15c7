#pragma once
// The thermal starts of jampack-jam (--prepare thermal | swap): hard-sphere states made by the
// paper's Methods (i) and (ii) (hard_sphere/preparation.hpp) and handed to the T = 0 jamming
// search as a configuration record, from which the search compresses (no rapid quench). Both
// are deterministic in the seed, so a resumed sample makes the same state again before it
// reads its checkpoint.

#include "checkpointing.hpp"
#include "run_options.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace tools {

inline bool thermal_start_asked(const po::variables_map& vm) {
  if (!vm.count("prepare")) return false;
  const auto& p = vm["prepare"].as<std::string>();
  return p == "thermal" || p == "swap";
}

/// What the thermal preparation of a sample reached (NaN where its method does not say).
struct thermal_report {
  double phi = NAN;                  ///< the hard-sphere state's packing fraction
  double beta_p_over_rho = NAN;      ///< thermal: where LS stopped; swap: mean of the hybrid's second half
  double beta_p_error = NAN;         ///< swap: its standard error
  double first_half = NAN;           ///< swap: the first half's mean (stationarity)
  double first_half_error = NAN;
  double swap_acceptance = NAN;      ///< swap: of the hybrid's swap trials at phi_g
  double swap_sweeps = 0;            ///< swap: MC sweeps of the whole preparation (rungs and phi_g)
  long rungs = 0;                    ///< swap: rungs of the compression ladder below phi_g
  long collisions = 0;               ///< EDMD collisions of the whole preparation
  std::string status = "reached";    ///< reached | compression_<EDMD status> (the search is skipped)
  bool reached() const { return status == "reached"; }
  /// The two halves agree within 3 combined standard errors.
  bool stationary() const { return !(std::abs(beta_p_over_rho - first_half) > 3 * std::hypot(beta_p_error, first_half_error)); }
};

inline void add_thermal_start_options(po::options_description& desc) {
  desc.add_options()
      ("phi-g", po::value<double>(), "swap: equilibrate PD hard spheres at this phi_g before the search")
      ("hybrid-cycles", po::value<long>()->default_value(400), "swap: EDMD/swap-MC cycles at phi_g, measured in two halves")
      ("md-time", po::value<double>()->default_value(0.1), "swap: EDMD time of a hybrid cycle")
      ("cycle-sweeps", po::value<long>()->default_value(50), "swap: swap-MC sweeps of a hybrid cycle")
      ("ladder-step", po::value<double>()->default_value(0.01), "swap: rungs this far apart in phi from 0.55 to phi_g (0: LS straight to phi_g)")
      ("rung-cycles", po::value<long>()->default_value(1000), "swap: hybrid cycles at each rung below phi_g")
      ("p-swap", po::value<double>()->default_value(0.2), "swap: probability that an MC trial is a diameter swap")
      ("hs-phi", po::value<double>()->default_value(0.363), "thermal: packing fraction of the MC equilibration")
      ("until-pressure", po::value<double>()->default_value(1000), "thermal: LS compression until beta P / rho reaches this")
      ("growth-rate", po::value<double>(), "thermal, swap: LS growth rate g (dD/dt = g D); default 3e-2 (thermal), 1e-3 (swap)");
}

/// The LS growth rates the programs default to. thermal: the paper's "rapid" compression; g sets
/// phi_J (BD N = 500: 0.643 at g = 1 and 0.1, 0.648 at 3e-2, 0.651 at 1e-2, 0.657 at 1e-3;
/// docs/hard_spheres.md), and 3e-2 is the rate whose phi_J sits at the paper's 0.648. swap: slow
/// enough that LS reaches phi_g <= 0.64 of PD without jamming on the way.
inline constexpr double thermal_growth_rate = 3e-2, swap_growth_rate = 1e-3;
inline double growth_rate_of(const po::variables_map& vm) {
  if (vm.count("growth-rate")) return vm["growth-rate"].as<double>();
  return vm["prepare"].as<std::string>() == "thermal" ? thermal_growth_rate : swap_growth_rate;
}

/// Refuses thermal-start options that cannot work, naming the value.
inline void check_thermal_start(const po::variables_map& vm) {
  if (!thermal_start_asked(vm)) {
    if (vm.count("phi-g")) jampack::detail::throw_invalid("--phi-g is for --prepare swap (here --prepare ", vm["prepare"].as<std::string>(), ")");
    return;
  }
  if (vm.count("input") || vm.count("inputs"))
    jampack::detail::throw_invalid("--prepare ", vm["prepare"].as<std::string>(), " makes its own start; drop --input");
  require<double>(vm, "growth-rate", [](double g) { return g > 0 && std::isfinite(g); }, "it must be finite and > 0");
  if (vm["prepare"].as<std::string>() == "thermal") {
    require<double>(vm, "hs-phi", [](double p) { return p > 0 && p < 0.55; }, "a fluid start must lie in (0, 0.55)");
    require<double>(vm, "until-pressure", [](double z) { return z > 1; }, "a reduced pressure beta P / rho must be > 1");
    require<long>(vm, "mc-sweeps", [](long s) { return s >= 0; }, "it must be >= 0");
    return;
  }
  if (!vm.count("phi-g")) jampack::detail::throw_invalid("--prepare swap needs --phi-g (phi_g = 0 is --prepare random)");
  require<double>(vm, "phi-g", [](double p) { return p > 0 && p < 0.7; }, "it must lie in (0, 0.7): above, hard spheres jam");
  require<long>(vm, "hybrid-cycles", [](long c) { return c >= 2; }, "the stationarity check needs >= 2");
  require<double>(vm, "md-time", [](double t) { return t >= 0 && std::isfinite(t); }, "it must be finite and >= 0");
  require<long>(vm, "cycle-sweeps", [](long s) { return s >= 0; }, "it must be >= 0");
  if (vm["md-time"].as<double>() == 0) jampack::detail::throw_invalid("--md-time is 0; the hybrid measures the pressure by EDMD and needs > 0");
  require<double>(vm, "ladder-step", [](double d) { return d >= 0 && d < 0.2; }, "it must lie in [0, 0.2)");
  require<long>(vm, "rung-cycles", [](long c) { return c >= 0; }, "it must be >= 0");
  require<double>(vm, "p-swap", [](double p) { return p >= 0 && p <= 1; }, "it must lie in [0, 1]");
}

/// The hard-sphere preparations run for minutes to an hour: a signal abandons them at once
/// (within 65536 events) instead of when they end; the sample is then reported interrupted.
inline void poll_interrupt() {
  if (interrupt_requested()) throw interrupted();
}
inline jampack::random_start_parameters polled_start() {
  jampack::random_start_parameters rp;
  rp.poll = poll_interrupt;
  return rp;
}

/// The record of sample k's thermal start: the diameters of the random start of that sample
/// (--sizes, --N, seed --seed + k), prepared as --prepare says. The report says what it reached.
template <int Dim>
jampack::configuration_record<double> thermal_start_record(const po::variables_map& vm, int k, thermal_report& rep) {
  using namespace jampack;
  const auto seed = vm["seed"].as<std::uint64_t>() + std::uint64_t(k);
  const auto d = random_record<double>(Dim, vm["sizes"].as<std::string>(), vm["N"].as<int>(), 0.3, seed).diameters;
  const double rate = growth_rate_of(vm);
  if (vm["prepare"].as<std::string>() == "thermal") {  // Methods (i)
    auto sys = random_hard_spheres<Dim>(d, vm["hs-phi"].as<double>(), seed, polled_start());
    bd_thermal_parameters p;
    p.poll = poll_interrupt;
    p.sweeps = vm["mc-sweeps"].as<long>();
    p.target_pressure = vm["until-pressure"].as<double>();
    p.growth_rate = rate;
    const auto r = prepare_bd_thermal(sys, p, seed);
    rep.phi = r.packing_fraction;
    rep.beta_p_over_rho = r.reduced_pressure;
    rep.collisions = r.collisions;
    if (!r.reached()) rep.status = std::string("compression_") + to_string(r.status);
    return to_record(sys);
  }
  const double phi_g = vm["phi-g"].as<double>();  // Methods (ii)
  auto sys = random_hard_spheres<Dim>(d, std::min(phi_g, 0.55), seed, polled_start());
  pd_swap_parameters p;
  p.poll = poll_interrupt;
  p.growth_rate = rate;
  p.cycles = vm["hybrid-cycles"].as<long>();
  p.ladder_step = vm["ladder-step"].as<double>();
  p.rung_cycles = vm["rung-cycles"].as<long>();
  p.hybrid.md_time = vm["md-time"].as<double>();
  p.hybrid.mc_sweeps = vm["cycle-sweeps"].as<long>();
  p.hybrid.mc.p_swap = vm["p-swap"].as<double>();
  const auto r = prepare_pd_swap(sys, phi_g, p, seed);
  rep.phi = double(sys.packing_fraction());
  rep.collisions = r.compression.collisions + r.ladder.md.collisions + r.equilibration.md.collisions;
  rep.rungs = r.rungs;
  rep.swap_sweeps = double(r.ladder.mc.trials + r.equilibration.mc.trials) / double(sys.size());
  if (r.compression.status != edmd_status::packing_fraction_reached) {
    rep.status = std::string("compression_") + to_string(r.compression.status);
    rep.beta_p_over_rho = r.compression.reduced_pressure;
    return to_record(sys);
  }
  rep.beta_p_over_rho = r.pressure_second_half.mean;
  rep.beta_p_error = r.pressure_second_half.error;
  rep.first_half = r.pressure_first_half.mean;
  rep.first_half_error = r.pressure_first_half.error;
  rep.swap_acceptance = r.equilibration.mc.swap_acceptance();
  return to_record(sys);
}

/// The record in scalar S (the hard-sphere protocols run in double; every value is exact in
/// a longer S).
template <class S>
jampack::configuration_record<S> record_in(const jampack::configuration_record<double>& r) {
  jampack::configuration_record<S> out;
  out.dim = r.dim;
  for (std::size_t a = 0; a < 3; ++a) out.lengths[a] = S(r.lengths[a]);
  out.tilt = S(r.tilt);
  out.strain = S(r.strain);
  out.coords.assign(r.coords.begin(), r.coords.end());
  out.diameters.assign(r.diameters.begin(), r.diameters.end());
  out.types = r.types;
  out.sizes_label = r.sizes_label;
  return out;
}

/// The summary lines of sample k's thermal start.
inline void thermal_summary(const thermal_report& r, const std::string& prefix) {
  summary(prefix + "hs_phi", r.phi);
  summary(prefix + "hs_beta_p_over_rho", r.beta_p_over_rho);
  if (!std::isnan(r.beta_p_error)) {
    summary(prefix + "hs_beta_p_over_rho_error", r.beta_p_error);
    summary(prefix + "hs_beta_p_over_rho_first_half", r.first_half);
    summary(prefix + "hs_stationary", r.stationary() ? "yes" : "no");
    summary(prefix + "hs_swap_acceptance", r.swap_acceptance);
    summary(prefix + "hs_swap_sweeps", r.swap_sweeps);
    summary(prefix + "hs_rungs", r.rungs);
  }
  summary(prefix + "hs_collisions", r.collisions);
  summary(prefix + "hs_status", r.status);
}

}  // namespace tools
