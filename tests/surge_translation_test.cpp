// The zero-frequency surge problem on the double body (no free surface): moving the body
// along x moves its steady flow, so phi_1 = -d phi / dx solves the Neumann problem with the
// surge m-term m_1 = -(H n)_x, and on the hull V . grad phi_1 = -a_x (a = H V). This is the
// hull's part of the translation check of docs/validation.md sec. 5.3b, where the full
// problem misses it pointwise by 0.74-0.76 of a_x on the Wigley III.
//
// On the smooth ellipsoid 2:1:0.8 the discrete solution meets it and converges: 4.0, 2.5
// and 1.7 % of a_x (integrated in absolute value) on 216, 600 and 1536 panels of the
// quarter. On the double body of a classic Wigley hull (L/B 10, B/T 1.6) it misses by
// about half, 0.53 and 0.51 on 30 x 8 and 60 x 16 panels: the flow
// about its sharp stem and stern edges is singular, and its Hessian (so m_1 and a_x)
// converges nowhere near them. Only the ellipsoid is asserted; the Wigley's figure is
// printed.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "bem/double_body.hpp"
#include "bem/neumann_solver.hpp"
#include "geometry/wigley_hull.hpp"
#include "support/ellipsoid_mesh.hpp"

namespace seakeep {
namespace {

/// int |V . grad phi_1 + a_x| dS over int |a_x| dS, phi_1 solved from the double body's own
/// surge m-term (its default, off-surface extrapolated Hessian).
real surge_translation_miss(const PanelMesh& quarter_or_half, real speed_m_s) {
  const DoubleBodyFlow flow = solve_double_body(quarter_or_half, speed_m_s);
  const NeumannSolver solver(quarter_or_half, ImageSystem::double_body());
  DenseVector m1(solver.size());
  for (Index i = 0; i < solver.size(); ++i) m1(i) = flow.m_terms[size_t(i)](0);
  const DenseVector strengths = solver.solve(m1);
  real miss = 0, size = 0;
  for (Index i = 0; i < solver.size(); ++i) {
    const Influence phi = solver.evaluate(strengths, solver.collocation_points()[size_t(i)], {false, true, false, false}, i);
    const Vec3& v = flow.velocity[size_t(i)];
    const real a_x = (flow.hessian[size_t(i)] * v).x(), area = quarter_or_half.areas()[size_t(i)];
    miss += std::abs(v.dot(phi.gradient) + a_x) * area;
    size += std::abs(a_x) * area;
  }
  return miss / size;
}

TEST(SurgeTranslation, TheDoubleBodysSurgeProblemIsItsMovedFlowOnASmoothBody) {
  real last = 1;
  for (const int n : {12, 20, 32}) {
    const PanelMesh quarter =
        testing::ellipsoid_cube_mesh(Vec3(2.0, 1.0, 0.8), n, testing::EllipsoidPart::quarter_y_lower_z);
    const real miss = surge_translation_miss(quarter, 1.0);
    std::cout << "ellipsoid 2:1:0.8, " << quarter.panel_count() << " panels on the quarter: V . grad phi_1 misses -a_x by "
              << miss << " of a_x\n";
    EXPECT_LT(miss, 0.05);
    EXPECT_LT(miss, last);
    last = miss;
  }
  for (const int n : {30, 60}) {
    const WigleyHull hull = WigleyHull::classic(3.0, 0.3, 0.1875, 0.1);
    HullMeshOptions options;
    options.length_panels = n;
    options.girth_panels = 4 * n / 15;
    const PanelMesh half = wetted_part(hull.mesh({}, Waterline{}, options).mesh);
    std::cout << "classic Wigley double body, " << n << " x " << options.girth_panels
              << " panels: V . grad phi_1 misses -a_x by " << surge_translation_miss(half, 1.6275)
              << " of a_x (not asserted: the sharp ends)\n";
  }
}

}  // namespace
}  // namespace seakeep
