#pragma once
// The calm-water flow at forward speed: fully nonlinear wave resistance with dynamic
// sinkage and trim by Jensen's iteration (method.md sec. 3), or its first step alone,
// the Neumann-Kelvin solution.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "geometry/hull.hpp"
#include "steady/free_surface_grid.hpp"
#include "steady/steady_flow.hpp"

namespace seakeep {

enum class SteadyMode {
  nonlinear,  ///< Jensen's iteration to the exact free-surface conditions (the default)
  linear,     ///< one Kelvin step on z = 0 at the static floating position
};

struct SteadyOptions {
  SteadyMode mode = SteadyMode::nonlinear;
  /// false: sinkage and trim held at the static floating position (the paper's "trim and
  /// sinkage suppressed"). The linear mode always holds them.
  bool free_attitude = true;
  /// With free_attitude false (or the linear mode): hold the ship at this attitude instead
  /// of the static one, as a captive model at a given sinkage and trim. The free-surface
  /// grid is still laid out from the static floating position, and sinkage and trim are
  /// still reported from it, so that nearby attitudes are solved on the same stations.
  std::optional<Attitude> held_attitude;
  int max_iterations = 10;
  /// Converged when the change of the elevation, and the change of sinkage and of trim
  /// times Lpp/2, are all below tolerance * the linear solution's maximum elevation.
  real tolerance = 1e-3;
  real relaxation = 1.0;           ///< under-relaxation of the elevation update
  real attitude_relaxation = 1.0;  ///< and of the sinkage and trim update
  /// Linearise the surface position too (the B_s term, method.md sec. 3). Off by default:
  /// B_s needs third derivatives of the last iterate, whose grid-scale noise made the
  /// Wigley diverge at Fn >= 0.32 on 0.02 L grids; the quasi-Newton form (surface frozen,
  /// with the Newton surface update) converges there in 9 steps and as fast as the
  /// consistent form on the default grids.
  bool consistent_linearisation = false;
  /// Over this many Kelvin wavelengths before the downstream edge the free-surface
  /// condition fades from the nonlinear one to the Kelvin condition (on the current
  /// surface). The source sheet ends at that edge; the nonlinear terms fed on the cut
  /// sheet's near field there and made fine grids diverge (docs/free-surface.md). 0: none.
  real outflow_fade_wavelengths = 1.0;
  /// After the Kelvin step no cell's elevation moves by more than this many grid spacings
  /// per step (0: no limit). It acts in the first few steps of fine grids, where the
  /// elevation is a spacing or more; near convergence the changes are far smaller.
  real max_step_spacings = 0.3;
  FreeSurfaceGridOptions grid;
};

/// The ship and its speed. `static_attitude`: the floating position at rest in calm
/// water, where the iteration starts and sinkage and trim are measured from.
struct SteadyProblem {
  const Hull* hull = nullptr;
  HullMeshOptions hull_mesh;
  real length_m = 0;
  real speed_m_s = 0;
  real rho = 1025;
  real g = 9.81;
  real mass_kg = 0;
  Vec3 centre_of_gravity_body_m = Vec3::Zero();
  Attitude static_attitude;
  real reference_wetted_surface_m2 = 0;  ///< at rest, both sides: the Cw reference
};

/// One step of the iteration, for the log and the residual history.
struct SteadyIteration {
  int iteration = 0;                ///< 1 = the Kelvin step
  real elevation_change_m = 0;      ///< max |zeta_new - zeta| over the free surface
  real residual = 0;                ///< the largest change over the linear max elevation
  Attitude attitude;                ///< the floating position this step was solved at
  real wave_resistance_N = 0;
  /// The most negative vertical acceleration a_z of the flow this step was linearised
  /// about, over the free surface (0 for the Kelvin step): a Stokes wave breaks at
  /// a_z = -g/2, where the steady problem has no solution (docs/free-surface.md).
  real min_vertical_acceleration_m_s2 = 0;
  /// Where the surface wanted to move most this step (x, y of that cell, m), and how many
  /// cells the step limit held back: where an iteration starts to run away.
  Vec2 largest_change_at_m = Vec2::Zero();
  int limited_cells = 0;
  real regrid_s = 0, assembly_s = 0, factorisation_s = 0, evaluation_s = 0;
  real total_s() const { return regrid_s + assembly_s + factorisation_s + evaluation_s; }
};

/// The step's diagnostics for a progress line: "min a_z ... m/s^2  largest change at x ...
/// y ... m (N cells limited)".
std::string describe_step_diagnostics(const SteadyIteration& step);

struct SteadySolution {
  SteadyProblem problem;
  SteadyOptions options;
  Attitude attitude;                ///< of the final flow
  HullMesh hull_mesh;               ///< wetted panels only, to the final wave profile
  FreeSurfaceGrid grid;
  std::vector<real> elevation_m;    ///< zeta0 per free-surface cell
  std::vector<Vec2> elevation_slope;  ///< (d zeta/dx, d zeta/dy) per cell
  std::vector<Vec2> wave_profile;   ///< (x, zeta) along the hull
  std::optional<SteadyFlow> flow;
  std::vector<Vec3> hull_velocity;  ///< grad Phi at the hull collocation points
  std::vector<real> hull_pressure_Pa;  ///< p0 = rho (U^2/2 - |grad Phi|^2/2 - g z)
  Vec3 pressure_force_N = Vec3::Zero();  ///< on the whole hull (both sides)
  real pitch_moment_N_m = 0;         ///< about the earth y axis, bow down +
  real wave_resistance_N = 0;        ///< -force x
  real wave_resistance_coefficient = 0;
  std::vector<SteadyIteration> history;
  bool converged = false;
  std::string message;               ///< why it stopped
  std::vector<std::string> warnings;

  real froude() const;
  /// A resistance as a coefficient: R / (rho/2 U^2 S), S the wetted surface at rest (both
  /// sides); 0 without a reference area.
  real resistance_coefficient(real resistance_N) const;
  real dynamic_sinkage_m() const { return attitude.sinkage_m - problem.static_attitude.sinkage_m; }
  real dynamic_trim_rad() const { return attitude.trim_rad - problem.static_attitude.trim_rad; }
};

using SteadyProgress = std::function<void(const SteadyIteration&)>;

/// Solves the steady problem. Never throws for a diverging or unconverged iteration: the
/// result says converged = false and why. Throws std::invalid_argument for U <= 0.
SteadySolution solve_steady(const SteadyProblem& problem, const SteadyOptions& options,
                            const SteadyProgress& progress = {});

/// The pre-solve check: the free-surface grid the solver would build, against the Kelvin
/// wavelength (too few cells per wavelength, the discrete wavenumber off by more than
/// 1 %). Findings are warnings; solve_steady repeats them in its result.
std::vector<std::string> check_steady_problem(const SteadyProblem& problem, const SteadyOptions& options);

/// The free-surface grid the solver starts from: at the static floating position, inner
/// edge on the calm waterline, spacing from the Kelvin wavelength and `options.grid`.
FreeSurfaceGrid free_surface_grid_for(const SteadyProblem& problem, const SteadyOptions& options);
/// The same with other grid options (the unsteady grid, when it is not the steady one).
FreeSurfaceGrid free_surface_grid_for(const SteadyProblem& problem, const FreeSurfaceGridOptions& options);

/// A hull mesh's waterline in the plane, stern to bow (x increasing, y >= 0): the
/// free-surface grid's inner edge.
std::vector<Vec2> waterline_in_plane(const HullMesh& mesh);

/// 2 pi U^2 / g.
real kelvin_wavelength(real speed_m_s, real g);

}  // namespace seakeep
