// jampack-shear: athermal quasistatic shear at constant volume or constant pressure, uniform or
// cyclic.
//
//   jampack-shear --input packing.data --minimizer cg --ftol 1e-14 --dgamma 1e-4 --gamma-max 0.3
//                 --csv shear.csv --output sheared.data   (one command)
//   jampack-shear --sizes bd --N 500 --phi 0.645 --seed 2 --dgamma 1e-3 --gamma-max 0.3 --csv demo.csv
//   jampack-shear --input packing.data --cyclic-amplitude 0.07 --cycles 20 --dgamma 1e-3
//   jampack-shear --input annealed.data --ensemble pressure --pressure 1e-3 --gamma-max 1
//
// The start (a file, or a random packing) is relaxed before the first step. One CSV row a step;
// summary lines at the end; exit 1 when any relaxation failed to converge (after writing
// everything it had), 2 on bad input.

#include "checkpointing.hpp"

#include <memory>

namespace {

using namespace jampack;

template <int Dim, class S, class Pot, class Ensemble>
int shear(const tools::po::variables_map& vm, const Ensemble& ensemble) {
  constexpr bool at_pressure = !std::is_same_v<Ensemble, constant_volume>;
  const auto record = tools::start_record<S>(vm);
  return tools::with_start_scene<Dim, S, Pot>(vm, record, [&](auto& scene, auto& x) {
    const auto conv = tools::convergence_from(vm);  // the ensemble adds its pressure criterion
    const double amplitude = vm.count("cyclic-amplitude") ? vm["cyclic-amplitude"].as<double>() : 0.0;
    std::unique_ptr<atomic_file> csv;  // opened now (a bad path fails before any work), filled at the end
    if (vm.count("csv")) csv = std::make_unique<atomic_file>(vm["csv"].as<std::string>());
    std::ostringstream header;
    write_csv_header<Dim>(header);
    std::string rows = header.str();
    auto add_row = [&](const aqs_record<Dim, S>& r, double t) {
      std::ostringstream row;
      write_csv_row(row, r, t);
      rows += row.str();
    };
    tools::progress_line progress(vm["quiet"].as<bool>() ? INFINITY : 5);
    strain_series series;
    relax_record<Dim, S> first;
    shear_state<Dim, S> state;
    tools::run_checkpoint checkpoint(vm, tools::run_header<Dim, S>(vm, "jampack-shear", amplitude > 0 ? "aqs_cyclic" : "aqs_uniform", record));
    auto save = [&](jampack::checkpoint& cp) {
      save_scene(cp, "scene", scene, x);
      save_state(cp, "first", first);
      save_state(cp, "shear", state);
      save_state(cp, "series", series);
      cp.put("csv", rows);
    };
    return tools::with_minimizer(vm, [&](auto& minimizer) {
      if (const auto cp = checkpoint.resume()) {
        load_scene(*cp, "scene", scene, x);
        load_state(*cp, "first", first);
        load_state(*cp, "shear", state);
        load_state(*cp, "series", series);
        rows = cp->raw("csv");
      } else {
        first = relax(scene, x, minimizer, conv, ensemble);
        add_row(first, progress.elapsed());
      }
      auto observer = [&](const aqs_record<Dim, S>& r, const auto&, const auto&) {
        add_row(r, progress.elapsed());
        series.add(r);
        progress.maybe([&](double t) {
          std::fprintf(stderr, "[jampack-shear %.0fs] step %ld gamma %.6g sigma %.4g P %.4g Z_NR %.3f evals %ld %s\n", t,
                       r.step, double(r.gamma), double(r.observed.shear_stress), double(r.observed.pressure),
                       r.observed.contacts.z_nr, r.relaxation.force_evaluations, to_string(r.relaxation.status));
        });
      };
      auto hook = [&](const auto&) { checkpoint.step(save); };
      const bool interrupted = tools::run_interruptible([&] {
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
      aqs_result<Dim, S> out = state.result;
      if (out.steps == 0) out.last = first;
      out.force_evaluations += first.relaxation.force_evaluations;
      out.max_force = std::max(out.max_force, first.relaxation.max_force);
      if (!first.relaxation.converged()) out.status = first.relaxation.status;
      if (csv && !interrupted) {
        csv->stream() << rows;
        csv->commit();
      }
      if (vm.count("output") && !interrupted) tools::write_output(vm["output"].as<std::string>(), scene, x);
      const auto& s = out.last.observed;
      tools::summary("N", particle_count(x));
      tools::summary("minimizer", minimizer.name());
      tools::summary("precision", scalar_name<S>());
      tools::summary("kernel", scene.kernel_name());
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
      tools::summary("wall_s", progress.elapsed());
      tools::summary("status", interrupted ? "interrupted" : to_string(out.status));
      if (interrupted) return tools::exit_interrupted;
      return int(out.status == minimize_status::converged ? tools::exit_ok : tools::exit_failed);
    });
  });
}

}  // namespace

int main(int argc, char** argv) {
  return tools::guarded("jampack-shear", [&] {
    tools::po::options_description desc("Options");
    desc.add_options()("help,h", "show this help");
    tools::add_start_options(desc);
    tools::add_minimizer_options(desc);
    desc.add_options()
        ("dgamma", tools::po::value<double>()->default_value(1e-4), "strain step")
        ("gamma-max", tools::po::value<double>()->default_value(0.3), "uniform shear: total strain")
        ("cyclic-amplitude", tools::po::value<double>(), "cyclic shear 0 -> A -> 0 -> -A -> 0 with this A")
        ("cycles", tools::po::value<long>()->default_value(10), "cyclic shear: number of cycles")
        ("return-tolerance", tools::po::value<double>()->default_value(1e-8), "cyclic: absorbing when every particle returns within this")
        ("stop-when-absorbed", tools::po::value<bool>()->default_value(true), "cyclic: stop at the absorbing cycle")
        ("stress-threshold", tools::po::value<double>()->default_value(1e-11), "gamma_j: first strain with sigma_xz above this (paper: BD 1e-11, PD 1e-8)")
        ("ensemble", tools::po::value<std::string>()->default_value("volume"), "volume (minimize U) | pressure (minimize H = U + P V)")
        ("pressure", tools::po::value<double>(), "--ensemble pressure: the imposed pressure P > 0")
        ("ptol", tools::po::value<double>()->default_value(1e-4), "--ensemble pressure: converged when also |P - P*| / P* < ptol")
        ("steady-from", tools::po::value<double>(), "steady-state window starts at this strain (default: the last third)")
        ("csv", tools::po::value<std::string>(), "time series, one row a step")
        ("output", tools::po::value<std::string>(), "final configuration (.data or .xyz)");
    tools::add_checkpoint_options(desc);
    tools::po::variables_map vm;
    if (!tools::parse(argc, argv, desc, vm, "jampack-shear: athermal quasistatic shear")) return 0;
    tools::require<double>(vm, "dgamma", [](double d) { return d > 0; }, "it must be > 0");
    tools::require<double>(vm, "gamma-max", [](double g) { return g >= 0; }, "it must be >= 0");
    tools::require<double>(vm, "cyclic-amplitude", [](double a) { return a > 0; }, "it must be > 0");
    tools::require<long>(vm, "cycles", [](long c) { return c >= 0; }, "it must be >= 0");
    tools::check_step_count(vm);
    tools::check_start_and_minimizer(vm);
    tools::require_name(vm, "ensemble", [](const std::string& e) { return e == "volume" || e == "pressure"; }, "volume or pressure");
    const bool at_pressure = vm["ensemble"].as<std::string>() == "pressure";
    if (at_pressure && !vm.count("pressure")) jampack::detail::throw_invalid("--ensemble pressure needs --pressure P");
    tools::require<double>(vm, "pressure", [](double p) { return p > 0 && std::isfinite(p); }, "it must be finite and > 0");
    tools::require<double>(vm, "ptol", [](double t) { return t > 0; }, "it must be > 0");
    tools::check_checkpoint_options(vm);
    return tools::dispatch(tools::start_dimension(vm), vm["precision"].as<std::string>(), vm["potential"].as<std::string>(),
                           [&]<int Dim, class S, class Pot>() {
                             if (at_pressure) return shear<Dim, S, Pot>(vm, constant_pressure<S>{S(vm["pressure"].as<double>()), vm["ptol"].as<double>()});
                             return shear<Dim, S, Pot>(vm, constant_volume{});
                           });
  });
}
