// The Haskind relation of the classical (Neumann-Kelvin) problem at forward speed, on
// Journee's fore-aft symmetric Wigley III at Fn 0.3 in head seas, at the wavelengths of
// the restrained-model experiment (lambda/L 1.25-2.0, docs/validation.md sec. 5.5).
//
// Green's second identity (tests/support/neumann_kelvin_identity.hpp) for phi = phi_D, the
// diffraction potential at speed U, and psi = phi_j(-U), the reverse-speed radiation
// potential of heave or pitch: I - J + L = 0 with
//   I = int_S phi_D (i omega n_j - m_j) dS,   J = -int_S phi_j(-U) dphi_w/dn dS,
// phi_w the incident wave (dphi_D/dn = -dphi_w/dn on the hull), L the waterline term. rho I
// is the diffraction force in Tuck's form; J and L give it from the incident wave and the
// radiation potential alone (Newman's 1965 form of Haskind's relation, here with the
// waterline term of the Neumann-Kelvin free-surface condition). Tuck's form is not the
// force the run integrates: it moves U phi_x onto the m-terms, which takes a stream
// tangent to the hull, and the uniform stream of the classical problem is not. The test
// prints both.
//
// What this checks: that the discrete diffraction solution and the discrete radiation
// solutions obey the identity the continuous problem gives them. They share the operator
// but not the right-hand side (the diffraction problem's hull condition comes from the
// incident wave), so a diffraction forcing that is wrong, or a wave that is not the one the
// radiation problems see, shows here. The potentials are the run's own (WaveLoadSolver,
// WaveLoads::hull_potential); a fore-aft symmetric hull gives the reverse-speed ones by the
// mirror.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "seakeeping/unsteady_domain.hpp"
#include "seakeeping/wave_loads.hpp"
#include "support/case_problem.hpp"
#include "support/neumann_kelvin_identity.hpp"

namespace seakeep {
namespace {

using testing::GreenIdentity;
using testing::HullField;
using testing::HullPoints;
constexpr int heave = testing::heave_mode, pitch = testing::pitch_mode;

/// dphi_D/dn = -n . grad phi_w at the collocation points.
Eigen::VectorXcd diffraction_normal_derivative(const HullPoints& hull, const IncidentWave& wave) {
  Eigen::VectorXcd out(Index(hull.points.size()));
  for (size_t p = 0; p < hull.points.size(); ++p) {
    const Eigen::Vector3cd grad = wave.gradient(hull.points[p]);
    out[Index(p)] = -(grad.x() * hull.normals[p].x() + grad.y() * hull.normals[p].y() + grad.z() * hull.normals[p].z());
  }
  return out;
}

struct Level {
  int length_panels, girth_panels;
  real points_per_wavelength;
};

TEST(HaskindRelation, DiffractionAgreesWithTheReverseSpeedRadiationOnWigleyIII) {
  const std::vector<real> wavelengths_over_l = {1.25, 1.5, 1.75, 2.0};
  const std::vector<Level> levels = {{40, 12, 15}, {60, 18, 21}};  // the case's hull, and finer
  for (const Level& level : levels) {
    const testing::ClassicalWigleyIII w =
        testing::classical_wigley_iii(level.length_panels, level.girth_panels, level.points_per_wavelength);
    const UnsteadyDomain& d = w.domain();
    const testing::LoadedCase& c = w.c;
    const HullPoints& hull = w.hull;
    std::cout << fmt::format("hull {} x {}, {} cells per Kelvin wavelength ({} + {} unknowns on the half)\n",
                             level.length_panels, level.girth_panels, level.points_per_wavelength,
                             d.hull.panel_count(), d.source_points.size());
    for (const real lambda_over_l : wavelengths_over_l) {
      const real k = 2 * pi / (lambda_over_l * c.problem.length_m);
      const IncidentWave wave{std::sqrt(k * d.g), pi, d.g};  // head seas
      const WaveLoads loads = w.solver->solve(wave, true);
      const HullField phi = testing::field_from_loads(d, loads, diffraction_pressure_column,
                                                      diffraction_normal_derivative(hull, wave));
      for (const int j : {heave, pitch}) {
        const HullField forward = testing::field_from_loads(d, loads, j, {});
        const HullField psi = testing::mirrored(forward, w.mirror.panel, testing::mirror_sign(j),
                                                testing::radiation_normal_derivative(d, hull, loads.omega_e, j, -1));
        const GreenIdentity t = testing::green_identity(d, hull, w.waterline, loads.omega_e, phi, psi);
        std::cout << fmt::format(
            "  lambda/L {:.2f} (omega_e sqrt(L/g) {:.2f}, tau {:.2f}), {}: |I| {:.4g}, |J| {:.4g}, |L| {:.4g}; "
            "|I - J| {:.3f}, with the waterline term |I - J + L| {:.4f} (of |I| + |J|); "
            "|diffraction force|, N/m: Tuck's form 2 rho |I| {:.4g}, as the run integrates the pressure {:.4g}\n",
            lambda_over_l, loads.omega_e * std::sqrt(c.problem.length_m / d.g), loads.tau,
            j == heave ? "heave" : "pitch", std::abs(t.i_term), std::abs(t.j_term), std::abs(t.l_term),
            t.without_waterline(), t.residual(), std::abs(2.0 * d.rho * t.i_term),
            std::abs(loads.diffraction_force[j]));
        if (&level == &levels.back()) {
          EXPECT_LT(t.residual(), 0.03) << "lambda/L " << lambda_over_l << " mode " << j;
          // So that the test fails if the identity held without its waterline term.
          EXPECT_GT(t.without_waterline(), 3 * t.residual()) << "lambda/L " << lambda_over_l << " mode " << j;
        }
      }
    }
  }
}

}  // namespace
}  // namespace seakeep
