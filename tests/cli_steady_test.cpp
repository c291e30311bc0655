// `seakeep steady` end to end: the Wigley example converges and writes its files with
// their units; a zero speed is bad input (exit 2, nothing written); a coarse grid warns;
// a diverging iteration exits with code 3 and says converged: false; a grid too large for
// the machine's memory is refused before the work starts (exit 5, nothing written).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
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


/// A classic Wigley case with the given speed and steady section.
std::string wigley_case(double beam_m, const std::string& speed, const std::string& steady) {
  return fmt::format(
      "name: steady test\n"
      "hull:\n  length_m: 1.0\n  beam_m: {}\n  draft_m: {}\n"
      "  wigley:\n    family: classic\n    freeboard_m: 0.1\n"
      "environment:\n  water_density_kg_m3: 1000.0\n  gravity_m_s2: 9.81\n"
      "loading:\n  mass_from_displacement: true\n  centre_of_gravity: {{x_m: 0.0, z_m: 0.0}}\n"
      "  radii_of_gyration_m: [0.04, 0.25, 0.25]\n"
      "speed:\n  {}\n"
      "numerics:\n  hull_panels: {{length: 40, girth: 8}}\n"
      "{}",
      beam_m, beam_m / 1.6, speed, steady);
}

TEST(CliSteady, WigleyExampleConvergesAndWritesItsResults) {
  const auto out = scratch_dir("cli-steady");
  const auto r = run_seakeep(
      fmt::format("steady {} -o {}", quoted(source_dir() / "examples/wigley_classic.yaml"), quoted(out)));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("step  1"), std::string::npos) << "progress on stderr";
  const auto j = nlohmann::json::parse(std::ifstream(out / "steady.json"));
  EXPECT_EQ(j["seakeep_output"], "steady");
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_NEAR(j["froude"].get<double>(), 0.3, 1e-12);
  for (const char* key : {"speed_m_s", "water_density_kg_m3", "gravity_m_s2", "wave_resistance_N", "Cw", "sinkage_m",
                          "trim_deg", "iterations"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GT(j["wave_resistance_N"].get<double>(), 0);
  EXPECT_GT(j["sinkage_m"].get<double>(), 0);
  EXPECT_EQ(j["residual_history"].size(), j["iterations"].get<size_t>());
  EXPECT_LE(j["iterations"].get<int>(), 10);
  // The Kelvin step is linearised about the uniform stream (a_z = 0); the converged Wigley
  // stays clear of breaking (a_z = -g/2) at every later step.
  EXPECT_EQ(j["history"][0]["min_vertical_acceleration_m_s2"].get<double>(), 0.0);
  for (const auto& step : j["history"]) {
    EXPECT_LE(step["min_vertical_acceleration_m_s2"].get<double>(), 0.0);
    EXPECT_GT(step["min_vertical_acceleration_m_s2"].get<double>(), -0.5 * 9.81);
    EXPECT_EQ(step["largest_change_at_m"].size(), 2u);
  }
  // The step limit acts after the Kelvin step only, and a converged step is not one it held
  // back (else the small last change would be the limit's, not the iteration's).
  EXPECT_EQ(j["history"].front()["limited_cells"].get<int>(), 0);
  EXPECT_EQ(j["history"].back()["limited_cells"].get<int>(), 0);

  const std::string profile = read_all(out / "wave_profile.csv");
  EXPECT_NE(profile.find("\nx_m,zeta_m\n"), std::string::npos);
  EXPECT_EQ(profile.find("NOT CONVERGED"), std::string::npos);
  const std::string pattern = read_all(out / "wave_pattern.csv");
  EXPECT_NE(pattern.find("\nx_m,y_m,zeta_m,dzeta_dx,dzeta_dy\n"), std::string::npos);
  const std::string vtk = read_all(out / "wave_pattern.vtk");
  const int cells = j["grid"]["free_surface_cells_half"].get<int>();
  EXPECT_NE(vtk.find(fmt::format("CELL_DATA {}", cells)), std::string::npos);
  EXPECT_NE(vtk.find("SCALARS zeta_m"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(out / "steady_hull.vtk"));
}

TEST(CliSteady, ZeroSpeedIsBadInputNamingTheField) {
  const auto dir = scratch_dir("cli-steady-zero");
  write_text(dir / "case.yaml", wigley_case(0.1, "froude: 0.0", ""));
  const auto r = run_seakeep(fmt::format("steady {} -o {}", quoted(dir / "case.yaml"), quoted(dir / "out")));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("case.yaml:17"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("speed.froude"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(CliSteady, ACoarseGridIsWarnedAbout) {
  const auto dir = scratch_dir("cli-steady-coarse");
  write_text(dir / "case.yaml",
             wigley_case(0.1, "froude: 0.3",
                         "steady:\n  mode: linear\n  free_surface: {points_per_wavelength: 6, cells_along_hull: 2}\n"));
  const auto r = run_seakeep(fmt::format("steady {} -o {}", quoted(dir / "case.yaml"), quoted(dir / "out")));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: free surface: 6.2 cells per Kelvin wavelength"), std::string::npos)
      << r.output;
  const auto j = nlohmann::json::parse(std::ifstream(dir / "out" / "steady.json"));
  EXPECT_FALSE(j["warnings"].empty());
}

TEST(CliSteady, ADivergingIterationExitsWithCodeThreeAndIsMarkedNotConverged) {
  // A very full Wigley (L/B = 4) at Fn 0.25: the surface update explodes (steady_solver_test).
  const auto dir = scratch_dir("cli-steady-diverging");
  write_text(dir / "case.yaml", wigley_case(0.25, "froude: 0.25", ""));
  const auto r = run_seakeep(fmt::format("steady {} -o {}", quoted(dir / "case.yaml"), quoted(dir / "out")));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("residual history"), std::string::npos) << r.output;
  const auto j = nlohmann::json::parse(std::ifstream(dir / "out" / "steady.json"));
  EXPECT_FALSE(j["converged"].get<bool>());
  EXPECT_NE(read_all(dir / "out" / "wave_profile.csv").find("NOT CONVERGED"), std::string::npos);
}

TEST(CliSteady, AProblemTooLargeForTheMemoryIsRefusedBeforeTheSolve) {
  // About a million free-surface cells: dense systems of ~80 TB.
  const auto dir = scratch_dir("cli-steady-too-large");
  write_text(dir / "case.yaml",
             wigley_case(0.1, "froude: 0.3",
                         "steady:\n  mode: linear\n  free_surface: {points_per_wavelength: 200, transverse_growth: 1.0,"
                         " side_lengths: 2.0, behind_lengths: 2.0, ahead_lengths: 1.0}\n"));
  const auto r = run_seakeep(fmt::format("steady {} -o {}", quoted(dir / "case.yaml"), quoted(dir / "out")));
  EXPECT_EQ(r.exit_code, 5) << r.output;
  EXPECT_NE(r.output.find("free-surface cells) needs"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("GiB of memory"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

}  // namespace
}  // namespace seakeep
