#pragma once
// The dispersion relation of the discretised unsteady free-surface condition: which
// wavenumbers a grid of raised point sources carries for the waves a ship radiates at
// forward speed (method.md sec. 4.3 and 7). The unsteady counterpart of
// steady/discrete_dispersion.hpp, and the pre-solve check of the shortest radiated wave.
#include "core/types.hpp"

namespace seakeep {

/// Lengths in U^2/g, so the Kelvin wavenumber is 1 and tau = omega_e U / g.
///
/// On z = 0 in uniform flow the condition is the Neumann-Kelvin one,
///   -omega_e^2 phi - 2 i omega_e U phi_x + U^2 phi_xx + g phi_z = 0,
/// and a plane wave exp(i k x) along x satisfies it for (tau - k)^2 = |k|. For tau > 1/4
/// there are two roots, both k > 0 (both waves behind the ship):
///   k1 = ((1 - sqrt(1 + 4 tau)) / 2)^2 (long),  k2 = ((1 + sqrt(1 + 4 tau)) / 2)^2 (short).
/// On an infinite square grid of spacing dx, sources a height h above the collocation
/// points, the discrete condition holds for the roots of the lattice symbol
///   D(k) = sum_m exp(-i k x_m) [(-tau^2 - 2 i tau d_x + d_xx + d_z) G](x_m, -h),
/// G = 1/(4 pi r). By Poisson's formula
///   D(k) = 1/dx^2 sum_{n, l} (|q| - (tau - q_x)^2) exp(-|q| h) / (2 |q|),
///   q = (k + 2 pi n / dx, 2 pi l / dx),
/// which converges like exp(-2 pi h / dx) per term (the real-space row sums of G diverge).
/// A stagger of the sources multiplies D by a phase, so it does not enter.
/// (steady/discrete_dispersion.hpp's neumann_kelvin_lattice_symbol along x.)
real unsteady_lattice_symbol(real k, real tau, real dx, real h);

struct UnsteadyWavenumbers {
  real long_continuous = 0;   ///< k1
  real short_continuous = 0;  ///< k2
  real long_discrete = 0;     ///< root of D nearest k1, NaN if none within 30 %
  real short_discrete = 0;    ///< root of D nearest k2, NaN if none within 30 %
};

/// The two radiated waves' wavenumbers (in g/U^2), exact and on the grid, for tau > 1/4;
/// dx = 2 pi / cells_per_kelvin_wavelength, h = height_over_spacing dx.
/// Throws std::invalid_argument for tau <= 1/4 (no such pair) or a non-positive grid.
UnsteadyWavenumbers discrete_unsteady_wavenumbers(real tau, real cells_per_kelvin_wavelength,
                                                  real height_over_spacing);

}  // namespace seakeep
