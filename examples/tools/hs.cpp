// jampack-hs: thermal hard spheres. Prepares a state (a file, or random insertion plus
// Lubachevsky-Stillinger growth), optionally compresses it (--grow-to, --until-pressure), runs
// local MC, swap MC, EDMD or their hybrid at fixed density, and reports beta P / rho with its
// error bar. The output is a configuration record that jampack-jam --input reads.
//
//   jampack-hs --dim 3 --sizes pd --N 2000 --phi 0.45 --method hybrid --sweeps 400 --output eq.data
//   jampack-hs --sizes bd --N 2000 --phi 0.363 --method mc --sweeps 2000 --until-pressure 1000 --output bd.data
//   jampack-hs --input eq.data --method swap --relaxation --sample-every 10 --fs-output fs.csv

#include "cli.hpp"
#include "hs_options.hpp"
#include "run_options.hpp"

#include <fstream>

#include <jampack/hard_sphere/relaxation.hpp>  // not (yet) in the umbrella header

namespace {

using namespace jampack;

std::vector<double> diameters_for(const std::string& kind, int n, std::uint64_t seed) {
  if (kind == "mono") return std::vector<double>(static_cast<std::size_t>(n), 1.0);
  if (kind == "bd") {
    const bidisperse<double> bd(n);
    std::vector<double> d(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) d[static_cast<std::size_t>(i)] = bd.diameter(i);
    return d;
  }
  if (kind == "pd") return paper_polydisperse<double>(n, seed ^ 0x5eedULL).diameters();
  detail::throw_invalid("--sizes is '", kind, "'; choose mono, bd or pd");
}

/// --relaxation: F_s(k, t) at the first peak of S(k) until it falls to 1/e (tau_alpha), in the
/// method's unit and in CPU seconds; no pressure run, no compression.
template <int Dim>
int run_relaxation(hard_sphere_system<Dim, double>& sys, const tools::po::variables_map& vm) {
  relaxation_parameters rp;
  rp.method = hard_sphere_method_from(vm["method"].as<std::string>());
  rp.k = vm["k"].as<double>();
  rp.every = vm["sample-every"].as<double>();
  rp.max_samples = vm["max-samples"].as<long>();
  rp.p_swap = vm["p-swap"].as<double>();
  rp.andersen_rate = vm["andersen-rate"].as<double>();
  rp.md_time_per_cycle = vm["md-time"].as<double>();
  rp.seed = vm["seed"].as<std::uint64_t>() + 17;
  const auto r = measure_relaxation(sys, rp);
  if (vm.count("fs-output")) {
    std::ofstream f(vm["fs-output"].as<std::string>());
    f << "t,fs,cpu_seconds\n";
    for (std::size_t s = 0; s < r.t.size(); ++s) f << r.t[s] << ',' << r.fs[s] << ',' << r.cpu_seconds[s] << '\n';
    if (!f) detail::throw_invalid("cannot write ", vm["fs-output"].as<std::string>());
  }
  if (vm.count("output")) write_configuration(vm["output"].as<std::string>(), to_record(sys));
  tools::summary("N", sys.size());
  tools::summary("method", vm["method"].as<std::string>());
  tools::summary("phi", sys.packing_fraction());
  tools::summary("k", r.k);
  tools::summary("unit", r.unit);
  tools::summary("samples", r.t.size() - 1);
  tools::summary("fs_last", r.fs.back());
  tools::summary("tau_alpha", r.tau);
  tools::summary("tau_alpha_cpu_seconds", r.tau_cpu_seconds);
  tools::summary("cpu_seconds", r.cpu_seconds.back());
  tools::summary("min_gap_ratio", sys.min_gap_ratio());
  tools::summary("status", r.reached() ? "reached" : "not_reached");
  return r.reached() ? tools::exit_ok : tools::exit_failed;
}

template <int Dim>
int run(const tools::po::variables_map& vm) {
  hard_sphere_system<Dim, double> sys;
  const auto seed = vm["seed"].as<std::uint64_t>();
  if (vm.count("input")) {
    sys = system_from_record<Dim>(read_configuration<double>(vm["input"].as<std::string>()));
  } else {
    const int n = vm["N"].as<int>();
    const double phi = vm["phi"].as<double>();
    sys = random_hard_spheres<Dim>(diameters_for(vm["sizes"].as<std::string>(), n, seed), phi, seed);
  }
  if (vm.count("relaxation")) return run_relaxation(sys, vm);
  const auto method = hard_sphere_method_from(vm["method"].as<std::string>());
  sampling_parameters sp;
  sp.method = method;
  sp.sweeps = vm["sweeps"].as<long>();
  sp.time = vm["time"].as<double>();
  sp.p_swap = vm["p-swap"].as<double>();
  sp.andersen_rate = vm["andersen-rate"].as<double>();
  sp.blocks = vm["blocks"].as<int>();
  sp.equilibration = vm["equilibrate"].as<double>();
  sp.seed = seed + 17;

  // the fixed-density run first (e.g. BD: MC at 0.363), then the compression if asked
  tools::progress_line progress;
  const auto res = sample_hard_spheres(sys, sp);
  const double sampled_phi = double(sys.packing_fraction());  // where beta_p_over_rho and bmcsl belong
  std::cerr << "jampack-hs: " << vm["method"].as<std::string>() << " done in " << progress.elapsed() << " s\n";
  bool reached = res.ok;
  std::string status = res.status;
  compression_result comp;
  const bool compress = vm.count("grow-to") || vm.count("until-pressure");
  if (compress && res.ok) {
    compression_goal g;
    if (vm.count("grow-to")) g.packing_fraction = vm["grow-to"].as<double>();
    if (vm.count("until-pressure")) g.reduced_pressure = vm["until-pressure"].as<double>();
    g.growth_rate = vm["growth-rate"].as<double>();
    g.max_collisions = vm["max-collisions"].as<long>();
    comp = compress_hard_spheres(sys, g, seed + 29);
    reached = comp.reached();
    status = std::string("compression_") + to_string(comp.status);
  }
  if (vm.count("output")) write_configuration(vm["output"].as<std::string>(), to_record(sys));

  tools::summary("N", sys.size());
  tools::summary("dim", Dim);
  tools::summary("method", vm["method"].as<std::string>());
  tools::summary("phi", sys.packing_fraction());
  if (compress) tools::summary("sampled_phi", sampled_phi);
  tools::summary("beta_p_over_rho", res.pressure.mean);
  tools::summary("beta_p_over_rho_error", res.pressure.error);
  if constexpr (Dim == 3) tools::summary("bmcsl", bmcsl_reduced_pressure(sys.diameters(), sampled_phi));
  else tools::summary("henderson_santos", disk_reduced_pressure(sys.diameters(), sampled_phi));
  tools::summary("mean_free_time", res.mean_free_time);
  tools::summary("collisions", res.collisions);
  tools::summary("collisions_per_second", res.collisions_per_second);
  tools::summary("trials", res.trials);
  tools::summary("trials_per_second", res.trials_per_second);
  tools::summary("swap_acceptance", res.swap_acceptance);
  tools::summary("displacement_acceptance", res.displacement_acceptance);
  if (compress) {
    tools::summary("compression_beta_p_over_rho", comp.reduced_pressure);
    tools::summary("compression_collisions", comp.collisions);
  }
  tools::summary("min_gap_ratio", sys.min_gap_ratio());
  tools::summary("status", status);
  if (vm.count("output")) tools::summary("output", vm["output"].as<std::string>());
  return reached ? tools::exit_ok : tools::exit_failed;
}

}  // namespace

int main(int argc, char** argv) {
  return tools::guarded("jampack-hs", [&] {
    namespace po = tools::po;
    const auto desc = tools::hs_options();
    po::variables_map vm;
    if (!tools::parse(argc, argv, desc, vm, tools::hs_usage)) return 0;
    tools::check_hs_options(vm);
    const int dim = vm.count("input") ? tools::start_dimension(vm) : vm["dim"].as<int>();
    if (dim == 2) return run<2>(vm);
    if (dim == 3) return run<3>(vm);
    detail::throw_invalid("--dim is ", dim, "; choose 2 or 3");
  });
}
