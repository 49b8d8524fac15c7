// EDMD collisions per CPU second against N (monodisperse 3D, phi = 0.40) and against phi
// (N = 10000), on the default calendar and on the binary heap; swap-MC trial moves per second
// (PD, phi = 0.55). Counters: collisions/s and ns/collision (per CPU second of the timed
// loop), crossings and stale events per collision; trials/s.
//
//   cmake --build build --target bench_edmd && build/bin/bench_edmd
//
// The source also compiles against the headers of earlier commits (whose only calendar is the
// heap), so that scripts/bench_edmd_before_after.sh can run the code before and after a change
// on the same starts, back to back.

#include <benchmark/benchmark.h>

#include <jampack/hard_sphere.hpp>

#include <map>
#include <memory>
#include <tuple>

using namespace jampack;

namespace {

// one start per (N, phi, sizes), shared by the repetitions and by both calendars: random
// insertion, fast Lubachevsky-Stillinger growth to phi (rate 0.1 up to 0.45, 0.02 above),
// then 5 N collisions at fixed size to leave the LS state behind
const hard_sphere_system<3>& start(index_type n, double phi, bool pd = false) {
  static std::map<std::tuple<index_type, int, bool>, std::unique_ptr<hard_sphere_system<3>>> cache;
  auto& slot = cache[{n, int(phi * 1000 + 0.5), pd}];
  if (!slot) {
    random_start_parameters rp;
    rp.growth_rate = phi <= 0.45 ? 0.1 : 0.02;
    const auto d = pd ? paper_polydisperse<double>(n, 3).diameters() : std::vector<double>(static_cast<std::size_t>(n), 1.0);
    slot = std::make_unique<hard_sphere_system<3>>(random_hard_spheres<3>(d, phi, 1, rp));
    edmd<3, double, binary_heap_calendar<>> md(*slot, {});
    edmd_stop warm;
    warm.collisions = 5L * n;
    md.run(warm);
  }
  return *slot;
}

template <class Driver>
void BM_edmd(benchmark::State& state) {
  const auto n = static_cast<index_type>(state.range(0));
  const double phi = double(state.range(1)) / 100;
  auto sys = start(n, phi);
  Driver md(sys, {});
  long collisions = 0, crossings = 0, stale = 0;
  for (auto _ : state) {
    edmd_stop stop;
    stop.collisions = std::max<long>(400000, 2L * n);
    const auto r = md.run(stop);
    collisions += r.run.collisions;
    crossings += r.run.cell_crossings;
    stale += r.run.stale_events;
  }
  state.counters["collisions/s"] = benchmark::Counter(double(collisions), benchmark::Counter::kIsRate);  // per CPU second
  state.counters["ns/collision"] = benchmark::Counter(double(collisions), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["crossings/collision"] = double(crossings) / double(collisions);
  state.counters["stale/collision"] = double(stale) / double(collisions);
}

using edmd_default = edmd<3>;  // the bucket calendar where it exists
using edmd_heap = edmd<3, double, binary_heap_calendar<>>;

void against_n(benchmark::internal::Benchmark* b) {
  for (long n : {1000L, 10000L, 32000L, 100000L, 1000000L}) b->Args({n, 40});
}
void against_phi(benchmark::internal::Benchmark* b) {
  for (long phi : {30L, 45L, 50L}) b->Args({10000, phi});
}
BENCHMARK_TEMPLATE(BM_edmd, edmd_default)->Apply(against_n)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_TEMPLATE(BM_edmd, edmd_default)->Apply(against_phi)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_TEMPLATE(BM_edmd, edmd_heap)->Args({32000, 40})->Args({1000000, 40})->Unit(benchmark::kMillisecond)->Iterations(3);

// Args: N, 100 phi, neighbour list (1) or cells only (0): the two routes run the same chain
// (tests/hard_sphere/swap_mc.test.cpp), so their ratio is the list's speed-up alone.
void BM_swap_mc_trials(benchmark::State& state) {
  const auto n = static_cast<index_type>(state.range(0));
  auto sys = start(n, double(state.range(1)) / 100, true);  // PD, as the paper swaps
  swap_mc_parameters p;
  if (state.range(2) == 0) p.skin = 0;
  swap_mc<3> mc(sys, p);
  mc.adapt(20);
  mc.reset_statistics();
  long trials = 0;
  for (auto _ : state) trials += mc.run(20).trials;
  state.counters["trials/s"] = benchmark::Counter(double(trials), benchmark::Counter::kIsRate);
  state.counters["swap_acceptance"] = mc.statistics().swap_acceptance();
  state.counters["list_builds_per_sweep"] = double(mc.list_builds()) / (double(trials) / double(n));
}
BENCHMARK(BM_swap_mc_trials)->Args({4000, 55, 1})->Args({4000, 55, 0})->Args({4000, 58, 1})->Args({4000, 58, 0})
    ->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
