#pragma once
// The zero-frequency limit of the full variant against the steady solver itself
// (tests/quasi_steady_stiffness_test.cpp, validation/seakeeping/stiffness_validation.cpp).
//
// Held still at a slightly different sinkage or trim, the ship at speed feels a different
// steady force. As omega_e -> 0 the linear seakeeping problem must predict that change: the
// radiation potential of a unit displacement is then the steady flow's change (the hull
// condition's m-terms, the free-surface condition linearised about the steady flow, with
// its B term), and its pressure, with the restoring of the moving hull in the steady
// pressure gradient (-rho s . a_g) and the weight (method.md sec. 4.3-4.7), is the change
// of the steady force.
//
// The steady side takes that change by central differences of nonlinear solves with the
// attitude held at the free-floating equilibrium plus and minus a small sinkage or trim,
// each regridding hull and surface. The seakeeping side takes the equilibrium's steady
// flow, solves the radiation problems at omega_e sqrt(L/g) = 1e-3 (the added-mass part is
// then 1e-6 of the rest) and adds the restoring matrix. The two share only the converged
// steady flow: one displaces the hull and solves again, the other linearises on the fixed
// hull.
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "io/case_model.hpp"
#include "motions/restoring.hpp"
#include "seakeeping/wave_loads.hpp"
#include "steady/steady_solver.hpp"

namespace seakeep::testing {

/// Rows: surge force, heave force, pitch moment (about the earth origin, bow down +);
/// columns: per unit heave u3 (up) and per unit pitch u5 (bow down), motions of the origin.
using StiffnessBlock = Eigen::Matrix<real, 3, 2>;

struct QuasiSteadyStiffness {
  StiffnessBlock steady;   ///< the steady solver's central differences
  StiffnessBlock linear;   ///< radiation at omega_e -> 0 plus the restoring
  /// The restoring with the gravity part of a_g alone on the same hull: what is left when
  /// the steady flow's terms are taken out. steady - gravity and linear - gravity are the
  /// speed effect, the part this comparison checks.
  StiffnessBlock gravity;
  StiffnessBlock radiation;  ///< the radiation part of `linear`
  /// `linear` with every mode's radiation as the moved steady flow
  /// (RadiationSteadyFlow::moved_all_modes), when asked for; otherwise zero.
  StiffnessBlock linear_moved_all = StiffnessBlock::Zero();
  /// The linear model's heave force and pitch moment per unit surge displacement: zero for
  /// the exact problem (the steady flow does not change when the ship is moved along x).
  Vec2 surge_column = Vec2::Zero();
  Index hull_panels = 0, surface_cells = 0;  ///< on the half
  real sinkage_m = 0, trim_rad = 0;          ///< dynamic, of the equilibrium
  real origin_depth_m = 0;                   ///< of the body origin below the earth origin, at the equilibrium
  std::string failure;                       ///< why a steady solve did not converge ("" if all did)

  /// (linear - steady) / (steady - gravity): the error of the linear model's speed effect;
  /// of `linear_side` (linear_moved_all) instead of `linear` when given.
  real speed_effect_error(int row, int column, const StiffnessBlock* linear_side = nullptr) const {
    const StiffnessBlock& l = linear_side ? *linear_side : linear;
    return (l(row, column) - steady(row, column)) / (steady(row, column) - gravity(row, column));
  }
};

namespace detail {

constexpr int surge = 0, heave = 2, pitch = 4;

/// The force (x, z) and pitch moment about the earth origin on the ship held at `attitude`.
inline Eigen::Vector3d held_steady_load(const SteadyProblem& problem, const SteadyOptions& base_options,
                                        const MassProperties& body, const Attitude& attitude, std::string& failure) {
  // Held at `attitude` with the free-surface grid's stations still laid out from the
  // static floating position: moving them with the attitude (where the waterline's ends
  // move, as at the S-175's counter) would put a change of grid into the difference.
  SteadyOptions options = base_options;
  options.free_attitude = false;
  options.held_attitude = attitude;
  const SteadySolution s = solve_steady(problem, options);
  if (!s.converged && failure.empty()) failure = "held at a perturbed attitude: " + s.message;
  const real weight = problem.mass_kg * problem.g;
  const Vec3 cog = attitude.to_earth(body.centre_of_gravity_m);
  // The weight (0, 0, -W) at the centre of gravity: pitch moment (x_g cross G)_y = W x_g.
  return {s.pressure_force_N.x(), s.pressure_force_N.z() - weight, s.pitch_moment_N_m + weight * cog.x()};
}

/// The restoring matrix with the held ship's weight terms: the general form, the wave
/// resistance included. (The run takes the resistance as balanced by thrust and leaves it
/// out; the held ship feels it turn and move with the hull: alpha x F0, u x F0.)
inline Mat6 held_restoring(const UnsteadyDomain& domain, const MassProperties& mass) {
  Mat6 r = restoring_matrix(domain, mass, WeightTerms::general);
  const Mat3 resistance = cross_matrix(Vec3(domain.steady_force_N.x(), 0, 0));
  r.block<3, 3>(0, 3) -= resistance;
  r.block<3, 3>(3, 0) -= resistance;
  return r;
}

inline StiffnessBlock block_of(const Mat6& k, real origin_depth_m) {
  Vec6 unit_heave = Vec6::Zero(), unit_pitch = Vec6::Zero();
  unit_heave(heave) = 1;
  // A trim step turns the hull about the body origin, which sits `origin_depth_m` below
  // the earth origin, so it also moves the earth origin's point by u1 (Attitude::to_earth).
  unit_pitch(pitch) = 1;
  unit_pitch(surge) = origin_depth_m;
  StiffnessBlock b;
  const Vec6 fh = k * unit_heave, fp = k * unit_pitch;
  b.col(0) << fh(surge), fh(heave), fh(pitch);
  b.col(1) << fp(surge), fp(heave), fp(pitch);
  return b;
}

}  // namespace detail

/// The steady options of the zero-frequency checks: `points_per_wavelength` cells per
/// Kelvin wavelength, converged tightly (1e-6) so that the differences are not the
/// iteration's.
inline SteadyOptions tightly_converged_options(real points_per_wavelength) {
  SteadyOptions options;
  options.grid.points_per_wavelength = points_per_wavelength;
  options.tolerance = 1e-6;
  options.max_iterations = 40;
  return options;
}

/// The free-floating steady solution; throws if it does not converge.
inline SteadySolution free_floating_equilibrium(const SteadyProblem& problem, const SteadyOptions& options) {
  SteadySolution equilibrium = solve_steady(problem, options);
  if (!equilibrium.converged) throw std::runtime_error("equilibrium: " + equilibrium.message);
  return equilibrium;
}

/// The wave loads at omega_e sqrt(L/g) = 1e-3: the zero-frequency limit (the added-mass
/// part of the radiation force is then 1e-6 of the rest). In head seas by default; an
/// oblique heading solves the antisymmetric class (sway, roll, yaw) too.
inline WaveLoads zero_frequency_loads(const UnsteadyDomain& domain, real length_m, bool keep_hull_pressure = false,
                                      real heading_rad = M_PI) {
  WaveLoadSolver solver(domain, std::abs(std::sin(heading_rad)) > 1e-9, Vec3::Zero());
  const real omega = 1e-3 * std::sqrt(domain.g / length_m);
  return solver.solve(IncidentWave{omega, heading_rad, domain.g}, keep_hull_pressure);
}

/// Both sides for one ship and grid. `options` the steady options (grid, tolerance); the
/// steps are `step` Lpp in sinkage and `step` rad in trim. `moved_all_modes`: the linear
/// side also with RadiationSteadyFlow::moved_all_modes (linear_moved_all). `inspect`, if
/// given, sees the equilibrium's unsteady domain. `aft_body_cap` false: the linear side
/// without the aft-body cap on the hull Hessian's x-derivatives (steady_domain).
inline QuasiSteadyStiffness quasi_steady_stiffness(const SteadyProblem& problem, const MassProperties& body,
                                                   const SteadyOptions& options, real step = 1e-3,
                                                   bool moved_all_modes = false,
                                                   const std::function<void(const UnsteadyDomain&)>& inspect = {},
                                                   bool aft_body_cap = true) {
  using namespace detail;
  QuasiSteadyStiffness out;
  const SteadySolution equilibrium = free_floating_equilibrium(problem, options);
  const Attitude at = equilibrium.attitude;
  out.sinkage_m = equilibrium.dynamic_sinkage_m();
  out.trim_rad = equilibrium.dynamic_trim_rad();
  out.origin_depth_m = at.sinkage_m;

  const UnsteadyDomain domain = steady_domain(equilibrium, default_hull_offset_fraction, nullptr, aft_body_cap);
  if (inspect) inspect(domain);
  out.hull_panels = domain.hull.panel_count();
  out.surface_cells = Index(domain.surface_points.size());
  const MassProperties mass = body.in_earth_frame(domain.attitude);
  const Mat6 restoring = held_restoring(domain, mass);
  UnsteadyDomain still = domain;
  for (HullBaseFlow& f : still.hull_flow) f.velocity.setZero();
  const Mat6 gravity = held_restoring(still, mass);

  const Mat6 radiation = zero_frequency_loads(domain, problem.length_m).radiation_force.real();

  out.linear = block_of(radiation + restoring, at.sinkage_m);
  out.gravity = block_of(gravity, at.sinkage_m);
  out.radiation = block_of(radiation, at.sinkage_m);
  const Mat6 linear = radiation + restoring;
  out.surge_column << linear(heave, surge), linear(pitch, surge);
  if (moved_all_modes) {
    UnsteadyDomain moved = domain;
    moved.radiation_steady_flow = RadiationSteadyFlow::moved_all_modes;
    const Mat6 moved_radiation = zero_frequency_loads(moved, problem.length_m).radiation_force.real();
    out.linear_moved_all = block_of(moved_radiation + restoring, at.sinkage_m);
  }

  const real d_sinkage = step * problem.length_m, d_trim = step;
  auto held = [&](real ds, real dt) {
    Attitude a = at;
    a.sinkage_m += ds;
    a.trim_rad += dt;
    return held_steady_load(problem, options, body, a, out.failure);
  };
  // u3 is up, sinkage down.
  out.steady.col(0) = -(held(d_sinkage, 0) - held(-d_sinkage, 0)) / (2 * d_sinkage);
  out.steady.col(1) = (held(0, d_trim) - held(0, -d_trim)) / (2 * d_trim);
  return out;
}

}  // namespace seakeep::testing
