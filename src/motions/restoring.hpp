#pragma once
// The frequency-independent restoring of the equations of motion (method.md sec. 4.7):
// the steady pressure gradient seen by the moving hull, -rho s . a_g, and the weight.
// Hydrostatic restoring is not added separately: at zero speed this is it.
#include "geometry/mass_properties.hpp"
#include "seakeeping/steady_pressure_gradient_load.hpp"  // steady_acceleration_minus_gravity
#include "seakeeping/unsteady_domain.hpp"

namespace seakeep {

/// How the weight terms are written (method.md sec. 4.7).
enum class WeightTerms {
  equilibrium,  ///< -alpha x G and -x_g x (alpha x G): steady force and moment balance the weight
  general,      ///< with the steady force F0 and moment M0 (fixed attitude at speed)
};

/// R with force and moment about the origin = R u, u = (surge .. yaw) of the origin:
///   rows 1-3: rho int (s . a_g) n dS  + weight terms,
///   rows 4-6: rho int (s . a_g) (x cross n) dS + weight terms,
/// s = u + alpha cross x, a_g = H V + (0, 0, g) of the steady flow per hull panel
/// (steady_pressure_gradient_load).
/// `mass` in the earth frame at the steady attitude. At U = 0 with x_g = x_b it is minus
/// the hydrostatic matrix (tests/restoring_consistency_test.cpp).
Mat6 restoring_matrix(const UnsteadyDomain& domain, const MassProperties& mass, WeightTerms weight);

}  // namespace seakeep
