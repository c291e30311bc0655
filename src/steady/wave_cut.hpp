#pragma once
// Wave resistance from the momentum the wave pattern carries through a transverse plane
// behind the ship: the cross-check of the pressure integral (issue 4, method.md sec. 3).
#include <vector>

#include "steady/steady_solver.hpp"

namespace seakeep {

/// Linear theory's momentum balance over the plane x = x_cut behind the ship (Havelock;
/// Newman, Marine Hydrodynamics, sec. 6.18):
///   R = rho g / 2 int zeta^2 dy + rho / 2 int int (phi_y^2 + phi_z^2 - phi_x^2) dz dy,
/// phi the perturbation potential (stream removed), y over both sides of the track out to
/// the grid's side edge, z from depth_m to the calm surface. For a steady wave train it is
/// the same on every plane behind the ship; in 2-D it is rho g a^2 / 4 per unit width.
struct WaveCutResistance {
  real x_cut_m = 0;
  real resistance_N = 0;
  real elevation_part_N = 0;  ///< the rho g zeta^2 / 2 term
  real velocity_part_N = 0;   ///< the kinetic term
  real depth_m = 0;
};

/// The cut through the free-surface grid's cell centres: zeta interpolated linearly
/// between the two columns either side of x_cut, velocities from the solution's flow on a
/// Gauss-Legendre rule in depth down to one Kelvin wavelength (where the transverse wave's
/// kinetic energy has fallen to e^{-4 pi}). Throws std::invalid_argument if the plane is
/// not behind the hull and inside the grid, or the solution has no flow.
WaveCutResistance wave_resistance_from_transverse_cut(const SteadySolution& solution, real x_cut_m);

/// The cut repeated on `cuts` planes evenly spread over the middle half of the wake
/// region (between the stern and the grid's aft edge): on a discrete, truncated pattern
/// the split between the two terms, and a little of the sum, oscillates with the plane's
/// position in the transverse wave, so the mean is the estimate and the range its spread.
struct WakeCutResistance {
  std::vector<WaveCutResistance> planes;  ///< from the stern side aft
  real mean_N = 0;
  real min_N() const;
  real max_N() const;
};
WakeCutResistance wave_resistance_from_wake_cuts(const SteadySolution& solution, int cuts = 8);

}  // namespace seakeep
