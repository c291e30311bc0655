#include "geometry/wall_sided_offsets.hpp"

#include <fmt/format.h>

namespace seakeep {
namespace {

// Points are (y half-breadth, z above baseline), z never decreasing.
std::vector<Vec2> wall_sided_station(const std::vector<Vec2>& points, real z_wall) {
  if (points.empty() || points.back().y() <= z_wall) return points;
  // From above: at a step on the height itself the wall continues its outer point.
  const real y_wall = section_half_breadth(points, z_wall, true);
  std::vector<Vec2> out;
  for (const Vec2& p : points)
    if (p.y() <= z_wall) out.push_back(p);
  // A station that crosses the height gets a point on it.
  if (!out.empty() && out.back().y() < z_wall) out.emplace_back(y_wall, z_wall);
  for (const Vec2& p : points)
    if (p.y() > z_wall) out.emplace_back(y_wall, p.y());
  return out;
}

}  // namespace

OffsetTable wall_sided_above(const OffsetTable& table, real z_above_baseline_m) {
  OffsetTable out = table;
  for (auto& station : out.stations) station.points = wall_sided_station(station.points, z_above_baseline_m);
  const std::string note = fmt::format("wall-sided above {:g} m above the baseline", z_above_baseline_m);
  out.note = out.note.empty() ? note : out.note + "; " + note;
  return out;
}

}  // namespace seakeep
