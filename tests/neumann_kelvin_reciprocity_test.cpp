// The reciprocity of the classical (Neumann-Kelvin) radiation problem, on Journee's fore-aft
// symmetric Wigley III at Fn 0.3.
//
// Green's second identity for phi = phi_k(U) and psi = phi_j(-U) (tests/support/
// neumann_kelvin_identity.hpp): I - J + L = 0 with
//   I = int_S phi_k(U) (i omega n_j - m_j) dS,   J = int_S phi_j(-U) (i omega n_k + m_k) dS,
// m the uniform stream's m-terms, and L the waterline term. rho I and rho J are the forces
// of Tuck's form at U and -U, so without L this is the Timman-Newman relation
// F_jk(U) = F_kj(-U).
//
// What this checks: that the discrete classical problem obeys the reciprocity of the
// continuous one, and how much of the Timman-Newman relation the waterline term L breaks.
// The residual I - J + L is measured against |I| + |J|. The potentials are the run's own
// (WaveLoadSolver, WaveLoads::hull_potential). For comparison the test also prints the
// Timman-Newman miss of the forces as the run integrates them (the pressure
// -rho (i omega - U d/dx) phi over the hull, method.md sec. 4.6), F_35 = -F_53 by the mirror.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>

#include "seakeeping/unsteady_domain.hpp"
#include "seakeeping/wave_loads.hpp"
#include "support/case_problem.hpp"
#include "support/neumann_kelvin_identity.hpp"

namespace seakeep {
namespace {

using testing::ForeAftMirror;
using testing::GreenIdentity;
using testing::HullField;
using testing::HullPoints;
using testing::WaterlinePanel;
constexpr int heave = testing::heave_mode, pitch = testing::pitch_mode;

/// The classical problem solved as the run solves it (WaveLoadSolver), in head seas at
/// encounter frequency omega_e, with the potentials on the hull.
WaveLoads solve_head_seas(WaveLoadSolver& solver, real omega_e) {
  const UnsteadyDomain& d = solver.domain();
  const real U = d.speed_m_s;
  // Head seas: omega_e = omega + omega^2 U / g.
  const real omega = d.g * (std::sqrt(1 + 4 * U * omega_e / d.g) - 1) / (2 * U);
  return solver.solve(IncidentWave{omega, pi, d.g}, true);
}

/// |F_35 + F_53| / (|F_35| + |F_53|) of the radiation forces as the run integrates them.
real pressure_form_miss(const WaveLoads& loads) {
  const complex f35 = loads.radiation_force(heave, pitch), f53 = loads.radiation_force(pitch, heave);
  return std::abs(f35 + f53) / (std::abs(f35) + std::abs(f53));
}

/// The three terms for phi = phi_k(U), psi = phi_j(-U).
GreenIdentity reciprocity(const UnsteadyDomain& d, const HullPoints& hull, const WaveLoads& loads,
                          const std::vector<Index>& mirror, const std::vector<WaterlinePanel>& waterline,
                          int j, int k) {
  const real w = loads.omega_e;
  const HullField phi = testing::field_from_loads(d, loads, k, testing::radiation_normal_derivative(d, hull, w, k, 1));
  const HullField forward_j = testing::field_from_loads(d, loads, j, {});
  const HullField psi =
      testing::mirrored(forward_j, mirror, testing::mirror_sign(j), testing::radiation_normal_derivative(d, hull, w, j, -1));
  return testing::green_identity(d, hull, waterline, w, phi, psi);
}

struct Level {
  int length_panels, girth_panels;
  real points_per_wavelength;
};

TEST(NeumannKelvinReciprocity, WaterlineTermClosesTheIdentityOnWigleyIII) {
  // omega_e sqrt(L/g) 2.5-4.5: tau 0.75-1.35, the range of the Timman-Newman figures in
  // docs/seakeeping.md. The case's hull (40 x 12) and a finer one; below 17 cells per
  // Kelvin wavelength the grid keeps its 30 cells along the hull.
  const std::vector<real> omegas_nd = {2.5, 3.5, 4.5};
  const std::vector<Level> levels = {{40, 12, 15}, {60, 18, 21}};
  for (const Level& level : levels) {
    testing::ClassicalWigleyIII w =
        testing::classical_wigley_iii(level.length_panels, level.girth_panels, level.points_per_wavelength);
    const UnsteadyDomain& d = w.domain();
    const testing::LoadedCase& c = w.c;
    const HullPoints& hull = w.hull;
    const ForeAftMirror& mirror = w.mirror;
    const std::vector<WaterlinePanel>& waterline = w.waterline;
    std::cout << fmt::format("hull {} x {}, {} cells per Kelvin wavelength ({} + {} unknowns on the half, "
                             "{} waterline panels; mirror centroids at most {:.1e} L apart)\n",
                             level.length_panels, level.girth_panels, level.points_per_wavelength,
                             d.hull.panel_count(), d.source_points.size(), waterline.size(), mirror.largest_distance_m / c.problem.length_m);
    for (const real w_nd : omegas_nd) {
      const real omega_e = w_nd * std::sqrt(c.problem.g / c.problem.length_m);
      const WaveLoads loads = solve_head_seas(*w.solver, omega_e);
      ASSERT_NEAR(loads.omega_e, omega_e, 1e-9 * omega_e);
      // (j, k) = (pitch, heave): the one pair the mirror does not make trivial.
      const GreenIdentity t = reciprocity(d, hull, loads, mirror.panel, waterline, pitch, heave);
      std::cout << fmt::format(
          "  omega_e sqrt(L/g) {:.1f} (tau {:.2f}): |I| {:.4f}, |J| {:.4f}, |L| {:.4f}; "
          "Timman-Newman miss: pressure forces {:.3f}, Tuck's form |I - J| {:.3f}; "
          "with the waterline term |I - J + L| {:.4f} (of |I| + |J|)\n",
          w_nd, omega_e * d.speed_m_s / d.g, std::abs(t.i_term), std::abs(t.j_term), std::abs(t.l_term),
          pressure_form_miss(loads), t.without_waterline(), t.residual());
      if (&level == &levels.back()) {
        EXPECT_GT(t.without_waterline(), 0.1) << "the waterline term no longer matters: check the test";
        EXPECT_LT(t.residual(), 0.03) << "the classical problem no longer obeys the Neumann-Kelvin reciprocity";
      }
    }
  }
}

}  // namespace
}  // namespace seakeep
