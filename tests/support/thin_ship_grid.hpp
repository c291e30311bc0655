#pragma once
// The compact free-surface domain of the thin-ship comparisons (tests/thin_ship_test.cpp,
// validation/steady): the thin-ship resistance is carried by short divergent waves that
// need ~100 cells per Kelvin wavelength, affordable only on a small domain.
#include "steady/free_surface_grid.hpp"

namespace seakeep::testing {

inline FreeSurfaceGridOptions compact_thin_ship_grid(real points_per_wavelength) {
  FreeSurfaceGridOptions grid;
  grid.points_per_wavelength = points_per_wavelength;
  grid.transverse_growth = 1.1;
  grid.side_lengths = 0.4;
  grid.behind_lengths = 0.5;
  grid.ahead_lengths = 0.3;
  return grid;
}

}  // namespace seakeep::testing
