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

struct OffsetTable {
  std::string source;            ///< file it was read from
  std::string note;              ///< how the table was changed after reading, if it was
  std::vector<OffsetStation> stations;  ///< strictly increasing x_from_ap_m
};

}  // namespace seakeep
