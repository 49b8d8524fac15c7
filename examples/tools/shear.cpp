// jampack-shear: athermal quasistatic shear at constant volume or constant pressure, uniform or
// cyclic.
//
//   jampack-shear --input packing.data --minimizer cg --ftol 1e-14 --dgamma 1e-4 --gamma-max 0.3
//                 --csv shear.csv --output sheared.data   (one command)
//   jampack-shear --sizes bd --N 500 --phi 0.645 --seed 2 --dgamma 1e-3 --gamma-max 0.3 --csv demo.csv
//   jampack-shear --input packing.data --cyclic-amplitude 0.07 --cycles 20 --dgamma 1e-3
//   jampack-shear --input annealed.data --ensemble pressure --pressure 1e-3 --gamma-max 1
//   jampack-shear --samples 8 --N 500 --phi 0.62 --ensemble pressure --pressure 1e-4 --csv cp.csv
//                 --average-csv cp_mean.csv       (8 random starts on threads, and their average)
//   jampack-shear --inputs 'packings/*.data' --dgamma 1e-4 --gamma-max 0.3 --average-csv mean.csv
//   jampack-shear --input annealed.data --trajectory shear.xyz --every 10   (frames for OVITO)
//   jampack-shear --input jammed.data --rescale-phi 0.68 --stress-threshold 1e-8   (below its phi_j)
//
// The start (a file, or a random packing) is relaxed before the first step. One CSV row a step;
// summary lines at the end (sample_k_ in front of each sample's lines with several samples,
// then the sample average: average_* over the last --steady-window); exit 1 when any relaxation failed to converge (after writing
// everything it had), 2 on bad input.

#include "checkpointing.hpp"
#include "shear_options.hpp"

#include <memory>

namespace {

using namespace jampack;

/// One shear run (one sample): what the summary and the averages need.
template <int Dim, class S>
struct shear_run {
  aqs_result<Dim, S> out;
  relax_record<Dim, S> first;
  strain_series series;
  std::string minimizer, kernel;
  bool interrupted = false;
  long particles = 0;
};

/// Sample k of `samples`: relax the start, shear it, write its CSV (_k inserted when samples > 1)
/// and final configuration; checkpoints and signals as a single run.
template <int Dim, class S, class Pot, class Ensemble>
shear_run<Dim, S> run_shear(const tools::po::variables_map& vm, const Ensemble& ensemble, int k, int samples) {
  shear_run<Dim, S> run;
  const auto record = tools::start_record<S>(vm, k);
  auto file = [&](const char* key) { return sample_path(vm[key].as<std::string>(), k, samples); };
  tools::with_start_scene<Dim, S, Pot>(vm, record, [&](auto& scene, auto& x) {
    const auto conv = tools::convergence_from(vm);  // the ensemble adds its pressure criterion
    const double amplitude = vm.count("cyclic-amplitude") ? vm["cyclic-amplitude"].as<double>() : 0.0;
    std::unique_ptr<atomic_file> csv;  // opened now (a bad path fails before any work), filled at the end
    if (vm.count("csv")) csv = std::make_unique<atomic_file>(file("csv"));
    const auto trajectory = tools::trajectory_from(vm, k, samples);  // likewise; frames from this run's start (or resume) on
    std::ostringstream header;
    write_csv_header<Dim>(header);
    std::string rows = header.str();
    auto add_row = [&](const aqs_record<Dim, S>& r, double t) {
      std::ostringstream row;
      write_csv_row(row, r, t);
      rows += row.str();
    };
    tools::progress_line progress(vm["quiet"].as<bool>() ? INFINITY : 5);
    const std::string who = samples > 1 ? " sample " + std::to_string(k) : "";
    auto& [out, first, series, minimizer_name, kernel_name, interrupted, particles] = run;
    particles = long(particle_count(x));
    shear_state<Dim, S> state;
    auto cp_header = tools::run_header<Dim, S>(vm, "jampack-shear", amplitude > 0 ? "aqs_cyclic" : "aqs_uniform", record);
    if (samples > 1) cp_header.emplace_back("sample", std::to_string(k));
    tools::run_checkpoint checkpoint(vm, cp_header, k, samples);
    auto save = [&](jampack::checkpoint& cp) {
      save_scene(cp, "scene", scene, x);
      save_state(cp, "first", first);
      save_state(cp, "shear", state);
      save_state(cp, "series", series);
      cp.put("csv", rows);
    };
    return tools::with_minimizer(vm, [&](auto& minimizer) {
      minimizer_name = minimizer.name();
      kernel_name = scene.kernel_name();
      if (const auto cp = checkpoint.resume()) {
        load_scene(*cp, "scene", scene, x);
        load_state(*cp, "first", first);
        load_state(*cp, "shear", state);
        load_state(*cp, "series", series);
        rows = cp->raw("csv");
      } else {
        if (vm.count("rescale-phi")) set_packing_fraction(scene, x, S(vm["rescale-phi"].as<double>()));
        first = relax(scene, x, minimizer, conv, ensemble);
        add_row(first, progress.elapsed());
        if (trajectory) trajectory->write(scene, x, 0);
      }
      auto observer = [&](const aqs_record<Dim, S>& r, auto& sc, const auto& xs) {
        add_row(r, progress.elapsed());
        series.add(r);
        if (trajectory) trajectory->offer(sc, xs, r.step);
        progress.maybe([&](double t) {
          std::fprintf(stderr, "[jampack-shear%s %.0fs] step %ld gamma %.6g sigma %.4g P %.4g Z_NR %.3f evals %ld %s\n", who.c_str(), t,
                       r.step, double(r.gamma), double(r.observed.shear_stress), double(r.observed.pressure),
                       r.observed.contacts.z_nr, r.relaxation.force_evaluations, to_string(r.relaxation.status));
        });
      };
      auto hook = [&](const auto&) { checkpoint.step(save); };
      interrupted = tools::run_interruptible([&] {
        if (first.relaxation.converged() && amplitude > 0) {
          const cyclic_parameters p{vm["dgamma"].as<double>(), amplitude, vm["cycles"].as<long>(), vm["return-tolerance"].as<double>(),
                                    vm["stop-when-absorbed"].as<bool>(), true, vm["stress-threshold"].as<double>()};
          (void)cyclic_shear(scene, x, minimizer, conv, p, ensemble, observer, state, hook);
        } else if (first.relaxation.converged()) {
          const aqs_parameters p{vm["dgamma"].as<double>(), vm["gamma-max"].as<double>(), vm["stress-threshold"].as<double>()};
          (void)aqs_shear(scene, x, minimizer, conv, p, ensemble, observer, state, hook);
        }
        checkpoint.write(save);  // the finished run: a resume from it has nothing left to do
      });
      out = state.result;
      if (out.steps == 0) out.last = first;
      out.force_evaluations += first.relaxation.force_evaluations;
      out.max_force = std::max(out.max_force, first.relaxation.max_force);
      if (!first.relaxation.converged()) out.status = first.relaxation.status;
      if (csv && !interrupted) {
        csv->stream() << rows;
        csv->commit();
      }
      if (trajectory && !interrupted) trajectory->commit();
      if (vm.count("output") && !interrupted) tools::write_output(file("output"), scene, x);
      return 0;
    });
  }, /*random_start=*/!vm.count("input") && !vm.count("inputs"));
  return run;
}

/// The summary lines of one run (prefixed sample_k_ by the caller for several samples).
template <int Dim, class S, class Ensemble>
void run_summary(const tools::po::variables_map& vm, const shear_run<Dim, S>& run, double wall_s) {
  constexpr bool at_pressure = !std::is_same_v<Ensemble, constant_volume>;
  const auto& [out, first, series, minimizer, kernel, interrupted, particles] = run;
  const double amplitude = vm.count("cyclic-amplitude") ? vm["cyclic-amplitude"].as<double>() : 0.0;
  const auto& s = out.last.observed;
  tools::summary("N", particles);
  tools::summary("minimizer", minimizer);
  tools::summary("precision", scalar_name<S>());
  tools::summary("kernel", kernel);
  tools::summary("phi_initial", first.observed.phi);
  tools::summary("ensemble", Ensemble::name());
  tools::summary("gamma", out.last.gamma);
  tools::summary("phi", s.phi);
  if constexpr (at_pressure) tools::summary("dilation", first.observed.phi - s.phi);
  if constexpr (at_pressure) tools::summary("pressure_error", out.last.relaxation.pressure_error);
  tools::snapshot_summary(s, Dim);
  if (!at_pressure && !std::isnan(double(out.gamma_stress))) tools::summary("gamma_j", out.gamma_stress);
  if (!std::isnan(double(out.gamma_isostatic))) tools::summary("gamma_isostatic", out.gamma_isostatic);
  if (amplitude > 0) tools::cyclic_summary(out);
  if (amplitude == 0 && series.size() >= 10) {
    const auto& g = series.gamma;
    tools::steady_summary(series, vm.count("steady-from") ? vm["steady-from"].as<double>() : g.front() + (g.back() - g.front()) * 2 / 3, Dim);
  }
  tools::summary("steps", out.steps);
  tools::summary("force_evals", out.force_evaluations);
  if (out.fallbacks + first.relaxation.fallbacks) tools::summary("fallbacks", out.fallbacks + first.relaxation.fallbacks);
  tools::summary("max_force", out.max_force);
  tools::summary("wall_s", wall_s);
  tools::summary("status", interrupted ? "interrupted" : to_string(out.status));
}

/// The sample average: `--average-csv` (mean and standard error at each strain) and the
/// steady state of the averaged curve over the last --steady-window of strain.
template <int Dim>
void average_summary(const tools::po::variables_map& vm, const std::vector<strain_series>& runs, bool at_pressure) {
  const auto avg = average_series(runs);
  if (vm.count("average-csv")) {
    atomic_file csv(vm["average-csv"].as<std::string>());
    write_average_csv(csv.stream(), avg);
    csv.commit();
  }
  tools::summary("average_samples", avg.samples);
  tools::summary("average_steps", avg.size());
  if (avg.size() < 2) return;
  const auto ss = averaged_steady(runs, vm["steady-window"].as<double>());
  tools::summary("average_window_from", ss.from);
  tools::summary("average_window_to", ss.to);
  const std::pair<std::string, averaged_steady_value> values[] = {
      {"phi", ss.phi}, {"pressure", ss.pressure}, {Dim == 3 ? "sigma_xz" : "sigma_xy", ss.shear_stress}, {"mu", ss.mu}};
  for (const auto& [key, v] : values) {
    tools::summary("average_" + key, v.mean);
    tools::summary("average_" + key + "_sem", v.sem);
    tools::summary("average_" + key + "_drift", v.drift);
  }
  const bool steady = at_pressure ? ss.reached(vm["steady-tolerance"].as<double>()) : ss.pressure_steady();
  tools::summary("average_steady_state", steady ? "reached" : "not_reached");
}

template <int Dim, class S, class Pot, class Ensemble>
int shear(const tools::po::variables_map& vm, const Ensemble& ensemble) {
  const int samples = vm.count("inputs") ? int(tools::input_files(vm).size()) : vm["samples"].as<int>();
  tools::progress_line clock;
  if (samples == 1 && !vm.count("inputs")) {  // one run: its lines unprefixed
    const auto run = run_shear<Dim, S, Pot>(vm, ensemble, 0, 1);
    run_summary<Dim, S, Ensemble>(vm, run, clock.elapsed());
    if (run.interrupted) return tools::exit_interrupted;
    return int(run.out.status == minimize_status::converged ? tools::exit_ok : tools::exit_failed);
  }
  const int threads = sample_threads(vm["threads"].as<int>(), samples);
  auto done = [&, quiet = vm["quiet"].as<bool>()](int k, const auto& r, int finished) {
    if (!quiet) std::fprintf(stderr, "[jampack-shear %.0fs] sample %d done (%d/%d): %s\n", clock.elapsed(), k, finished, samples,
                             r.ok() ? (r.value.interrupted ? "interrupted" : to_string(r.value.out.status)) : r.error.c_str());
  };
  const auto results = run_samples(samples, threads, [&](int k) { return run_shear<Dim, S, Pot>(vm, ensemble, k, samples); }, done);
  std::vector<strain_series> runs;
  bool all_ok = true, interrupted = false;
  for (int k = 0; k < samples; ++k) {
    const auto& r = results[std::size_t(k)];
    if (!r.ok()) detail::throw_invalid("sample ", k, ": ", r.error);
    tools::summary_prefix_scope prefix("sample_" + std::to_string(k) + "_");
    run_summary<Dim, S, Ensemble>(vm, r.value, r.wall_s);
    runs.push_back(r.value.series);
    all_ok = all_ok && r.value.out.status == minimize_status::converged;
    interrupted = interrupted || r.value.interrupted;
  }
  tools::summary("samples", samples);
  tools::summary("threads", threads);
  if (!interrupted && vm["gamma-max"].as<double>() > 0 && !vm.count("cyclic-amplitude")) average_summary<Dim>(vm, runs, !std::is_same_v<Ensemble, constant_volume>);
  tools::summary("wall_s", clock.elapsed());
  tools::summary("status", interrupted ? "interrupted" : all_ok ? "converged" : "failed");
  if (interrupted) return tools::exit_interrupted;
  return all_ok ? tools::exit_ok : tools::exit_failed;
}

}  // namespace

int main(int argc, char** argv) {
  return tools::guarded("jampack-shear", [&] {
    const auto desc = tools::shear_options();
    tools::po::variables_map vm;
    if (!tools::parse(argc, argv, desc, vm, tools::shear_usage)) return 0;
    tools::check_shear_options(vm);
    const bool at_pressure = vm["ensemble"].as<std::string>() == "pressure";
    return tools::dispatch(tools::start_dimension(vm), vm["precision"].as<std::string>(), vm["potential"].as<std::string>(),
                           [&]<int Dim, class S, class Pot>() {
                             if (at_pressure) return shear<Dim, S, Pot>(vm, constant_pressure<S>{S(vm["pressure"].as<double>()), vm["ptol"].as<double>()});
                             return shear<Dim, S, Pot>(vm, constant_volume{});
                           });
  });
}
