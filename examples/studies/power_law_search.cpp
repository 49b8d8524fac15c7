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
#include <cstdio>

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
  // A converged minimization may keep overlaps whose force, delta^(alpha - 1), is below ftol; the
  // jammed threshold (E/N > 1e-16 at harmonic overlaps) means overlaps of sqrt(2e-16) = 1.4e-8.
  // For alpha > 3 at ftol 1e-14 the first exceeds the second: the tolerance, not the threshold,
  // decides "jammed" (docs/stability.md (d), case 2). Said, never silent.
  const double overlap_left = std::pow(ftol, 1 / (alpha - 1));
  const double overlap_jammed = std::sqrt(2 * jamming_parameters{}.jammed_energy);
  const bool resolved = overlap_left < overlap_jammed;
  tools::summary("overlap_left_by_ftol", overlap_left);
  tools::summary("overlap_of_jammed_threshold", overlap_jammed);
  tools::summary("jammed_threshold_resolved", resolved);
  if (!resolved)
    std::fprintf(stderr,
                 "power-law-search: at alpha %g, --ftol %g lets a converged minimization keep overlaps up to %.2e, above "
                 "the %.2e that the jammed threshold means: the tolerance decides what counts as jammed and phi_J may be "
                 "low; --ftol below %.2e resolves it (docs/stability.md (d), case 2)\n",
                 alpha, ftol, overlap_left, overlap_jammed, std::pow(overlap_jammed, alpha - 1));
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
