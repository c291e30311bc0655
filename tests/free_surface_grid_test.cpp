// The free-surface grid's transverse cells: square at the hull, growing outward, no wider
// than the cap when one is set, and square across the band next to the hull when one is.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "steady/free_surface_grid.hpp"

namespace seakeep {
namespace {

real widest_cell(const FreeSurfaceGrid& grid) {
  real widest = 0;
  for (int j = 0; j < grid.rows(); ++j) widest = std::max(widest, grid.cell_width(0, j));
  return widest;
}

TEST(FreeSurfaceGrid, OuterCellsGrowUnlessCapped) {
  // 1 m waterline, 0.1 m Kelvin wavelength, 25 cells per wavelength: fine enough that the
  // geometric growth reaches many spacings before the side edge (1 m out).
  FreeSurfaceGridOptions options;
  options.points_per_wavelength = 25;
  const FreeSurfaceGrid grown(1.0, -0.5, 0.5, 0.1, options);
  options.max_width_spacings = 2;
  const FreeSurfaceGrid capped(1.0, -0.5, 0.5, 0.1, options);
  const real dx = grown.spacing_m();
  std::cout << "widest cell: " << widest_cell(grown) / dx << " spacings (" << grown.rows() << " rows), capped at 2: "
            << widest_cell(capped) / dx << " (" << capped.rows() << " rows)\n";
  EXPECT_GT(widest_cell(grown), 4 * dx);
  // The widths are scaled by a few per cent to end on the side edge.
  EXPECT_LT(widest_cell(capped), 2.1 * dx);
  EXPECT_NEAR(capped.cell_width(0, 0), dx, 0.05 * dx);  // square at the hull either way
  EXPECT_GT(capped.rows(), grown.rows());
}

TEST(FreeSurfaceGrid, CellsStaySquareAcrossTheBandNextToTheHull) {
  FreeSurfaceGridOptions options;
  options.points_per_wavelength = 25;
  options.square_band_lengths = 0.3;
  const FreeSurfaceGrid banded(1.0, -0.5, 0.5, 0.1, options);
  const real dx = banded.spacing_m();
  // Column 0 lies behind the stern, where the inner edge is the centreline.
  real y = 0;
  int j = 0;
  for (; y + banded.cell_width(0, j) <= 0.3 - 0.5 * dx; ++j) {
    EXPECT_NEAR(banded.cell_width(0, j), dx, 0.05 * dx) << "row " << j;
    y += banded.cell_width(0, j);
  }
  std::cout << "square band 0.3 L: " << j << " square rows of " << banded.rows() << ", widest "
            << widest_cell(banded) / dx << " spacings\n";
  EXPECT_GE(j, 10);                        // about 0.3 L / dx of them
  EXPECT_GT(widest_cell(banded), 2 * dx);  // and growing beyond the band
}

}  // namespace
}  // namespace seakeep
