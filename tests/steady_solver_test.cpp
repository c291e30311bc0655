// The steady solver on the classic Wigley hull: the Kelvin pattern of the linear mode
// (wavelength, no upstream waves, no reflection from the downstream edge), the nonlinear
// iteration's convergence with sinkage and trim, and the refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "geometry/hydrostatics.hpp"
#include "geometry/wigley_hull.hpp"
#include "steady/steady_solver.hpp"

namespace seakeep {
namespace {

constexpr real g = 9.81;

struct WigleyCase {
  WigleyHull hull;
  SteadyProblem problem;
};

/// Classic Wigley, L = 1 m, B/L = 0.1, T/B = 1/1.6 (the ITTC hull), free to sink and trim
/// about its centre of buoyancy.
WigleyCase classic_wigley(real froude) {
  WigleyCase c{WigleyHull::classic(1.0, 0.1, 0.1 / 1.6, 0.05), {}};
  SteadyProblem& p = c.problem;
  p.hull_mesh.length_panels = 40;
  p.hull_mesh.girth_panels = 8;
  p.length_m = 1.0;
  p.speed_m_s = froude * std::sqrt(g * p.length_m);
  p.rho = 1000;
  p.g = g;
  const Hydrostatics h = compute_hydrostatics(c.hull.mesh({}, Waterline{}, p.hull_mesh).mesh);
  p.mass_kg = p.rho * h.volume_m3;
  p.centre_of_gravity_body_m = Vec3(h.centre_of_buoyancy_m.x(), 0, 0);
  p.reference_wetted_surface_m2 = h.wetted_surface_m2;
  return c;
}

SteadySolution solve(WigleyCase& c, SteadyOptions options) {
  c.problem.hull = &c.hull;
  return solve_steady(c.problem, options);
}

real max_abs_elevation(const SteadySolution& s) {
  real m = 0;
  for (const real z : s.elevation_m) m = std::max(m, std::abs(z));
  return m;
}

/// Wavelength along the row next to the centreline behind the stern, from its zero
/// crossings (linear interpolation between cell centres).
real centreline_wavelength_behind(const SteadySolution& s, real x_from, real x_to) {
  std::vector<real> crossings;
  for (int i = 0; i + 1 < s.grid.columns(); ++i) {
    const real xa = s.grid.centre(i, 0).x(), xb = s.grid.centre(i + 1, 0).x();
    if (xa < x_from || xb > x_to) continue;
    const real za = s.elevation_m[size_t(s.grid.cell(i, 0))];
    const real zb = s.elevation_m[size_t(s.grid.cell(i + 1, 0))];
    if ((za < 0) != (zb < 0)) crossings.push_back(xa + (xb - xa) * za / (za - zb));
  }
  if (crossings.size() < 3) return std::nan("");
  return 2 * (crossings.back() - crossings.front()) / real(crossings.size() - 1);
}

TEST(SteadySolver, KelvinPatternOfTheLinearModeHasTheKelvinWavelengthBehindTheHull) {
  WigleyCase c = classic_wigley(0.3);
  SteadyOptions options;
  options.mode = SteadyMode::linear;
  options.grid.behind_lengths = 2.0;  // three wavelengths to measure over
  const SteadySolution s = solve(c, options);
  ASSERT_TRUE(s.converged);
  const real lambda = kelvin_wavelength(c.problem.speed_m_s, g);
  // From 0.2 L behind the stern to 0.2 L before the downstream edge.
  const real measured = centreline_wavelength_behind(s, -0.5 - 2.0 + 0.2, -0.5 - 0.2);
  std::cout << "centreline wavelength behind the Wigley, Fn 0.3, linear: " << measured / lambda
            << " of 2 pi U^2/g (" << s.grid.columns() << " x " << s.grid.rows() << " cells)\n";
  EXPECT_NEAR(measured / lambda, 1.0, 0.03);
}

TEST(SteadySolver, NoWavesAheadOfTheBow) {
  WigleyCase c = classic_wigley(0.3);
  SteadyOptions options;
  options.mode = SteadyMode::linear;
  options.grid.ahead_lengths = 0.8;  // room to look 0.3 L and more ahead
  const SteadySolution s = solve(c, options);
  real ahead = 0;
  for (int i = 0; i < s.grid.columns(); ++i)
    for (int j = 0; j < s.grid.rows(); ++j)
      if (s.grid.centre(i, j).x() > 0.5 + 0.3)
        ahead = std::max(ahead, std::abs(s.elevation_m[size_t(s.grid.cell(i, j))]));
  std::cout << "max elevation more than 0.3 L ahead of the bow: " << ahead / max_abs_elevation(s)
            << " of the maximum\n";
  EXPECT_LT(ahead, 0.03 * max_abs_elevation(s));
}

TEST(SteadySolver, LengtheningTheDownstreamDomainLeavesTheNearFieldUnchanged) {
  WigleyCase c = classic_wigley(0.3);
  SteadyOptions options;
  options.mode = SteadyMode::linear;
  const SteadySolution base = solve(c, options);
  options.grid.behind_lengths *= 1.5;
  const SteadySolution longer = solve(c, options);
  // The same cells near the hull: the longer grid has extra columns at its downstream end.
  const int shift = longer.grid.columns() - base.grid.columns();
  ASSERT_GT(shift, 0);
  real change = 0, scale = 0;
  for (int i = 0; i < base.grid.columns(); ++i)
    for (int j = 0; j < base.grid.rows(); ++j) {
      const Vec2 p = base.grid.centre(i, j);
      if (p.x() < -0.5 - 0.2 || p.y() > 0.3) continue;
      const real a = base.elevation_m[size_t(base.grid.cell(i, j))];
      const real b = longer.elevation_m[size_t(longer.grid.cell(i + shift, j))];
      ASSERT_NEAR(longer.grid.centre(i + shift, j).x(), p.x(), 1e-9);
      change = std::max(change, std::abs(a - b));
      scale = std::max(scale, std::abs(a));
    }
  std::cout << "near-field change with the downstream domain 1.5 times longer: " << change / scale
            << " of the maximum; Cw " << base.wave_resistance_coefficient << " -> "
            << longer.wave_resistance_coefficient << "\n";
  EXPECT_LT(change, 0.02 * scale);
}

class NonlinearWigley : public ::testing::TestWithParam<real> {};

TEST_P(NonlinearWigley, ConvergesInAtMostTenStepsWithSinkageAndTrim) {
  const real froude = GetParam();
  WigleyCase c = classic_wigley(froude);
  const SteadySolution s = solve(c, SteadyOptions{});
  std::cout << "Fn " << froude << ": " << s.message << ", Cw " << s.wave_resistance_coefficient
            << ", sinkage/L " << s.dynamic_sinkage_m() << ", trim " << s.dynamic_trim_rad()
            << " rad; residuals";
  for (const auto& it : s.history) std::cout << ' ' << it.residual;
  std::cout << '\n';
  ASSERT_TRUE(s.converged) << s.message;
  EXPECT_LE(s.history.size(), 10u);
  EXPECT_LT(s.history.back().residual, 1e-3);
  // The Wigley sinks at these speeds (Bernoulli suction along the sides).
  EXPECT_GT(s.dynamic_sinkage_m(), 0.0);
  EXPECT_GT(s.wave_resistance_N, 0.0);
}

INSTANTIATE_TEST_SUITE_P(FroudeNumbers, NonlinearWigley, ::testing::Values(0.25, 0.30, 0.35));

TEST(SteadySolver, AFineGridConvergesAtFn040) {
  // Fn 0.40 on 25 cells per wavelength and 50 along the hull. With the old flow carried to
  // the new surface by a first-order Taylor step, and no outflow fade, this diverged at
  // step 3; taken where it was solved (docs/free-surface.md) it converges, to the default
  // grid's sinkage within 5 %. (The step limit and the outflow fade are needed on finer S-175 grids, too slow
  // for this suite; docs/free-surface.md gives the commands.)
  WigleyCase c = classic_wigley(0.40);
  SteadyOptions fine;
  fine.grid.points_per_wavelength = 25;
  fine.grid.cells_along_hull = 50;
  const SteadySolution s = solve(c, fine);
  const SteadySolution coarse = solve(c, SteadyOptions{});
  std::cout << "Fn 0.40, 25 cells per wavelength: " << s.message << " (Cw " << s.wave_resistance_coefficient
            << ", sinkage/L " << s.dynamic_sinkage_m() << "; default grid " << coarse.dynamic_sinkage_m() << ")\n";
  ASSERT_TRUE(s.converged) << s.message;
  EXPECT_LE(s.history.size(), 10u);
  EXPECT_NEAR(s.dynamic_sinkage_m(), coarse.dynamic_sinkage_m(), 0.05 * coarse.dynamic_sinkage_m());
}

TEST(SteadySolver, FixedAttitudeKeepsTheFloatingPositionAtRest) {
  WigleyCase c = classic_wigley(0.3);
  SteadyOptions options;
  options.free_attitude = false;
  options.max_iterations = 3;
  const SteadySolution s = solve(c, options);
  EXPECT_EQ(s.dynamic_sinkage_m(), 0.0);
  EXPECT_EQ(s.dynamic_trim_rad(), 0.0);
}

TEST(SteadySolver, RefusesZeroSpeed) {
  WigleyCase c = classic_wigley(0.3);
  c.problem.speed_m_s = 0;
  EXPECT_THROW(solve(c, SteadyOptions{}), std::invalid_argument);
}

TEST(SteadySolver, WarnsWhenTheGridIsTooCoarseForTheWavelength) {
  WigleyCase c = classic_wigley(0.3);
  SteadyOptions options;
  options.mode = SteadyMode::linear;
  options.grid.points_per_wavelength = 6;
  options.grid.cells_along_hull = 2;  // let the wavelength alone set the spacing
  const SteadySolution s = solve(c, options);
  ASSERT_FALSE(s.warnings.empty());
  EXPECT_NE(s.warnings.front().find("cells per Kelvin wavelength"), std::string::npos);
}

TEST(SteadySolver, ADivergingIterationIsReportedNotPassedOn) {
  // A very full Wigley (L/B = 4) at Fn 0.25: the bow wave steepens beyond what the
  // iteration can follow and the surface update explodes in the second step.
  WigleyCase c = classic_wigley(0.25);
  c.hull = WigleyHull::classic(1.0, 0.25, 0.25 / 1.6, 0.1);
  const Hydrostatics h = compute_hydrostatics(c.hull.mesh({}, Waterline{}, c.problem.hull_mesh).mesh);
  c.problem.mass_kg = c.problem.rho * h.volume_m3;
  c.problem.reference_wetted_surface_m2 = h.wetted_surface_m2;
  const SteadySolution s = solve(c, SteadyOptions{});
  EXPECT_FALSE(s.converged);
  EXPECT_NE(s.message.find("diverged"), std::string::npos) << s.message;
}

}  // namespace
}  // namespace seakeep
