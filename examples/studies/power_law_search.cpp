// power-law-search: the jamming search of the SI and the isotropic equation of state for the
// power-law contact V = (epsilon / alpha) delta^alpha at any alpha > 1 given at run time, the
// soft and stiff cases of docs/stability.md (the programs take harmonic and Hertzian only).
// One 3D BD sample: a random start at phi = 0.6, a quench, the search, then the EOS to --eos-to
// in steps of 1e-4. FIRE, max |f| < --ftol (1e-14); its time step follows the contact stiffness and the
// search's energy thresholds the exponent (minimize/contact_time_scale.hpp,
// protocol/jamming_search.hpp).
//
//   power-law-search --alpha 3.5 --N 500 --seed 5 --eos-to 0.70 [--ftol 1e-14]

#include "cli.hpp"
#include "run_options.hpp"

#include <chrono>
#include <cmath>

namespace {

using namespace jampack;

int search(const tools::po::variables_map& vm) {
  const double alpha = vm["alpha"].as<double>();
  const int n = vm["N"].as<int>();
  if (!(alpha > 1) || !std::isfinite(alpha)) detail::throw_invalid("--alpha is ", alpha, "; it must be finite and > 1");
  if (n < 2) detail::throw_invalid("--N is ", n, "; it must be at least 2");
  const double eos_to = vm["eos-to"].as<double>();
  if (!(eos_to > 0 && eos_to < 1)) detail::throw_invalid("--eos-to is ", eos_to, "; it must lie in (0, 1)");
  auto start = random_packing<lees_edwards_box<3, double>>(bidisperse<double>(n), n, 0.6, vm["seed"].as<std::uint64_t>());
  scene s(power_law<double>{1.0, alpha}, start.sizes, start.box, verlet_list<3, double>(0.1));
  auto x = start.x;
  const auto t0 = std::chrono::steady_clock::now();
  const double ftol = vm["ftol"].as<double>();
  if (!(ftol > 0) || !std::isfinite(ftol)) detail::throw_invalid("--ftol is ", ftol, "; it must be finite and > 0");
  const max_force_below conv{ftol};
  const auto quench = relax(s, x, fire{}, conv);
  const auto r = jamming_search(s, x, fire{}, conv, jamming_parameters{});
  long eos_evals = 0, eos_failed = 0, eos_steps = 0;
  double p_end = 0;
  if (r.status == jamming_status::converged && eos_to > double(r.phi_j)) {
    for (const auto& rec : isotropic_compression(s, x, fire{}, conv, eos_to, 1e-4)) {
      eos_evals += rec.relaxation.force_evaluations;
      eos_failed += rec.relaxation.converged() ? 0 : 1;
      ++eos_steps;
      p_end = double(rec.observed.pressure);
    }
  }
  tools::summary("alpha", alpha);
  tools::summary("ftol", ftol);
  tools::summary("kernel", s.kernel_name());
  tools::summary("quench_status", to_string(quench.relaxation.status));
  summarize(r, "", [](const std::string& k, const auto& v) { tools::summary(k, v); });
  tools::summary("search_force_evals", r.force_evaluations);
  tools::summary("eos_steps", eos_steps);
  tools::summary("eos_failed", eos_failed);
  tools::summary("eos_force_evals", eos_evals);
  tools::summary("pressure_at_eos_end", p_end);
  tools::summary("wall_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  const bool ok = quench.relaxation.converged() && r.status == jamming_status::converged && eos_failed == 0;
  tools::summary("status", ok ? "converged" : "failed");
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return tools::guarded("power-law-search", [&] {
    tools::po::options_description desc("Options");
    desc.add_options()("help,h", "show this help")
        ("alpha", tools::po::value<double>()->default_value(2.5), "exponent of V = delta^alpha / alpha (> 1)")
        ("N", tools::po::value<int>()->default_value(500), "number of particles (3D BD)")
        ("seed", tools::po::value<std::uint64_t>()->default_value(5), "random seed")
        ("eos-to", tools::po::value<double>()->default_value(0.70), "isotropic compression after the search to this phi")
        ("ftol", tools::po::value<double>()->default_value(1e-14), "force tolerance of every minimization");
    tools::po::variables_map vm;
    if (!tools::parse(argc, argv, desc, vm, "power-law-search: jamming search and EOS at any exponent")) return 0;
    return search(vm);
  });
}
