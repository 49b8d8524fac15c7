// trace-relaxation: the residual of one relaxation against wall time and force evaluations,
// for the accuracy report (docs/accuracy.md). Reads a relaxed packing, applies one affine AQS
// step (or none), and relaxes it with the chosen minimizer and scalar, recording the max force
// component after every evaluation. A tolerance below the round-off floor (default 1e-30) shows
// where each scalar type stalls. `--minimizer newton` polishes instead (minimize/newton.hpp):
// Newton-Raphson with the Hessian factorized in double, for a packing already relaxed in a lower
// scalar (docs/stability.md, the polish route).
//
//   trace-relaxation --input relaxed.data --dgamma 1e-4 --minimizer cg --precision long-double --csv t.csv

#include "cli.hpp"
#include "newton_option.hpp"

#include <chrono>
#include <fstream>

namespace {

using namespace jampack;

template <int Dim, class S, class Pot>
int trace(const tools::po::variables_map& vm) {
  auto record = read_configuration<S>(vm["input"].as<std::string>());
  return jampack::with_record_scene<Dim, S, Pot>(record, S(0.1), [&](auto scene) -> int {
    auto x = positions_of<Dim>(record);
    scene.check_distinct(x);  // also refuses coincident particles
    affine_shear(scene.box(), x, S(vm["dgamma"].as<double>()));
    std::ofstream out(vm["csv"].as<std::string>());
    out.precision(17);
    out << "minimizer,precision,evaluation,wall_s,max_force,value\n";
    const auto conv = tools::convergence_from(vm);
    const auto run = [&](auto& minimizer) -> int {
      const auto t0 = std::chrono::steady_clock::now();
      long k = 0;
      auto obj = traced(energy_objective(scene, x), [&](const auto& inner, S value) {
        const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        out << minimizer.name() << "," << scalar_name<S>() << "," << ++k << "," << t << ","
            << double(inner.particle_forces().cwiseAbs().maxCoeff()) << "," << double(value) << "\n";
      });
      const auto r = minimizer.minimize(obj, conv);
      tools::summary("minimizer", minimizer.name());
      tools::summary("precision", scalar_name<S>());
      tools::summary("kernel", scene.kernel_name());
      tools::summary("status", to_string(r.status));
      tools::summary("force_evals", r.force_evaluations);
      tools::summary("max_force", r.max_force);
      tools::summary("fallbacks", r.fallbacks);
      tools::summary("wall_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      if (vm.count("output")) tools::write_output(vm["output"].as<std::string>(), scene, x);
      return 0;
    };
    return tools::with_minimizer_or_newton(vm, run);
  });
}

}  // namespace

int main(int argc, char** argv) {
  return tools::guarded("trace-relaxation", [&] {
    tools::po::options_description desc("Options");
    desc.add_options()("help,h", "show this help")
        ("input", tools::po::value<std::string>()->required(), "relaxed configuration")
        ("dgamma", tools::po::value<double>()->default_value(1e-4), "affine shear step before the relaxation")
        ("potential", tools::po::value<std::string>()->default_value("harmonic"), "harmonic | hertzian")
        ("precision", tools::po::value<std::string>()->default_value("double"), tools::precision_choices)
        ("csv", tools::po::value<std::string>()->required(), "trace output")
        ("output", tools::po::value<std::string>(), "write the relaxed configuration (to continue it with another minimizer)");
    tools::add_minimizer_options(desc, tools::minimizer_or_newton_help);
    tools::po::variables_map vm;
    if (!tools::parse(argc, argv, desc, vm, "trace-relaxation: residual against time")) return 0;
    const int dim = jampack::configuration_dimension(vm["input"].as<std::string>());
    return tools::dispatch(dim, vm["precision"].as<std::string>(), vm["potential"].as<std::string>(),
                           [&]<int Dim, class S, class Pot>() { return trace<Dim, S, Pot>(vm); });
  });
}
