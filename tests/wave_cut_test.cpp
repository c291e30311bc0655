// The wave-cut resistance (steady/wave_cut.hpp): the momentum of the wave pattern behind
// the classic Wigley at Fn 0.3 against the pressure integral over the hull, and the
// agreement between planes that linear theory makes exact.
#include <gtest/gtest.h>

#include <iostream>

#include "steady/steady_solver.hpp"
#include "steady/wave_cut.hpp"
#include "support/case_problem.hpp"

namespace seakeep {
namespace {

TEST(WaveCut, MomentumBehindTheWigleyMatchesThePressureResistance) {
  const testing::LoadedCase wigley = testing::load_case("examples/wigley_classic.yaml");
  const SteadySolution s = solve_steady(wigley.problem, SteadyOptions{});
  ASSERT_TRUE(s.converged) << s.message;
  const WakeCutResistance cut = wave_resistance_from_wake_cuts(s);
  // The ρ g ζ²/2 term alone swings with the plane's phase in the transverse wave; the
  // kinetic term takes it up (in 2-D exactly).
  real elevation_min = 1e300, elevation_max = 0;
  for (const WaveCutResistance& plane : cut.planes) {
    elevation_min = std::min(elevation_min, plane.elevation_part_N);
    elevation_max = std::max(elevation_max, plane.elevation_part_N);
  }
  const real spread = (cut.max_N() - cut.min_N()) / cut.mean_N;
  const real elevation_spread = (elevation_max - elevation_min) / cut.mean_N;
  std::cout << "Wigley Fn 0.3, nonlinear: pressure R_w " << s.wave_resistance_N << " N, wave cut "
            << cut.mean_N << " N (" << cut.mean_N / s.wave_resistance_N << " of it) over " << cut.planes.size()
            << " planes x = " << cut.planes.front().x_cut_m << " to " << cut.planes.back().x_cut_m
            << " m, spread " << spread
            << " of the mean (the elevation term alone: " << elevation_spread << ")\n";
  EXPECT_NEAR(cut.mean_N, s.wave_resistance_N, 0.2 * s.wave_resistance_N);
  EXPECT_LT(spread, 0.1);
  EXPECT_GT(elevation_spread, 3 * spread);  // the kinetic term matters: the check can fail
}

TEST(WaveCut, RefusesAPlaneOutsideTheWake) {
  const testing::LoadedCase wigley = testing::load_case("examples/wigley_classic.yaml");
  SteadyOptions linear;
  linear.mode = SteadyMode::linear;
  const SteadySolution s = solve_steady(wigley.problem, linear);
  EXPECT_THROW(wave_resistance_from_transverse_cut(s, 0.0), std::invalid_argument);  // midship
  EXPECT_THROW(wave_resistance_from_transverse_cut(s, -100.0), std::invalid_argument);  // beyond the grid
}

}  // namespace
}  // namespace seakeep
