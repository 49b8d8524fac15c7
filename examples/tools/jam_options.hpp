#pragma once
// jampack-jam's options and their checks, apart from its work, so that every check runs
// before any work and the option fuzzer (fuzz/fuzz_options.cpp) reaches them alone.

#include "checkpointing.hpp"
#include "thermal_start.hpp"

namespace tools {

inline constexpr const char* jam_usage = "jampack-jam: jamming densities";

inline po::options_description jam_options() {
  po::options_description desc("Options");
  desc.add_options()("help,h", "show this help");
  add_start_options(desc, 0.60);
  add_minimizer_options(desc);
  add_jamming_options(desc);
  desc.add_options()
      ("samples", po::value<int>()->default_value(1), "independent samples (seeds seed, seed+1, ...)")
      ("threads", po::value<int>()->default_value(0), "worker threads (0: all cores), per rank under mpirun")
      ("from-phi-j", po::bool_switch(), "with --input: the file is at its phi_J (a jampack-jam --output), no search; it must "
                                        "relax unjammed (E/N <= 1e-16) at its own phi, which is then phi_J")
      ("eos-to", po::value<double>(), "after the search: isotropic compression to this phi")
      ("eos-step", po::value<double>()->default_value(1e-4), "isotropic compression step")
      ("csv", po::value<std::string>(), "equation of state, one row a compression step")
      ("output", po::value<std::string>(), "final configuration(s); _k inserted per sample when --samples > 1");
  add_preparation_options(desc);
  add_thermal_start_options(desc);
  add_trajectory_options(desc, "--trajectory: a frame every this many minimizations of the search and the annealing (and the end)");
  add_checkpoint_options(desc);
  return desc;
}

/// Throws invalid_input naming the first bad option.
inline void check_jam_options(const po::variables_map& vm) {
  require<int>(vm, "samples", [](int s) { return s >= 1; }, "it must be >= 1");
  require<long>(vm, "every", [](long e) { return e >= 1; }, "it must be >= 1");
  require<double>(vm, "dphi-min", [](double d) { return d > 0; }, "it must be > 0");
  require<double>(vm, "final-compress-step", [](double d) { return d > 0 && d < 1; }, "it must lie in (0, 1)");
  require<double>(vm, "final-decompress-fraction", [](double f) { return f >= 0 && f < 1; }, "it must lie in [0, 1)");
  check_start_and_minimizer(vm);
  check_checkpoint_options(vm);
  require<double>(vm, "eos-to", in_unit_interval, "it must lie in (0, 1)");
  if (vm["from-phi-j"].as<bool>() && !vm.count("input"))
    jampack::detail::throw_invalid("--from-phi-j is set without --input: it takes a packing file as already at its phi_J");
  require_name(vm, "prepare", [](const std::string& p) { return p == "random" || p == "hard-spheres" || p == "thermal" || p == "swap"; },
               "random, hard-spheres, thermal or swap");
  check_thermal_start(vm);
}

}  // namespace tools
