// The parts of a Newton step (minimize/newton.hpp) on the relaxed 3D BD harmonic packing
// (phi = 0.66, FIRE to max |f| < 1e-14): assembling the sparse Hessian, its double LDL^T
// factorization (Eigen's SimplicialLDLT, AMD ordering), one solve, and one force evaluation for
// scale; then the whole polish of the double minimum in long double to 1e-17.

#include <benchmark/benchmark.h>
#include <jampack/jampack.hpp>
#include <jampack/minimize/newton.hpp>

#include <Eigen/SparseCholesky>

namespace {

using namespace jampack;
template <class S>
using scene_t = scene<harmonic<S>, bidisperse<S>, lees_edwards_box<3, S>, verlet_list<3, S>>;

template <class S>
struct relaxed_packing {
  scene_t<S> scene;
  positions_t<3, S> x;
};

template <class S>
relaxed_packing<S> make_packing(index_type n) {
  auto d = random_packing<lees_edwards_box<3>>(bidisperse<>(n), n, 0.66, 1);
  scene_t<double> sd(harmonic<>{}, d.sizes, d.box, verlet_list<3>(0.1));
  relax(sd, d.x, fire(), max_force_below{1e-14});
  auto p = random_packing<lees_edwards_box<3, S>>(bidisperse<S>(n), n, S(0.66), 1);
  scene_t<S> s(harmonic<S>{}, p.sizes, p.box, verlet_list<3, S>(S(0.1)));
  return {std::move(s), d.x.template cast<S>()};
}

Eigen::SparseMatrix<double> shifted(const Eigen::SparseMatrix<double>& h) {
  Eigen::SparseMatrix<double> id(h.rows(), h.cols());
  id.setIdentity();
  return h + 1e-12 * h.diagonal().cwiseAbs().mean() * id;
}

void BM_hessian_assembly(benchmark::State& state) {
  auto pk = make_packing<double>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(hessian(pk.scene, pk.x).h.nonZeros());
}

void BM_hessian_ldlt_factorization(benchmark::State& state) {
  auto pk = make_packing<double>(state.range(0));
  const auto h = shifted(hessian(pk.scene, pk.x).h);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  ldlt.analyzePattern(h);
  for (auto _ : state) {
    ldlt.factorize(h);
    benchmark::DoNotOptimize(ldlt.vectorD().data());
  }
  state.counters["nnz_H"] = double(h.nonZeros());
  state.counters["nnz_L"] = double(ldlt.matrixL().nestedExpression().nonZeros());
}

void BM_hessian_ldlt_analysis(benchmark::State& state) {
  auto pk = make_packing<double>(state.range(0));
  const auto h = shifted(hessian(pk.scene, pk.x).h);
  for (auto _ : state) {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
    ldlt.analyzePattern(h);
    benchmark::DoNotOptimize(&ldlt);
  }
}

void BM_hessian_ldlt_solve(benchmark::State& state) {
  auto pk = make_packing<double>(state.range(0));
  const auto h = shifted(hessian(pk.scene, pk.x).h);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(h);
  const Eigen::VectorXd f = Eigen::VectorXd::Random(h.rows());
  for (auto _ : state) benchmark::DoNotOptimize(ldlt.solve(f).eval().data());
}

void BM_force_evaluation(benchmark::State& state) {
  auto pk = make_packing<double>(state.range(0));
  positions_t<3, double> f(3, pk.x.cols());
  for (auto _ : state) benchmark::DoNotOptimize(pk.scene.template compute<want_energy | want_forces>(pk.x, &f).energy);
}

void BM_newton_polish_long_double(benchmark::State& state) {
  const auto start = make_packing<long double>(state.range(0));
  long evals = 0, runs = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto pk = start;
    state.ResumeTiming();
    const auto r = relax(pk.scene, pk.x, newton(), max_force_below{1e-17});
    if (!r.relaxation.converged()) state.SkipWithError("Newton polish did not converge");
    evals += r.relaxation.force_evaluations;
    ++runs;
  }
  state.counters["evals"] = double(evals) / double(runs);
}

BENCHMARK(BM_force_evaluation)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_hessian_assembly)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_hessian_ldlt_analysis)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_hessian_ldlt_factorization)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_hessian_ldlt_solve)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_newton_polish_long_double)->Arg(2000)->Iterations(5)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
