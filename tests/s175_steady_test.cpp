// The S-175 at Fn 0.275, nonlinear with free sinkage and trim, at about the paper's
// resolution (630 hull panels, ~1430 free-surface cells on the half): the iteration
// converges within ten steps (the paper: three). Sinkage and trim are printed next to the
// paper's computed 0.0025 Lpp and 0.00045 rad by the stern (method.md sec. 3); they are
// compared in docs/validation.md, not asserted (a computation, not an experiment).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "steady/steady_solver.hpp"
#include "support/case_problem.hpp"

namespace seakeep {
namespace {

TEST(S175Steady, NonlinearIterationConvergesWithinTenSteps) {
  // 35 x 18 = 630 hull panels (the paper's 631); mass and floating position from that mesh.
  const testing::LoadedCase s175 = testing::load_case("examples/s175.yaml", 35, 18);
  const SteadyProblem& p = s175.problem;
  SteadyOptions options;
  options.grid.points_per_wavelength = 16;

  const SteadySolution s = solve_steady(p, options);
  std::cout << "S-175 Fn " << s.froude() << ": " << s.message << " (" << s.hull_mesh.mesh.panel_count()
            << " hull panels, " << s.grid.size() << " free-surface cells); sinkage/Lpp "
            << s.dynamic_sinkage_m() / p.length_m << " (paper 0.0025), trim " << s.dynamic_trim_rad()
            << " rad bow down (paper -0.00045), Cw " << s.wave_resistance_coefficient << "; residuals";
  for (const auto& it : s.history) std::cout << ' ' << it.residual;
  std::cout << '\n';
  ASSERT_TRUE(s.converged) << s.message;
  EXPECT_LE(s.history.size(), 10u);
  EXPECT_GT(s.dynamic_sinkage_m(), 0.0);
}

// Held at the free-floating solution's own sinkage and trim, the ship must feel the same
// steady force: the same equations on the same grid. The S-175's waterline ends move with
// the attitude (its counter), so this fails if holding the ship also moves the
// free-surface grid's stations, which are laid out from the static floating position:
// the pitch moment was then 6.5e6 N m off on the example's grid (1.5e-4 W Lpp), and the
// held solves of the zero-frequency check (support/quasi_steady_stiffness.hpp) diverged
// on the fine grid.
TEST(S175Steady, HeldAtItsOwnAttitudeTheFreeFloatingSolutionIsReproduced) {
  const testing::LoadedCase s175 = testing::load_case("examples/s175.yaml", 25, 13);
  const SteadyProblem& p = s175.problem;
  SteadyOptions options;
  options.grid.points_per_wavelength = 10;
  options.tolerance = 1e-6;
  options.max_iterations = 40;
  const SteadySolution free = solve_steady(p, options);
  ASSERT_TRUE(free.converged) << free.message;
  options.free_attitude = false;
  options.held_attitude = free.attitude;
  const SteadySolution held = solve_steady(p, options);
  ASSERT_TRUE(held.converged) << held.message;
  EXPECT_EQ(held.dynamic_sinkage_m(), free.dynamic_sinkage_m());
  EXPECT_EQ(held.dynamic_trim_rad(), free.dynamic_trim_rad());
  const real scale = p.mass_kg * p.g * p.length_m;
  const real moment = std::abs(held.pitch_moment_N_m - free.pitch_moment_N_m) / scale;
  const real force = std::abs(held.pressure_force_N.z() - free.pressure_force_N.z()) / (p.mass_kg * p.g);
  std::cout << "S-175 held at its free-floating attitude: pitch moment differs by " << moment
            << " of W Lpp, vertical force by " << force << " of W\n";
  EXPECT_LT(moment, 1e-6);
  EXPECT_LT(force, 1e-6);
}

}  // namespace
}  // namespace seakeep
