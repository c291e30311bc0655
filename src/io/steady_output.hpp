#pragma once
// The steady solution's output files: summary (JSON), wave profile and wave pattern (CSV),
// and the free surface as a panel mesh for VTK.
#include <iosfwd>
#include <nlohmann/json.hpp>

#include "geometry/panel_mesh.hpp"
#include "steady/steady_solver.hpp"

namespace seakeep {

/// The fields of steady.json that come from the solution itself (docs/outputs.md): speed,
/// resistance, sinkage and trim, convergence and its history, grid sizes, timings.
nlohmann::ordered_json steady_summary_json(const SteadySolution& solution);

/// x_m, zeta_m along the hull, stern to bow; a `#` comment header says the conventions
/// (and NOT CONVERGED when the solution is not).
void write_wave_profile_csv(std::ostream& out, const SteadySolution& solution);
/// x_m, y_m, zeta_m, dzeta_dx, dzeta_dy per free-surface cell (the y >= 0 half).
void write_wave_pattern_csv(std::ostream& out, const SteadySolution& solution);

/// The free surface as quadrilateral panels through the grid nodes at their heights
/// (for drawing), one panel per cell in the cells' order.
PanelMesh wave_pattern_mesh(const SteadySolution& solution);

}  // namespace seakeep
