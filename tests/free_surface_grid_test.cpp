// The free-surface grid's transverse cells: square at the hull, growing outward, no wider
// than the cap when one is set, and square across the band next to the hull when one is;
// and the pre-solve check's word on the sources' height.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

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

std::vector<std::string> check_at(real cells_per_wavelength, real source_height_spacings) {
  FreeSurfaceGridOptions options;
  options.points_per_wavelength = cells_per_wavelength;
  options.source_height_spacings = source_height_spacings;
  const FreeSurfaceGrid grid(1.0, -0.5, 0.5, 0.1, options);
  const std::vector<std::string> findings = grid.check(0.1);
  for (const std::string& f : findings)
    std::cout << cells_per_wavelength << " cells, " << source_height_spacings << " spacings: " << f << "\n";
  return findings;
}

bool mentions(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(FreeSurfaceGrid, PreSolveCheckNamesTheSourceHeightOnFineGrids) {
  // The default (15 cells, 1.5 spacings) passes; at 25 cells the divergent waves are more than
  // 1 % off (docs/free-surface.md) while the transverse one is not, and 2 spacings cure both.
  EXPECT_TRUE(check_at(15, 1.5).empty());
  const std::vector<std::string> fine = check_at(25, 1.5);
  ASSERT_EQ(fine.size(), 1u);
  EXPECT_TRUE(mentions(fine[0], "divergent waves"));
  EXPECT_FALSE(mentions(fine[0], "discrete Kelvin wavenumber"));
  EXPECT_TRUE(mentions(fine[0], "2 spacings keep them within"));
  EXPECT_TRUE(check_at(25, 2).empty());
  // Far finer the transverse wave is off too: one finding names both.
  const std::vector<std::string> finest = check_at(180, 1.5);
  ASSERT_EQ(finest.size(), 1u);
  EXPECT_TRUE(mentions(finest[0], "discrete Kelvin wavenumber"));
  EXPECT_TRUE(mentions(finest[0], "divergent waves"));
}

}  // namespace
}  // namespace seakeep
