#pragma once
// jampack-shear's options and their checks, apart from its work, so that every check runs
// before any work and the option fuzzer (fuzz/fuzz_options.cpp) reaches them alone.

#include "checkpointing.hpp"

#include <cmath>
#include <string>

namespace tools {

inline constexpr const char* shear_usage = "jampack-shear: athermal quasistatic shear";

inline po::options_description shear_options() {
  po::options_description desc("Options");
  desc.add_options()("help,h", "show this help");
  add_start_options(desc);
  add_minimizer_options(desc);
  desc.add_options()
      ("rescale-phi", po::value<double>(),
       "with --input/--inputs: rescale box and positions (diameters kept) to this packing fraction before the first "
       "relaxation: a jammed packing decompressed below its phi_j (shear jamming) or compressed above it")
      ("dgamma", po::value<double>()->default_value(1e-4), "strain step")
      ("gamma-max", po::value<double>()->default_value(0.3), "uniform shear: total strain")
      ("cyclic-amplitude", po::value<double>(), "cyclic shear 0 -> A -> 0 -> -A -> 0 with this A")
      ("cycles", po::value<long>()->default_value(10), "cyclic shear: number of cycles")
      ("return-tolerance", po::value<double>()->default_value(1e-8), "cyclic: absorbing when every particle returns within this")
      ("stop-when-absorbed", po::value<bool>()->default_value(true), "cyclic: stop at the absorbing cycle")
      ("stress-threshold", po::value<double>()->default_value(1e-11), "gamma_j: first strain with sigma_xz above this (paper: BD 1e-11, PD 1e-8)")
      ("ensemble", po::value<std::string>()->default_value("volume"), "volume (minimize U) | pressure (minimize H = U + P V)")
      ("pressure", po::value<double>(), "--ensemble pressure: the imposed pressure P > 0")
      ("ptol", po::value<double>()->default_value(1e-4), "--ensemble pressure: converged when also |P - P*| / P* < ptol")
      ("steady-from", po::value<double>(), "steady-state window starts at this strain (default: the last third)")
      ("csv", po::value<std::string>(), "time series, one row a step (_k inserted per sample with several samples)")
      ("output", po::value<std::string>(), "final configuration (.data or .xyz; _k inserted per sample)")
      ("samples", po::value<int>()->default_value(1), "without --input: independent random starts (seeds seed, seed+1, ...)")
      ("inputs", po::value<std::string>(), "one sample per file matching this pattern ('dir/*.data', sorted)")
      ("threads", po::value<int>()->default_value(0), "several samples: worker threads (0: all cores)")
      ("average-csv", po::value<std::string>(), "several samples: the sample-averaged curve (mean and sem at each strain)")
      ("steady-window", po::value<double>()->default_value(0.2), "several samples: the averaged steady state over the last this much strain")
      ("steady-tolerance", po::value<double>()->default_value(2e-4), "several samples, constant P: steady when |drift of <phi>| across the window is below this");
  add_trajectory_options(desc, "--trajectory: a frame every this many strain steps (and the relaxed start)");
  add_checkpoint_options(desc);
  return desc;
}

/// Throws invalid_input naming the first bad option (a --inputs pattern that matches no file
/// included: it is globbed here).
inline void check_shear_options(const po::variables_map& vm) {
  require<double>(vm, "dgamma", [](double d) { return d > 0; }, "it must be > 0");
  require<double>(vm, "gamma-max", [](double g) { return g >= 0; }, "it must be >= 0");
  require<double>(vm, "cyclic-amplitude", [](double a) { return a > 0; }, "it must be > 0");
  require<long>(vm, "cycles", [](long c) { return c >= 0; }, "it must be >= 0");
  check_step_count(vm);
  require<long>(vm, "every", [](long e) { return e >= 1; }, "it must be >= 1");
  require<int>(vm, "samples", [](int n) { return n >= 1; }, "it must be >= 1");
  require<int>(vm, "threads", [](int t) { return t >= 0; }, "it must be >= 0 (0: all cores)");
  require<double>(vm, "steady-window", [](double w) { return w > 0; }, "it must be > 0");
  require<double>(vm, "steady-tolerance", [](double t) { return t > 0; }, "it must be > 0");
  if (vm.count("inputs") && (vm.count("input") || vm["samples"].as<int>() > 1))
    jampack::detail::throw_invalid("--inputs gives the samples itself: drop --input and --samples");
  if (vm.count("input") && vm["samples"].as<int>() > 1)
    jampack::detail::throw_invalid("--samples ", vm["samples"].as<int>(), " needs random starts; for files use --inputs 'pattern'");
  if (vm.count("rescale-phi") && !vm.count("input") && !vm.count("inputs"))
    jampack::detail::throw_invalid("--rescale-phi ", shortest(vm["rescale-phi"].as<double>()), " rescales a file's packing: give --input or --inputs");
  require<double>(vm, "rescale-phi", in_unit_interval, "it must lie in (0, 1)");
  if (vm.count("inputs")) (void)input_files(vm);  // refuses a pattern that matches nothing, before any work
  check_start_and_minimizer(vm);
  require_name(vm, "ensemble", [](const std::string& e) { return e == "volume" || e == "pressure"; }, "volume or pressure");
  if (vm["ensemble"].as<std::string>() == "pressure" && !vm.count("pressure")) jampack::detail::throw_invalid("--ensemble pressure needs --pressure P");
  require<double>(vm, "pressure", [](double p) { return p > 0 && std::isfinite(p); }, "it must be finite and > 0");
  require<double>(vm, "ptol", [](double t) { return t > 0; }, "it must be > 0");
  check_checkpoint_options(vm);
}

}  // namespace tools
