// The zero-frequency surge and sway problems on the double body (no free surface): moving
// the body along x or y moves its steady flow, so phi_j = -d phi / dx_j solves the Neumann
// problem with the m-term m_j = -(H n)_j, and on the hull V . grad phi_j = -a_j (a = H V).
// This is the hull's part of the translation check of docs/validation.md sec. 5.3b: solved
// with the hull Hessian's m-terms (RadiationSteadyFlow::hull_hessian) the full problem misses
// it on the Wigley III, which is why the run takes the moved steady flow instead
// (translation_invariance_test).
//
// On the smooth ellipsoid 2:1:0.8 the discrete solution meets it and converges: surge 4.0,
// 2.5 and 1.7 % of a_x (integrated in absolute value), sway 6.4, 3.0 and 1.4 % of a_y, on
// 216, 600 and 1536 panels of the quarter. On the double body of a classic Wigley hull
// (L/B 10, B/T 1.6) it misses by 0.53 and 0.51 in surge and 0.95 and 0.83 in sway on
// 30 x 8 and 60 x 16 panels: the flow about its sharp stem, stern and keel edges is
// singular, and its Hessian (so m_j and a_j) converges nowhere near them. Only the
// ellipsoid is asserted; the Wigley's figures are printed.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "bem/double_body.hpp"
#include "bem/neumann_solver.hpp"
#include "geometry/wigley_hull.hpp"
#include "support/ellipsoid_mesh.hpp"

namespace seakeep {
namespace {

constexpr int surge = 0, sway = 1;

/// int |V . grad phi_j + a_j| dS over int |a_j| dS, phi_j (j surge or sway) solved from the
/// double body's own m-term (its default, off-surface extrapolated Hessian); sway is odd in y.
real translation_miss(const PanelMesh& quarter_or_half, real speed_m_s, int mode) {
  const DoubleBodyFlow flow = solve_double_body(quarter_or_half, speed_m_s);
  const NeumannSolver solver(quarter_or_half, ImageSystem::double_body(mode == sway ? -1 : +1));
  DenseVector m1(solver.size());
  for (Index i = 0; i < solver.size(); ++i) m1(i) = flow.m_terms[size_t(i)](mode);
  const DenseVector strengths = solver.solve(m1);
  real miss = 0, size = 0;
  for (Index i = 0; i < solver.size(); ++i) {
    const Influence phi = solver.evaluate(strengths, solver.collocation_points()[size_t(i)], {false, true, false, false}, i);
    const Vec3& v = flow.velocity[size_t(i)];
    const real a_j = (flow.hessian[size_t(i)] * v)(mode), area = quarter_or_half.areas()[size_t(i)];
    miss += std::abs(v.dot(phi.gradient) + a_j) * area;
    size += std::abs(a_j) * area;
  }
  return miss / size;
}

TEST(SurgeTranslation, TheDoubleBodysSurgeAndSwayProblemsAreItsMovedFlowOnASmoothBody) {
  real last_surge = 1, last_sway = 1;
  for (const int n : {12, 20, 32}) {
    const PanelMesh quarter =
        testing::ellipsoid_cube_mesh(Vec3(2.0, 1.0, 0.8), n, testing::EllipsoidPart::quarter_y_lower_z);
    const real surge_miss = translation_miss(quarter, 1.0, surge), sway_miss = translation_miss(quarter, 1.0, sway);
    std::cout << "ellipsoid 2:1:0.8, " << quarter.panel_count() << " panels on the quarter: V . grad phi_j misses -a_j by "
              << surge_miss << " of a_x (surge), " << sway_miss << " of a_y (sway)\n";
    EXPECT_LT(surge_miss, 0.05);
    EXPECT_LT(surge_miss, last_surge);
    EXPECT_LT(sway_miss, 0.07);
    EXPECT_LT(sway_miss, last_sway);
    last_surge = surge_miss;
    last_sway = sway_miss;
  }
  for (const int n : {30, 60}) {
    const WigleyHull hull = WigleyHull::classic(3.0, 0.3, 0.1875, 0.1);
    HullMeshOptions options;
    options.length_panels = n;
    options.girth_panels = 4 * n / 15;
    const PanelMesh half = wetted_part(hull.mesh({}, Waterline{}, options).mesh);
    std::cout << "classic Wigley double body, " << n << " x " << options.girth_panels
              << " panels: V . grad phi_j misses -a_j by " << translation_miss(half, 1.6275, surge) << " of a_x (surge), "
              << translation_miss(half, 1.6275, sway) << " of a_y (sway; not asserted: the sharp edges)\n";
  }
}

}  // namespace
}  // namespace seakeep
