#include "seakeeping/unsteady_free_surface_condition.hpp"

namespace seakeep {

UnsteadyFreeSurfaceCondition unsteady_free_surface_condition(const FreeSurfaceBaseFlow& base, real g) {
  const Vec3& v = base.velocity;
  const Vec3 a = base.hessian * v;
  UnsteadyFreeSurfaceCondition c;
  c.second = v * v.transpose();
  c.first0 = 2 * a + Vec3(0, 0, g) + base.b * v;
  c.value1 = base.b;
  c.first1 = 2 * v;
  c.vertical_acceleration = g + a.z();
  return c;
}

std::array<real, 3> UnsteadyFreeSurfaceCondition::parts(real potential, const Vec3& gradient,
                                                        const Mat3& hessian) const {
  return {(second.array() * hessian.array()).sum() + first0.dot(gradient),
          value1 * potential + first1.dot(gradient), potential};
}

complex UnsteadyFreeSurfaceCondition::apply(real omega_e, complex potential,
                                            const Eigen::Vector3cd& gradient,
                                            const Eigen::Matrix3cd& hessian) const {
  const complex i(0, 1);
  const complex l0 = (second.cast<complex>().array() * hessian.array()).sum() +
                     first0.cast<complex>().dot(gradient);
  // Vector3cd::dot conjugates its left side; the coefficients are real, so it does not.
  const complex l1 = value1 * potential + first1.cast<complex>().dot(gradient);
  return l0 + i * omega_e * l1 - omega_e * omega_e * potential;
}

complex unsteady_elevation(const UnsteadyFreeSurfaceCondition& condition, real omega_e,
                           complex potential, const Eigen::Vector3cd& gradient) {
  const Vec3 v = 0.5 * condition.first1;
  const complex i(0, 1);
  return -(i * omega_e * potential + v.cast<complex>().dot(gradient)) / condition.vertical_acceleration;
}

}  // namespace seakeep
