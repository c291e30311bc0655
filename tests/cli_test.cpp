// The seakeep program end to end: the examples run, and every class of bad input exits
// with code 2, names the file, line and field, and writes nothing.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "support/test_paths.hpp"

namespace seakeep {
namespace {

using testing::quoted;
using testing::read_all;
using testing::run_seakeep;
using testing::scratch_dir;
using testing::source_dir;
using testing::write_text;

TEST(Cli, HydrostaticsOfTheS175Example) {
  const auto out = scratch_dir("cli-hydrostatics");
  const auto r = run_seakeep(
      fmt::format("hydrostatics {} -o {}", quoted(source_dir() / "examples/s175.yaml"), quoted(out)));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("block coefficient"), std::string::npos);
  std::ifstream in(out / "hydrostatics.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["seakeep_output"], "hydrostatics");
  EXPECT_GT(j["at_reference_draft"]["volume_m3"].get<double>(), 23000);
  EXPECT_TRUE(j["free_floating"]["converged"].get<bool>());
  EXPECT_EQ(j["at_reference_draft"]["restoring_matrix_about_origin"]["values"].size(), 6u);
}

TEST(Cli, MeshOfTheWigleyExampleAsVtk) {
  const auto out = scratch_dir("cli-mesh");
  const auto r =
      run_seakeep(fmt::format("mesh {} -o {}", quoted(source_dir() / "examples/wigley3.yaml"), quoted(out)));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream vtk(out / "hull_mesh.vtk");
  std::string text((std::istreambuf_iterator<char>(vtk)), std::istreambuf_iterator<char>());
  const auto polygons = text.find("POLYGONS ");
  ASSERT_NE(polygons, std::string::npos);
  EXPECT_EQ(std::stoi(text.substr(polygons + 9)), 40 * 12);  // the example's length x girth panels
  EXPECT_NE(text.find("CELL_DATA 480"), std::string::npos);
  EXPECT_NE(text.find("NORMALS normal"), std::string::npos);
  const auto quality = nlohmann::json::parse(std::ifstream(out / "mesh_quality.json"));
  EXPECT_TRUE(quality["quality"]["normals_into_fluid"].get<bool>());
  EXPECT_LT(quality["quality"]["closure_relative"].get<double>(), 1e-10);
}

// A small valid case around a given hull block, with its output folder inside `dir`.
std::string case_text(const std::string& hull_block) {
  return fmt::format(
      "name: bad input test\n"
      "hull:\n"
      "  length_m: 175.0\n"
      "  draft_m: 9.5\n"
      "{}"
      "loading:\n"
      "  mass_from_displacement: true\n"
      "  centre_of_gravity: {{x_m: 0.0, z_m: 0.0}}\n"
      "  radii_of_gyration_m: [8.0, 42.0, 42.0]\n"
      "outputs:\n"
      "  directory: out\n",
      hull_block);
}

const std::string offsets_block = "  offsets:\n    file: hull.csv\n";

std::string offsets_text() {
  std::ifstream in(source_dir() / "examples/s175_offsets_seaway.csv");
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

struct BadInput {
  std::string name;
  std::string case_file;                                  ///< contents of case.yaml
  std::vector<std::pair<std::string, std::string>> files; ///< other files in the folder
  std::string named_file;                                 ///< file the message must name
  std::string location;                                   ///< ":line" (and column) it must give
  std::string field;                                      ///< key path or column it must name
};

class CliBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliBadInput, ExitsWithCodeTwoNamesTheLocationAndWritesNothing) {
  const BadInput& c = GetParam();
  const auto dir = scratch_dir("cli-bad-" + c.name);
  write_text(dir / "case.yaml", c.case_file);
  for (const auto& [name, text] : c.files) write_text(dir / name, text);
  for (const char* command : {"hydrostatics", "mesh"}) {
    const auto r = run_seakeep(fmt::format("{} {}", command, quoted(dir / "case.yaml")));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    const std::string expected = fmt::format("{}{}", c.named_file, c.location);
    EXPECT_NE(r.output.find(expected), std::string::npos) << "expected '" << expected << "' in: " << r.output;
    EXPECT_NE(r.output.find(c.field), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "out")) << "output written despite the error";
  }
}

std::string replace_line(std::string text, int line, const std::string& with) {
  std::stringstream in(text);
  std::string out, row;
  for (int n = 1; std::getline(in, row); ++n) out.append(n == line ? with : row).append("\n");
  return out;
}

// Line of the first row of station 3.00 in the offsets file (after its header).
int first_row_of(const std::string& text, const std::string& prefix) {
  std::stringstream in(text);
  std::string row;
  for (int n = 1; std::getline(in, row); ++n)
    if (row.rfind(prefix, 0) == 0) return n;
  return -1;
}

std::vector<BadInput> bad_inputs() {
  const std::string csv = offsets_text();
  const int station3 = first_row_of(csv, "3.00,");
  const int station4 = first_row_of(csv, "4.00,");
  // Station 3 moved to x = 40 m, ahead of station 4 (35 m): x decreases at station 4.
  std::string swapped = csv;
  for (auto at = swapped.find("\n3.00,26.2500,"); at != std::string::npos; at = swapped.find("\n3.00,26.2500,", at))
    swapped.replace(at, 14, "\n3.00,40.0000,");
  const std::string gdf_nan =
      "nan mesh\n1.0 9.81\n1 0\n1\n0 0 -1\n1 0 -1\nnan 1 -1\n0 1 -1\n";
  const std::string stl_degenerate =
      "solid bad\nfacet normal 0 0 1\nouter loop\nvertex 0 0 -1\nvertex 1 0 -1\nvertex 2 0 -1\n"
      "endloop\nendfacet\nendsolid bad\n";
  return {
      {"unknown_key", replace_line(case_text(offsets_block), 4, "  draught_m: 9.5"),
       {{"hull.csv", csv}}, "case.yaml", ":4:", "hull.draught_m"},
      {"missing_key", replace_line(case_text(offsets_block), 4, ""), {{"hull.csv", csv}},
       "case.yaml", ":3:", "hull.draft_m"},
      {"wrong_type", replace_line(case_text(offsets_block), 4, "  draft_m: deep"),
       {{"hull.csv", csv}}, "case.yaml", ":4:", "hull.draft_m"},
      {"unphysical_value", replace_line(case_text(offsets_block), 3, "  length_m: -175.0"),
       {{"hull.csv", csv}}, "case.yaml", ":3:", "hull.length_m"},
      {"stations_out_of_order", case_text(offsets_block), {{"hull.csv", swapped}}, "hull.csv",
       fmt::format(":{}:", station4), "x_from_AP_m"},
      {"malformed_offsets_line", case_text(offsets_block),
       {{"hull.csv", replace_line(csv, station3 + 2, "3.00,26.2500,2,0.0200,0.53x")}}, "hull.csv",
       fmt::format(":{}:", station3 + 2), "half_breadth_m"},
      {"mesh_with_nan", case_text("  mesh:\n    file: hull.gdf\n"), {{"hull.gdf", gdf_nan}},
       "hull.gdf", ":7:", "vertex 3 of panel 1"},
      {"degenerate_facet", case_text("  mesh:\n    file: hull.stl\n"), {{"hull.stl", stl_degenerate}},
       "hull.stl", ":2:", "facet 1"},
      {"missing_file", case_text(offsets_block), {}, "case.yaml", ":6:", "hull.offsets.file"},
  };
}

INSTANTIATE_TEST_SUITE_P(EachErrorClass, CliBadInput, ::testing::ValuesIn(bad_inputs()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace seakeep

namespace seakeep {
namespace {

TEST(Cli, DoubleBodyFlowOfTheWigleyExample) {
  const auto out = testing::scratch_dir("cli-double-body");
  const auto r = testing::run_seakeep(
      fmt::format("double-body {} -o {}", quoted(testing::source_dir() / "examples/wigley3.yaml"), quoted(out)));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto summary = nlohmann::json::parse(std::ifstream(out / "double_body.json"));
  EXPECT_EQ(summary["panels_half_hull"], 40 * 12);
  // Over-pressure at the bow, but never above stagnation (Cp = 1).
  EXPECT_LE(summary["pressure_coefficient_max"].get<double>(), 1.0);
  EXPECT_GT(summary["pressure_coefficient_max"].get<double>(), 0.0);
  EXPECT_LT(summary["pressure_coefficient_min"].get<double>(), 0.0);
  // d'Alembert: no resistance in potential flow without a free surface.
  const double q_s = 0.5 * 1000 * std::pow(summary["speed_m_s"].get<double>(), 2) * 1.35;
  EXPECT_LT(std::abs(summary["pressure_force_x_N"].get<double>()) / q_s, 5e-3);
  std::ifstream vtk(out / "double_body.vtk");
  const std::string text((std::istreambuf_iterator<char>(vtk)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("SCALARS pressure_coefficient double 1"), std::string::npos);
  EXPECT_NE(text.find("VECTORS velocity_m_s double"), std::string::npos);
  EXPECT_NE(text.find("FIELD cell_arrays 1\nm_terms 6 480 double"), std::string::npos);
}

}  // namespace
}  // namespace seakeep
