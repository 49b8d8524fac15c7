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

#include "run_options.hpp"

#include <cmath>
#include <ctime>
#include <type_traits>
#include <vector>

namespace {

using namespace jampack;

template <int Dim, class S>
void csv_header(std::ostream& o) {
  o << "step,gamma,energy_per_particle,pressure";
  for (int a = 0; a < Dim; ++a)
    for (int b = a; b < Dim; ++b) o << "," << tools::stress_key(a, b);
  o << ",shear_stress,mu,phi,Z,Z_NR,rattlers,max_force,pressure_error,force_evals,iterations,status,wall_s,cpu_s\n";
}

template <int Dim, class S>
void csv_row(std::ostream& o, const aqs_record<Dim, S>& r, double wall_s) {
  const auto& s = r.observed;
  o << r.step << "," << double(r.gamma) << "," << double(s.energy_per_particle) << "," << double(s.pressure);
  for (int a = 0; a < Dim; ++a)
    for (int b = a; b < Dim; ++b) o << "," << double(s.stress(a, b));
  o << "," << double(s.shear_stress) << "," << double(s.mu) << "," << double(s.phi) << "," << s.contacts.z << ","
    << s.contacts.z_nr << "," << s.contacts.rattlers << "," << double(r.relaxation.max_force) << ","
    << double(r.relaxation.pressure_error) << "," << r.relaxation.force_evaluations << "," << r.relaxation.iterations << ","
    << to_string(r.relaxation.status) << "," << wall_s << "," << double(std::clock()) / CLOCKS_PER_SEC << "\n";
}

template <int Dim, class S, class Pot, class Ensemble>
int shear(const tools::po::variables_map& vm, const Ensemble& ensemble) {
  constexpr bool at_pressure = !std::is_same_v<Ensemble, constant_volume>;
  auto record = tools::start_record<S>(vm);
  return tools::with_scene<Dim, S, Pot>(record, S(vm["skin"].as<double>()), [&](auto scene) -> int {
    auto x = positions_of<Dim>(record);
    scene.check(x);
    const auto conv = tools::convergence_from(vm);  // the ensemble adds its pressure criterion
    std::vector<double> g_series, phi_series, p_series, s_series, mu_series;
    const double dgamma = vm["dgamma"].as<double>();
    const double amplitude = vm.count("cyclic-amplitude") ? vm["cyclic-amplitude"].as<double>() : 0.0;
    const long cycles = vm["cycles"].as<long>();
    tools::csv_file csv;
    if (vm.count("csv")) {
      csv = tools::csv_file(vm["csv"].as<std::string>());
      csv_header<Dim, S>(csv.stream());
    }
    tools::progress_line progress;
    return tools::with_minimizer(vm, [&](auto& minimizer) {
      auto first = relax(scene, x, minimizer, conv, ensemble);
      if (csv.active()) csv_row(csv.stream(), first, progress.elapsed());
      const S phi_initial = first.observed.phi;
      aqs_result<Dim, S> out;
      auto observer = [&](const aqs_record<Dim, S>& r, const auto&, const auto&) {
        if (csv.active()) csv_row(csv.stream(), r, progress.elapsed());
        g_series.push_back(double(r.gamma));
        phi_series.push_back(double(r.observed.phi));
        p_series.push_back(double(r.observed.pressure));
        s_series.push_back(double(r.observed.shear_stress));
        mu_series.push_back(double(r.observed.mu));
        progress.maybe([&](double t) {
          std::fprintf(stderr, "[jampack-shear %.0fs] step %ld gamma %.6g sigma %.4g P %.4g Z_NR %.3f evals %ld %s\n", t,
                       r.step, double(r.gamma), double(r.observed.shear_stress), double(r.observed.pressure),
                       r.observed.contacts.z_nr, r.relaxation.force_evaluations, to_string(r.relaxation.status));
        });
      };
      if (first.relaxation.converged()) {
        if (amplitude > 0) {
          cyclic_parameters p;
          p.dgamma = dgamma;
          p.amplitude = amplitude;
          p.cycles = cycles;
          p.return_tolerance = vm["return-tolerance"].as<double>();
          p.stress_threshold = vm["stress-threshold"].as<double>();
          p.stop_when_absorbed = vm["stop-when-absorbed"].as<bool>();
          out = cyclic_shear(scene, x, minimizer, conv, p, ensemble, observer);
        } else {
          aqs_parameters p;
          p.dgamma = dgamma;
          p.gamma_max = vm["gamma-max"].as<double>();
          p.stress_threshold = vm["stress-threshold"].as<double>();
          out = aqs_shear(scene, x, minimizer, conv, p, ensemble, observer);
        }
      }
      if (out.steps == 0) out.last = first;
      out.force_evaluations += first.relaxation.force_evaluations;
      out.max_force = std::max(out.max_force, first.relaxation.max_force);
      if (!first.relaxation.converged()) out.status = first.relaxation.status;
      csv.finish();
      if (vm.count("output")) {
        wrap_into_box(scene.box(), x);
        write_configuration(vm["output"].as<std::string>(), make_record(scene.box(), scene.dispersity(), x));
      }
      const auto& s = out.last.observed;
      tools::summary("N", particle_count(x));
      tools::summary("minimizer", minimizer.name());
      tools::summary("precision", scalar_name<S>());
      tools::summary("kernel", scene.kernel_name());
      tools::summary("phi_initial", phi_initial);
      tools::summary("ensemble", Ensemble::name());
      tools::summary("gamma", out.last.gamma);
      tools::summary("phi", s.phi);
      if constexpr (at_pressure) {
        tools::summary("dilation", phi_initial - s.phi);
        tools::summary("pressure_error", out.last.relaxation.pressure_error);
      }
      tools::summary("energy_per_particle", s.energy_per_particle);
      tools::summary("pressure", s.pressure);
      tools::summary(Dim == 3 ? "sigma_xz" : "sigma_xy", s.shear_stress);
      tools::summary("mu", s.mu);
      tools::summary("Z", s.contacts.z);
      tools::summary("Z_NR", s.contacts.z_nr);
      using std::isnan;
      if (!at_pressure && !isnan(out.gamma_stress)) tools::summary("gamma_j", out.gamma_stress);
      if (!isnan(out.gamma_isostatic)) tools::summary("gamma_isostatic", out.gamma_isostatic);
      if (amplitude > 0) {
        tools::summary("cycles", out.cycles);
        tools::summary("absorbing_cycle", out.absorbing_cycle);
        tools::summary("last_cycle_displacement", out.last_cycle_displacement);
      }
      if (amplitude == 0 && g_series.size() >= 10) {
        const double from = vm.count("steady-from") ? vm["steady-from"].as<double>()
                                                    : g_series.front() + (g_series.back() - g_series.front()) * 2 / 3;
        const auto ss = steady_state(g_series, phi_series, p_series, s_series, mu_series, from);
        tools::summary("stress_peak_gamma", ss.stress_peak.gamma);
        tools::summary("stress_peak", ss.stress_peak.value);
        tools::summary("mu_peak_gamma", ss.mu_peak.gamma);
        tools::summary("mu_peak", ss.mu_peak.value);
        tools::summary("steady_from", from);
        tools::summary("steady_state", ss.reached() ? "reached" : "not_reached");
        // the window itself, reached or not: mean, block standard error, fitted drift across it
        auto window = [](const std::string& key, const steady_value& v) {
          tools::summary("window_" + key, v.mean);
          tools::summary("window_" + key + "_sem", v.sem);
          tools::summary("window_" + key + "_drift", v.drift);
        };
        window("phi", ss.phi);
        window("pressure", ss.pressure);
        window(Dim == 3 ? "sigma_xz" : "sigma_xy", ss.shear_stress);
        window("mu", ss.mu);
        if (ss.reached()) {
          const char* sk = Dim == 3 ? "sigma_xz_s" : "sigma_xy_s";
          tools::summary("phi_s", ss.phi.mean);
          tools::summary("phi_s_sem", ss.phi.sem);
          tools::summary("pressure_s", ss.pressure.mean);
          tools::summary("pressure_s_sem", ss.pressure.sem);
          tools::summary(sk, ss.shear_stress.mean);
          tools::summary(std::string(sk) + "_sem", ss.shear_stress.sem);
          tools::summary("mu_s", ss.mu.mean);
          tools::summary("mu_s_sem", ss.mu.sem);
        }
      }
      tools::summary("steps", out.steps);
      tools::summary("force_evals", out.force_evaluations);
      tools::summary("max_force", out.max_force);
      tools::summary("wall_s", progress.elapsed());
      tools::summary("status", to_string(out.status));
      return out.status == minimize_status::converged ? tools::exit_ok : tools::exit_failed;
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
    tools::po::variables_map vm;
    if (!tools::parse(argc, argv, desc, vm, "jampack-shear: athermal quasistatic shear")) return 0;
    const double dgamma = vm["dgamma"].as<double>();
    if (!(dgamma > 0)) jampack::detail::throw_invalid("--dgamma is ", dgamma, "; it must be > 0");
    if (!(vm["gamma-max"].as<double>() >= 0)) jampack::detail::throw_invalid("--gamma-max is ", vm["gamma-max"].as<double>(), "; it must be >= 0");
    if (vm.count("cyclic-amplitude") && !(vm["cyclic-amplitude"].as<double>() > 0))
      jampack::detail::throw_invalid("--cyclic-amplitude is ", vm["cyclic-amplitude"].as<double>(), "; it must be > 0");
    if (vm["cycles"].as<long>() < 0) jampack::detail::throw_invalid("--cycles is ", vm["cycles"].as<long>(), "; it must be >= 0");
    tools::convergence_from(vm);  // validate before any work
    const auto& mname = vm["minimizer"].as<std::string>();
    if (mname != "fire" && mname != "fire2" && mname != "cg")
      jampack::detail::throw_invalid("--minimizer is '", mname, "'; choose fire, fire2 or cg");
    const auto& ensemble = vm["ensemble"].as<std::string>();
    if (ensemble != "volume" && ensemble != "pressure")
      jampack::detail::throw_invalid("--ensemble is '", ensemble, "'; choose volume or pressure");
    if (ensemble == "pressure") {
      if (!vm.count("pressure")) jampack::detail::throw_invalid("--ensemble pressure needs --pressure P");
      const double p = vm["pressure"].as<double>();
      if (!(p > 0) || !std::isfinite(p)) jampack::detail::throw_invalid("--pressure is ", p, "; it must be finite and > 0");
      if (!(vm["ptol"].as<double>() > 0)) jampack::detail::throw_invalid("--ptol is ", vm["ptol"].as<double>(), "; it must be > 0");
    }
    return tools::dispatch(tools::start_dimension(vm), vm["precision"].as<std::string>(), vm["potential"].as<std::string>(),
                           [&]<int Dim, class S, class Pot>() {
                             if (ensemble == "pressure")
                               return shear<Dim, S, Pot>(vm, constant_pressure<S>{S(vm["pressure"].as<double>()), vm["ptol"].as<double>()});
                             return shear<Dim, S, Pot>(vm, constant_volume{});
                           });
  });
}
