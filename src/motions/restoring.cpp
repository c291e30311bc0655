#include "motions/restoring.hpp"

#include "seakeeping/rigid_body_modes.hpp"
#include "seakeeping/steady_pressure_gradient_load.hpp"

namespace seakeep {

Mat6 restoring_matrix(const UnsteadyDomain& d, const MassProperties& mass, WeightTerms weight) {
  Mat6 r = steady_pressure_gradient_load(d);
  const Vec3 gravity_force(0, 0, -mass.mass_kg * d.g);
  const Mat3 G = cross_matrix(gravity_force), X = cross_matrix(mass.centre_of_gravity_m);
  if (weight == WeightTerms::equilibrium) {
    r.block<3, 3>(0, 3) += G;      // -alpha x G = G x alpha
    r.block<3, 3>(3, 3) += X * G;  // -x_g x (alpha x G) = [x_g] [G] alpha
  } else {
    // The horizontal steady force (the wave resistance) is taken as balanced by thrust.
    Vec3 f0 = d.steady_force_N;
    f0.x() = 0;
    const Mat3 F = cross_matrix(f0), M = cross_matrix(d.steady_moment_N_m);
    r.block<3, 3>(0, 3) += -F;          // alpha x F0
    r.block<3, 3>(3, 0) += -F - G;      // u x F0 + u x G
    r.block<3, 3>(3, 3) += -M + G * X;  // alpha x M0 + (alpha x x_g) x G
  }
  return r;
}

}  // namespace seakeep
