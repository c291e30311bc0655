// The S-175 nonlinear steady solve at the paper's resolution (about 630 hull panels and
// 1430 free-surface cells on the half; method.md sec. 7), Fn 0.275, free sinkage and trim:
// wall time of the whole solve and its split per iteration (counters, seconds per step).
// Run: ./build/bench/steady_bench
#include <benchmark/benchmark.h>

#include <cmath>

#include "geometry/equilibrium.hpp"
#include "geometry/hydrostatics.hpp"
#include "geometry/offsets_hull.hpp"
#include "io/offsets_reader.hpp"
#include "steady/steady_solver.hpp"

namespace {

using namespace seakeep;

void S175NonlinearSteady(benchmark::State& state) {
  const OffsetsHull hull(
      read_offsets_csv(std::string(SEAKEEP_SOURCE_DIR) + "/examples/s175_offsets_seaway.csv"), 175.0, 9.5);
  SteadyProblem p;
  p.hull = &hull;
  p.hull_mesh.length_panels = int(state.range(0));
  p.hull_mesh.girth_panels = int(state.range(1));
  p.length_m = 175.0;
  p.rho = 1025;
  p.g = 9.81;
  p.speed_m_s = 0.275 * std::sqrt(p.g * p.length_m);
  const Hydrostatics at_draft = compute_hydrostatics(hull.mesh({}, Waterline{}, p.hull_mesh).mesh);
  p.mass_kg = p.rho * at_draft.volume_m3;
  p.centre_of_gravity_body_m = Vec3(-2.48, 0, 0.02);  // the example's loading (examples/s175.yaml)
  const Equilibrium rest = find_equilibrium(hull, p.hull_mesh, p.rho, p.g, p.mass_kg, p.centre_of_gravity_body_m);
  p.static_attitude = rest.attitude;
  p.reference_wetted_surface_m2 = rest.hydrostatics.wetted_surface_m2;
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
