#pragma once
// The free-surface condition of the unsteady problem, linearised about the steady flow
// (method.md sec. 4.3): the row every free-surface collocation point contributes, split
// into the three frequency-independent parts of L(omega_e) = L0 + i omega_e L1 - omega_e^2 L2.
#include <array>

#include "core/types.hpp"
#include "kernels/influence.hpp"

namespace seakeep {

/// The steady (base) flow at one point of the steady wave surface: velocity V = grad Phi
/// (stream included), Hessian H of Phi, and B = -(1 / a_g,z) d/dz (grad Phi . a_g); the
/// third derivatives of Phi for the moved steady flow (seakeeping/moved_steady_flow.hpp).
struct FreeSurfaceBaseFlow {
  Vec3 velocity = Vec3::Zero();
  Mat3 hessian = Mat3::Zero();
  real b = 0;
  ThirdDerivatives third{};
};

/// Coefficients of one collocation point's condition on an unsteady potential phi:
///   (-omega_e^2 + i omega_e B) phi + (2 i omega_e V + a + a_g + B V) . grad phi
///     + V_i V_j phi_ij = rhs,
/// a = H V, a_g = a + (0, 0, g). As a polynomial in omega_e:
///   L0 phi = V_i V_j phi_ij + (2 a + (0, 0, g) + B V) . grad phi
///   L1 phi = B phi + 2 V . grad phi
///   L2 phi = phi.
/// With V = (-U, 0, 0), H = 0, B = 0 it is the Neumann-Kelvin condition
///   -omega_e^2 phi - 2 i omega_e U phi_x + U^2 phi_xx + g phi_z = 0.
struct UnsteadyFreeSurfaceCondition {
  Mat3 second = Mat3::Zero();  ///< V V^T
  Vec3 first0 = Vec3::Zero();  ///< 2 a + (0, 0, g) + B V
  real value1 = 0;             ///< B
  Vec3 first1 = Vec3::Zero();  ///< 2 V
  real vertical_acceleration = 0;  ///< a_g,z = g + a_z, for the unsteady elevation

  /// (L0, L1, L2) applied to a field with this potential, gradient and Hessian at the point.
  std::array<real, 3> parts(real potential, const Vec3& gradient, const Mat3& hessian) const;
  /// L(omega_e) applied to a complex field (the incident wave).
  complex apply(real omega_e, complex potential, const Eigen::Vector3cd& gradient,
                const Eigen::Matrix3cd& hessian) const;
};

UnsteadyFreeSurfaceCondition unsteady_free_surface_condition(const FreeSurfaceBaseFlow& base, real g);

/// The unsteady elevation from the linearised dynamic condition,
/// zeta = -(i omega_e phi + V . grad phi) / a_g,z.
complex unsteady_elevation(const UnsteadyFreeSurfaceCondition& condition, real omega_e,
                           complex potential, const Eigen::Vector3cd& gradient);

}  // namespace seakeep
