// The classical variant's domain (uniform flow, flat surface, calm waterline): its
// free-surface cells start at the hull's calm waterline, and its radiation coefficients
// do not depend on where the grid is truncated at the side. Both failed once: the grid's
// inner edge was left on the centreline, so the first rows of cells lay inside the
// waterplane, and the S-175's coefficients swung by a factor of two or more (damping
// even negative) as the side edge moved, while the full variant's stayed put.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

#include "seakeeping/unsteady_domain.hpp"
#include "seakeeping/wave_loads.hpp"
#include "support/case_problem.hpp"

namespace seakeep {
namespace {

/// Half-breadth of the calm waterline at x, from the hull vertices on z = 0: the largest
/// y of the waterline vertices, interpolated between the stations that hold them.
real waterline_half_breadth(const PanelMesh& hull, real x) {
  std::map<real, real> y_at;
  for (Index i = 0; i < hull.panel_count(); ++i)
    for (int c = 0; c < 4; ++c) {
      const Vec3 v = hull.vertex(i, c);
      if (std::abs(v.z()) < 1e-9) y_at[v.x()] = std::max(y_at[v.x()], v.y());
    }
  if (y_at.empty() || x <= y_at.begin()->first || x >= y_at.rbegin()->first) return 0;
  const auto upper = y_at.upper_bound(x);
  const auto lower = std::prev(upper);
  const real t = (x - lower->first) / (upper->first - lower->first);
  return lower->second + t * (upper->second - lower->second);
}

TEST(ClassicalDomain, FreeSurfaceStartsAtTheCalmWaterline) {
  const testing::LoadedCase s175 = testing::load_case("examples/s175.yaml", 25, 10);
  SteadyOptions options;
  options.grid.points_per_wavelength = 10;
  const UnsteadyDomain d = classical_domain(s175.problem, options);
  int inside = 0;
  real deepest_m = 0;
  for (const Vec3& p : d.surface_points) {
    const real b = waterline_half_breadth(d.hull, p.x());
    if (p.y() < b - 1e-6) {
      ++inside;
      deepest_m = std::max(deepest_m, b - p.y());
    }
  }
  std::cout << "S-175 classical domain: " << d.surface_points.size() << " free-surface points, " << inside
            << " inside the calm waterline (deepest " << deepest_m << " m)\n";
  EXPECT_EQ(inside, 0);
}

struct HeaveAndPitch {
  real a33, b33, a55, b55;
};

/// Classical radiation coefficients of the S-175 (coarse grid) with the grid's side edge
/// `side_lengths` Lpp from the centreline, at omega_e sqrt(L/g) = each of `frequencies`.
std::vector<HeaveAndPitch> s175_classical(real side_lengths, const std::vector<real>& frequencies) {
  const testing::LoadedCase s175 = testing::load_case("examples/s175.yaml", 25, 10);
  const real U = s175.problem.speed_m_s, g = s175.problem.g, L = s175.problem.length_m;
  SteadyOptions options;
  options.grid.points_per_wavelength = 10;
  options.grid.cells_along_hull = 20;
  options.grid.side_lengths = side_lengths;
  WaveLoadSolver solver(classical_domain(s175.problem, options), false, Vec3(-L / 2, 0, -1));
  std::vector<HeaveAndPitch> out;
  for (const real nd : frequencies) {
    const real omega_e = nd / std::sqrt(L / g);
    // Head seas: omega_e = omega + omega^2 U / g, solved for the wave frequency.
    const real omega = (-1 + std::sqrt(1 + 4 * U / g * omega_e)) / (2 * U / g);
    const WaveLoads loads = solver.solve(IncidentWave{omega, pi, g});
    const complex f33 = loads.radiation_force(2, 2), f55 = loads.radiation_force(4, 4);
    out.push_back({f33.real() / (omega_e * omega_e), -f33.imag() / omega_e, f55.real() / (omega_e * omega_e),
                   -f55.imag() / omega_e});
  }
  return out;
}

TEST(ClassicalDomain, RadiationDoesNotDependOnTheSideEdge) {
  // tau 0.83-1.24: the waves lie in a wedge behind the ship, so moving the side edge
  // outward should change the coefficients less and less.
  const std::vector<real> frequencies{3.0, 3.5, 4.0, 4.5};
  const auto near = s175_classical(1.0, frequencies);
  const auto mid = s175_classical(1.5, frequencies);
  const auto far = s175_classical(2.0, frequencies);
  auto change = [](real a, real b) { return std::abs(b / a - 1); };
  real first = 0, second = 0;
  for (size_t k = 0; k < frequencies.size(); ++k) {
    EXPECT_GT(near[k].b33, 0);
    EXPECT_GT(near[k].b55, 0);
    for (auto [a, b, c] : {std::tuple{near[k].a33, mid[k].a33, far[k].a33}, {near[k].b33, mid[k].b33, far[k].b33},
                           {near[k].a55, mid[k].a55, far[k].a55}, {near[k].b55, mid[k].b55, far[k].b55}}) {
      first = std::max(first, change(a, b));
      second = std::max(second, change(b, c));
    }
  }
  std::cout << "S-175 classical A33, B33, A55, B55 at omega_e sqrt(L/g) 3-4.5: largest change "
            << 100 * first << " % (side edge 1 -> 1.5 L), " << 100 * second << " % (1.5 -> 2 L)\n";
  // Measured 4.6 % and 1.4 %; before the inner edge was set, factors of two and more.
  EXPECT_LT(first, 0.06);
  EXPECT_LT(second, 0.03);
  EXPECT_LT(second, first);
}

}  // namespace
}  // namespace seakeep
