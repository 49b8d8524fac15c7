// linear-response: the shear modulus of a relaxed packing two ways, for docs/stability.md.
// Reads a packing, relaxes it (the chosen minimizer, scalar and tolerance), then computes
//   - G from linear response, (1/V)(d2U/dgamma2 - Xi^T H^+ Xi) (observables/linear_response.hpp),
//     and the zero modes of the Hessian (d translations, d per rattler, floppy modes);
//   - the slope of sigma_xz over AQS steps to gamma = -2h, -h, 0, h, 2h from the relaxed start
//     (a symmetric least-squares line, so the quadratic term of sigma(gamma) cancels);
// and prints both with their relative difference.
//
//   linear-response --input relaxed.data --minimizer fire --ftol 1e-14 --dgamma 1e-7 [--precision long-double]
//   linear-response --input relaxed.data --minimizer newton --ftol 1e-28 --precision quad  (Newton: minutes, not hours)

#include "cli.hpp"
#include "newton_option.hpp"

#include <jampack/observables/linear_response.hpp>

#include <chrono>
#include <vector>

namespace {

using namespace jampack;

template <class S>
S symmetric_slope(const std::vector<S>& g, const std::vector<S>& s) {
  S mg = 0, ms = 0;
  for (std::size_t k = 0; k < g.size(); ++k) mg += g[k], ms += s[k];
  mg /= S(g.size());
  ms /= S(g.size());
  S sxy = 0, sxx = 0;
  for (std::size_t k = 0; k < g.size(); ++k) sxy += (g[k] - mg) * (s[k] - ms), sxx += (g[k] - mg) * (g[k] - mg);
  return sxy / sxx;
}

template <int Dim, class S, class Pot>
int respond(const tools::po::variables_map& vm) {
  const auto record = read_configuration<S>(vm["input"].as<std::string>());
  return tools::with_start_scene<Dim, S, Pot>(vm, record, [&](auto& scene, auto& x) {
    const auto conv = tools::convergence_from(vm);
    return tools::with_minimizer_or_newton(vm, [&](auto& minimizer) {
      const auto start = relax(scene, x, minimizer, conv);
      const auto t0 = std::chrono::steady_clock::now();
      const auto lr = shear_modulus(scene, x);
      const auto zm = zero_modes(scene, x);
      const double lr_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const S h = S(vm["dgamma"].as<double>());
      const S gamma0 = scene.box().strain();
      std::vector<S> gamma, sigma;
      bool converged = start.relaxation.converged();
      S worst = start.relaxation.max_force;
      for (int k = -2; k <= 2; ++k) {
        auto s = scene;
        auto y = x;
        const auto rec = aqs_step(s, y, minimizer, conv, gamma0 + S(k) * h);
        converged = converged && rec.relaxation.converged();
        worst = std::max(worst, rec.relaxation.max_force);
        gamma.push_back(rec.gamma - gamma0);
        sigma.push_back(rec.observed.shear_stress);
      }
      const S slope = symmetric_slope(gamma, sigma);
      using std::abs;
      tools::summary("N", particle_count(x));
      tools::summary("precision", scalar_name<S>());
      tools::summary("minimizer", minimizer.name());
      tools::summary("max_force", worst);
      tools::summary("rattlers", lr.rattlers);
      tools::summary("zero_modes", zm.total);
      tools::summary("floppy_modes", zm.floppy);
      tools::summary("lowest_eigenvalue", zm.lowest);
      tools::summary("g_affine", lr.affine);
      tools::summary("g_linear_response", lr.g);
      tools::summary("solve_residual", lr.residual);
      tools::summary("linear_response_s", lr_s);
      tools::summary("g_aqs_slope", slope);
      tools::summary("relative_difference", abs(lr.g - slope) / abs(slope));
      tools::summary("status", converged && lr.solved ? "converged" : "failed");
      return converged && lr.solved ? tools::exit_ok : tools::exit_failed;
    });
  });
}

}  // namespace

int main(int argc, char** argv) {
  return tools::guarded("linear-response", [&] {
    tools::po::options_description desc("Options");
    desc.add_options()("help,h", "show this help")
        ("input", tools::po::value<std::string>()->required(), "packing to relax and shear")
        ("dgamma", tools::po::value<double>()->default_value(1e-7), "AQS strain step h of the slope (steps to -2h .. 2h)")
        ("potential", tools::po::value<std::string>()->default_value("harmonic"), "harmonic | hertzian")
        ("precision", tools::po::value<std::string>()->default_value("double"), tools::precision_choices)
        ("skin", tools::po::value<double>()->default_value(0.1), "Verlet-list skin");
    tools::add_minimizer_options(desc, tools::minimizer_or_newton_help);
    tools::po::variables_map vm;
    if (!tools::parse(argc, argv, desc, vm, "linear-response: G from the Hessian against the AQS slope")) return 0;
    tools::require<double>(vm, "dgamma", [](double h) { return h > 0; }, "it must be > 0");
    const int dim = jampack::configuration_dimension(vm["input"].as<std::string>());
    return tools::dispatch(dim, vm["precision"].as<std::string>(), vm["potential"].as<std::string>(),
                           [&]<int Dim, class S, class Pot>() { return respond<Dim, S, Pot>(vm); });
  });
}
