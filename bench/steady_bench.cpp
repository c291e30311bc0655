// The S-175 nonlinear steady solve at the paper's resolution (about 630 hull panels and
// 1430 free-surface cells on the half; method.md sec. 7), Fn 0.275, free sinkage and trim:
// wall time of the whole solve and its split per iteration (counters, seconds per step).
// Run: ./build/bench/steady_bench
#include <benchmark/benchmark.h>

#include <cmath>

#include "io/case_model.hpp"

namespace {

using namespace seakeep;

void S175NonlinearSteady(benchmark::State& state) {
  // The example case (hull, loading, speed) at the benchmark's panelling.
  CaseFile spec = read_case_file(std::string(SEAKEEP_SOURCE_DIR) + "/examples/s175.yaml");
  spec.hull_mesh.length_panels = int(state.range(0));
  spec.hull_mesh.girth_panels = int(state.range(1));
  const CaseModel model = build_case_model(spec);
  const SteadyProblem p = steady_problem_for(model, floating_position_at_rest(model));
  SteadyOptions options;
  options.grid.points_per_wavelength = real(state.range(2));

  SteadySolution s;
  for (auto _ : state) s = solve_steady(p, options);
  real regrid = 0, assembly = 0, lu = 0, evaluation = 0;
  for (const SteadyIteration& it : s.history) {
    regrid += it.regrid_s;
    assembly += it.assembly_s;
    lu += it.factorisation_s;
    evaluation += it.evaluation_s;
  }
  const real steps = real(s.history.size());
  state.counters["hull_panels"] = real(s.hull_mesh.mesh.panel_count());
  state.counters["surface_cells"] = real(s.grid.size());
  state.counters["iterations"] = steps;
  state.counters["converged"] = s.converged ? 1 : 0;
  state.counters["regrid_s_per_step"] = regrid / steps;
  state.counters["assembly_s_per_step"] = assembly / steps;
  state.counters["lu_s_per_step"] = lu / steps;
  state.counters["evaluation_s_per_step"] = evaluation / steps;
}

// 35 x 18 = 630 hull panels (plus the transom cap), 16 cells per wavelength: ~1400 cells.
BENCHMARK(S175NonlinearSteady)->Args({35, 18, 16})->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
