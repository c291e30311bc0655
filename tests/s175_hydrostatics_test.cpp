// S-175 from its offsets: panel hydrostatics against the lofted sections integrated along
// x (no mesh), against the trapezoidal rule over the stations, and against the values
// VERES computed from the same offsets (validation/reference/s175/particulars.csv, B).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "geometry/hydrostatics.hpp"
#include "geometry/lofted_hydrostatics.hpp"
#include "geometry/offsets_hull.hpp"
#include "geometry/sectional_hydrostatics.hpp"
#include "io/case_file.hpp"
#include "io/offsets_reader.hpp"
#include "support/test_paths.hpp"

namespace seakeep {
namespace {

// particulars.csv rows by quantity name: value column (the file is used unchanged).
std::map<std::string, real> read_particulars() {
  std::ifstream in(testing::source_dir() / "validation/reference/s175/particulars.csv");
  std::map<std::string, real> values;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("quantity,", 0) == 0) continue;
    std::stringstream row(line);
    std::string quantity, value;
    std::getline(row, quantity, ',');
    std::getline(row, value, ',');
    try {
      values[quantity] = std::stod(value);
    } catch (...) {
      // text rows (title line, tank description) have no numeric value
    }
  }
  return values;
}

struct S175 {
  CaseFile spec = read_case_file(testing::source_dir() / "examples/s175.yaml");
  OffsetsHull hull{read_offsets_csv(testing::source_dir() / "examples/s175_offsets_seaway.csv"),
                   spec.hull.length_m, spec.hull.draft_m};
  real half_length() const { return 0.5 * spec.hull.length_m; }
};

Hydrostatics panel_hydrostatics(const S175& s, int length_panels, int girth_panels) {
  HullMeshOptions options = s.spec.hull_mesh;
  options.length_panels = length_panels;
  options.girth_panels = girth_panels;
  return compute_hydrostatics(s.hull.mesh(Attitude{}, Waterline{}, options).mesh);
}

TEST(S175Hydrostatics, PanelsAgreeWithTheLoftedSections) {
  const S175 s;
  const HullIntegrals sections = integrate_lofted_sections(s.hull);
  // 120 x 40 panels on the half hull; 60 x 20 is reported in docs/validation.md.
  const Hydrostatics h = panel_hydrostatics(s, 120, 40);
  const real keel = -s.spec.hull.draft_m;
  auto near = [](real panels, real reference) {
    std::printf(" %+.3f%%", 100 * (panels / reference - 1));
    EXPECT_NEAR(panels / reference, 1.0, 3e-3);
  };
  std::printf("120 x 40 panels vs lofted sections: V, S, LCB, KB, Awp, LCF, BMt, BMl:");
  near(h.volume_m3, sections.volume_m3);
  near(h.wetted_surface_m2, sections.wetted_surface_m2);
  near(h.centre_of_buoyancy_m.x() + s.half_length(), sections.lcb_m() + s.half_length());
  near(h.centre_of_buoyancy_m.z() - keel, sections.kb_m() - keel);
  near(h.waterplane_area_m2, sections.waterplane_area_m2);
  near(h.centre_of_flotation_m.x() + s.half_length(), sections.lcf_m() + s.half_length());
  near(h.transverse_metacentric_radius_m(), sections.bm_t_m());
  near(h.longitudinal_metacentric_radius_m(), sections.bm_l_m());
  std::printf("\n");
}

TEST(S175Hydrostatics, PanelErrorsFallWithRefinement) {
  const S175 s;
  const HullIntegrals sections = integrate_lofted_sections(s.hull);
  real previous = 1;
  for (int n : {30, 60, 120, 240}) {
    const real error = std::abs(panel_hydrostatics(s, n, n / 3).volume_m3 / sections.volume_m3 - 1);
    std::printf("%d x %d: volume error %.2e\n", n, n / 3, error);
    EXPECT_LT(error, 0.5 * previous) << n;
    previous = error;
  }
}

TEST(S175Hydrostatics, LoftedSectionsAgreeWithTheTrapezoidalRuleOverStations) {
  // Two different fairings of the same offsets: they may differ by the fairing, not more.
  const S175 s;
  const HullIntegrals lofted = integrate_lofted_sections(s.hull);
  const SectionalHydrostatics stations =
      integrate_sections(s.hull.table(), even_keel_waterline(s.hull.table(), s.spec.hull.draft_m));
  const HullIntegrals t = stations.with_nose();
  EXPECT_NEAR(lofted.volume_m3 / t.volume_m3, 1.0, 3e-3);
  EXPECT_NEAR((lofted.lcb_m() + s.half_length()) / t.lcb_m(), 1.0, 3e-3);
  EXPECT_NEAR((lofted.kb_m() + s.spec.hull.draft_m) / t.kb_m(), 1.0, 3e-3);
  EXPECT_NEAR(lofted.waterplane_area_m2 / t.waterplane_area_m2, 1.0, 3e-3);
  EXPECT_NEAR(lofted.bm_t_m() / t.bm_t_m(), 1.0, 3e-3);
}

TEST(S175Hydrostatics, AgreesWithVeresFromTheSameOffsets) {
  const S175 s;
  auto reference = read_particulars();
  const real rho = 1025.0;  // the density VERES used (particulars.csv, displacement row note)
  // 60 x 20: the mesh this comparison was made on (the example itself runs at the
  // paper's 35 x 18).
  const Hydrostatics h = panel_hydrostatics(s, 60, 20);
  const real keel = -s.spec.hull.draft_m;
  const real kg = reference.at("VCG (KG)");
  const real kb = h.centre_of_buoyancy_m.z() - keel;
  const real gm_t = kb + h.transverse_metacentric_radius_m() - kg;
  std::printf("panels (60 x 20) vs VERES: displacement %.2f t / %.2f, KB %.4f / %.3f, LCB %.3f / %.3f, "
              "Awp %.2f / %.2f, GMt %.4f / %.3f\n",
              rho * h.volume_m3 / 1000, reference.at("Displacement (calculated by VERES from offsets)"), kb,
              reference.at("KB (calculated)"), h.centre_of_buoyancy_m.x() + s.half_length(),
              reference.at("LCB (calculated)"), h.waterplane_area_m2,
              reference.at("Waterplane area (calculated)"), gm_t, reference.at("GMt (calculated)"));
  auto near = [](real value, real veres) { EXPECT_NEAR(value / veres, 1.0, 5e-3); };
  near(rho * h.volume_m3 / 1000, reference.at("Displacement (calculated by VERES from offsets)"));
  near(kb, reference.at("KB (calculated)"));
  near(h.centre_of_buoyancy_m.x() + s.half_length(), reference.at("LCB (calculated)"));
  near(h.waterplane_area_m2, reference.at("Waterplane area (calculated)"));
  near(gm_t, reference.at("GMt (calculated)"));
}

}  // namespace
}  // namespace seakeep
