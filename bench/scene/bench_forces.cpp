// One evaluation of energy + forces + virial for 3D BD harmonic spheres at phi = 0.66, against
// N, neighbor policy and scalar type. Counters, in plain numbers (nanoseconds of CPU time per
// evaluation, not rates; CPU time because the benchmark machine is shared): ns per particle,
// ns per contact (pair with r < D_ij), contacts per particle.

#include <benchmark/benchmark.h>

#include <ctime>
#include <jampack/jampack.hpp>

namespace {

using namespace jampack;

template <class S, class Nb>
Nb make_neighbors() {
  if constexpr (std::is_same_v<Nb, verlet_list<3, S>>) return Nb(S(0.1));
  else return Nb{};
}

template <class S, class Nb>
void BM_energy_forces_virial(benchmark::State& state) {
  const auto n = static_cast<index_type>(state.range(0));
  auto p = random_packing<lees_edwards_box<3, S>>(bidisperse<S>(n), n, S(0.66), 1);
  scene sc(harmonic<S>{}, p.sizes, p.box, make_neighbors<S, Nb>());
  positions_t<3, S> f(3, n);
  auto e = sc.evaluate(p.x, f);
  const std::clock_t t0 = std::clock();
  for (auto _ : state) {
    e = sc.evaluate(p.x, f);
    benchmark::DoNotOptimize(e);
    benchmark::DoNotOptimize(f.data());
  }
  const double ns = 1e9 * static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
  const double evals = static_cast<double>(state.iterations());
  state.counters["ns_per_particle"] = ns / (evals * n);
  state.counters["ns_per_contact"] = ns / (evals * static_cast<double>(e.contacts));
  state.counters["contacts_per_particle"] = static_cast<double>(e.contacts) / n;
}

BENCHMARK_TEMPLATE(BM_energy_forces_virial, double, verlet_list<3, double>)->RangeMultiplier(10)->Range(1000, 1000000)->Arg(2000);
BENCHMARK_TEMPLATE(BM_energy_forces_virial, long double, verlet_list<3, long double>)->Arg(2000);
BENCHMARK_TEMPLATE(BM_energy_forces_virial, double, cell_list<3>)->Arg(2000);
BENCHMARK_TEMPLATE(BM_energy_forces_virial, double, all_pairs)->Arg(2000);

}  // namespace

BENCHMARK_MAIN();
