#pragma once
// jampack-measure's options and their checks, apart from its work (fuzz/fuzz_options.cpp
// reaches them alone).

#include "cli.hpp"

#include <string>

namespace tools {

inline constexpr const char* measure_usage = "jampack-measure: observables of a configuration";

inline po::options_description measure_options() {
  po::options_description desc("Options");
  desc.add_options()("help,h", "show this help")
      ("input", po::value<std::string>()->required(), "configuration (.data LAMMPS, .xyz extended XYZ)")
      ("potential", po::value<std::string>()->default_value("harmonic"), "harmonic | hertzian")
      ("precision", po::value<std::string>()->default_value("double"), precision_choices);
  return desc;
}

/// Throws invalid_input naming a bad precision or potential before the file is read.
inline void check_measure_options(const po::variables_map& vm) { check_precision_and_potential(vm); }

}  // namespace tools
