#pragma once
// The geometry and the base flow of the unsteady problem at one speed: the steady wetted
// hull and the free-surface grid on the steady wave surface (method.md sec. 4), with the
// steady flow sampled where the unsteady conditions need it.
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/attitude.hpp"
#include "geometry/panel_mesh.hpp"
#include "seakeeping/unsteady_free_surface_condition.hpp"
#include "steady/free_surface_grid.hpp"
#include "steady/steady_solver.hpp"

namespace seakeep {

/// The steady flow at a hull collocation point: velocity, Hessian of Phi (for the
/// m-terms) and the steady pressure.
struct HullBaseFlow {
  Vec3 velocity = Vec3::Zero();
  Mat3 hessian = Mat3::Zero();
  real pressure_Pa = 0;  ///< p0 = rho (U^2/2 - |grad Phi|^2/2 - g z)
};

/// How the radiation problems take in the steady flow.
enum class RadiationSteadyFlow : std::uint8_t {
  /// phi_j = -psi_j + chi_j for all six modes, psi_j = s_j . grad phi_s the steady flow
  /// carried along by the motion (phi_s = Phi + U x the steady disturbance, s_j the
  /// displacement field of mode j; seakeeping/moved_steady_flow.hpp). psi_j meets the
  /// disturbance's part of the m-term hull condition exactly, so chi_j has
  /// d chi / dn = i omega_e n_j + m_j(uniform stream) on the hull: the hull Hessian drops out,
  /// with its errors at the hull's sharp edges. On the surface chi_j meets
  /// L(omega_e) chi_j = L(omega_e) psi_j, which takes the steady flow's third derivatives
  /// there; for surge and sway L0 psi_j = 0 exactly (moved along x or y the steady flow is
  /// the same flow), and that part is left out, so a surge or sway at omega_e -> 0
  /// changes no force (docs/theory.md sec. 3.4a).
  moved_all_modes,
  /// The same for surge and sway only; heave and the rotations take the m-terms of the
  /// hull Hessian (method.md sec. 4.4 as written).
  moved_translations,
  /// The m-terms of the hull Hessian for every mode (method.md sec. 4.4 as written);
  /// kept for the check that shows why not.
  hull_hessian,
};

/// "moved_translations", "moved_all_modes", "hull_hessian": the case file's names.
std::string to_string(RadiationSteadyFlow form);

/// Everything the unsteady operators need at one speed. On the y >= 0 half
/// (`half_domain`, solved with image sources in y) or on the whole domain.
struct UnsteadyDomain {
  std::string description;         ///< "classical (uniform flow, z = 0)", ...
  real speed_m_s = 0;
  real g = 9.81;
  real rho = 1025;
  bool half_domain = true;
  Attitude attitude;               ///< the steady floating position
  PanelMesh hull;                  ///< wetted panels, earth frame
  std::vector<HullBaseFlow> hull_flow;   ///< one per hull panel
  std::vector<Vec3> surface_points;      ///< collocation points on the steady surface
  std::vector<Vec3> source_points;       ///< raised, staggered point sources
  std::vector<FreeSurfaceBaseFlow> surface_flow;  ///< one per collocation point
  FreeSurfaceGrid grid;            ///< the half grid (kept for outputs)
  Vec3 steady_force_N = Vec3::Zero();   ///< -int p0 n dS over the whole hull
  Vec3 steady_moment_N_m = Vec3::Zero();  ///< -int p0 (x cross n) dS, about the origin
  /// Hull panels whose Hessian is the sources' own off the panel (steady_domain).
  Index hull_hessian_off_surface_panels = 0;
  RadiationSteadyFlow radiation_steady_flow = RadiationSteadyFlow::moved_translations;
};

/// The classical variant (method.md sec. 6): Phi = -U x, flat surface z = 0, the hull at
/// its static floating position to the calm waterline. The grid is the one the steady
/// solver would build for this problem (the same cells as the full variant's).
UnsteadyDomain classical_domain(const SteadyProblem& problem, const SteadyOptions& options);

/// Linearised about a converged steady solution: its wetted hull and attitude, its grid
/// on the final wave surface, Phi and derivatives from its flow. The hull Hessian (the
/// m-terms, the steady acceleration) comes from the steady surface velocity
/// (bem/surface_velocity_hessian.hpp); on panels where that fit has too few neighbours
/// (a transom cap one panel wide) it is the sources' Hessian `hull_offset_fraction` of
/// the panel's size off the panel. In the aft body its x-derivatives are capped at their
/// largest value at 80 % Lpp from the bow (method.md sec. 4.4: the components H_xx, H_xy,
/// H_xz, clipped in magnitude, sign kept); `aft_body_cap` false leaves them as they are
/// (for studies of what the cap does: docs/validation.md sec. 5.3b).
///
/// With `grid_options` the free surface is a grid of its own instead of the steady
/// solver's: stations from the static waterline's ends as the steady grid's, inner edge
/// on the steady wetted hull's waterline, and each collocation point on the steady wave
/// surface, where the steady flow satisfies the dynamic condition
/// g zeta + |grad Phi|^2 / 2 = U^2 / 2 (Newton steps in zeta from zeta = 0, slope
/// g + a_z kept at least g/2 as in the steady iteration). On the steady grid's own cells
/// this gives back the steady elevation, to 3.7e-9 m in tests/unsteady_grid_test.cpp.
/// How far off the panel, in its size, the sources' Hessian is taken where the fit has too
/// few neighbours (steady_domain).
constexpr real default_hull_offset_fraction = 0.25;
UnsteadyDomain steady_domain(const SteadySolution& steady, real hull_offset_fraction = default_hull_offset_fraction,
                             const FreeSurfaceGridOptions* grid_options = nullptr, bool aft_body_cap = true);

/// The steady wave surface at points (x, y) of the plane, from the dynamic condition on
/// the steady flow (see steady_domain); `newton_steps` steps from zeta = 0.
std::vector<real> steady_elevation_at(const SteadySolution& steady, const std::vector<Vec2>& points,
                                      int newton_steps = 6);

/// The same problem on the whole domain: hull, grid and base flow mirrored in y. For the
/// check that the symmetric split changes nothing.
UnsteadyDomain whole_domain(const UnsteadyDomain& half);

/// The hull's source sheet: the wetted panels, continued above the waterline as far as the
/// domain's grid asks (FreeSurfaceGrid::hull_sheet_height_m, geometry/sheet_continuation.hpp).
/// What PanelSources is built from.
PanelMesh hull_source_sheet(const UnsteadyDomain& domain);

}  // namespace seakeep
