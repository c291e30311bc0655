// The moved steady flow psi_j = s_j . grad phi_s (seakeeping/moved_steady_flow.hpp) on a
// steady flow built of point sources and the uniform stream, whose derivatives the kernel
// gives exactly:
// - psi's gradient and Hessian against central differences of psi itself;
// - -d psi_j / dn is the disturbance's part of the m-terms (bem/double_body.hpp), so that
//   with the stream's part it is the m-term of the whole flow;
// - the free-surface operator L0 applied to the heave psi_3 = d Phi / dz is -g B, the
//   identity the combined condition's z-derivative gives (d/dz of grad Phi . a_g).
#include <gtest/gtest.h>

#include <array>

#include "bem/double_body.hpp"
#include "kernels/point_source.hpp"
#include "seakeeping/moved_steady_flow.hpp"
#include "seakeeping/unsteady_free_surface_condition.hpp"
#include "steady/free_surface_condition.hpp"

namespace seakeep {
namespace {

constexpr real speed = 2.0, g = 9.81;

/// Phi = -U x + a few sources below and above the point of interest (a smooth field).
Influence steady_flow(const Vec3& x) {
  static const std::array<std::pair<Vec3, real>, 3> sources{
      {{Vec3(0.3, 0.1, -0.9), 1.7}, {Vec3(-0.4, -0.3, -1.2), -2.3}, {Vec3(0.1, 0.2, 1.1), 0.8}}};
  Influence f;
  for (const auto& [at, strength] : sources) {
    Influence s = point_source_influence(at, x, DerivativeSet::up_to(3));
    s *= strength;
    f += s;
  }
  f.potential -= speed * x.x();
  f.gradient.x() -= speed;
  return f;
}

MovedSteadyFlowField field_at(int mode, const Vec3& x) {
  const Influence f = steady_flow(x);
  return moved_steady_flow_field(mode, x, f.gradient, f.hessian, f.third, speed);
}

TEST(MovedSteadyFlow, DerivativesAreThoseOfPsi) {
  const Vec3 x(0.2, -0.1, 0.05);
  const real h = 1e-4;
  for (int mode = 0; mode < 6; ++mode) {
    const MovedSteadyFlowField f = field_at(mode, x);
    for (int i = 0; i < 3; ++i) {
      const Vec3 e = h * Vec3::Unit(i);
      const MovedSteadyFlowField plus = field_at(mode, x + e), minus = field_at(mode, x - e);
      EXPECT_NEAR(f.gradient[i], (plus.value - minus.value) / (2 * h), 1e-6) << "mode " << mode << ", d/dx" << i;
      for (int l = 0; l < 3; ++l)
        EXPECT_NEAR(f.hessian(i, l), (plus.gradient[l] - minus.gradient[l]) / (2 * h), 1e-6)
            << "mode " << mode << ", d2/dx" << i << "dx" << l;
    }
  }
}

TEST(MovedSteadyFlow, NormalDerivativeIsTheDisturbancesMTerm) {
  const Vec3 x(0.2, -0.1, -0.3);
  const Vec3 n = Vec3(0.3, -0.5, 0.8).normalized();
  const Influence f = steady_flow(x);
  const Vec6 whole = m_terms(x, n, f.gradient, f.hessian);
  const Vec6 stream = m_terms(x, n, Vec3(-speed, 0, 0), Mat3::Zero());
  for (int mode = 0; mode < 6; ++mode) {
    const real d_psi_dn = n.dot(field_at(mode, x).gradient);
    EXPECT_NEAR(-d_psi_dn, whole[mode] - stream[mode], 1e-12 * (1 + std::abs(whole[mode]))) << "mode " << mode;
  }
}

// The hull's parts: psi itself and V . grad psi = s . (H V) + (S V) . w.
TEST(MovedSteadyFlow, HullPartsAddUpToTheConvection) {
  const Vec3 x(0.2, -0.1, -0.3);
  const Influence f = steady_flow(x);
  for (int mode = 0; mode < 6; ++mode) {
    const MovedSteadyFlowField field = field_at(mode, x);
    const MovedSteadyFlowOnHull hull = moved_steady_flow_on_hull(mode, x, f.gradient, f.hessian, speed);
    EXPECT_NEAR(hull.value, field.value, 1e-14) << "mode " << mode;
    const real convection = f.gradient.dot(field.gradient);
    EXPECT_NEAR(hull.acceleration + hull.rotation, convection, 1e-12 * (1 + std::abs(convection))) << "mode " << mode;
    if (mode < 3) {
      EXPECT_EQ(hull.rotation, 0.0) << "mode " << mode;
    }
  }
}

TEST(MovedSteadyFlow, L0OfHeaveIsMinusGB) {
  const Vec3 x(0.2, -0.1, 0.02);
  const Influence f = steady_flow(x);
  FreeSurfaceBaseFlow base{f.gradient, f.hessian, 0, f.third};
  base.b = steady_b_coefficient(combined_condition_z_derivative(f.gradient, f.hessian, f.third, g), f.gradient,
                                f.hessian, g);
  const MovedSteadyFlowField heave = field_at(2, x);
  const real l0 = unsteady_free_surface_condition(base, g).parts(heave.value, heave.gradient, heave.hessian)[0];
  EXPECT_NEAR(l0, -g * base.b, 1e-12 * std::abs(g * base.b));
  EXPECT_GT(std::abs(base.b), 1e-3);  // not a trivially zero check
}

}  // namespace
}  // namespace seakeep
