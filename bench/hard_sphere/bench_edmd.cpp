// EDMD collisions per second against N (monodisperse 3D, phi = 0.40; N = 32000 also at 0.30 and
// 0.50) and swap-MC trial moves per second (PD, phi = 0.55). Counters: collisions/s (wall), crossings per collision, trials/s.
//
//   cmake --build build --target bench_edmd && build/bin/bench_edmd

#include <benchmark/benchmark.h>

#include <jampack/hard_sphere.hpp>

#include <map>
#include <tuple>
#include <memory>

using namespace jampack;

namespace {

// one equilibrated start per (N, phi), shared by the repetitions
const hard_sphere_system<3>& start(index_type n, double phi, bool pd = false) {
  static std::map<std::tuple<index_type, int, bool>, std::unique_ptr<hard_sphere_system<3>>> cache;
  auto& slot = cache[{n, int(phi * 1000), pd}];
  if (!slot) {
    random_start_parameters rp;
    rp.growth_rate = 1e-2;
    const auto d = pd ? paper_polydisperse<double>(n, 3).diameters() : std::vector<double>(static_cast<std::size_t>(n), 1.0);
    slot = std::make_unique<hard_sphere_system<3>>(random_hard_spheres<3>(d, phi, 1, rp));
    edmd<3> md(*slot, {});
    edmd_stop warm;
    warm.collisions = 5L * n;  // leave the LS state behind
    md.run(warm);
  }
  return *slot;
}

void BM_edmd_collisions(benchmark::State& state) {
  const auto n = static_cast<index_type>(state.range(0));
  const double phi = double(state.range(1)) / 100;
  auto sys = start(n, phi);
  edmd<3> md(sys, {});
  long collisions = 0, crossings = 0;
  double wall = 0;
  for (auto _ : state) {
    edmd_stop stop;
    stop.collisions = std::max<long>(200000, 2L * n);
    const auto r = md.run(stop);
    collisions += r.run.collisions;
    crossings += r.run.cell_crossings;
    wall += r.run.wall_seconds;
  }
  state.counters["collisions/s"] = benchmark::Counter(double(collisions), benchmark::Counter::kIsRate);  // per CPU second
  state.counters["wall_collisions/s"] = double(collisions) / wall;
  state.counters["crossings/collision"] = double(crossings) / double(collisions);
  state.counters["N"] = double(n);
}
BENCHMARK(BM_edmd_collisions)->ArgsProduct({{1000, 4000, 32000, 100000, 1000000}, {40}})->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_edmd_collisions)->ArgsProduct({{32000}, {30, 50}})->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_swap_mc_trials(benchmark::State& state) {
  const auto n = static_cast<index_type>(state.range(0));
  auto sys = start(n, 0.55, true);  // PD, as the paper swaps
  swap_mc_parameters p;
  swap_mc<3> mc(sys, p);
  long trials = 0;
  double wall = 0;
  for (auto _ : state) {
    const auto r = mc.run(20);
    trials += r.trials;
    wall += r.wall_seconds;
  }
  state.counters["trials/s"] = benchmark::Counter(double(trials), benchmark::Counter::kIsRate);
  state.counters["wall_trials/s"] = double(trials) / wall;
  state.counters["swap_acceptance"] = mc.statistics().swap_acceptance();
}
BENCHMARK(BM_swap_mc_trials)->Arg(4000)->Arg(32000)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
