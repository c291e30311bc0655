#include "seakeeping/discrete_unsteady_dispersion.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/nearest_root.hpp"
#include "steady/discrete_dispersion.hpp"

namespace seakeep {

real unsteady_lattice_symbol(real k, real tau, real dx, real h) {
  return neumann_kelvin_lattice_symbol(k, 0, tau, dx, h);
}

UnsteadyWavenumbers discrete_unsteady_wavenumbers(real tau, real cells_per_kelvin_wavelength,
                                                  real height_over_spacing) {
  if (!(tau > 0.25))
    throw std::invalid_argument("discrete_unsteady_wavenumbers: tau must exceed 1/4 (two radiated waves)");
  if (!(cells_per_kelvin_wavelength > 0) || !(height_over_spacing > 0))
    throw std::invalid_argument("discrete_unsteady_wavenumbers: the grid needs positive cells and height");
  const real dx = 2 * pi / cells_per_kelvin_wavelength, h = height_over_spacing * dx;
  const real s = std::sqrt(1 + 4 * tau);
  UnsteadyWavenumbers w;
  w.long_continuous = 0.25 * (1 - s) * (1 - s);
  w.short_continuous = 0.25 * (1 + s) * (1 + s);
  // The two roots are at least a factor 34 apart (tau = 1/4), so the 30 % windows are
  // disjoint.
  for (auto [exact, found] : {std::pair{w.long_continuous, &w.long_discrete},
                              std::pair{w.short_continuous, &w.short_discrete}})
    *found = nearest_root([&](real k) { return unsteady_lattice_symbol(k, tau, dx, h); }, 0.7 * exact, 1.3 * exact,
                          exact, 400);
  return w;
}

}  // namespace seakeep
