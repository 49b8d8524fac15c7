// One evaluation of energy + forces + virial for 3D BD harmonic spheres at phi = 0.66, against
// N, neighbor policy and scalar type. Counters: ns per particle and per contact pair.

#include <benchmark/benchmark.h>
#include <jampack/jampack.hpp>

namespace {

using namespace jampack;

template <class S, class Nb>
void BM_energy_forces_virial(benchmark::State& state) {
  const auto n = static_cast<index_type>(state.range(0));
  auto p = random_packing<lees_edwards_box<3, S>>(bidisperse<S>(n), n, S(0.66), 1);
  Nb nb = [] {
    if constexpr (std::is_same_v<Nb, verlet_list<3, S>>) return Nb(S(0.1));
    else return Nb{};
  }();
  scene sc(harmonic<S>{}, p.sizes, p.box, std::move(nb));
  positions_t<3, S> f(3, n);
  auto e = sc.evaluate(p.x, f);
  for (auto _ : state) {
    e = sc.evaluate(p.x, f);
    benchmark::DoNotOptimize(e);
    benchmark::DoNotOptimize(f.data());
  }
  const double evals = static_cast<double>(state.iterations());
  state.counters["ns_per_particle"] = benchmark::Counter(evals * n * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["ns_per_contact"] = benchmark::Counter(evals * e.contacts * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["contacts_per_particle"] = double(e.contacts) / n;
}

BENCHMARK_TEMPLATE(BM_energy_forces_virial, double, verlet_list<3, double>)->RangeMultiplier(10)->Range(1000, 1000000)->Arg(2000);
BENCHMARK_TEMPLATE(BM_energy_forces_virial, long double, verlet_list<3, long double>)->Arg(2000);
BENCHMARK_TEMPLATE(BM_energy_forces_virial, double, cell_list<3>)->Arg(2000);
BENCHMARK_TEMPLATE(BM_energy_forces_virial, double, all_pairs)->Arg(2000);

}  // namespace

BENCHMARK_MAIN();
