// One evaluation of energy + forces + virial for 3D BD harmonic spheres (1.0 / 1.4, 50:50) at
// phi = 0.66 (bench/support/packings.hpp), against N, packing (relaxed by FIRE, or random and
// unrelaxed), neighbor policy, scalar type and loop (the packed kernel, or the generic loop).
// Also the Verlet rebuild and the skin trade-off: evaluation cost against FIRE steps with
// rebuilds, and (model/...) the PD model and the Hertzian and power-law potentials against BD
// harmonic at N = 2000, and threads inside one evaluation (threaded/..., timed by the wall
// clock).
//
// Counters are plain numbers computed from the CPU time of the timed loop (std::clock: the
// benchmark machine is shared, and wall time counts the time other jobs hold the core):
//   ns_per_particle   nanoseconds per evaluation per particle
//   ns_per_contact    nanoseconds per evaluation per pair with r < D_ij
//   contacts_per_particle, list_pairs_per_particle (Verlet half list, skin included),
//   slots_per_particle (packed rows: list pairs plus padding).
// The label names the loop that ran: avx512, avx2 or scalar (packed kernel), or generic.
//
//   cmake -S . -B build -DJAMPACK_NATIVE=ON && cmake --build build --target benchmarks
//   build/bin/bench_forces --benchmark_filter=relaxed --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true       (one line; see the _min rows)

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <string>
#include <vector>

#include "support/packings.hpp"

namespace {

using namespace jampack;

enum packing_kind { relaxed_packing, random_packing_kind };

template <class S>
jb::packing<S> make_packing(packing_kind kind, index_type n) {
  return kind == relaxed_packing ? jb::relaxed_bd<S>(n) : jb::random_bd<S>(n);
}

template <class S, class Nb>
Nb make_neighbors(double skin) {
  if constexpr (std::is_same_v<Nb, verlet_list<3, S>>) return Nb(S(skin));
  else return Nb{};
}

struct cpu_timer {
  std::clock_t t0 = std::clock();
  double ns() const { return 1e9 * static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC; }
};

template <class Scene>
void set_counters(benchmark::State& state, const Scene& sc, double ns, index_type n, index_type contacts) {
  const double evals = static_cast<double>(state.iterations());
  state.counters["ns_per_particle"] = ns / (evals * n);
  state.counters["ns_per_contact"] = ns / (evals * static_cast<double>(contacts));
  state.counters["contacts_per_particle"] = static_cast<double>(contacts) / n;
  if constexpr (requires { sc.neighbors().pair_count(); })
    state.counters["list_pairs_per_particle"] = static_cast<double>(sc.neighbors().pair_count()) / n;
  if constexpr (Scene::packed_kernel)
    state.counters["slots_per_particle"] = static_cast<double>(sc.neighbors().packed().slot_count()) / n;
}

/// Times energy + forces + virial of scene sc at x and sets the counters; `Generic` forces the
/// generic loop (scene::compute_generic).
template <bool Generic, class Scene, class X>
void time_evaluations(benchmark::State& state, Scene& sc, const X& x) {
  const auto n = static_cast<index_type>(x.cols());
  X f(3, n);
  auto once = [&] {
    if constexpr (Generic) return sc.template compute_generic<want_all>(x, &f);
    else return sc.evaluate(x, f);
  };
  auto e = once();
  const cpu_timer t;
  for (auto _ : state) {
    e = once();
    benchmark::DoNotOptimize(e);
    benchmark::DoNotOptimize(f.data());
  }
  set_counters(state, sc, t.ns(), n, e.contacts);
  state.SetLabel(Generic ? "generic" : Scene::kernel_name());
}

/// BD harmonic: energy + forces + virial; `Generic` forces the generic loop.
template <class S, class Nb, packing_kind Kind, bool Generic = false>
void BM_evaluate(benchmark::State& state) {
  const auto n = static_cast<index_type>(state.range(0));
  const double skin = state.range(1) / 1000.0;
  auto p = make_packing<S>(Kind, n);
  scene sc(harmonic<S>{}, p.sizes, p.box, make_neighbors<S, Nb>(skin));
  time_evaluations<Generic>(state, sc, p.x);
}

/// Threads inside one evaluation (scene::set_evaluation_threads) on the relaxed BD packing,
/// skin 0.1: range(1) threads on full rows, or 0 for the serial half-list kernel. Timed by the
/// wall clock (CPU time would add up the threads), so ns_per_particle here is wall time per
/// evaluation per particle, for every row alike; compare the rows of one run.
void BM_threaded(benchmark::State& state) {
  const auto n = static_cast<index_type>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  auto p = jb::relaxed_bd<double>(n);
  scene sc(harmonic<double>{}, p.sizes, p.box, verlet_list<3, double>(0.1));
  sc.set_evaluation_threads(threads);
  positions_t<3, double> f(3, n);
  auto e = sc.evaluate(p.x, f);
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    e = sc.evaluate(p.x, f);
    benchmark::DoNotOptimize(e);
    benchmark::DoNotOptimize(f.data());
  }
  const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
  set_counters(state, sc, ns, n, e.contacts);
  state.counters["threads"] = threads;
  state.SetLabel(std::string(decltype(sc)::kernel_name()) + (threads > 0 ? " full rows" : " half list"));
}

/// Size models and potentials side by side at N = 2000, skin 0.1, on relaxed packings: the BD
/// packing (harmonic, Hertzian, power law at alpha 2.7 and 7/2: the same pairs, other formulas)
/// and the PD one (relaxed harmonic PD: per-particle diameters).
/// `Pot` names the potential by a type with a static make().
enum class sizes_model { bd, pd };
template <sizes_model Sizes, class Pot, bool Generic = false>
void BM_model(benchmark::State& state) {
  const index_type n = 2000;
  auto run = [&](const auto& p) {
    scene sc(Pot::make(), p.sizes, p.box, verlet_list<3>(0.1));
    time_evaluations<Generic>(state, sc, p.x);
  };
  if constexpr (Sizes == sizes_model::bd) run(jb::relaxed_bd<double>(n));
  else run(jb::relaxed_pd(n));
}

/// A Verlet rebuild: the cell grid, the half list, and (for the packed kernel) its layout and
/// the first load of the rows; ns per particle.
template <packing_kind Kind>
void BM_verlet_rebuild(benchmark::State& state) {
  const auto n = static_cast<index_type>(state.range(0));
  const double skin = state.range(1) / 1000.0;
  auto p = make_packing<double>(Kind, n);
  scene sc(harmonic<>{}, p.sizes, p.box, verlet_list<3>(skin));
  auto e = sc.energy(p.x);
  const cpu_timer t;
  for (auto _ : state) {
    sc.neighbors().invalidate();
    e = sc.energy(p.x);
    benchmark::DoNotOptimize(e);
  }
  const double ns = t.ns();
  // the energy pass itself, measured apart, is subtracted
  const cpu_timer t2;
  for (int k = 0; k < 20; ++k) benchmark::DoNotOptimize(e = sc.energy(p.x));
  const double pass = t2.ns() / 20;
  state.counters["ns_per_particle"] = (ns / static_cast<double>(state.iterations()) - pass) / n;
  state.counters["list_pairs_per_particle"] = static_cast<double>(sc.neighbors().pair_count()) / n;
}

/// The skin trade-off: 2000 FIRE steps from the random packing (N = 2000), rebuilds included.
void BM_fire_steps(benchmark::State& state) {
  const index_type n = 2000;
  const double skin = state.range(0) / 1000.0;
  long steps = 0, builds = 0;
  double ns = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto p = jb::random_bd<double>(n);
    scene sc(harmonic<>{}, p.sizes, p.box, verlet_list<3>(skin));
    energy_objective obj(sc, p.x);
    fire_parameters fp;
    fp.max_iterations = 2000;
    state.ResumeTiming();
    const cpu_timer t;
    const auto res = fire(fp).minimize(obj, max_force_below{1e-14});
    ns += t.ns();
    steps += res.iterations;
    builds += sc.neighbors().builds();
  }
  state.counters["ns_per_particle_step"] = ns / (static_cast<double>(steps) * n);
  state.counters["steps_per_build"] = static_cast<double>(steps) / static_cast<double>(builds);
}

constexpr int skin_default = 100;  // 0.1 in thousandths

// With --benchmark_repetitions, also report the fastest repetition: on a shared machine the
// other jobs only ever add time.
double fastest(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

void sizes_relaxed(benchmark::internal::Benchmark* b) {
  for (long n : {1000L, 2000L, 8000L, 64000L, 216000L, 1000000L}) b->Args({n, skin_default});
}
void sizes_random(benchmark::internal::Benchmark* b) {
  for (long n : {1000L, 2000L, 10000L, 100000L, 1000000L}) b->Args({n, skin_default});
}

// the headline: packed kernel on relaxed packings, N = 1e3 .. 1e6
BENCHMARK_TEMPLATE(BM_evaluate, double, verlet_list<3, double>, relaxed_packing)->Name("relaxed/verlet/double")->Apply(sizes_relaxed)->ComputeStatistics("min", fastest);
BENCHMARK_TEMPLATE(BM_evaluate, double, verlet_list<3, double>, random_packing_kind)->Name("random/verlet/double")->Apply(sizes_random)->ComputeStatistics("min", fastest);
// threads inside one evaluation: 0 (serial half list), 1 and 2 threads on full rows
BENCHMARK(BM_threaded)->Name("threaded/relaxed")->ArgsProduct({{2000, 8000, 64000, 1000000}, {0, 1, 2}})->UseRealTime()->ComputeStatistics("min", fastest);
// what the packed kernel buys: the generic loop on the same lists
BENCHMARK_TEMPLATE(BM_evaluate, double, verlet_list<3, double>, relaxed_packing, true)->Name("relaxed/verlet/double/generic")->Args({2000, skin_default})->Args({1000000, skin_default})->ComputeStatistics("min", fastest);
BENCHMARK_TEMPLATE(BM_evaluate, double, verlet_list<3, double>, random_packing_kind, true)->Name("random/verlet/double/generic")->Args({2000, skin_default})->Args({1000000, skin_default})->ComputeStatistics("min", fastest);
// double against long double (the generic loop: long double has no packed kernel)
BENCHMARK_TEMPLATE(BM_evaluate, long double, verlet_list<3, long double>, relaxed_packing)->Name("relaxed/verlet/long_double")->Args({2000, skin_default})->ComputeStatistics("min", fastest);
BENCHMARK_TEMPLATE(BM_evaluate, long double, verlet_list<3, long double>, random_packing_kind)->Name("random/verlet/long_double")->Args({2000, skin_default})->ComputeStatistics("min", fastest);
// neighbor policies: all pairs, cell list rebuilt every evaluation, Verlet list
BENCHMARK_TEMPLATE(BM_evaluate, double, cell_list<3>, relaxed_packing)->Name("relaxed/cell_list/double")->Args({2000, 0})->ComputeStatistics("min", fastest);
BENCHMARK_TEMPLATE(BM_evaluate, double, all_pairs, relaxed_packing)->Name("relaxed/all_pairs/double")->Args({2000, 0})->ComputeStatistics("min", fastest);
// skin: list length against rebuild frequency
BENCHMARK_TEMPLATE(BM_evaluate, double, verlet_list<3, double>, relaxed_packing)->Name("relaxed/verlet/double/skin")->Args({2000, 0})->Args({2000, 25})->Args({2000, 50})->Args({2000, 200})->Args({2000, 300})->ComputeStatistics("min", fastest);
BENCHMARK_TEMPLATE(BM_verlet_rebuild, relaxed_packing)->Name("relaxed/verlet_rebuild")->Args({2000, 0})->Args({2000, 50})->Args({2000, skin_default})->Args({2000, 200})->Args({1000000, skin_default})->ComputeStatistics("min", fastest);
// size models and potentials against harmonic BD, N = 2000 (packed kernel, then generic loop)
struct harmonic_pot {
  static harmonic<> make() { return {}; }
};
struct hertzian_pot {
  static hertzian<> make() { return {}; }
};
struct power_law_pot {  // a run-time exponent: one pow per pair
  static power_law<> make() { return {1.0, 2.7}; }
};
struct power_law_7_2_pot {  // alpha = 7/2 fixed at compile time: products and one square root
  static half_integer_power_law<double, 7> make() { return {}; }
};
#define JAMPACK_BENCH_MODEL(sizes, pot)                                                                       \
  BENCHMARK_TEMPLATE(BM_model, sizes_model::sizes, pot##_pot)->Name("model/" #sizes "/" #pot)->ComputeStatistics("min", fastest); \
  BENCHMARK_TEMPLATE(BM_model, sizes_model::sizes, pot##_pot, true)                                          \
      ->Name("model/" #sizes "/" #pot "/generic")                                                             \
      ->ComputeStatistics("min", fastest)
JAMPACK_BENCH_MODEL(bd, harmonic);
JAMPACK_BENCH_MODEL(pd, harmonic);
JAMPACK_BENCH_MODEL(bd, hertzian);
JAMPACK_BENCH_MODEL(pd, hertzian);
JAMPACK_BENCH_MODEL(bd, power_law);
JAMPACK_BENCH_MODEL(pd, power_law);
JAMPACK_BENCH_MODEL(bd, power_law_7_2);
BENCHMARK(BM_fire_steps)->Name("fire_steps/skin")->Arg(0)->Arg(25)->Arg(50)->Arg(100)->Arg(200)->Arg(300)->Iterations(3)->Unit(benchmark::kMillisecond)->ComputeStatistics("min", fastest);

}  // namespace

BENCHMARK_MAIN();
