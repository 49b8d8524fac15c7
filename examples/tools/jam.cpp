// jampack-jam: jamming densities by the compression/decompression search of the paper's SI,
// over independent samples in parallel; optionally from thermal hard-sphere states (Methods i and ii),
// mechanical annealing by cyclic shear, and the isotropic equation of state.
//
//   jampack-jam --dim 3 --sizes bd --N 2000 --samples 8
//   jampack-jam --N 500 --samples 4 --anneal-phi 0.655 --anneal-amplitude 0.07
//   jampack-jam --N 500 --samples 4 --eos-to 0.70 --csv eos.csv
//   jampack-jam --input jammed.data --from-phi-j --eos-to 0.72 --csv eos.csv   (EOS of a packing already at phi_J)
//   jampack-jam --sizes bd --N 2000 --samples 8 --prepare thermal   (Methods i: HS MC at 0.363, LS to beta P / rho = 1000)
//   jampack-jam --sizes pd --N 1000 --samples 4 --prepare swap --phi-g 0.62   (Methods ii: swap-equilibrated at phi_g)
//   jampack-jam --N 500 --trajectory search.xyz --every 100   (frames of the search, for OVITO)
//   mpirun -np 4 jampack-jam --N 2000 --samples 16 --threads 2     (built with JAMPACK_MPI)

#include "jam_options.hpp"
#include "input_at_phi_j.hpp"
#include "jam_sample.hpp"
#include "mpi_job.hpp"
#include "search_progress.hpp"

namespace {

using namespace jampack;
using tools::sample_stage;

template <int Dim, class S, class Pot>
tools::sample_result<Dim, S> run_sample(const tools::po::variables_map& vm, int k) {
  if (tools::interrupt_requested()) throw tools::interrupted();  // a sample not begun when the signal came
  tools::sample_result<Dim, S> out;
  const bool thermal = tools::thermal_start_asked(vm);  // the hard-sphere state is the start: no quench
  const auto record = thermal ? tools::record_in<S>(tools::thermal_start_record<Dim>(vm, k, out.hs.emplace())) : tools::start_record<S>(vm, k);
  if (thermal && !out.hs->reached()) {  // no state to search from: said, not hidden
    out.status = "preparation_failed";
    out.stage = sample_stage::done;
    return out;
  }
  auto header = tools::run_header<Dim, S>(vm, "jampack-jam", "jamming_search", record);
  header.emplace_back("sample", std::to_string(k));
  tools::run_checkpoint checkpoint(vm, header, k, vm["samples"].as<int>());
  const jamming_parameters jp = tools::jamming_parameters_from(vm);
  const auto conv = tools::convergence_from(vm);
  const auto trajectory = tools::trajectory_from(vm, k, vm["samples"].as<int>());
  long minimization = 0;  // the trajectory's step: minimizations of the search and the annealing
  const bool quiet = vm["quiet"].as<bool>();
  tools::progress_line progress;  // a line every 5 s between minimizations
  tools::with_start_scene<Dim, S, Pot>(vm, record, [&](auto& scene, auto& x) {
    return tools::with_minimizer(vm, [&](auto& minimizer) {
      auto save = [&](jampack::checkpoint& cp) { tools::save_sample(cp, out, scene, x); };
      auto hook = [&](const auto& state) {
        if (!quiet) progress.maybe([&](double t) { tools::print_search_progress(stderr, k, t, state); });
        if (trajectory) trajectory->offer(scene, x, ++minimization);
        checkpoint.step(save);
      };
      if (const auto cp = checkpoint.resume()) {
        tools::load_sample(*cp, out, scene, x);
      } else if (vm["prepare"].as<std::string>() == "hard-spheres") {  // not resumable inside
        const auto r = prepare_at_jamming(scene, x, minimizer, conv, tools::preparation_parameters_from(vm, jp),
                                          vm["seed"].as<std::uint64_t>() + std::uint64_t(k));
        out.mc_acceptance = r.mc.acceptance();
        out.search.result = r.jamming;
        out.search.phase = jamming_phase::done;
      } else if (!vm.count("input") && !thermal) {
        (void)rapid_quench(scene, x, minimizer, conv, S(vm["phi"].as<double>()));
      }
      if (out.stage == sample_stage::search && vm["from-phi-j"].as<bool>()) {
        out.search.result = tools::input_at_phi_j(scene, x, minimizer, conv, jp);
        out.search.phase = jamming_phase::done;  // the search below returns it as it stands
      }
      if (out.stage == sample_stage::search) {
        (void)jamming_search(scene, x, minimizer, conv, jp, out.search, hook);
        out.force_evals = out.jamming().force_evaluations;
        out.status = to_string(out.jamming().status);
        const bool anneal = out.jamming().status == jamming_status::converged && vm.count("anneal-phi");
        if (anneal && !(vm["anneal-phi"].as<double>() > double(out.jamming().phi_j))) out.status = "anneal_phi_below_phi_J";
        out.stage = out.status == "anneal_phi_below_phi_J" ? sample_stage::done : anneal ? sample_stage::anneal : sample_stage::eos;
      }
      if (out.stage == sample_stage::anneal) {
        auto write_annealed = [&](const auto& sc, const auto& y, const auto&) {
          if (vm.count("output-annealed")) tools::write_output(tools::sample_file(vm, "output-annealed", k), sc, y);
        };
        const auto& a = *(out.anneal = mechanical_annealing(scene, x, minimizer, conv, tools::annealing_parameters_from(vm, jp),
                                                            write_annealed, out.annealing, hook));
        out.force_evals += a.force_evaluations + a.jamming.force_evaluations;
        if (a.jamming.status != jamming_status::converged) out.status = to_string(a.jamming.status);
        out.stage = sample_stage::eos;
      }
      if (out.stage == sample_stage::eos && vm.count("eos-to") && out.status == "converged") {  // not resumable inside
        const S phi_start = packing_fraction(scene, x);
        const S phi_to = S(vm["eos-to"].as<double>());
        const double dphi = vm["eos-step"].as<double>();
        const long steps = phi_to > phi_start ? long(std::ceil(double((phi_to - phi_start) / S(dphi)) - 1e-9)) : 0;
        long evaluations = 0;
        auto report = [&](const auto& rec, const auto&, const auto&) {
          evaluations += rec.relaxation.force_evaluations;
          if (!quiet) progress.maybe([&](double t) { tools::print_eos_progress(stderr, k, t, rec, steps, evaluations); });
        };
        std::ostringstream rows;
        for (const auto& r : isotropic_compression(scene, x, minimizer, conv, phi_to, dphi, report)) {
          out.force_evals += r.relaxation.force_evaluations;
          write_eos_csv_row(rows, k, r, phi_start);
          if (!r.relaxation.converged()) out.status = "eos_not_converged";
        }
        out.eos_rows = rows.str();
      }
      out.stage = sample_stage::done;
      checkpoint.write(save);  // a resume from it only writes the outputs again
      if (trajectory) {  // the last frame: the packing as the sample ends
        trajectory->write(scene, x, minimization + 1);
        trajectory->commit();
      }
      if (vm.count("output") && out.status != "anneal_phi_below_phi_J")
        tools::write_output(tools::sample_file(vm, "output", k), scene, x);
      return 0;
    });
  }, /*random_start=*/!vm.count("input") && !thermal);
  return out;
}

template <int Dim, class S, class Pot>
int jam(const tools::po::variables_map& vm, const tools::mpi_job& job) {
  const int samples = vm["samples"].as<int>(), threads = sample_threads(vm["threads"].as<int>(), samples);
  tools::progress_line clock;
  auto done = [&, quiet = vm["quiet"].as<bool>()](int k, const auto& r, int finished) {
    if (!quiet) std::fprintf(stderr, "[jampack-jam %.0fs] sample %d done (%d/%d): phi_J %.8f %s\n", clock.elapsed(), k, finished, samples,
                 double(r.value.jamming().phi_j), r.ok() ? r.value.status.c_str() : "error");
  };
  const auto results = job.run_samples(
      samples, threads, [&](int k) { return run_sample<Dim, S, Pot>(vm, k); }, tools::encode_sample<Dim, S>,
      tools::decode_sample<Dim, S>, done);
  if (!job.root()) return tools::exit_ok;  // rank 0 has every outcome and reports them
  if (tools::interrupted_any(results)) return tools::interrupted_summary(results);  // those under way wrote their checkpoints
  for (const auto& r : results)
    if (!r.ok()) detail::throw_invalid(r.error);
  if (vm.count("csv") && vm.count("eos-to")) {
    atomic_file csv(vm["csv"].as<std::string>());
    write_eos_csv_header(csv.stream());
    for (const auto& r : results) csv.stream() << r.value.eos_rows;
    csv.commit();
  }
  std::vector<double> phis, annealed, hs_phis, hs_pressures;
  long evals = 0, mins = 0;
  bool all_ok = true;
  for (int k = 0; k < samples; ++k) {
    const auto& r = results[std::size_t(k)].value;
    tools::sample_summary(r, results[std::size_t(k)].wall_s, k);
    if (!std::isnan(double(r.jamming().phi_j))) phis.push_back(double(r.jamming().phi_j));
    if (r.anneal) annealed.push_back(double(r.anneal->jamming.phi_j));
    if (r.hs && r.hs->reached()) {
      hs_phis.push_back(r.hs->phi);
      hs_pressures.push_back(r.hs->beta_p_over_rho);
    }
    evals += r.force_evals;
    mins += r.jamming().minimizations + (r.anneal ? r.anneal->jamming.minimizations : 0);
    all_ok = all_ok && r.status == "converged";
  }
  tools::summary("N", vm.count("input") ? std::string("from input") : std::to_string(vm["N"].as<int>()));
  tools::summary("samples", samples);
  tools::mean_summary("phi_J", phis);
  tools::mean_summary("phi_j_annealed", annealed);
  if (tools::thermal_start_asked(vm)) tools::summary("hs_growth_rate", tools::growth_rate_of(vm));
  tools::mean_summary("hs_phi", hs_phis);
  tools::mean_summary("hs_beta_p_over_rho", hs_pressures);
  tools::summary("minimizations", mins);
  tools::summary("force_evals", evals);
  tools::summary("threads", threads);
  if (job.size() > 1) tools::summary("ranks", job.size());
  tools::summary("wall_s", clock.elapsed());
  tools::summary("status", all_ok ? "converged" : "failed");
  return all_ok ? tools::exit_ok : tools::exit_failed;
}

}  // namespace

int main(int argc, char** argv) {
  const tools::mpi_job job(argc, argv);
  return tools::guarded("jampack-jam", [&] {
    const auto desc = tools::jam_options();
    tools::po::variables_map vm;
    if (!tools::parse(argc, argv, desc, vm, tools::jam_usage)) return 0;
    tools::check_jam_options(vm);
    return tools::dispatch(tools::start_dimension(vm), vm["precision"].as<std::string>(), vm["potential"].as<std::string>(),
                           [&]<int Dim, class S, class Pot>() { return jam<Dim, S, Pot>(vm, job); });
  });
}
