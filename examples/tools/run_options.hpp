#pragma once
// Options shared by the programs that relax configurations: where the start comes from
// (a file, or a fresh random packing), the minimizer, and the convergence criterion.

#include "cli.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <glob.h>

namespace tools {

/// --input, or --sizes/--N/--phi/--seed; and the physics choices.
inline void add_start_options(po::options_description& desc, double default_phi = 0.66) {
  desc.add_options()
      ("input", po::value<std::string>(), "start from this configuration (.data LAMMPS, .xyz extended XYZ)")
      ("sizes", po::value<std::string>()->default_value("bd"), "without --input: mono | bd | pd")
      ("N", po::value<int>()->default_value(500), "without --input: number of particles")
      ("phi", po::value<double>()->default_value(default_phi), "without --input: packing fraction")
      ("seed", po::value<std::uint64_t>()->default_value(1), "without --input: random seed")
      ("dim", po::value<int>()->default_value(3), "without --input: dimension (2 or 3)")
      ("potential", po::value<std::string>()->default_value("harmonic"), "harmonic | hertzian")
      ("precision", po::value<std::string>()->default_value("double"), precision_choices)
      ("skin", po::value<double>()->default_value(0.1), "Verlet-list skin (length units)")
      ("eval-threads", po::value<int>()->default_value(0),
       "threads inside each force evaluation, for one large system (N >= 1e5): 0 the serial kernel; "
       "k >= 1 full rows on k threads, the same bits for any k");
}

/// --trajectory FILE --every k: multi-frame extended XYZ of a run (io/trajectory.hpp).
inline void add_trajectory_options(po::options_description& desc, const char* every_what) {
  desc.add_options()
      ("trajectory", po::value<std::string>(), "multi-frame extended XYZ (OVITO): positions, radius, force, contacts, rattler; _k per sample")
      ("every", po::value<long>()->default_value(10), every_what);
}

/// The trajectory of sample k of `samples` when --trajectory is given (opened now, so a bad path
/// fails before any work; the programs check --every when they parse it), else null.
inline std::unique_ptr<jampack::trajectory_writer> trajectory_from(const po::variables_map& vm, int k, int samples) {
  if (!vm.count("trajectory")) return nullptr;
  return std::make_unique<jampack::trajectory_writer>(jampack::sample_path(vm["trajectory"].as<std::string>(), k, samples),
                                                      vm["every"].as<long>());
}

inline void add_minimizer_options(po::options_description& desc,
                                  const char* minimizer_help = "fire (recommended) | fire2 | cg (continued by FIRE where it stalls: fallbacks in the summary)") {
  desc.add_options()
      ("minimizer", po::value<std::string>()->default_value("fire"), minimizer_help)
      ("ftol", po::value<double>()->default_value(1e-14), "force tolerance")
      ("criterion", po::value<std::string>()->default_value("max-force"),
       "max-force (every component below ftol: the paper's CG) | balanced (more than 99.5% of "
       "particles with |f| <= ftol: the paper's FIRE)")
      ("max-iterations", po::value<long>()->default_value(1000000), "iteration limit of one minimization")
      ("quiet", po::bool_switch(), "no progress lines on stderr");
}

/// The jamming search of the paper's SI (protocol/jamming_search.hpp).
inline void add_jamming_options(po::options_description& desc) {
  desc.add_options()
      ("dphi-start", po::value<double>()->default_value(5e-4), "first compression step")
      ("dphi-min", po::value<double>()->default_value(1e-6), "bisection ends below this step")
      ("jammed-energy", po::value<double>()->default_value(1e-16), "jammed when E/N exceeds this")
      ("final-cycle", po::value<bool>()->default_value(true), "final compression (1e-5 to E/N > 1e-6) and decompression (1e-6)")
      ("final-compress-step", po::value<double>()->default_value(1e-5), "final cycle: compression step")
      ("final-decompress-fraction", po::value<double>()->default_value(0),
       "final cycle: each decompression step this fraction of the distance to the phi_J extrapolated from E ~ (phi - phi_J)^alpha, "
       "at least 1e-6; 0: steps of 1e-6 (the SI)");
}
inline jampack::jamming_parameters jamming_parameters_from(const po::variables_map& vm) {
  return {.dphi_start = vm["dphi-start"].as<double>(), .dphi_min = vm["dphi-min"].as<double>(),
          .jammed_energy = vm["jammed-energy"].as<double>(), .final_compress_step = vm["final-compress-step"].as<double>(),
          .final_decompress_fraction = vm["final-decompress-fraction"].as<double>(), .final_cycle = vm["final-cycle"].as<bool>()};
}

/// The preparations of the paper's Methods (protocol/preparation.hpp): hard-sphere MC before
/// the search (i), and mechanical annealing by cyclic shear after it.
inline void add_preparation_options(po::options_description& desc) {
  desc.add_options()
      ("prepare", po::value<std::string>()->default_value("random"),
       "random (search from a random start at --phi, as the SI) | hard-spheres (HS MC at 0.363, rapid T = 0 compression to --quench-phi, search) | "
       "thermal (Methods i: HS MC at --hs-phi, LS compression to --until-pressure, search) | swap (Methods ii: LS to --phi-g, EDMD/swap-MC hybrid, search)")
      ("mc-sweeps", po::value<long>()->default_value(2000), "hard-spheres, thermal: MC sweeps at fixed step")
      ("quench-phi", po::value<double>()->default_value(0.60), "hard-spheres: rapid compression target")
      ("anneal-phi", po::value<double>(), "mechanical annealing at this phi > phi_J, then search phi_j")
      ("anneal-amplitude", po::value<double>()->default_value(0.07), "annealing: cyclic strain amplitude")
      ("anneal-dgamma", po::value<double>()->default_value(1e-3), "annealing: strain step")
      ("anneal-cycles", po::value<long>()->default_value(50), "annealing: cycle limit")
      ("output-annealed", po::value<std::string>(), "annealing: also write the annealed packing at --anneal-phi (before the phi_j search)");
}
inline jampack::preparation_parameters preparation_parameters_from(const po::variables_map& vm, const jampack::jamming_parameters& jp) {
  return {.sweeps = vm["mc-sweeps"].as<long>(), .quench_phi = vm["quench-phi"].as<double>(), .search = jp};
}
inline jampack::annealing_parameters annealing_parameters_from(const po::variables_map& vm, const jampack::jamming_parameters& jp) {
  return {.phi = vm["anneal-phi"].as<double>(), .amplitude = vm["anneal-amplitude"].as<double>(), .dgamma = vm["anneal-dgamma"].as<double>(),
          .max_cycles = vm["anneal-cycles"].as<long>(), .search = jp};
}

/// Checks the start and minimizer options before any work, with messages that name the option.
inline void check_start_and_minimizer(const po::variables_map& vm) {
  require<int>(vm, "N", [](int n) { return n >= 2; }, "a packing needs N >= 2");
  if (!vm.count("input")) check_memory_for(vm["N"].as<int>());
  require<double>(vm, "phi", in_unit_interval, "it must lie in (0, 1)");
  require<int>(vm, "dim", [](int d) { return d == 2 || d == 3; }, "choose 2 or 3");
  check_precision_and_potential(vm);
  require_name(vm, "sizes", [](const std::string& s) { return s == "mono" || s == "bd" || s == "pd"; },
               jampack::size_distribution_names);
  require_name(vm, "minimizer", jampack::is_minimizer_name, jampack::minimizer_names);
  require_name(vm, "criterion", [](const std::string& c) { return c == "max-force" || c == "balanced"; },
               "max-force or balanced");
  require<double>(vm, "ftol", [](double f) { return f > 0; }, "it must be > 0");
  require<long>(vm, "max-iterations", [](long m) { return m > 0; }, "it must be > 0");
  require<int>(vm, "eval-threads", [](int t) { return t >= 0; }, "it must be >= 0 (0: the serial kernel)");
}

/// Refuses a strain path of more than 1e8 AQS steps (--gamma-max or the cycles over --dgamma):
/// at a millisecond a step that is days of work, almost always a mistyped option.
inline void check_step_count(const po::variables_map& vm) {
  const double dgamma = vm["dgamma"].as<double>();
  const double path = vm.count("cyclic-amplitude") ? 4 * vm["cyclic-amplitude"].as<double>() * double(vm["cycles"].as<long>())
                                                   : vm["gamma-max"].as<double>();
  if (path / dgamma > 1e8)
    jampack::detail::throw_invalid("--dgamma ", dgamma, " takes ", path / dgamma, " steps over a strain of ", path,
                                   "; more than 1e8 steps is refused (a larger --dgamma or a shorter path)");
}

inline jampack::runtime_convergence convergence_from(const po::variables_map& vm) {
  return jampack::convergence_named(vm["criterion"].as<std::string>(), vm["ftol"].as<double>());
}

/// Calls body(minimizer) with the minimizer named by --minimizer, which prints a progress line
/// on stderr every 5 s of any minimization that runs longer (none with --quiet).
template <class Body>
int with_minimizer(const po::variables_map& vm, Body&& body) {
  const double every = vm["quiet"].as<bool>() ? std::numeric_limits<double>::infinity() : 5.0;
  jampack::progress_printer print(stderr, vm["ftol"].as<double>(), every, "minimize");
  return jampack::with_minimizer_named(vm["minimizer"].as<std::string>(), vm["max-iterations"].as<long>(), [&](auto& m) {
    auto reporting = jampack::with_progress(m, print);
    return body(reporting);
  });
}

/// The files --inputs names (a shell pattern, e.g. 'dir/*.data'), sorted; refused when none
/// matches.
inline std::vector<std::string> input_files(const po::variables_map& vm) {
  const auto pattern = vm["inputs"].as<std::string>();
  glob_t found{};
  const int rc = ::glob(pattern.c_str(), 0, nullptr, &found);
  std::vector<std::string> files(found.gl_pathv, found.gl_pathv + (rc == 0 ? found.gl_pathc : 0));
  ::globfree(&found);
  if (files.empty()) jampack::detail::throw_invalid("--inputs '", pattern, "' matches no file");
  std::sort(files.begin(), files.end());
  return files;
}

/// The start configuration in scalar S: the file named by --input (or the k-th of --inputs), or
/// a random packing of sample k (seed --seed + k).
template <class S>
jampack::configuration_record<S> start_record(const po::variables_map& vm, int k = 0) {
  if (vm.count("inputs")) return jampack::read_configuration<S>(input_files(vm).at(std::size_t(k)));
  if (vm.count("input")) return jampack::read_configuration<S>(vm["input"].as<std::string>());
  return jampack::random_record<S>(vm["dim"].as<int>(), vm["sizes"].as<std::string>(), vm["N"].as<int>(),
                                   S(vm["phi"].as<double>()), vm["seed"].as<std::uint64_t>() + std::uint64_t(k));
}

/// Dimension of the start: the file's header, or --dim.
inline int start_dimension(const po::variables_map& vm) {
  if (vm.count("inputs")) return jampack::configuration_dimension(input_files(vm).front());
  return vm.count("input") ? jampack::configuration_dimension(vm["input"].as<std::string>()) : vm["dim"].as<int>();
}

/// Refuses a force tolerance below the round-off floor of the scene at x
/// (observables/force_floor.hpp): the run could only end stalled. The message names the floor,
/// what makes it, and the longer scalar that would reach the tolerance.
template <class Scene, class X>
void check_reachable_tolerance(double ftol, Scene& scene, const X& x, bool overlapping_start = false) {
  using S = typename Scene::scalar_type;
  const auto f = overlapping_start ? jampack::force_floor_of_overlapping_start(scene, x) : jampack::force_floor(scene, x);
  if (!(ftol < double(f.floor))) return;
  const double ld_floor = double(f.floor) * double(std::numeric_limits<long double>::epsilon() / std::numeric_limits<S>::epsilon());
  std::ostringstream why;  // six digits: the figures a user types back
  why << "--ftol " << ftol << " is below the round-off floor " << double(f.floor) << " of this packing in "
      << jampack::scalar_name<S>() << " (" << f.factor << " x contact stiffness " << double(f.stiffness) << " x ulp "
      << double(f.box_ulp) << " of the box length " << double(scene.box().lengths().maxCoeff()) << "); choose --ftol >= "
      << double(f.floor);
  if (ld_floor < double(f.floor)) why << " or --precision long-double (floor " << ld_floor << ")";
  jampack::detail::throw_invalid(why.str());
}

/// Calls body(scene, x) with the fastest scene for the record (two size classes where the
/// diameters allow, scene/from_record.hpp), its positions, checked. `random_start`: the record is
/// a random start (overlapping everywhere), so a harmonic tolerance check needs no pair pass and
/// a tolerance below the floor is refused at once, at any N, before the neighbor list is built.
/// `ftol`: the tolerance to check against the floor (none: --ftol, where given).
template <int Dim, class S, class Pot, class Body>
int with_start_scene(const po::variables_map& vm, const jampack::configuration_record<S>& record, Body&& body,
                     bool random_start = false, std::optional<double> ftol = std::nullopt) {
  if (!ftol && vm.count("ftol")) ftol = vm["ftol"].as<double>();
  return jampack::with_record_scene<Dim, S, Pot>(record, S(vm["skin"].as<double>()), [&](auto scene) -> int {
    auto x = jampack::positions_of<Dim>(record);
    if (vm.count("eval-threads")) scene.set_evaluation_threads(vm["eval-threads"].as<int>());
    scene.check(x);
    if (ftol) check_reachable_tolerance(*ftol, scene, x, random_start);
    scene.check_distinct(x);  // also refuses coincident particles
    return body(scene, x);
  });
}

/// The summary lines of a steady-state analysis of the window gamma >= from (observables/series.hpp).
inline void steady_summary(const jampack::strain_series& series, double from, int dim) {
  const auto ss = series.steady(from);
  const std::string sk = dim == 3 ? "sigma_xz" : "sigma_xy";
  summary("stress_peak_gamma", ss.stress_peak.gamma);
  summary("stress_peak", ss.stress_peak.value);
  summary("mu_peak_gamma", ss.mu_peak.gamma);
  summary("mu_peak", ss.mu_peak.value);
  summary("steady_from", from);
  summary("steady_state", ss.reached() ? "reached" : "not_reached");
  // the window itself, reached or not: mean, block standard error, fitted drift across it
  const std::pair<std::string, jampack::steady_value> values[] = {
      {"phi", ss.phi}, {"pressure", ss.pressure}, {sk, ss.shear_stress}, {"mu", ss.mu}};
  for (const auto& [key, v] : values) {
    summary("window_" + key, v.mean);
    summary("window_" + key + "_sem", v.sem);
    summary("window_" + key + "_drift", v.drift);
  }
  if (!ss.reached()) return;
  for (const auto& [key, v] : values) {
    const std::string k = key == "phi" ? "phi_s" : key == "pressure" ? "pressure_s" : key == "mu" ? "mu_s" : key + "_s";
    summary(k, v.mean);
    summary(k + "_sem", v.sem);
  }
}

/// The summary lines of a cyclic shear run: cycles, the absorbing cycle (0: none), last return.
template <class Result>
void cyclic_summary(const Result& out) {
  summary("cycles", out.cycles);
  summary("absorbing_cycle", out.absorbing_cycle);
  summary("last_cycle_displacement", out.last_cycle_displacement);
}

/// key_mean and key_sem over samples (nothing for no samples).
inline void mean_summary(const std::string& key, const std::vector<double>& values) {
  if (values.empty()) return;
  const auto m = jampack::sample_mean(values);
  summary(key + "_mean", m.mean);
  summary(key + "_sem", m.sem);
}

/// The summary lines of the observables of one configuration.
template <class Snapshot>
void snapshot_summary(const Snapshot& s, int dim) {
  summary("energy_per_particle", s.energy_per_particle);
  summary("pressure", s.pressure);
  summary(dim == 3 ? "sigma_xz" : "sigma_xy", s.shear_stress);
  summary("mu", s.mu);
  summary("Z", s.contacts.z);
  summary("Z_NR", s.contacts.z_nr);
}

/// Writes the configuration (positions wrapped into the box) to `path`.
template <class Scene, class X>
void write_output(const std::string& path, const Scene& scene, X x) {
  jampack::wrap_into_box(scene.box(), x);
  jampack::write_configuration(path, jampack::make_record(scene.box(), scene.dispersity(), x));
}

/// Progress on stderr at most every few seconds.
class progress_line {
 public:
  explicit progress_line(double every_s = 5) : m_every(every_s), m_last(clock::now()), m_t0(m_last) {}
  template <class F>
  void maybe(F&& print) {
    const auto now = clock::now();
    if (std::chrono::duration<double>(now - m_last).count() >= m_every) {
      m_last = now;
      print(std::chrono::duration<double>(now - m_t0).count());
    }
  }
  double elapsed() const { return std::chrono::duration<double>(clock::now() - m_t0).count(); }

 private:
  using clock = std::chrono::steady_clock;
  double m_every;
  clock::time_point m_last, m_t0;
};

}  // namespace tools
