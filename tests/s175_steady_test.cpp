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

}  // namespace
}  // namespace seakeep
