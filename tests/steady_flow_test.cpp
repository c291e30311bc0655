// SteadyFlow, the value the seakeeping problem consumes: its derivatives are consistent
// with each other (finite differences one order down) and harmonic (Laplace's equation
// for the potential and each of its derivatives), at free-surface points and near the hull.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/hydrostatics.hpp"
#include "geometry/wigley_hull.hpp"
#include "steady/free_surface_condition.hpp"
#include "steady/steady_solver.hpp"

namespace seakeep {
namespace {

const SteadySolution& wigley_linear() {
  static const SteadySolution solution = [] {
    static const WigleyHull hull = WigleyHull::classic(1.0, 0.1, 0.1 / 1.6, 0.05);
    SteadyProblem p;
    p.hull = &hull;
    p.hull_mesh.length_panels = 24;
    p.hull_mesh.girth_panels = 6;
    p.length_m = 1.0;
    p.speed_m_s = 0.3 * std::sqrt(9.81);
    p.rho = 1000;
    p.g = 9.81;
    const Hydrostatics h = compute_hydrostatics(hull.mesh({}, Waterline{}, p.hull_mesh).mesh);
    p.mass_kg = p.rho * h.volume_m3;
    p.reference_wetted_surface_m2 = h.wetted_surface_m2;
    SteadyOptions options;
    options.mode = SteadyMode::linear;
    options.grid.points_per_wavelength = 10;
    return solve_steady(p, options);
  }();
  return solution;
}

/// Points where the seakeeping problem needs the flow: on the free surface near the bow
/// shoulder and behind the stern, and just off the hull's side.
std::vector<Vec3> probe_points() { return {{0.3, 0.12, 0.0}, {-0.7, 0.05, 0.0}, {0.1, 0.07, -0.02}}; }

TEST(SteadyFlow, DerivativesAgreeWithDifferencesOfTheOrderBelow) {
  const SteadyFlow& flow = *wigley_linear().flow;
  const real step = 1e-4;
  for (const Vec3& x : probe_points()) {
    const Influence f = flow.evaluate(x, DerivativeSet::up_to(3));
    for (int k = 0; k < 3; ++k) {
      Vec3 e = Vec3::Zero();
      e[k] = step;
      const Influence plus = flow.evaluate(x + e, DerivativeSet::up_to(2));
      const Influence minus = flow.evaluate(x - e, DerivativeSet::up_to(2));
      const real scale_1 = f.gradient.norm(), scale_2 = f.hessian.norm();
      EXPECT_NEAR((plus.potential - minus.potential) / (2 * step), f.gradient[k], 1e-6 * scale_1);
      const Vec3 d_gradient = (plus.gradient - minus.gradient) / (2 * step);
      EXPECT_LT((d_gradient - f.hessian.col(k)).norm(), 1e-5 * scale_2);
      const Mat3 d_hessian = (plus.hessian - minus.hessian) / (2 * step);
      real scale_3 = 0;
      for (const real t : f.third) scale_3 = std::max(scale_3, std::abs(t));
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          EXPECT_NEAR(d_hessian(i, j), f.third[size_t(third_index(i, j, k))], 1e-4 * scale_3)
              << "T_" << i << j << k << " at " << x.transpose();
    }
  }
}

TEST(SteadyFlow, PotentialAndItsDerivativesAreHarmonic) {
  const SteadyFlow& flow = *wigley_linear().flow;
  for (const Vec3& x : probe_points()) {
    const Influence f = flow.evaluate(x, DerivativeSet::up_to(3));
    EXPECT_LT(std::abs(f.hessian.trace()), 1e-8 * f.hessian.norm());
    real scale_3 = 0;
    for (const real t : f.third) scale_3 = std::max(scale_3, std::abs(t));
    for (int k = 0; k < 3; ++k) {
      const real laplacian = f.third[size_t(third_index(0, 0, k))] +
                             f.third[size_t(third_index(1, 1, k))] +
                             f.third[size_t(third_index(2, 2, k))];
      EXPECT_LT(std::abs(laplacian), 1e-5 * scale_3) << "d/dx_" << k << " of the Laplacian";
    }
  }
}

TEST(SteadyFlow, IncludesTheStream) {
  const SteadySolution& s = wigley_linear();
  // Far ahead and far to the side the flow is the stream (-U, 0, 0).
  const Influence f = s.flow->evaluate({3.0, 3.0, -1.0}, DerivativeSet::up_to(1));
  EXPECT_NEAR(f.gradient.x(), -s.problem.speed_m_s, 0.01 * s.problem.speed_m_s);
  EXPECT_NEAR(f.gradient.y(), 0.0, 0.01 * s.problem.speed_m_s);
}

}  // namespace
}  // namespace seakeep

namespace seakeep {
namespace {

// B of the unsteady free-surface condition needs d/dz of the combined condition
// grad Phi . a_g; the closed form from the third derivatives must agree with a central
// difference of the condition's value along z. Tolerance 1e-4 relative, as for the third
// derivatives above: the hull panels' are central differences of their Hessians (measured
// 2e-5).
TEST(SteadyFlow, CombinedConditionZDerivativeAgreesWithADifference) {
  const SteadyFlow& flow = *wigley_linear().flow;
  const real g = 9.81, step = 1e-4;
  for (const Vec3& x : probe_points()) {
    const Influence f = flow.evaluate(x, DerivativeSet::up_to(3));
    const Vec3 dz(0, 0, step);
    const Influence up = flow.evaluate(x + dz, DerivativeSet::up_to(2));
    const Influence down = flow.evaluate(x - dz, DerivativeSet::up_to(2));
    const real difference = (combined_condition_value(up.gradient, up.hessian, g) -
                             combined_condition_value(down.gradient, down.hessian, g)) /
                            (2 * step);
    const real closed_form = combined_condition_z_derivative(f.gradient, f.hessian, f.third, g);
    EXPECT_NEAR(closed_form, difference, 1e-4 * std::abs(difference)) << x.transpose();
  }
}

}  // namespace
}  // namespace seakeep
