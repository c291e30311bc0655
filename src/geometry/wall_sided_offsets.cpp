#include "geometry/wall_sided_offsets.hpp"

#include <fmt/format.h>

namespace seakeep {
namespace {

// Points are (y half-breadth, z above baseline), z never decreasing.
std::vector<Vec2> wall_sided_station(const std::vector<Vec2>& points, real z_wall) {
  if (points.empty() || points.back().y() <= z_wall) return points;
  std::vector<Vec2> out;
  real y_wall = 0;  // half-breadth at z_wall: 0 if the station starts above it
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2& p = points[i];
    if (p.y() <= z_wall) {
      out.push_back(p);
      y_wall = p.x();  // the last point at or below the height, for a point on it
      continue;
    }
    if (i > 0 && points[i - 1].y() < z_wall) {
      const Vec2& lo = points[i - 1];
      const real w = (z_wall - lo.y()) / (p.y() - lo.y());
      y_wall = (1 - w) * lo.x() + w * p.x();
      out.emplace_back(y_wall, z_wall);
    }
    out.emplace_back(y_wall, p.y());
  }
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
