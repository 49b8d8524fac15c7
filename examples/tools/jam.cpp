// jampack-jam: jamming densities by the compression/decompression search of the paper's SI,
// over independent samples in parallel; optionally with hard-sphere MC preparation (Methods i),
// mechanical annealing by cyclic shear, and the isotropic equation of state.
//
//   jampack-jam --dim 3 --sizes bd --N 2000 --samples 8
//   jampack-jam --N 500 --samples 4 --anneal-phi 0.655 --anneal-amplitude 0.07
//   jampack-jam --N 500 --samples 4 --eos-to 0.70 --csv eos.csv

#include "run_options.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <thread>
#include <vector>

namespace {

using namespace jampack;

struct sample_outcome {
  double phi_J = NAN, phi_unjammed = NAN, phi_jammed = NAN;
  double phi_j_annealed = NAN;  // after mechanical annealing
  long anneal_cycles = 0, absorbing_cycle = 0;
  bool anneal_unjammed = false;
  double mc_acceptance = NAN;
  long minimizations = 0, force_evals = 0, failed = 0;
  std::string first_failure;  // "status at phi ... max_force ..." of the first failed minimization
  std::string status = "converged";
  double wall_s = 0;
  std::string eos_rows;
  std::string error;
};

std::string indexed_path(const std::string& path, int k, int samples) {
  if (samples == 1) return path;
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + "_" + std::to_string(k);
  return path.substr(0, dot) + "_" + std::to_string(k) + path.substr(dot);
}

template <int Dim, class S, class Pot, class Minimizer>
sample_outcome run_sample(const tools::po::variables_map& vm, int k, Minimizer minimizer) {
  sample_outcome out;
  tools::progress_line clock;
  const auto seed = vm["seed"].as<std::uint64_t>() + std::uint64_t(k);
  const auto conv = tools::convergence_from(vm);
  configuration_record<S> record;
  if (vm.count("input")) {
    record = read_configuration<S>(vm["input"].as<std::string>());
  } else {
    tools::po::variables_map local = vm;
    local.erase("seed");
    local.insert({"seed", tools::po::variable_value(seed, false)});
    record = tools::start_record<S>(local);
  }
  return tools::with_scene<Dim, S, Pot>(record, S(vm["skin"].as<double>()), [&](auto scene) -> sample_outcome {
    auto x = positions_of<Dim>(record);
    scene.check(x);
    jamming_parameters jp;
    jp.dphi_min = vm["dphi-min"].as<double>();
    jp.dphi_start = vm["dphi-start"].as<double>();
    jp.jammed_energy = vm["jammed-energy"].as<double>();
    jp.final_cycle = vm["final-cycle"].as<bool>();
    jamming_result<S> jr;
    if (vm["prepare"].as<std::string>() == "hard-spheres") {
      preparation_parameters pp;
      pp.search = jp;
      pp.sweeps = vm["mc-sweeps"].as<long>();
      pp.quench_phi = vm["quench-phi"].as<double>();
      const auto r = prepare_at_jamming(scene, x, minimizer, conv, pp, seed);
      out.mc_acceptance = r.mc.acceptance();
      jr = r.jamming;
    } else {
      if (!vm.count("input")) rapid_quench(scene, x, minimizer, conv, S(vm["phi"].as<double>()));
      jr = jamming_search(scene, x, minimizer, conv, jp);
    }
    out.phi_J = double(jr.phi_j);
    out.phi_unjammed = double(jr.phi_unjammed);
    out.phi_jammed = double(jr.phi_jammed);
    out.minimizations = jr.minimizations;
    out.force_evals = jr.force_evaluations;
    out.failed = jr.failed_minimizations;
    if (jr.failed_minimizations) {
      std::ostringstream why;
      why.precision(10);
      why << to_string(jr.first_failure) << " at phi " << double(jr.first_failure_phi) << " with max_force "
          << double(jr.first_failure_max_force);
      out.first_failure = why.str();
    }
    out.status = to_string(jr.status);
    if (jr.status == jamming_status::converged && vm.count("anneal-phi")) {
      annealing_parameters ap;
      ap.phi = vm["anneal-phi"].as<double>();
      ap.amplitude = vm["anneal-amplitude"].as<double>();
      ap.dgamma = vm["anneal-dgamma"].as<double>();
      ap.max_cycles = vm["anneal-cycles"].as<long>();
      ap.search = jp;
      if (ap.phi > out.phi_J) {
        auto a = anneal_by_cyclic_shear(scene, x, minimizer, conv, ap);
        if (vm.count("output-annealed")) {
          auto y = x;
          wrap_into_box(scene.box(), y);
          write_configuration(indexed_path(vm["output-annealed"].as<std::string>(), k, vm["samples"].as<int>()),
                              make_record(scene.box(), scene.dispersity(), y));
        }
        a.jamming = jamming_search(scene, x, minimizer, conv, ap.search);
        out.phi_j_annealed = double(a.jamming.phi_j);
        out.anneal_cycles = a.cycles;
        out.absorbing_cycle = a.absorbing_cycle;
        out.anneal_unjammed = a.unjammed;
        out.force_evals += a.force_evaluations + a.jamming.force_evaluations;
        out.minimizations += a.jamming.minimizations;
        out.failed += a.jamming.failed_minimizations;
        if (a.jamming.status != jamming_status::converged) out.status = to_string(a.jamming.status);
      } else {
        out.status = "anneal_phi_below_phi_J";
      }
    }
    if (vm.count("eos-to") && out.status == "converged") {
      std::ostringstream rows;
      rows.precision(17);
      const S phi_start = packing_fraction(scene, x);
      const auto recs = isotropic_compression(scene, x, minimizer, conv, S(vm["eos-to"].as<double>()), vm["eos-step"].as<double>());
      for (const auto& r : recs) {
        out.force_evals += r.relaxation.force_evaluations;
        rows << k << "," << double(r.observed.phi) << "," << double(r.observed.phi / phi_start - 1) << "," << double(r.observed.pressure)
             << "," << double(r.observed.energy_per_particle) << "," << r.observed.contacts.z << "," << r.observed.contacts.z_nr
             << "," << double(r.relaxation.max_force) << "," << to_string(r.relaxation.status) << "\n";
        if (!r.relaxation.converged()) out.status = "eos_not_converged";
      }
      out.eos_rows = rows.str();
    }
    if (vm.count("output")) {
      wrap_into_box(scene.box(), x);
      write_configuration(indexed_path(vm["output"].as<std::string>(), k, vm["samples"].as<int>()),
                          make_record(scene.box(), scene.dispersity(), x));
    }
    out.wall_s = clock.elapsed();
    return out;
  });
}

template <int Dim, class S, class Pot>
int jam(const tools::po::variables_map& vm) {
  const int samples = vm["samples"].as<int>();
  int threads = vm["threads"].as<int>();
  if (threads <= 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::min(threads, samples);
  std::vector<sample_outcome> results(static_cast<std::size_t>(samples));
  std::atomic<int> next{0};
  std::mutex io;
  tools::progress_line clock;
  int done = 0;
  auto worker = [&] {
    for (int k = next++; k < samples; k = next++) {
      sample_outcome r;
      try {
        tools::with_minimizer(vm, [&](auto& m) {
          r = run_sample<Dim, S, Pot>(vm, k, m);
          return 0;
        });
      } catch (const std::exception& e) {
        r.status = "error";
        r.error = e.what();
      }
      results[static_cast<std::size_t>(k)] = r;
      std::lock_guard lock(io);
      ++done;
      std::fprintf(stderr, "[jampack-jam %.0fs] sample %d done (%d/%d): phi_J %.8f %s\n", clock.elapsed(), k, done, samples,
                   r.phi_J, r.status.c_str());
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  for (const auto& r : results)
    if (r.status == "error") jampack::detail::throw_invalid(r.error);

  if (vm.count("csv") && vm.count("eos-to")) {
    std::string text = "sample,phi,phi_over_phi_J_minus_1,pressure,energy_per_particle,Z,Z_NR,max_force,status\n";
    for (const auto& r : results) text += r.eos_rows;
    jampack::detail::write_file_atomically(vm["csv"].as<std::string>(), text);
  }
  auto mean_sem = [](const std::vector<double>& v) {
    double m = 0, s = 0;
    for (double a : v) m += a;
    m /= double(v.size());
    for (double a : v) s += (a - m) * (a - m);
    const double sem = v.size() > 1 ? std::sqrt(s / double(v.size() - 1) / double(v.size())) : 0.0;
    return std::pair{m, sem};
  };
  std::vector<double> phis, annealed;
  long evals = 0, mins = 0;
  bool all_ok = true;
  for (int k = 0; k < samples; ++k) {
    const auto& r = results[static_cast<std::size_t>(k)];
    const std::string p = "sample_" + std::to_string(k) + "_";
    tools::summary(p + "phi_J", r.phi_J);
    tools::summary(p + "bracket", std::to_string(r.phi_unjammed) + " " + std::to_string(r.phi_jammed));
    if (!std::isnan(r.mc_acceptance)) tools::summary(p + "mc_acceptance", r.mc_acceptance);
    if (!std::isnan(r.phi_j_annealed)) {
      tools::summary(p + "phi_j_annealed", r.phi_j_annealed);
      tools::summary(p + "anneal_cycles", r.anneal_cycles);
      tools::summary(p + "absorbing_cycle", r.absorbing_cycle);
      tools::summary(p + "anneal_unjammed", r.anneal_unjammed);
      annealed.push_back(r.phi_j_annealed);
    }
    tools::summary(p + "minimizations", r.minimizations);
    if (r.failed) {
      tools::summary(p + "failed_minimizations", r.failed);
      if (!r.first_failure.empty()) tools::summary(p + "first_failure", r.first_failure);
    }
    tools::summary(p + "wall_s", r.wall_s);
    tools::summary(p + "status", r.status);
    if (!std::isnan(r.phi_J)) phis.push_back(r.phi_J);
    evals += r.force_evals;
    mins += r.minimizations;
    all_ok = all_ok && r.status == "converged";
  }
  tools::summary("N", vm.count("input") ? std::string("from input") : std::to_string(vm["N"].as<int>()));
  tools::summary("samples", samples);
  if (!phis.empty()) {
    const auto [m, s] = mean_sem(phis);
    tools::summary("phi_J_mean", m);
    tools::summary("phi_J_sem", s);
  }
  if (!annealed.empty()) {
    const auto [m, s] = mean_sem(annealed);
    tools::summary("phi_j_annealed_mean", m);
    tools::summary("phi_j_annealed_sem", s);
  }
  tools::summary("minimizations", mins);
  tools::summary("force_evals", evals);
  tools::summary("threads", threads);
  tools::summary("wall_s", clock.elapsed());
  tools::summary("status", all_ok ? "converged" : "failed");
  return all_ok ? tools::exit_ok : tools::exit_failed;
}

}  // namespace

int main(int argc, char** argv) {
  return tools::guarded("jampack-jam", [&] {
    tools::po::options_description desc("Options");
    desc.add_options()("help,h", "show this help");
    tools::add_start_options(desc, 0.60);
    tools::add_minimizer_options(desc);
    desc.add_options()
        ("samples", tools::po::value<int>()->default_value(1), "independent samples (seeds seed, seed+1, ...)")
        ("threads", tools::po::value<int>()->default_value(0), "worker threads (0: all cores)")
        ("prepare", tools::po::value<std::string>()->default_value("random"),
         "random (search from a random start at --phi, as the SI) | hard-spheres (Methods i: HS MC at 0.363, rapid compression, search)")
        ("mc-sweeps", tools::po::value<long>()->default_value(2000), "hard-spheres: MC sweeps at fixed step")
        ("quench-phi", tools::po::value<double>()->default_value(0.60), "hard-spheres: rapid compression target")
        ("dphi-start", tools::po::value<double>()->default_value(5e-4), "first compression step")
        ("dphi-min", tools::po::value<double>()->default_value(1e-6), "bisection ends below this step")
        ("jammed-energy", tools::po::value<double>()->default_value(1e-16), "jammed when E/N exceeds this")
        ("final-cycle", tools::po::value<bool>()->default_value(true), "final compression (1e-5 to E/N > 1e-6) and decompression (1e-6)")
        ("anneal-phi", tools::po::value<double>(), "mechanical annealing at this phi > phi_J, then search phi_j")
        ("anneal-amplitude", tools::po::value<double>()->default_value(0.07), "annealing: cyclic strain amplitude")
        ("anneal-dgamma", tools::po::value<double>()->default_value(1e-3), "annealing: strain step")
        ("anneal-cycles", tools::po::value<long>()->default_value(50), "annealing: cycle limit")
        ("output-annealed", tools::po::value<std::string>(), "annealing: also write the annealed packing at --anneal-phi (before the phi_j search)")
        ("eos-to", tools::po::value<double>(), "after the search: isotropic compression to this phi")
        ("eos-step", tools::po::value<double>()->default_value(1e-4), "isotropic compression step")
        ("csv", tools::po::value<std::string>(), "equation of state, one row a compression step")
        ("output", tools::po::value<std::string>(), "final configuration(s); _k inserted per sample when --samples > 1");
    tools::po::variables_map vm;
    if (!tools::parse(argc, argv, desc, vm, "jampack-jam: jamming densities")) return 0;
    const int samples = vm["samples"].as<int>();
    if (samples < 1) jampack::detail::throw_invalid("--samples is ", samples, "; it must be >= 1");
    const double dmin = vm["dphi-min"].as<double>();
    if (!(dmin > 0)) jampack::detail::throw_invalid("--dphi-min is ", dmin, "; it must be > 0");
    const double phi = vm["phi"].as<double>();
    if (!(phi > 0 && phi < 1)) jampack::detail::throw_invalid("--phi is ", phi, "; it must lie in (0, 1)");
    if (vm.count("eos-to") && !(vm["eos-to"].as<double>() > 0 && vm["eos-to"].as<double>() < 1))
      jampack::detail::throw_invalid("--eos-to is ", vm["eos-to"].as<double>(), "; it must lie in (0, 1)");
    const auto& prep = vm["prepare"].as<std::string>();
    if (prep != "random" && prep != "hard-spheres") jampack::detail::throw_invalid("--prepare is '", prep, "'; choose random or hard-spheres");
    tools::convergence_from(vm);
    const auto& mname = vm["minimizer"].as<std::string>();
    if (mname != "fire" && mname != "fire2" && mname != "cg")
      jampack::detail::throw_invalid("--minimizer is '", mname, "'; choose fire, fire2 or cg");
    return tools::dispatch(tools::start_dimension(vm), vm["precision"].as<std::string>(), vm["potential"].as<std::string>(),
                           [&]<int Dim, class S, class Pot>() { return jam<Dim, S, Pot>(vm); });
  });
}
