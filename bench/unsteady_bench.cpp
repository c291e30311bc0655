// The per-frequency hot path of the seakeeping run at the S-175 example's resolution
// (630 hull panels, ~1300 free-surface points on the half, classical base flow, head seas):
// combining L0 + i w L1 - w^2 L2, as the system itself in fresh memory (a strided transpose
// of the stored parts, as the run did before) and, side by side, as its transpose, fresh or
// in the memory of the last factors as the run does now; the old combine with its
// factorisation; our factorisation alone; and a bare LAPACK zgetrf of a random matrix of the
// same size (the ratios docs/performance.md quotes).
#include <benchmark/benchmark.h>
#include <lapacke.h>

#include <cmath>
#include <random>
#include <utility>

#include "io/case_model.hpp"
#include "seakeeping/unsteady_operator.hpp"

namespace seakeep {
namespace {

const UnsteadyOperator& s175_operator() {
  static const UnsteadyOperator op = [] {
    const CaseModel model = build_case_model(read_case_file(std::string(SEAKEEP_SOURCE_DIR) + "/examples/s175.yaml"));
    const SteadyProblem problem = steady_problem_for(model, floating_position_at_rest(model));
    return assemble_unsteady_operator(classical_domain(problem, SteadyOptions{}), ImageSystem::symmetric_in_y());
  }();
  return op;
}

constexpr real omega_e = 1.0;  // rad/s, mid-range for the S-175

void BM_Combine(benchmark::State& state) {
  const UnsteadyOperator& op = s175_operator();
  for (auto _ : state) benchmark::DoNotOptimize(op.system(omega_e));
  state.counters["N"] = real(op.size());
}

void BM_CombineTransposed(benchmark::State& state) {
  const UnsteadyOperator& op = s175_operator();
  for (auto _ : state) benchmark::DoNotOptimize(op.system_transposed(omega_e));
  state.counters["N"] = real(op.size());
}

void BM_CombineTransposedInPlace(benchmark::State& state) {
  const UnsteadyOperator& op = s175_operator();
  ComplexMatrix t;
  for (auto _ : state) {
    op.system_transposed(omega_e, t);
    benchmark::DoNotOptimize(t.data());
  }
  state.counters["N"] = real(op.size());
}

void BM_CombineAndFactor(benchmark::State& state) {
  const UnsteadyOperator& op = s175_operator();
  for (auto _ : state) {
    ComplexDenseLu lu(op.system(omega_e));
    benchmark::DoNotOptimize(lu);
  }
  state.counters["N"] = real(op.size());
}

/// The factorisation alone, as the run's "factor" timer sees it: the transpose built
/// (untimed) in the memory of the last factors, as WaveLoadSolver does, then factored.
void BM_Factor(benchmark::State& state) {
  const UnsteadyOperator& op = s175_operator();
  ComplexMatrix memory;
  for (auto _ : state) {
    state.PauseTiming();
    op.system_transposed(omega_e, memory);
    state.ResumeTiming();
    ComplexDenseLu lu(std::move(memory), ComplexDenseLu::Given::transpose);
    benchmark::DoNotOptimize(lu);
    state.PauseTiming();
    memory = std::move(lu).release();
    state.ResumeTiming();
  }
  state.counters["N"] = real(op.size());
}

void BM_BareZgetrf(benchmark::State& state) {
  const Index n = s175_operator().size();
  std::mt19937 random(7);
  std::normal_distribution<real> normal;
  ComplexMatrix a(n, n);
  for (Index j = 0; j < n; ++j)
    for (Index i = 0; i < n; ++i) a(i, j) = complex(normal(random), normal(random));
  std::vector<int> pivots(static_cast<size_t>(n));
  for (auto _ : state) {
    state.PauseTiming();
    ComplexMatrix copy = a;
    state.ResumeTiming();
    LAPACKE_zgetrf(LAPACK_COL_MAJOR, int(n), int(n), reinterpret_cast<lapack_complex_double*>(copy.data()),
                   int(n), pivots.data());
    benchmark::DoNotOptimize(copy.data());
  }
  state.counters["N"] = real(n);
}

BENCHMARK(BM_Combine)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CombineTransposed)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CombineTransposedInPlace)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CombineAndFactor)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Factor)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BareZgetrf)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace seakeep
