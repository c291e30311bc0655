#include "io/steady_output.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <cmath>
#include <ostream>

#include "steady/wave_cut.hpp"

namespace seakeep {
namespace {

using json = nlohmann::ordered_json;

const char* mode_name(SteadyMode mode) {
  return mode == SteadyMode::nonlinear ? "nonlinear" : "linear";
}

void write_csv_header(std::ostream& out, const SteadySolution& s, const char* what) {
  fmt::print(out, "# seakeep steady flow: {}; Fn {:.4f}, U {:.4f} m/s, mode {}{}\n", what,
             s.froude(), s.problem.speed_m_s, mode_name(s.options.mode),
             s.options.free_attitude && s.options.mode == SteadyMode::nonlinear
                 ? ", free sinkage and trim" : ", fixed attitude");
  fmt::print(out, "# frame: x forward from Lpp/2, y to port, z up from the calm waterline; m\n");
  if (!s.converged) fmt::print(out, "# NOT CONVERGED: {}\n", s.message);
}

}  // namespace

json steady_summary_json(const SteadySolution& s) {
  const real rad_to_deg = 180 / pi;
  json j;
  j["froude"] = s.froude();
  j["speed_m_s"] = s.problem.speed_m_s;
  j["water_density_kg_m3"] = s.problem.rho;
  j["gravity_m_s2"] = s.problem.g;
  j["mode"] = mode_name(s.options.mode);
  j["attitude"] = s.options.free_attitude && s.options.mode == SteadyMode::nonlinear ? "free" : "fixed";
  j["converged"] = s.converged;
  j["message"] = s.message;
  j["wave_resistance_N"] = s.wave_resistance_N;
  j["Cw"] = s.wave_resistance_coefficient;
  j["Cw_reference_area_m2"] = s.problem.reference_wetted_surface_m2;
  j["Cw_definition"] = "R_w / (rho/2 U^2 S), S the wetted surface at rest (both sides); R_w from "
                       "pressure integration over the wetted hull";
  if (s.flow) {
    // The cross-check of the pressure integral: the momentum of the wave pattern behind.
    try {
      const WakeCutResistance cut = wave_resistance_from_wake_cuts(s);
      j["wave_cut"] = {{"wave_resistance_N", cut.mean_N},
                       {"Cw", s.resistance_coefficient(cut.mean_N)},
                       {"range_N", {cut.min_N(), cut.max_N()}},
                       {"x_from_m", cut.planes.front().x_cut_m},
                       {"x_to_m", cut.planes.back().x_cut_m},
                       {"cuts", cut.planes.size()},
                       {"definition",
                        "mean over transverse planes behind the ship of linear theory's momentum balance "
                        "rho g/2 int zeta^2 dy + rho/2 int int (phi_y^2 + phi_z^2 - phi_x^2) dz dy, over both "
                        "sides out to the grid's side edge and one Kelvin wavelength deep; range = the "
                        "smallest and largest plane (docs/free-surface.md)"}};
    } catch (const std::invalid_argument& e) {
      j["wave_cut"] = {{"not_computed", e.what()}};
    }
  }
  j["sinkage_m"] = s.dynamic_sinkage_m();
  j["sinkage_over_Lpp"] = s.dynamic_sinkage_m() / s.problem.length_m;
  j["trim_deg"] = s.dynamic_trim_rad() * rad_to_deg;
  j["trim_rad"] = s.dynamic_trim_rad();
  j["sinkage_trim_definition"] =
      "dynamic: relative to the floating position at rest in calm water; sinkage + = deeper, "
      "trim + = bow down";
  j["static_attitude"] = {{"sinkage_m", s.problem.static_attitude.sinkage_m},
                          {"trim_deg", s.problem.static_attitude.trim_rad * rad_to_deg}};
  j["attitude_from_reference_draft"] = {{"sinkage_m", s.attitude.sinkage_m},
                                        {"trim_deg", s.attitude.trim_rad * rad_to_deg}};
  j["pressure_force_N"] = {s.pressure_force_N.x(), s.pressure_force_N.y(), s.pressure_force_N.z()};
  j["pitch_moment_N_m"] = s.pitch_moment_N_m;
  j["iterations"] = s.history.size();
  json residuals = json::array(), history = json::array();
  for (const SteadyIteration& it : s.history) {
    residuals.push_back(it.residual);
    history.push_back({{"iteration", it.iteration},
                       {"residual", it.residual},
                       {"elevation_change_m", it.elevation_change_m},
                       {"sinkage_m", it.attitude.sinkage_m - s.problem.static_attitude.sinkage_m},
                       {"trim_deg", (it.attitude.trim_rad - s.problem.static_attitude.trim_rad) * rad_to_deg},
                       {"wave_resistance_N", it.wave_resistance_N},
                       {"min_vertical_acceleration_m_s2", it.min_vertical_acceleration_m_s2},
                       {"largest_change_at_m", {it.largest_change_at_m.x(), it.largest_change_at_m.y()}},
                       {"limited_cells", it.limited_cells},
                       {"regrid_s", it.regrid_s},
                       {"assembly_s", it.assembly_s},
                       {"factorisation_s", it.factorisation_s},
                       {"evaluation_s", it.evaluation_s}});
  }
  j["residual_history"] = residuals;
  j["residual_definition"] =
      "max |zeta_new - zeta| over the free surface / max |zeta| of the linear (first) step; "
      "converged when it and the changes of sinkage and of trim * Lpp/2, on the same scale, are "
      "below the tolerance";
  j["tolerance"] = s.options.tolerance;
  j["history"] = history;
  const FreeSurfaceGrid& g = s.grid;
  j["grid"] = {{"hull_panels_half", s.hull_mesh.mesh.panel_count()},
               {"free_surface_cells_half", g.size()},
               {"free_surface_columns", g.columns()},
               {"free_surface_rows", g.rows()},
               {"spacing_m", g.spacing_m()},
               {"cells_per_kelvin_wavelength", g.points_per_wavelength(kelvin_wavelength(s.problem.speed_m_s, s.problem.g))},
               {"source_height_spacings", g.options().source_height_spacings},
               {"hull_sheet_above_waterline_spacings", g.options().hull_sheet_above_waterline_spacings},
               {"ahead_lengths", g.options().ahead_lengths},
               {"behind_lengths", g.options().behind_lengths},
               {"side_lengths", g.options().side_lengths}};
  j["warnings"] = s.warnings;
  return j;
}

void write_wave_profile_csv(std::ostream& out, const SteadySolution& s) {
  write_csv_header(out, s, "wave profile on the hull (elevation extrapolated from the first two "
                           "free-surface rows)");
  out << "x_m,zeta_m\n";
  for (const Vec2& p : s.wave_profile) fmt::print(out, "{:.6g},{:.6g}\n", p.x(), p.y());
}

void write_wave_pattern_csv(std::ostream& out, const SteadySolution& s) {
  write_csv_header(out, s, "wave pattern, one row per free-surface cell (y >= 0 half)");
  out << "x_m,y_m,zeta_m,dzeta_dx,dzeta_dy\n";
  for (int i = 0; i < s.grid.columns(); ++i)
    for (int jj = 0; jj < s.grid.rows(); ++jj) {
      const Index c = s.grid.cell(i, jj);
      const Vec2 p = s.grid.centre(i, jj);
      fmt::print(out, "{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", p.x(), p.y(), s.elevation_m[size_t(c)],
                 s.elevation_slope[size_t(c)].x(), s.elevation_slope[size_t(c)].y());
    }
}

PanelMesh wave_pattern_mesh(const SteadySolution& s) {
  const FreeSurfaceGrid& g = s.grid;
  const std::vector<real> heights = g.node_heights(s.elevation_m);
  std::vector<Vec3> vertices;
  for (int i = 0; i <= g.columns(); ++i)
    for (int j = 0; j <= g.rows(); ++j) {
      const Vec2 p = g.node(i, j);
      vertices.emplace_back(p.x(), p.y(), heights[size_t(i) * size_t(g.rows() + 1) + size_t(j)]);
    }
  auto id = [&](int i, int j) { return Index(i) * (g.rows() + 1) + j; };
  std::vector<PanelVertices> panels;
  for (int i = 0; i < g.columns(); ++i)
    for (int j = 0; j < g.rows(); ++j)
      panels.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  std::vector<PanelRole> roles(panels.size(), PanelRole::wetted);
  return PanelMesh(std::move(vertices), std::move(panels), std::move(roles), Symmetry::half_y);
}

}  // namespace seakeep
