// trace-jamming: where the SI's jamming search spends its force evaluations (issue 11 item 2).
// The start of `jampack-jam --sizes bd --N n --seed s` (a random 3D BD packing quenched at
// phi = 0.6; FIRE, max |f| < 1e-14), then the search, writing one CSV row per minimization:
// the phase it leaves the search in, phi, E/N, the classification and the evaluations it
// took. The final cycle's steps are options, to measure how they move phi_J and the cost:
//
//   trace-jamming --N 500 --seed 1 --csv search.csv [--final-compress-step 1e-5]
//                 [--final-decompress-fraction 0] [--skin 0.1]

#include "cli.hpp"
#include "run_options.hpp"
#include "search_progress.hpp"

#include <chrono>
#include <fstream>

namespace {

using namespace jampack;

int trace(const tools::po::variables_map& vm) {
  const int n = vm["N"].as<int>();
  if (n < 2) detail::throw_invalid("--N is ", n, "; it must be at least 2");
  auto start = random_packing<lees_edwards_box<3, double>>(bidisperse<double>(n), n, 0.6, vm["seed"].as<std::uint64_t>());
  scene s(harmonic<double>{}, start.sizes, start.box, verlet_list<3, double>(vm["skin"].as<double>()));
  auto x = start.x;
  const max_force_below conv{1e-14};
  const jamming_parameters jp = tools::jamming_parameters_from(vm);
  std::ofstream csv(vm["csv"].as<std::string>());
  csv.precision(12);
  csv << "minimization,phase_after,phi,energy_pp,jammed,evals,cumulative_evals\n";  // the phase it leaves the search in
  long before = 0;
  auto row = [&](const jamming_state<double>& st) {  // the minimization just done
    const auto& r = st.result;
    csv << r.minimizations << "," << tools::phase_name(st.phase) << "," << st.phi << "," << st.energy << "," << st.jammed << ","
        << r.force_evaluations - before << "," << r.force_evaluations << "\n";
    before = r.force_evaluations;
  };
  const auto t0 = std::chrono::steady_clock::now();
  (void)rapid_quench(s, x, fire{}, conv, 0.6);
  jamming_state<double> st;
  const auto r = jamming_search(s, x, fire{}, conv, jp, st, row);
  row(st);
  summarize(r, "", [](const std::string& k, const auto& v) { tools::summary(k, v); });
  tools::summary("force_evals", r.force_evaluations);
  tools::summary("status", to_string(r.status));
  tools::summary("wall_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return r.status == jamming_status::converged ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return tools::guarded("trace-jamming", [&] {
    tools::po::options_description desc("Options");
    desc.add_options()("help,h", "show this help")
        ("N", tools::po::value<int>()->default_value(500), "number of particles (3D BD)")
        ("seed", tools::po::value<std::uint64_t>()->default_value(1), "random seed of the start")
        ("skin", tools::po::value<double>()->default_value(0.1), "Verlet-list skin: another value sums the same forces in another order")
        ("csv", tools::po::value<std::string>()->required(), "one row a minimization");
    tools::add_jamming_options(desc);
    tools::po::variables_map vm;
    if (!tools::parse(argc, argv, desc, vm, "trace-jamming: the cost of the jamming search, minimization by minimization")) return 0;
    return trace(vm);
  });
}
