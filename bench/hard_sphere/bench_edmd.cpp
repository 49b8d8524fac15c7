// EDMD collisions per second against N (monodisperse, phi = 0.40 and 0.50, 3D) and swap-MC
// trial moves per second. Counters: collisions/s (wall), crossings per collision, trials/s.
//
//   cmake --build build --target bench_edmd && build/bin/bench_edmd

#include <benchmark/benchmark.h>

#include <jampack/hard_sphere.hpp>

#include <map>
#include <memory>

using namespace jampack;

namespace {

// one equilibrated start per (N, phi), shared by the repetitions
const hard_sphere_system<3>& start(index_type n, double phi) {
  static std::map<std::pair<index_type, int>, std::unique_ptr<hard_sphere_system<3>>> cache;
  auto& slot = cache[{n, int(phi * 1000)}];
  if (!slot) {
    random_start_parameters rp;
    rp.growth_rate = 1e-2;
    slot = std::make_unique<hard_sphere_system<3>>(random_hard_spheres<3>(std::vector<double>(static_cast<std::size_t>(n), 1.0), phi, 1, rp));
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
  state.counters["collisions/s"] = double(collisions) / wall;
  state.counters["crossings/collision"] = double(crossings) / double(collisions);
  state.counters["N"] = double(n);
}
BENCHMARK(BM_edmd_collisions)->ArgsProduct({{1000, 4000, 32000, 100000, 1000000}, {40}})->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_edmd_collisions)->ArgsProduct({{32000}, {30, 50}})->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_swap_mc_trials(benchmark::State& state) {
  const auto n = static_cast<index_type>(state.range(0));
  auto sys = start(n, 0.40);
  sys.diameters() = paper_polydisperse<double>(n, 3).diameters();
  // the PD diameters at the mono box: shrink to phi 0.40
  sys.scale_diameters(std::cbrt(0.40 / sys.packing_fraction()));
  swap_mc_parameters p;
  swap_mc<3> mc(sys, p);
  long trials = 0;
  double wall = 0;
  for (auto _ : state) {
    const auto r = mc.run(20);
    trials += r.trials;
    wall += r.wall_seconds;
  }
  state.counters["trials/s"] = double(trials) / wall;
}
BENCHMARK(BM_swap_mc_trials)->Arg(4000)->Arg(32000)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
