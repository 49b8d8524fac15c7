// trace-annealing: where a mechanical annealing spends its force evaluations (issue 11 item 3).
// Reads a packing at its phi_J, compresses it to --phi in steps of 1e-4 and shears it
// cyclically (0 -> A -> 0 -> -A -> 0, dgamma 1e-3, A = 0.07: annealing_parameters' defaults)
// along cyclic_shear's path, as anneal_by_cyclic_shear does,
// writing one CSV row per minimization: stage, step, strain, evaluations, wall time, E/N, Z,
// Z_NR, the residual and the status. Two experiments on top of the protocol's own path:
//   --extrapolate-below u: start each strain step from the affine move plus the last step's
//     non-affine displacement scaled by the strain ratio, where that displacement's largest
//     component is below u (0: never, the protocol's path to the bit);
//   --dump-above n: write the configuration before each of the first four steps that took more
//     than n evaluations (dump_<step>.data), for trace-relaxation.
// The column evals_below is the evaluation at which E/N first fell below --note-below (-1:
// never): what a minimization stopped there, once the packing is unjammed, would have spent on
// the same step, measured without moving the path.
//
//   trace-annealing --input jammed.data --phi 0.653 --cycles 5 --csv anneal.csv

#include "cli.hpp"
#include "run_options.hpp"

#include <chrono>
#include <fstream>
#include <limits>
#include <type_traits>
#include <vector>

namespace {

using namespace jampack;

/// The inner policy, noting the evaluation at which E/N first fell below `floor` into *first
/// (reset it to -1 before each minimization).
template <class Inner>
struct noting_floor {
  Inner inner;
  double floor;
  long* first;
  double balance_threshold() const noexcept { return inner.balance_threshold(); }
  template <Objective O>
  bool operator()(const O& o) const {
    const auto n = o.particle_forces().cols();
    if (*first < 0 && o.value() < typename O::scalar_type(floor) * typename O::scalar_type(n)) *first = o.evaluations();
    return inner(o);
  }
};

struct trace_options {
  double phi, extrapolate_below, note_below;
  long cycles, dump_above;
};

/// A CSV writer for relax records, timing each minimization from the previous row.
class step_log {
 public:
  explicit step_log(const std::string& path) : m_out(path), m_t0(std::chrono::steady_clock::now()) {
    m_out.precision(10);
    m_out << "stage,step,gamma,phi,evals,wall_s,energy_pp,z,z_nr,max_force,status,evals_below\n";
  }
  template <class Rec>
  void write(const char* stage, const Rec& rec, long evals_below) {
    const auto t1 = std::chrono::steady_clock::now();
    m_out << stage << "," << rec.step << "," << double(rec.gamma) << "," << double(rec.observed.phi) << ","
          << rec.relaxation.force_evaluations << "," << std::chrono::duration<double>(t1 - m_t0).count() << ","
          << double(rec.observed.energy_per_particle) << "," << rec.observed.contacts.z << "," << rec.observed.contacts.z_nr
          << "," << double(rec.relaxation.max_force) << "," << to_string(rec.relaxation.status) << "," << evals_below << "\n";
    m_t0 = t1;
  }

 private:
  std::ofstream m_out;
  std::chrono::steady_clock::time_point m_t0;
};

/// The cyclic path of cyclic_shear, step by step, with the optional extrapolated start.
template <class Scene, class X, class M, class Conv>
long cycles_traced(Scene& scene, X& x, M& minimizer, const Conv& conv, long& noted, const trace_options& o, step_log& log) {
  using S = typename Scene::scalar_type;
  std::vector<S> path;
  const annealing_parameters p;  // the protocol's amplitude and strain step, from one place
  const S a = S(p.amplitude);
  detail::append_leg(path, S(0), a, p.dgamma);
  detail::append_leg(path, a, -a, p.dgamma);
  detail::append_leg(path, -a, S(0), p.dgamma);
  // buffers kept across steps (assignments reuse their storage); filled only where asked for
  const bool extrapolating = o.extrapolate_below > 0, dumping = o.dump_above < std::numeric_limits<long>::max();
  X u = X::Zero(x.rows(), x.cols()), before = u, affine = u;
  S last_step = 0;
  long k = 0, extrapolated = 0, evals = 0;
  int dumped = 0;
  const S gamma0 = scene.box().strain();
  for (long c = 1; c <= o.cycles; ++c)
    for (S g : path) {
      if (dumping) before = x;
      const S strain_before = scene.box().strain(), step = gamma0 + g - strain_before;
      affine_shear(scene.box(), x, step);
      if (extrapolating) {
        affine = x;
        if (last_step != 0 && u.cwiseAbs().maxCoeff() < S(o.extrapolate_below)) x += u * (step / last_step), ++extrapolated;
      }
      noted = -1;
      auto rec = relax(scene, x, minimizer, conv, constant_volume{});
      rec.step = ++k;
      evals += rec.relaxation.force_evaluations;
      log.write("cycle", rec, noted);
      if (dumping && rec.relaxation.force_evaluations > o.dump_above && dumped < 4) {
        auto at_start = scene;
        at_start.box().set_strain(strain_before);
        tools::write_output("dump_" + std::to_string(k) + ".data", at_start, before);
        tools::summary("dumped_step_" + std::to_string(k), double(step));
        ++dumped;
      }
      if (!rec.relaxation.converged()) {
        tools::summary("status", to_string(rec.relaxation.status));
        return evals;
      }
      if (extrapolating) u = x - affine;
      last_step = step;
    }
  tools::summary("extrapolated_steps", extrapolated);
  tools::summary("cycle_steps", k);
  return evals;
}

template <int Dim, class S, class Pot>
int trace(const tools::po::variables_map& vm, const trace_options& o) {
  auto record = read_configuration<S>(vm["input"].as<std::string>());
  return jampack::with_record_scene<Dim, S, Pot>(record, S(0.1), [&](auto scene) -> int {
    auto x = positions_of<Dim>(record);
    scene.check_distinct(x);
    step_log log(vm["csv"].as<std::string>());
    long noted = -1;
    const noting_floor conv{tools::convergence_from(vm), o.note_below, &noted};
    return tools::with_minimizer(vm, [&](auto& minimizer) -> int {
      const auto t0 = std::chrono::steady_clock::now();
      compression_state<S> cs;
      auto logged = [&](const auto& rec, const auto&, const auto&) {
        log.write("compress", rec, noted);
        noted = -1;
      };
      isotropic_compression(scene, x, minimizer, conv, S(o.phi), annealing_parameters{}.compress_step, logged, cs, null_observer{});
      tools::summary("compression_evals", cs.force_evaluations);
      tools::summary("cycle_evals", cycles_traced(scene, x, minimizer, conv, noted, o, log));
      tools::summary("wall_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      return 0;
    });
  });
}

}  // namespace

int main(int argc, char** argv) {
  return tools::guarded("trace-annealing", [&] {
    tools::po::options_description desc("Options");
    desc.add_options()("help,h", "show this help")
        ("input", tools::po::value<std::string>()->required(), "packing at its phi_J (3D, double)")
        ("phi", tools::po::value<double>()->default_value(0.653), "annealing density, above the input's")
        ("cycles", tools::po::value<long>()->default_value(5), "cycles of 0 -> 0.07 -> 0 -> -0.07 -> 0 (dgamma 1e-3)")
        ("extrapolate-below", tools::po::value<double>()->default_value(0), "extrapolate the non-affine displacement where its largest component is below this (0: never)")
        ("note-below", tools::po::value<double>()->default_value(1e-20), "column evals_below: the evaluation at which E/N first fell below this")
        ("dump-above", tools::po::value<long>()->default_value(0), "write the start of steps that took more evaluations than this (0: never)")
        ("csv", tools::po::value<std::string>()->required(), "one row a minimization");
    tools::add_minimizer_options(desc);
    tools::po::variables_map vm;
    if (!tools::parse(argc, argv, desc, vm, "trace-annealing: the cost of mechanical annealing, step by step")) return 0;
    trace_options o{vm["phi"].as<double>(), vm["extrapolate-below"].as<double>(), vm["note-below"].as<double>(), vm["cycles"].as<long>(),
                    vm["dump-above"].as<long>()};
    if (o.dump_above <= 0) o.dump_above = std::numeric_limits<long>::max();
    if (!(o.note_below >= 0)) detail::throw_invalid("--note-below is ", o.note_below, "; it must be >= 0");
    if (o.cycles < 1) detail::throw_invalid("--cycles is ", o.cycles, "; it must be >= 1");
    return tools::dispatch(3, "double", "harmonic", [&]<int Dim, class S, class Pot>() {
      if constexpr (Dim == 3 && std::is_same_v<S, double>) return trace<Dim, S, Pot>(vm, o);
      else return 1;
    });
  });
}
