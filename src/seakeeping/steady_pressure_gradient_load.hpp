#pragma once
// The load of the steady pressure gradient on the moving hull, -rho s . a_g (method.md
// sec. 4.6): the pressure part of the restoring (motions/restoring.hpp), and the part the
// moved steady flow's convective pressure carries (seakeeping/wave_loads.cpp).
#include "seakeeping/unsteady_domain.hpp"

namespace seakeep {

/// a_g = H V + (0, 0, g) at one hull panel.
Vec3 steady_acceleration_minus_gravity(const HullBaseFlow& base, real g);

/// P with P u = rho int (s . a_g) N dS over the whole wetted hull, N = (n, x cross n),
/// s = u + alpha cross x for u = (surge .. yaw) of the origin: the restoring without the
/// weight terms. The integrals are exact for a panelwise constant a_g (edge-midpoint rule
/// on each triangle, with the triangle's own normal).
Mat6 steady_pressure_gradient_load(const UnsteadyDomain& domain);

/// The same with a = H V alone, the steady flow's own acceleration without gravity: the
/// load of the convective pressure rho s . a of the moved steady flow (wave_loads.cpp).
Mat6 steady_convective_acceleration_load(const UnsteadyDomain& domain);

}  // namespace seakeep
