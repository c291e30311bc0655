#pragma once
// The steady flow carried along by a rigid-body motion of the ship, psi_j = s_j . grad phi_s
// (phi_s = Phi + U x the steady disturbance, s_j the displacement field of unit mode j):
// the part of each radiation potential that meets the m-term hull condition exactly
// (docs/theory.md sec. 3.4a), with the derivatives the free-surface condition applies to it.
#include "core/types.hpp"
#include "kernels/influence.hpp"

namespace seakeep {

/// psi_j, grad psi_j and its Hessian at one point, from the steady velocity V (stream
/// included), Hessian H and third derivatives T of Phi there. s_j = e_j for surge, sway
/// and heave, e_(j-3) x x for roll, pitch and yaw:
///   psi = s . w,  grad psi = S^T w + H s,  (psi)_il = s_m T_mil + (S^T H)_il + (S^T H)_li,
/// w = V + (U, 0, 0), S = d s / d x (zero for translations, the cross-product matrix of
/// e_(j-3) for rotations).
struct MovedSteadyFlowField {
  real value = 0;
  Vec3 gradient = Vec3::Zero();
  Mat3 hessian = Mat3::Zero();
};
MovedSteadyFlowField moved_steady_flow_field(int mode, const Vec3& x, const Vec3& velocity, const Mat3& hessian,
                                             const ThirdDerivatives& third, real speed_m_s);

/// What the hull pressure of -psi_j needs at a hull point: psi_j, and V . grad psi_j split
/// as s . (H V) (the steady acceleration, whose load the restoring integrates by its own
/// rule) plus (S V) . w (zero for translations).
struct MovedSteadyFlowOnHull {
  real value = 0;         ///< psi = s . w
  real acceleration = 0;  ///< s . (H V)
  real rotation = 0;      ///< (S V) . w
};
MovedSteadyFlowOnHull moved_steady_flow_on_hull(int mode, const Vec3& x, const Vec3& velocity, const Mat3& hessian,
                                                real speed_m_s);

/// s_j at x and its gradient S = d s / d x.
Vec3 rigid_displacement(int mode, const Vec3& x);
Mat3 rigid_displacement_gradient(int mode);

}  // namespace seakeep
