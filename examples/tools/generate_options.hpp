#pragma once
// jampack-generate's options and their checks, apart from its work (fuzz/fuzz_options.cpp
// reaches them alone).

#include "cli.hpp"

#include <string>

namespace tools {

inline constexpr const char* generate_usage = "jampack-generate: random configuration of soft spheres";

inline po::options_description generate_options() {
  po::options_description desc("Options");
  desc.add_options()("help,h", "show this help")
      ("dim", po::value<int>()->default_value(3), "dimension, 2 or 3")
      ("sizes", po::value<std::string>()->default_value("bd"), "mono | bd (1.0/1.4, 50:50) | pd (P(D)~D^-3, mean 1)")
      ("N", po::value<int>()->default_value(2000), "number of particles (>= 2)")
      ("phi", po::value<double>()->default_value(0.66), "packing fraction, in (0, 1)")
      ("seed", po::value<std::uint64_t>()->default_value(1), "random seed")
      ("output", po::value<std::string>()->required(), "output file (.data LAMMPS, .xyz extended XYZ)");
  return desc;
}

/// Throws invalid_input naming the first bad option.
inline void check_generate_options(const po::variables_map& vm) {
  require_name(vm, "sizes", [](const std::string& s) { return s == "mono" || s == "bd" || s == "pd"; },
               jampack::size_distribution_names);
  require<int>(vm, "N", [](int n) { return n >= 2; }, "a packing needs N >= 2");
  check_memory_for(vm["N"].as<int>());
  require<double>(vm, "phi", in_unit_interval, "it must lie in (0, 1)");
  require<int>(vm, "dim", [](int d) { return d == 2 || d == 3; }, "choose 2 or 3");
}

}  // namespace tools
