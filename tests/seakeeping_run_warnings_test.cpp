// A seakeeping run passes on the free-surface grid's pre-solve findings: the steady grid's
// (which the steady solver keeps with its solution) for the variants on the steady flow,
// and the grid's own check for the classical variant, which has no steady solve. Once the
// run printed neither, so a grid far too coarse for the Kelvin wave went unmentioned on
// stderr and in summary.json. A finding that two grids share word for word is listed once.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include "motions/seakeeping_run.hpp"
#include "support/case_problem.hpp"

namespace seakeep {
namespace {

bool has_warning(const SeakeepingRun& run, const std::string& prefix, const std::string& text) {
  return std::any_of(run.warnings.begin(), run.warnings.end(), [&](const std::string& w) {
    return w.rfind(prefix, 0) == 0 && w.find(text) != std::string::npos;
  });
}

/// A free surface 0.6 L to the side and behind, 10 cells along the hull.
SteadyOptions small_domain() {
  SteadyOptions steady;
  steady.grid.cells_along_hull = 10;
  steady.grid.side_lengths = 0.6;
  steady.grid.behind_lengths = 0.6;
  return steady;
}

TEST(SeakeepingRunWarnings, TheGridChecksReachTheRun) {
  const testing::LoadedCase wigley = testing::load_case("examples/wigley_classic.yaml", 16, 4);
  SteadyOptions steady = small_domain();
  steady.grid.points_per_wavelength = 6;  // below the check's 10 cells per Kelvin wavelength
  SeakeepingOptions options;
  options.variants = {Variant::full, Variant::classical};
  options.headings_deg = {180};
  options.omegas_rad_s = {3.0 * std::sqrt(wigley.model.g() / wigley.model.length_m())};
  options.surge.enabled = false;
  const SeakeepingRun run = run_seakeeping(wigley.problem, steady, wigley.model.mass, options);
  for (const std::string& w : run.warnings) std::cout << "warning: " << w << "\n";
  // The classical variant's grid is the steady one on the calm waterline: the same finding,
  // listed once for both.
  EXPECT_TRUE(has_warning(run, "full variant, steady flow; classical variant, unsteady grid: ",
                          "cells per Kelvin wavelength"));
  EXPECT_EQ(std::count_if(run.warnings.begin(), run.warnings.end(),
                          [](const std::string& w) { return w.find("cells per Kelvin wavelength") != std::string::npos; }),
            1);
  // The unsteady resolution check finds the same for both variants: one line naming both.
  EXPECT_TRUE(has_warning(run, "full and classical variants: ", "shortest incident wave"));
  // The full variant's unsteady problem is on the steady grid: checked once, not twice.
  EXPECT_FALSE(has_warning(run, "full variant, unsteady grid: ", "cells per Kelvin wavelength"));
}

// Just above tau = 0.25 the variants on the steady flow are warned of (docs/validation.md
// sec. 5.4); the classical variant, which stays on the long-wave limit there, is not.
TEST(SeakeepingRunWarnings, NearCriticalTauIsWarnedOf) {
  const testing::LoadedCase wigley = testing::load_case("examples/wigley_classic.yaml", 16, 4);
  const SteadyOptions steady = small_domain();
  SeakeepingOptions options;
  options.variants = {Variant::full, Variant::classical};
  options.headings_deg = {180};
  // omega sqrt(L/g) 0.75 and 3.0 at Fn 0.3: tau 0.276 and 1.71.
  const real scale = std::sqrt(wigley.model.g() / wigley.model.length_m());
  options.omegas_rad_s = {0.75 * scale, 3.0 * scale};
  options.surge.enabled = false;
  SeakeepingRun run = run_seakeeping(wigley.problem, steady, wigley.model.mass, options);
  for (const std::string& w : run.warnings) std::cout << "warning: " << w << "\n";
  EXPECT_TRUE(has_warning(run, "full variant: ", "1 heading-frequency pair(s) with tau between 0.25 and 0.30"));
  EXPECT_FALSE(has_warning(run, "classical variant: ", "heading-frequency pair"));
  options.radiation_steady_flow = RadiationSteadyFlow::moved_all_modes;
  run = run_seakeeping(wigley.problem, steady, wigley.model.mass, options);
  EXPECT_FALSE(has_warning(run, "full variant: ", "heading-frequency pair"));
}

}  // namespace
}  // namespace seakeep
