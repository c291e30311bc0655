// Offsets wall-sided above a waterline: the stations cut at that height, the hull under it
// unchanged, and no overhang or transom above it for the stern wave to wet.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "geometry/hydrostatics.hpp"
#include "geometry/offsets_hull.hpp"
#include "geometry/wall_sided_offsets.hpp"
#include "io/case_file.hpp"
#include "io/hull_loader.hpp"
#include "io/offsets_reader.hpp"
#include "support/test_paths.hpp"

namespace seakeep {
namespace {

constexpr real s175_length_m = 175.0, s175_draft_m = 9.5;  // examples/s175.yaml

OffsetTable s175_table() { return read_offsets_csv(testing::source_dir() / "examples/s175_offsets_seaway.csv"); }

OffsetTable one_station(std::vector<Vec2> points) {
  OffsetTable t;
  t.source = "test";
  t.stations.push_back({0, 0, std::move(points), 1});
  return t;
}

void expect_points(const std::vector<Vec2>& got, const std::vector<Vec2>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i].x(), want[i].x(), 1e-12) << "point " << i;
    EXPECT_NEAR(got[i].y(), want[i].y(), 1e-12) << "point " << i;
  }
}

TEST(wall_sided_offsets, StationsAreHeldAtTheirHalfBreadthAboveTheHeight) {
  // (y, z): crossing the height between two points gets a point on it.
  expect_points(wall_sided_above(one_station({{0, 0}, {2, 4}, {4, 8}, {5, 10}}), 5).stations[0].points,
                {{0, 0}, {2, 4}, {2.5, 5}, {2.5, 8}, {2.5, 10}});
  // A point on the height is kept and gets no twin.
  expect_points(wall_sided_above(one_station({{0, 0}, {2, 5}, {4, 8}}), 5).stations[0].points,
                {{0, 0}, {2, 5}, {2, 8}});
  // A station starting above the height (the S-175's transom) has no breadth there.
  expect_points(wall_sided_above(one_station({{0, 6}, {1, 7}}), 5).stations[0].points, {{0, 6}, {0, 7}});
  // A station ending below it is left as it is.
  expect_points(wall_sided_above(one_station({{0, 0}, {1, 3}}), 5).stations[0].points, {{0, 0}, {1, 3}});
  EXPECT_EQ(wall_sided_above(one_station({{0, 0}, {1, 3}}), 5).note, "wall-sided above 5 m above the baseline");
}

TEST(wall_sided_offsets, S175UnderTheWaterlineIsTheSameHull) {
  const OffsetsHull lofted(s175_table(), s175_length_m, s175_draft_m);
  const OffsetsHull wall(wall_sided_above(s175_table(), s175_draft_m), s175_length_m, s175_draft_m);
  EXPECT_NE(wall.description().find("wall-sided above 9.5 m above the baseline"), std::string::npos);
  auto breadth_at = [](const std::vector<Vec2>& section, real z) { return section_half_breadth(section, z); };
  int sections_with_flare = 0;
  real largest_near_waterline = 0;
  for (real x = lofted.x_aft(); x <= lofted.x_fore(); x += 0.5) {
    const std::vector<Vec2> a = lofted.section(x), b = wall.section(x);
    const real keel = std::max(a.front().y(), b.front().y());
    // Below the lowest tabulated height under the waterline (9.0 m above the baseline for
    // most stations) the sections are the same.
    for (real z = keel; z <= -0.5; z += 0.05)
      EXPECT_NEAR(breadth_at(b, z), breadth_at(a, z), 1e-12) << "x " << x << " z " << z;
    // Above it, where no station near x has a point at the waterline, the lofted section
    // is straight from 9.0 to 10.0 m and the wall-sided one has a vertex at 9.5 m, faired
    // along x like every vertex: a small difference in the interpolation, no more.
    for (real z = std::max(keel, -0.5); z <= 0; z += 0.01)
      largest_near_waterline = std::max(largest_near_waterline, std::abs(breadth_at(b, z) - breadth_at(a, z)));
    // Above the waterline the wall-sided section keeps its waterline half-breadth.
    const real at_waterline = breadth_at(b, 0);
    for (const Vec2& p : b) {
      if (p.y() > 0) {
        EXPECT_NEAR(p.x(), at_waterline, 1e-9) << "x " << x << " z " << p.y();
      }
    }
    sections_with_flare += a.back().x() > at_waterline + 0.1;
  }
  EXPECT_LT(largest_near_waterline, 2e-3);  // m; the offsets are given to 1 cm
  std::printf("largest half-breadth difference between 9.0 and 9.5 m above the baseline: %.2e m\n",
              largest_near_waterline);
  EXPECT_GT(sections_with_flare, 100);  // the check above compared hulls that differ

  HullMeshOptions options;
  options.length_panels = 35, options.girth_panels = 18;
  const Hydrostatics h_lofted = compute_hydrostatics(lofted.mesh({}, Waterline{}, options).mesh);
  const Hydrostatics h_wall = compute_hydrostatics(wall.mesh({}, Waterline{}, options).mesh);
  // At rest the two wetted meshes differ only by that interpolation.
  EXPECT_NEAR(h_wall.volume_m3, h_lofted.volume_m3, 1e-7 * h_lofted.volume_m3);
  EXPECT_NEAR(h_wall.waterplane_area_m2, h_lofted.waterplane_area_m2, 1e-5 * h_lofted.waterplane_area_m2);
  EXPECT_NEAR(h_wall.centre_of_buoyancy_m.x(), h_lofted.centre_of_buoyancy_m.x(), 1e-4);
  std::printf("at rest: volume %.10g and %.10g m3, waterplane %.10g and %.10g m2 (lofted, wall-sided)\n",
              h_lofted.volume_m3, h_wall.volume_m3, h_lofted.waterplane_area_m2, h_wall.waterplane_area_m2);
}

// Trimmed by the stern, the lofted S-175's counter and transom dip in and the mesher
// closes the transom with a flat cap; wall-sided there is neither.
TEST(wall_sided_offsets, S175SternDownHasNoTransomToWet) {
  const OffsetsHull lofted(s175_table(), s175_length_m, s175_draft_m);
  const OffsetsHull wall(wall_sided_above(s175_table(), s175_draft_m), s175_length_m, s175_draft_m);
  const Attitude stern_down{0.5, -0.01};  // 0.5 m deeper, 0.57 deg by the stern: the stern 1.4 m deeper
  HullMeshOptions options;
  options.length_panels = 35, options.girth_panels = 18;
  auto transom_area = [&](const OffsetsHull& hull) {
    const PanelMesh mesh = hull.mesh(stern_down, Waterline{}, options).mesh;
    real area = 0;
    for (Index i = 0; i < mesh.panel_count(); ++i)
      if (std::abs(mesh.normals()[i].x()) > 0.99 && mesh.centroids()[i].x() < hull.x_aft() + 1)
        area += mesh.areas()[i];
    return area;
  };
  EXPECT_GT(transom_area(lofted), 1.0);  // m2 on the half
  EXPECT_EQ(transom_area(wall), 0.0);
}

// The case file's key reaches the hull the commands build.
TEST(wall_sided_offsets, CaseFileKeyReachesTheHull) {
  CaseFile spec = read_case_file(testing::source_dir() / "examples/s175.yaml");
  EXPECT_EQ(load_hull(spec.hull)->description().find("wall-sided"), std::string::npos);
  std::get<OffsetsHullSpec>(spec.hull.source).above_waterline = AboveWaterline::wall_sided;
  EXPECT_NE(load_hull(spec.hull)->description().find("wall-sided above 9.5 m above the baseline"),
            std::string::npos);
}

}  // namespace
}  // namespace seakeep
