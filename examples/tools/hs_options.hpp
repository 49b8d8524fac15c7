#pragma once
// jampack-hs's options and their checks, apart from its work, so that every check runs before
// the start is made (a random insertion of 10^6 spheres takes minutes) and the option fuzzer
// (fuzz/fuzz_options.cpp) reaches them alone.

#include "cli.hpp"

#include <cmath>
#include <string>

#include <jampack/hard_sphere/sampling.hpp>

namespace tools {

inline constexpr const char* hs_usage = "jampack-hs: thermal hard spheres (MC, swap MC, EDMD, hybrid)";

inline po::options_description hs_options() {
  po::options_description desc("Options");
  desc.add_options()("help,h", "show this help")
      ("input", po::value<std::string>(), "start from this configuration (.data, .xyz); must have no overlap")
      ("dim", po::value<int>()->default_value(3), "without --input: 2 or 3")
      ("sizes", po::value<std::string>()->default_value("mono"), "without --input: mono | bd | pd")
      ("N", po::value<int>()->default_value(500), "without --input: number of spheres")
      ("phi", po::value<double>()->default_value(0.40), "without --input: packing fraction (random insertion + LS growth)")
      ("seed", po::value<std::uint64_t>()->default_value(1), "random seed")
      ("method", po::value<std::string>()->default_value("edmd"), "mc | swap | edmd | hybrid")
      ("sweeps", po::value<long>()->default_value(0), "MC sweeps (mc, swap) or hybrid cycles (1 sweep + --md-time of EDMD each)")
      ("time", po::value<double>()->default_value(0.0), "EDMD time (edmd; hybrid without --sweeps)")
      ("p-swap", po::value<double>()->default_value(0.2), "probability that an MC trial is a swap (swap, hybrid)")
      ("andersen-rate", po::value<double>()->default_value(0.1), "Andersen kicks per particle per unit time (edmd, hybrid)")
      ("blocks", po::value<int>()->default_value(20), "blocks for the pressure error bar")
      ("equilibrate", po::value<double>()->default_value(0.25), "unmeasured run first, as a fraction of --sweeps / --time")
      ("grow-to", po::value<double>(), "afterwards, LS compression to this packing fraction")
      ("until-pressure", po::value<double>(), "afterwards, LS compression until beta P / rho reaches this")
      ("growth-rate", po::value<double>()->default_value(1e-3), "LS growth rate g (dD/dt = g D)")
      ("max-collisions", po::value<long>()->default_value(2000000000L), "collision budget of the compression")
      ("relaxation", "instead: sample F_s(k, t) until it falls to 1/e and report tau_alpha (edmd, swap, mc, hybrid)")
      ("k", po::value<double>()->default_value(0.0), "--relaxation: wavenumber (0: first peak of S(k) of the start)")
      ("sample-every", po::value<double>()->default_value(1.0), "--relaxation: EDMD time, MC sweeps or hybrid cycles between samples")
      ("max-samples", po::value<long>()->default_value(1000), "--relaxation: give up after this many samples")
      ("md-time", po::value<double>()->default_value(1.0), "--relaxation with hybrid: EDMD time per cycle (one swap sweep each)")
      ("fs-output", po::value<std::string>(), "--relaxation: write t, F_s, CPU seconds as CSV")
      ("output", po::value<std::string>(), "write the final configuration (.data LAMMPS, .xyz extended XYZ)");
  return desc;
}

/// Throws invalid_input naming the first bad option.
inline void check_hs_options(const po::variables_map& vm) {
  using jampack::hard_sphere_method;
  if (!vm.count("input")) {
    require<int>(vm, "N", [](int n) { return n >= 2; }, "hard spheres need N >= 2");
    check_memory_for(vm["N"].as<int>());
    require<double>(vm, "phi", in_unit_interval, "it must lie in (0, 1)");
    require<int>(vm, "dim", [](int d) { return d == 2 || d == 3; }, "choose 2 or 3");
    require_name(vm, "sizes", [](const std::string& s) { return s == "mono" || s == "bd" || s == "pd"; }, "mono, bd or pd");
  }
  require_name(vm, "method", jampack::is_hard_sphere_method_name, jampack::hard_sphere_method_names);
  const auto method = jampack::hard_sphere_method_from(vm["method"].as<std::string>());
  require<double>(vm, "p-swap", [](double p) { return p >= 0 && p <= 1; }, "it must lie in [0, 1]");
  require<double>(vm, "andersen-rate", [](double r) { return r >= 0 && std::isfinite(r); }, "it must be finite and >= 0");
  require<double>(vm, "growth-rate", [](double g) { return g > 0 && std::isfinite(g); }, "it must be finite and > 0");
  require<double>(vm, "grow-to", in_unit_interval, "it must lie in (0, 1)");
  require<double>(vm, "until-pressure", [](double z) { return z > 1; }, "a reduced pressure beta P / rho must be > 1");
  require<long>(vm, "max-collisions", [](long c) { return c >= 1; }, "it must be >= 1");
  if (vm.count("relaxation")) {
    require<double>(vm, "sample-every", [](double e) { return e > 0 && std::isfinite(e); }, "it must be finite and > 0");
    require<long>(vm, "max-samples", [](long m) { return m >= 1; }, "it must be >= 1");
    require<double>(vm, "md-time", [](double t) { return t > 0 && std::isfinite(t); }, "it must be finite and > 0");
    require<double>(vm, "k", [](double k) { return k >= 0 && std::isfinite(k); }, "it must be finite and >= 0 (0: the first peak of S(k))");
    return;
  }
  const bool is_md = method == hard_sphere_method::edmd;
  if (is_md && !vm["sweeps"].defaulted()) jampack::detail::throw_invalid("--sweeps is for mc, swap and hybrid; EDMD runs for --time");
  if (!is_md && vm["sweeps"].as<long>() == 0 && !(method == hard_sphere_method::hybrid && vm["time"].as<double>() > 0))
    jampack::detail::throw_invalid("--method ", vm["method"].as<std::string>(), " needs --sweeps S > 0");
  require<long>(vm, "sweeps", [](long n) { return n >= 0; }, "it must be >= 0");
  require<int>(vm, "blocks", [](int b) { return b >= 1; }, "it must be >= 1");
  require<double>(vm, "time", [](double t) { return t >= 0 && std::isfinite(t); }, "it must be finite and >= 0");
  require<double>(vm, "equilibrate", [](double e) { return e >= 0 && e < 1; }, "it must lie in [0, 1)");
}

}  // namespace tools
