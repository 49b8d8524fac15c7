// fire-time-step: what FIRE's largest time step dt_max buys, against the stability limit of the
// packing itself (docs/performance.md, "FIRE's time step against the stability limit"). For each
// sample (a random 3D BD packing at phi, harmonic, skin 0.1) and each dt_max it prints one CSV
// row: the force evaluations of the relaxation from the random start, and those of `--aqs-steps`
// constant-volume AQS steps of `--dgamma` from the packing relaxed at the first dt_max (the same
// start for every dt_max), with the status of each. The stability limit of velocity Verlet,
// 2 / omega_max, comes from the largest eigenvalue of the Hessian of that relaxed packing (unit
// masses: omega_max^2 = lambda_max), by power iteration.
//
//   fire-time-step --N 2000 --samples 6 --dt-max 0.5,0.6,0.7 > fire_time_step.csv

#include "cli.hpp"

#include <jampack/observables/hessian.hpp>

#include <sstream>
#include <vector>

namespace {

using namespace jampack;

/// lambda_max of a symmetric positive semi-definite matrix by power iteration from a fixed start.
double largest_eigenvalue(const Eigen::SparseMatrix<double>& h, int iterations) {
  Eigen::VectorXd v = Eigen::VectorXd::Ones(h.rows()) + Eigen::VectorXd::LinSpaced(h.rows(), 0.0, 1.0);
  double lambda = 0;
  for (int k = 0; k < iterations; ++k) {
    const Eigen::VectorXd w = h * v;
    lambda = v.dot(w) / v.dot(v);
    v = w.normalized();
  }
  return lambda;
}

std::vector<double> parse_list(const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) out.push_back(std::stod(item));
  for (double v : out)
    if (!(v > 0)) detail::throw_invalid("--dt-max holds ", v, "; every time step must be > 0");
  if (out.empty()) detail::throw_invalid("--dt-max is '", text, "'; give at least one time step");
  return out;
}

int study(const tools::po::variables_map& vm) {
  const long n = vm["N"].as<long>();
  const double phi = vm["phi"].as<double>(), dgamma = vm["dgamma"].as<double>(), ftol = vm["ftol"].as<double>();
  const long steps = vm["aqs-steps"].as<long>();
  const auto dts = parse_list(vm["dt-max"].as<std::string>());
  std::cout << "seed,dt_max,lambda_max,stability_dt,relax_evaluations,relax_status,relax_energy_per_particle,"
               "aqs_evaluations,aqs_failed_steps\n";
  std::cout.precision(10);
  for (long k = 0; k < vm["samples"].as<long>(); ++k) {
    const auto seed = static_cast<unsigned>(vm["seed"].as<long>() + k);
    const auto start = random_packing<lees_edwards_box<3>>(bidisperse<>(n), n, phi, seed);
    positions_t<3, double> relaxed;
    double lambda = 0;
    for (std::size_t d = 0; d < dts.size(); ++d) {
      fire_parameters fp;
      fp.dt_max = dts[d];
      auto x = start.x;
      scene s(harmonic<>{}, start.sizes, start.box, verlet_list<3>(0.1));
      const auto r = relax(s, x, fire(fp), max_force_below{ftol});
      if (d == 0) {
        relaxed = x;
        lambda = largest_eigenvalue(hessian(s, x).h, 500);
      }
      s.box() = start.box;
      x = relaxed;
      long evaluations = 0, failed = 0;
      for (long step = 1; step <= steps; ++step) {
        const auto a = aqs_step(s, x, fire(fp), max_force_below{ftol}, dgamma * double(step));
        evaluations += a.relaxation.force_evaluations;
        failed += a.relaxation.converged() ? 0 : 1;
      }
      std::cout << seed << "," << dts[d] << "," << lambda << "," << 2 / std::sqrt(lambda) << "," << r.relaxation.force_evaluations
                << "," << to_string(r.relaxation.status) << "," << r.observed.energy_per_particle << "," << evaluations << ","
                << failed << std::endl;
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return tools::guarded("fire-time-step", [&] {
    tools::po::options_description desc("Options");
    desc.add_options()("help,h", "show this help")
        ("N", tools::po::value<long>()->default_value(2000), "particles (3D BD, harmonic)")
        ("phi", tools::po::value<double>()->default_value(0.66), "packing fraction")
        ("seed", tools::po::value<long>()->default_value(1), "first seed")
        ("samples", tools::po::value<long>()->default_value(6), "seeds seed, seed+1, ...")
        ("dt-max", tools::po::value<std::string>()->default_value("0.5,0.6,0.7"), "FIRE's dt_max values, comma-separated (the first also relaxes the AQS start)")
        ("aqs-steps", tools::po::value<long>()->default_value(100), "constant-volume AQS steps from the relaxed packing")
        ("dgamma", tools::po::value<double>()->default_value(1e-4), "AQS strain step")
        ("ftol", tools::po::value<double>()->default_value(1e-14), "max |f| of every minimization");
    tools::po::variables_map vm;
    if (!tools::parse(argc, argv, desc, vm, "fire-time-step: FIRE's dt_max against the packing's stability limit")) return 0;
    tools::require<long>(vm, "N", [](long v) { return v >= 2; }, "it must be >= 2");
    tools::require<long>(vm, "samples", [](long v) { return v >= 1; }, "it must be >= 1");
    tools::require<long>(vm, "aqs-steps", [](long v) { return v >= 0; }, "it must be >= 0");
    tools::require<double>(vm, "phi", tools::in_unit_interval, "it must lie in (0, 1)");
    tools::require<double>(vm, "ftol", [](double v) { return v > 0; }, "it must be > 0");
    return study(vm);
  });
}
