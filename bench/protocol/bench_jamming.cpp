// Wall time and force evaluations of one jamming-density search (the SI protocol: dphi 5e-4
// halving below dphi_min = 1e-6, jammed when E/N > 1e-16, final cycle) on a 3D BD harmonic
// packing from a random start quenched to phi = 0.60, per minimizer, max force below 1e-14.
// One search per benchmark run (Iterations(1)): N = 500 takes about a minute, N = 2000 several.
// BM_jamming_search_cheap_final_cycle: FIRE with the cheaper final cycle of docs/performance.md
// (compression steps 1e-4, decompression steps half the extrapolated distance to phi_J).
//   build/bin/bench_jamming --benchmark_filter=/500
//   build/bin/bench_jamming --benchmark_filter=/2000       (long)

#include <benchmark/benchmark.h>
#include <jampack/jampack.hpp>

namespace {

using namespace jampack;
using scene_t = scene<harmonic<>, bidisperse<>, lees_edwards_box<3>, verlet_list<3>>;

template <class Minimizer>
void run_search(benchmark::State& state, const jamming_parameters& jp) {
  const auto n = static_cast<index_type>(state.range(0));
  jamming_result<double> r;
  for (auto _ : state) {
    state.PauseTiming();
    auto p = random_packing<lees_edwards_box<3>>(bidisperse<>(n), n, 0.60, 1);
    scene_t s(harmonic<>{}, p.sizes, p.box, verlet_list<3>(0.1));
    Minimizer m;
    const max_force_below conv{1e-14};
    rapid_quench(s, p.x, m, conv, 0.60);
    state.ResumeTiming();
    r = jamming_search(s, p.x, m, conv, jp);
  }
  state.counters["phi_J"] = r.phi_j;
  state.counters["minimizations"] = double(r.minimizations);
  state.counters["force_evals"] = double(r.force_evaluations);
  state.counters["failed_minimizations"] = double(r.failed_minimizations);
  state.counters["converged"] = r.status == jamming_status::converged ? 1 : 0;
  state.SetLabel(scene_t::kernel_name());
}

template <class Minimizer>
void BM_jamming_search(benchmark::State& state) {
  run_search<Minimizer>(state, jamming_parameters{});
}

void BM_jamming_search_cheap_final_cycle(benchmark::State& state) {
  run_search<fire>(state, jamming_parameters{.final_compress_step = 1e-4, .final_decompress_fraction = 0.5});
}

BENCHMARK_TEMPLATE(BM_jamming_search, fire)->Arg(500)->Arg(2000)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_TEMPLATE(BM_jamming_search, fire2)->Arg(500)->Arg(2000)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_TEMPLATE(BM_jamming_search, conjugate_gradient)->Arg(500)->Arg(2000)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_jamming_search_cheap_final_cycle)->Arg(500)->Arg(2000)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
