#pragma once
// Body-plan offsets as tabulated: stations along the length, each a list of
// (half-breadth, height) points from the keel up.
#include <string>
#include <vector>

#include "core/types.hpp"

namespace seakeep {

/// One station of the body plan, in the table's own frame: x from the aft perpendicular
/// (forward positive), z above the baseline, y half-breadth >= 0. Points go up the
/// section from the keel; z never decreases.
struct OffsetStation {
  real station_number = 0;       ///< as tabulated (0 = AP, 20 = FP for the S-175 table)
  real x_from_ap_m = 0;
  std::vector<Vec2> points;      ///< (y half-breadth, z above baseline)
  int first_line = 0;            ///< line of the file where the station starts (for messages)
};

/// Half-breadth of a section given as (y, z) points up from the keel (z never decreasing):
/// y linear in z between the points, 0 below the first and the last point's above the
/// last. Where several points share a height (a flat bottom or a step) the limit from above
/// or from below is taken, as asked. Serves stations in the table's frame and lofted
/// sections in the body frame alike.
real section_half_breadth(const std::vector<Vec2>& points, real z, bool from_above = true);

struct OffsetTable {
  std::string source;            ///< file it was read from
  std::string note;              ///< how the table was changed after reading, if it was
  std::vector<OffsetStation> stations;  ///< strictly increasing x_from_ap_m
};

}  // namespace seakeep
