#pragma once
// Body-plan offsets with the sides made vertical above a waterline: the hull above it
// follows that waterline straight up instead of the tabulated flare, counter and transom
// (docs/geometry.md, "Wall-sided above the waterline").
#include "geometry/offset_table.hpp"

namespace seakeep {

/// The table with every station's half-breadth above `z_above_baseline_m` held at its
/// value there (y linear between the tabulated points, as the lofting takes it). A
/// station that crosses that height gets a point on it; one whose first point lies above
/// it keeps its heights with half-breadth 0; one that ends below it is unchanged. Points
/// at or below the height are kept as they are, so every station is the same under it.
/// Between stations the lofted hull can differ a little just under it, where the new
/// point gives the faired sections a vertex (2e-4 m on the S-175, docs/geometry.md).
/// `note` of the result says what was done, for descriptions of the hull.
OffsetTable wall_sided_above(const OffsetTable& table, real z_above_baseline_m);

}  // namespace seakeep
