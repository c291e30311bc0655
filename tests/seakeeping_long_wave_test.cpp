// Long waves (issue acceptance): the S-175 in head seas at omega sqrt(L/g) = 1.0
// (lambda/L about 6) follows the wave surface: heave/A and pitch/(kA) within 10 % of 1.
// Independent of the hydrodynamics in the limit; a check that forces, restoring, mass
// and the equations of motion fit together. Classical variant (no steady solve), a
// coarse grid.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "motions/seakeeping_run.hpp"
#include "support/case_problem.hpp"

namespace seakeep {
namespace {

TEST(SeakeepingLongWave, S175HeadSeasFollowsTheWave) {
  const testing::LoadedCase s175 = testing::load_case("examples/s175.yaml", 30, 10);
  const CaseModel& model = s175.model;
  const SteadyProblem& problem = s175.problem;
  SteadyOptions steady;
  steady.grid.points_per_wavelength = 8;
  SeakeepingOptions options;
  options.variants = {Variant::classical};
  options.headings_deg = {180};
  options.omegas_rad_s = {1.0 / std::sqrt(model.length_m() / model.g())};
  options.surge.enabled = false;
  const SeakeepingRun run = run_seakeeping(problem, steady, model.mass, options);
  ASSERT_EQ(run.results.size(), 1u);
  const FrequencyResult& r = run.results.front();
  ASSERT_TRUE(r.motions) << r.skipped_because;
  const real heave = std::abs(r.motions->motion_cog[2]);
  const real pitch = std::abs(r.motions->motion_cog[4]) / r.wavenumber;
  std::cout << "S-175 head seas, omega sqrt(L/g) 1.0, lambda/L " << 2 * pi / r.wavenumber / model.length_m()
            << ", tau " << r.tau << ": heave/A " << heave << ", pitch/kA " << pitch << " ("
            << run.setups.front().hull_panels << " hull panels, " << run.setups.front().surface_points
            << " free-surface points)\n";
  EXPECT_NEAR(heave, 1.0, 0.10);
  EXPECT_NEAR(pitch, 1.0, 0.10);
}

}  // namespace
}  // namespace seakeep
