// Time and force evaluations of one AQS strain step (dgamma = 1e-4, max force component below
// 1e-14) on a relaxed 3D BD harmonic packing (N = 2000, phi = 0.66), per minimizer, at constant
// volume and at constant pressure (P = 1e-3). Each benchmark iteration is the next strain step
// of one continuing run, so the figures average over elastic steps and plastic events.

#include <benchmark/benchmark.h>
#include <jampack/jampack.hpp>
#include <jampack/minimize/newton.hpp>

namespace {

using namespace jampack;
using scene_t = scene<harmonic<>, bidisperse<>, lees_edwards_box<3>, verlet_list<3>>;

struct relaxed_packing {
  scene_t scene;
  positions_t<3, double> x;
};

relaxed_packing make_packing(index_type n) {
  auto p = random_packing<lees_edwards_box<3>>(bidisperse<>(n), n, 0.66, 1);
  scene_t s(harmonic<>{}, p.sizes, p.box, verlet_list<3>(0.1));
  conjugate_gradient cg;
  relax(s, p.x, cg, max_force_below{1e-14});
  return {std::move(s), std::move(p.x)};
}

/// Newton-Raphson (Hessian factorized in double), continued by FIRE where it stalls: at
/// constant volume only (Newton does not polish enthalpies).
struct newton_then_fire : fallback_minimizer<newton, fire> {
  newton_then_fire() : fallback_minimizer<newton, fire>(newton{}, fire{}) {}
};

template <class Minimizer, class Ensemble>
void run_steps(benchmark::State& state, const Ensemble& ensemble, bool pressure) {
  const auto n = static_cast<index_type>(state.range(0));
  auto pk = make_packing(n);
  Minimizer m;
  const auto conv = all_of{max_force_below{1e-14}, pressure_within{pressure ? 1e-4 : 1e300}};
  if (pressure) relax(pk.scene, pk.x, m, conv, ensemble);
  long evals = 0, steps = 0, failed = 0, fallbacks = 0;
  double worst = 0;
  for (auto _ : state) {
    const double target = pk.scene.box().strain() + 1e-4;
    const auto rec = aqs_step(pk.scene, pk.x, m, conv, target, ensemble);
    evals += rec.relaxation.force_evaluations;
    worst = std::max(worst, double(rec.relaxation.max_force));
    failed += rec.relaxation.converged() ? 0 : 1;
    fallbacks += rec.relaxation.fallbacks;
    ++steps;
  }
  state.counters["evals_per_step"] = double(evals) / double(steps);
  state.counters["us_per_eval"] = benchmark::Counter(double(evals) * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["max_force"] = worst;
  state.counters["failed_steps"] = double(failed);
  state.counters["fallbacks"] = double(fallbacks);
}

template <class Minimizer>
void BM_aqs_step_constant_volume(benchmark::State& state) {
  run_steps<Minimizer>(state, constant_volume{}, false);
}
template <class Minimizer>
void BM_aqs_step_constant_pressure(benchmark::State& state) {
  run_steps<Minimizer>(state, constant_pressure<double>{1e-3}, true);
}

BENCHMARK_TEMPLATE(BM_aqs_step_constant_volume, conjugate_gradient)->Arg(2000)->Iterations(100)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_aqs_step_constant_volume, fire)->Arg(2000)->Iterations(100)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_aqs_step_constant_volume, fire2)->Arg(2000)->Iterations(100)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_aqs_step_constant_volume, newton_then_fire)->Arg(2000)->Iterations(10)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_aqs_step_constant_pressure, conjugate_gradient)->Arg(2000)->Iterations(50)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_aqs_step_constant_pressure, fire)->Arg(2000)->Iterations(50)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_aqs_step_constant_pressure, fire2)->Arg(2000)->Iterations(50)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
