// The unsteady free-surface grid of its own (SeakeepingOptions::surface_grid,
// steady_domain): the steady wave surface recovered from the steady flow by the dynamic
// condition, on the steady grid's own cells, against the elevation the steady iteration
// ended with; and a run whose unsteady grid has the steady grid's options against the run
// on the steady grid itself. Classic Wigley at Fn 0.3 on a coarse grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "motions/seakeeping_run.hpp"
#include "seakeeping/unsteady_domain.hpp"
#include "support/case_problem.hpp"

namespace seakeep {
namespace {

SteadyOptions coarse_steady() { return testing::coarse_wigley_steady_options(12); }

TEST(UnsteadyGrid, TheDynamicConditionGivesBackTheSteadySurface) {
  const testing::LoadedCase wigley = testing::load_case("examples/wigley_classic.yaml", 16, 4);
  const SteadyOptions options = coarse_steady();
  const SteadySolution steady = solve_steady(wigley.problem, options);
  ASSERT_TRUE(steady.converged) << steady.message;
  std::vector<Vec2> centres;
  for (int i = 0; i < steady.grid.columns(); ++i)
    for (int j = 0; j < steady.grid.rows(); ++j) centres.push_back(steady.grid.centre(i, j));
  const std::vector<real> zeta = steady_elevation_at(steady, centres);
  real largest = 0, difference = 0;
  for (size_t i = 0; i < zeta.size(); ++i) {
    largest = std::max(largest, std::abs(steady.elevation_m[i]));
    difference = std::max(difference, std::abs(zeta[i] - steady.elevation_m[i]));
  }
  std::cout << "steady surface from the dynamic condition on the steady cells: largest difference " << difference
            << " m against a largest elevation of " << largest << " m (" << steady.grid.size() << " cells, "
            << steady.history.size() << " steps, tolerance " << options.tolerance << " of the linear maximum)\n";
  // The iteration stops when a step moves the surface by less than the tolerance times the
  // linear maximum, and its last surface is one Newton step on the last flow's dynamic
  // condition; the recovered surface is that condition's root, so the two differ by the
  // square of a step below the tolerance (measured 3.7e-9 m).
  EXPECT_LT(difference, 0.01 * options.tolerance * largest);
}

TEST(UnsteadyGrid, AGridOfItsOwnWithTheSteadyOptionsChangesNothing) {
  const testing::LoadedCase wigley = testing::load_case("examples/wigley_classic.yaml", 16, 4);
  const CaseModel& model = wigley.model;
  const SteadyOptions steady = coarse_steady();
  SeakeepingOptions options;
  options.variants = {Variant::full, Variant::classical};
  options.headings_deg = {180};
  options.omegas_rad_s = {2.5 * std::sqrt(model.g() / model.length_m()), 3.0 * std::sqrt(model.g() / model.length_m())};
  const SeakeepingRun on_steady_grid = run_seakeeping(wigley.problem, steady, model.mass, options);
  options.surface_grid = steady.grid;
  const SeakeepingRun own_grid = run_seakeeping(wigley.problem, steady, model.mass, options);
  ASSERT_EQ(on_steady_grid.results.size(), own_grid.results.size());
  for (size_t r = 0; r < own_grid.results.size(); ++r) {
    const MotionResult& a = *on_steady_grid.results[r].motions;
    const MotionResult& b = *own_grid.results[r].motions;
    const real difference = (a.motion_origin - b.motion_origin).norm() / a.motion_origin.norm();
    std::cout << to_string(own_grid.results[r].variant) << ", omega " << own_grid.results[r].omega_rad_s
              << " rad/s: motions on the steady grid and on a grid of its own, relative difference " << difference
              << "\n";
    // Classical: the same grid on z = 0, so the same numbers. Full: the surface differs by
    // the test above's few nanometres (measured 1.5-3.3e-9).
    EXPECT_LT(difference, own_grid.results[r].variant == Variant::classical ? 1e-12 : 1e-6);
  }
  EXPECT_EQ(on_steady_grid.setups.front().surface_points, own_grid.setups.front().surface_points);
}

}  // namespace
}  // namespace seakeep
