#include "seakeeping/moved_steady_flow.hpp"

namespace seakeep {
namespace {

Vec3 disturbance_velocity(const Vec3& velocity, real speed_m_s) { return velocity + Vec3(speed_m_s, 0, 0); }

}  // namespace

Vec3 rigid_displacement(int mode, const Vec3& x) {
  if (mode < 3) return Vec3::Unit(mode);
  return Vec3::Unit(mode - 3).cross(x);
}

Mat3 rigid_displacement_gradient(int mode) {
  Mat3 s = Mat3::Zero();
  if (mode < 3) return s;
  // (e x x)_m = eps_mab e_a x_b, so d s_m / d x_b = eps_mab e_a: the cross-product matrix.
  for (int b = 0; b < 3; ++b) s.col(b) = Vec3::Unit(mode - 3).cross(Vec3::Unit(b));
  return s;
}

MovedSteadyFlowField moved_steady_flow_field(int mode, const Vec3& x, const Vec3& velocity, const Mat3& hessian,
                                             const ThirdDerivatives& third, real speed_m_s) {
  const Vec3 s = rigid_displacement(mode, x);
  const Mat3 S = rigid_displacement_gradient(mode);
  const Vec3 w = disturbance_velocity(velocity, speed_m_s);
  MovedSteadyFlowField f;
  f.value = s.dot(w);
  f.gradient = S.transpose() * w + hessian * s;
  const Mat3 sh = S.transpose() * hessian;
  for (int i = 0; i < 3; ++i)
    for (int l = 0; l < 3; ++l) {
      real t = 0;
      for (int m = 0; m < 3; ++m) t += s[m] * third[size_t(third_index(m, i, l))];
      f.hessian(i, l) = t + sh(i, l) + sh(l, i);
    }
  return f;
}

MovedSteadyFlowOnHull moved_steady_flow_on_hull(int mode, const Vec3& x, const Vec3& velocity, const Mat3& hessian,
                                                real speed_m_s) {
  const Vec3 s = rigid_displacement(mode, x);
  const Mat3 S = rigid_displacement_gradient(mode);
  const Vec3 w = disturbance_velocity(velocity, speed_m_s);
  return {s.dot(w), s.dot(hessian * velocity), (S * velocity).dot(w)};
}

}  // namespace seakeep
