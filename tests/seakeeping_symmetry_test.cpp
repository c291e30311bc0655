// The symmetric split (method.md sec. 4.5): an oblique-sea case solved on the whole
// domain, hull and free surface mirrored explicitly and no image sources, must agree with
// the two half-domain problems (y-even and y-odd parts, image sources of either sign) to
// 1e-6. Classic Wigley at Fn 0.3, 150 deg, a coarse grid, classical and full base flows;
// and the full base flow with every mode's radiation as the moved steady flow
// (RadiationSteadyFlow::moved_all_modes), whose surface forcing takes the steady flow's
// third derivatives, mirrored for the other side.
#include <gtest/gtest.h>

#include <iostream>

#include "motions/seakeeping_run.hpp"
#include "seakeeping/wave_loads.hpp"
#include "support/case_problem.hpp"

namespace seakeep {
namespace {

real relative_difference(const Vec6c& a, const Vec6c& b) { return (a - b).norm() / b.norm(); }

/// A coarse free surface, 6 cells per Kelvin wavelength.
SteadyOptions coarse_grid() {
  SteadyOptions steady;
  steady.grid.points_per_wavelength = 6;
  steady.grid.cells_along_hull = 10;
  steady.grid.side_lengths = 0.6;
  steady.grid.behind_lengths = 0.6;
  return steady;
}

void expect_split_equals_whole(Variant variant) {
  const testing::LoadedCase wigley = testing::load_case("examples/wigley_classic.yaml", 16, 4);
  const CaseModel& model = wigley.model;
  const SteadyProblem& problem = wigley.problem;
  const SteadyOptions steady = coarse_grid();
  SeakeepingOptions options;
  options.variants = {variant};
  options.headings_deg = {150};
  options.omegas_rad_s = {3.0 * std::sqrt(model.g() / model.length_m())};
  options.surge.enabled = false;
  const SeakeepingRun split = run_seakeeping(problem, steady, model.mass, options);
  options.whole_domain = true;
  const SeakeepingRun whole = run_seakeeping(problem, steady, model.mass, options);
  const MotionResult& s = *split.results.front().motions;
  const MotionResult& w = *whole.results.front().motions;
  real radiation = 0;
  for (int j = 0; j < 6; ++j)
    radiation = std::max(radiation, relative_difference(s.loads.radiation_force.col(j), w.loads.radiation_force.col(j)));
  const real exciting = relative_difference(s.loads.exciting_force(), w.loads.exciting_force());
  const real motion = relative_difference(s.motion_origin, w.motion_origin);
  std::cout << to_string(variant) << ": split vs whole domain (" << split.setups.front().hull_panels << " + "
            << split.setups.front().surface_points << " unknowns on the half): radiation force " << radiation
            << ", exciting force " << exciting << ", motions " << motion << " (relative)\n";
  EXPECT_LT(radiation, 1e-6);
  EXPECT_LT(exciting, 1e-6);
  EXPECT_LT(motion, 1e-6);
}

TEST(SeakeepingSymmetry, MovedSteadyFlowSplitEqualsWholeDomain) {
  const testing::LoadedCase wigley = testing::load_case("examples/wigley_classic.yaml", 16, 4);
  const SteadyOptions steady = coarse_grid();
  const SteadySolution solution = solve_steady(wigley.problem, steady);
  ASSERT_TRUE(solution.converged) << solution.message;
  UnsteadyDomain half = steady_domain(solution);
  half.radiation_steady_flow = RadiationSteadyFlow::moved_all_modes;
  const UnsteadyDomain whole = whole_domain(half);
  const IncidentWave wave{3.0 * std::sqrt(wigley.model.g() / wigley.model.length_m()), 150 * M_PI / 180, wigley.model.g()};
  const Vec3 propeller(-0.45 * wigley.model.length_m(), 0, -0.02 * wigley.model.length_m());
  const WaveLoads s = WaveLoadSolver(half, true, propeller).solve(wave);
  const WaveLoads w = WaveLoadSolver(whole, true, propeller).solve(wave);
  real radiation = 0;
  for (int j = 0; j < 6; ++j)
    radiation = std::max(radiation, relative_difference(s.radiation_force.col(j), w.radiation_force.col(j)));
  const real diffraction = relative_difference(s.diffraction_force, w.diffraction_force);
  std::cout << "full, moved steady flow in every mode: split vs whole domain: radiation force " << radiation
            << ", diffraction force " << diffraction << " (relative)\n";
  EXPECT_LT(radiation, 1e-6);
  EXPECT_LT(diffraction, 1e-6);
}

TEST(SeakeepingSymmetry, ClassicalSplitEqualsWholeDomain) { expect_split_equals_whole(Variant::classical); }
TEST(SeakeepingSymmetry, FullSplitEqualsWholeDomain) { expect_split_equals_whole(Variant::full); }

}  // namespace
}  // namespace seakeep
