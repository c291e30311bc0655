#pragma once
// Radiation and diffraction at one wave frequency and heading: the unit radiation
// potentials and the diffraction potential on the steady hull and surface, and the forces
// their pressure exerts (method.md sec. 4.4-4.6). Motions are the next layer's business.
#include <array>
#include <optional>

#include "seakeeping/incident_wave.hpp"
#include "seakeeping/unsteady_operator.hpp"

namespace seakeep {

using Vec6c = Eigen::Matrix<complex, 6, 1>;
using Mat6c = Eigen::Matrix<complex, 6, 6>;

/// Where each part of one frequency's time went, in seconds.
struct WaveLoadTimings {
  real combine_s = 0, factor_s = 0, solve_s = 0, forces_s = 0;
  real total_s() const { return combine_s + factor_s + solve_s + forces_s; }
};

/// Hydrodynamic forces on the whole hull about the earth-frame origin, complex amplitudes
/// with time factor exp(+i omega_e t); modes surge, sway, heave, roll, pitch, yaw.
struct WaveLoads {
  IncidentWave wave;
  real omega_e = 0;
  real tau = 0;
  /// Column j: the force of the radiation pressure -rho (i omega_e + V . grad) phi_j for
  /// a unit amplitude of mode j: F_kj = -int p_j n_k dS (n_k generalised, into the fluid).
  /// Columns of modes not excited (sway, roll, yaw in head seas) are zero.
  Mat6c radiation_force = Mat6c::Zero();
  bool antisymmetric_solved = false;
  Vec6c incident_force = Vec6c::Zero();     ///< Froude-Krylov, per metre of wave amplitude
  Vec6c diffraction_force = Vec6c::Zero();  ///< per metre of wave amplitude
  Vec6c exciting_force() const { return incident_force + diffraction_force; }
  /// x-velocity of the incident and diffracted wave at the propeller (per metre of wave
  /// amplitude), for the surge correction (method.md sec. 5).
  complex propeller_inflow = 0;
  /// (1/S) int d phi_w / dx dS over the wetted hull.
  complex orbital_velocity = 0;
  /// The unsteady pressure -rho (i omega_e + V . grad) phi at the panel centroids of the
  /// whole hull, when asked for (`solve(wave, true)`): rows the half hull's panels, then
  /// their mirror images (for a half domain); columns the six radiation problems (per
  /// unit motion of the origin: Pa/m, Pa/rad; zero for the modes not excited), the
  /// diffraction and the incident wave (per metre of wave amplitude, Pa/m).
  ComplexMatrix hull_pressure;
  /// The potential phi itself at the same points and in the same columns, asked for with
  /// the pressure (the incident column is the incident wave's potential).
  ComplexMatrix hull_potential;
  WaveLoadTimings timings;
};

/// Columns of WaveLoads::hull_pressure after the six modes.
inline constexpr Index diffraction_pressure_column = 6, incident_pressure_column = 7;

/// The operators of one speed, assembled once; then `solve` per heading and frequency.
class WaveLoadSolver {
 public:
  /// `antisymmetric`: assemble the antisymmetric class too (needed unless every heading
  /// is 0 or 180 deg). A whole-domain `domain` has a single class with all modes.
  WaveLoadSolver(UnsteadyDomain domain, bool antisymmetric, Vec3 propeller_m);

  const UnsteadyDomain& domain() const { return domain_; }
  /// One incident wave; the antisymmetric class is solved only for oblique headings.
  /// `keep_hull_pressure`: also return the pressure of every problem on the hull.
  /// Not const: the system matrix's memory is kept from one call to the next.
  WaveLoads solve(const IncidentWave& wave, bool keep_hull_pressure = false);
  /// Frees the memory solve() keeps (one N x N complex matrix) when no more solves follow.
  void release_workspace() { system_ = ComplexMatrix(); }

 private:
  UnsteadyDomain domain_;
  Vec3 propeller_m_;
  real wetted_surface_m2_ = 0;
  /// The modes solved as the moved steady flow psi_j plus chi_j (RadiationSteadyFlow):
  /// what every solve needs of psi_j, computed once per speed.
  struct MovedSteadyFlow {
    std::vector<real> hull_psi;            ///< psi per hull panel
    /// V . grad psi per hull panel, in two parts: s . (H V), whose force is
    /// acceleration_force, and (S V) . w, integrated panel by panel
    std::vector<real> hull_acceleration, hull_rotation;
    std::vector<real> surface_l0;          ///< L0 psi per surface point (zero for surge and sway)
    std::vector<real> surface_psi, surface_l1;  ///< psi and L1 psi = B psi + 2 V . grad psi
    /// -rho int (s . H V) N dS by the restoring's rule (steady_convective_acceleration_load)
    Vec6 acceleration_force = Vec6::Zero();
  };
  std::array<std::optional<MovedSteadyFlow>, 6> moved_;  ///< per mode; empty where the m-terms are used
  bool moved_steady_flow(int mode) const { return moved_[size_t(mode)].has_value(); }
  UnsteadyOperator symmetric_;
  std::optional<UnsteadyOperator> antisymmetric_;
  /// d/dx at the propeller of each unit source of the symmetric (or whole-domain) class:
  /// the diffracted inflow is this row times the strengths. On y = 0 the antisymmetric
  /// class adds nothing.
  DenseVector propeller_row_;
  /// The memory of the system matrix, reused by every class and frequency: a fresh
  /// N x N complex matrix costs about 30 times more in first-touch page faults than
  /// combining the operator into it (docs/performance.md).
  ComplexMatrix system_;
};

/// tau = omega_e U / g.
real encounter_tau(real omega_e, real speed_m_s, real g);

}  // namespace seakeep
