// jampack-polish: the polish route of docs/stability.md (b). Reads a packing relaxed in a lower
// precision (double, on the SIMD kernel), polishes it in long double or quad by Newton-Raphson
// (minimize/newton.hpp: the Hessian factorized in double, the forces and the update in the high
// scalar), continued by FIRE where Newton stalls, and writes the polished packing with all of
// the scalar's digits. Nothing is written unless the polish converged.
//
//   jampack-shear --sizes bd --N 2000 --phi 0.66 --seed 1 --gamma-max 0 --output relaxed.data
//   jampack-polish --input relaxed.data --precision quad --output polished.data   (3 evaluations)

#include "cli.hpp"
#include "run_options.hpp"

#include <jampack/minimize/newton.hpp>

#include <chrono>
#include <limits>
#include <type_traits>

namespace {

using namespace jampack;

/// The floor each scalar reaches on a jammed packing (docs/stability.md (a)): the default --ftol.
template <class S>
double default_tolerance() {
  if constexpr (std::is_same_v<S, double>) return 1e-14;
  else if constexpr (std::is_same_v<S, long double>) return 1e-17;
  else return 1e-28;
}

template <int Dim, class S, class Pot>
int polish(const tools::po::variables_map& vm) {
  const auto record = read_configuration<S>(vm["input"].as<std::string>());
  const double ftol = vm.count("ftol") ? vm["ftol"].as<double>() : default_tolerance<S>();
  return tools::with_start_scene<Dim, S, Pot>(vm, record, [&](auto& scene, auto& x) -> int {
    positions_t<Dim, S> f0;
    (void)scene.evaluate(x, f0);
    const S max_force_start = f0.cwiseAbs().maxCoeff();
    newton_parameters np;
    fire_parameters fp;
    fp.max_iterations = vm["max-iterations"].as<long>();
    const double every = vm["quiet"].as<bool>() ? std::numeric_limits<double>::infinity() : 5.0;
    progress_printer print(stderr, ftol, every, "polish");
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = relax(scene, x, with_progress(with_fallback(newton(np), fire(fp)), print), max_force_below{ftol});
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto cs = contact_numbers(scene, x);
    tools::summary("N", particle_count(x));
    tools::summary("precision", scalar_name<S>());
    tools::summary("potential", Pot::name());
    tools::summary("ftol", ftol);
    tools::summary("max_force_start", max_force_start);
    tools::summary("max_force", r.relaxation.max_force);
    tools::summary("force_evals", r.relaxation.force_evaluations);
    tools::summary("fallbacks", r.relaxation.fallbacks);
    tools::summary("energy", r.observed.energy);
    tools::summary("pressure", r.observed.pressure);
    tools::summary("Z_NR", cs.z_nr);
    tools::summary("rattlers", cs.rattlers);
    tools::summary("wall_s", wall);
    tools::summary("status", to_string(r.relaxation.status));
    if (!r.relaxation.converged()) {
      if (vm.count("output")) std::fprintf(stderr, "jampack-polish: not converged; %s not written\n", vm["output"].as<std::string>().c_str());
      return tools::exit_failed;
    }
    if (vm.count("output")) tools::write_output(vm["output"].as<std::string>(), scene, x);
    return tools::exit_ok;
  }, /*random_start=*/false, ftol);
}

#ifdef JAMPACK_HAS_QUAD
constexpr const char* default_precision = "quad";
#else
constexpr const char* default_precision = "long-double";
#endif

}  // namespace

int main(int argc, char** argv) {
  return tools::guarded("jampack-polish", [&] {
    tools::po::options_description desc("Options");
    desc.add_options()("help,h", "show this help")
        ("input", tools::po::value<std::string>()->required(), "packing relaxed in a lower precision (LAMMPS data or extended XYZ)")
        ("output", tools::po::value<std::string>(), "the polished packing, written only if the polish converged")
        ("precision", tools::po::value<std::string>()->default_value(default_precision), tools::precision_choices)
        ("potential", tools::po::value<std::string>()->default_value("harmonic"), "harmonic | hertzian")
        ("ftol", tools::po::value<double>(), "max force tolerance (default: the scalar's floor on a jammed packing, 1e-14 double, 1e-17 long double, 1e-28 quad)")
        ("max-iterations", tools::po::value<long>()->default_value(1000000), "iteration limit of the FIRE continuation")
        ("skin", tools::po::value<double>()->default_value(0.1), "Verlet-list skin")
        ("quiet", tools::po::bool_switch(), "no progress lines on stderr");
    tools::po::variables_map vm;
    if (!tools::parse(argc, argv, desc, vm, "jampack-polish: a packing polished to a higher precision's floor by Newton")) return 0;
    tools::check_precision_and_potential(vm);
    if (vm.count("ftol")) tools::require<double>(vm, "ftol", [](double t) { return t > 0 && std::isfinite(t); }, "it must be finite and > 0");
    tools::require<long>(vm, "max-iterations", [](long m) { return m > 0; }, "it must be > 0");
    tools::require<double>(vm, "skin", [](double s) { return s > 0 && std::isfinite(s); }, "it must be finite and > 0");
    const int dim = jampack::configuration_dimension(vm["input"].as<std::string>());
    return tools::dispatch(dim, vm["precision"].as<std::string>(), vm["potential"].as<std::string>(),
                           [&]<int Dim, class S, class Pot>() { return polish<Dim, S, Pot>(vm); });
  });
}
