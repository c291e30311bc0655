// The reciprocity of the classical (Neumann-Kelvin) radiation problem, on Journee's fore-aft
// symmetric Wigley III at Fn 0.3.
//
// Green's second identity for phi = phi_k(U) and psi = phi_j(-U), with the Neumann-Kelvin
// conditions (i omega - U d/dx)^2 phi + g phi_z = 0 and its reverse-speed twin on z = 0,
// reduces the free-surface integral to the waterline, by integrating its x-derivatives
// (the reciprocity argument of Timman & Newman 1962 with this free-surface condition):
//   I - J + L = 0,
//   I = int_S phi_k(U) (i omega n_j - m_j) dS,   J = int_S phi_j(-U) (i omega n_k + m_k) dS,
//   L = (1/g) oint_WL [2 i omega U phi psi + U^2 (phi psi_x - psi phi_x)] mu_x dl,
// n into the fluid, m the uniform stream's m-terms, mu the waterline's normal out of the
// free surface (into the hull). rho I and rho J are the forces of Tuck's form at U and -U,
// so without L this is the Timman-Newman relation F_jk(U) = F_kj(-U). For a hull that is
// its own mirror image in x the reverse-speed potentials are the forward ones mirrored:
// phi_3(-U)(x) = phi_3(U)(-x), phi_5(-U)(x) = -phi_5(U)(-x), so one forward-speed run
// holds every term.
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
#include <map>
#include <stdexcept>

#include "bem/double_body.hpp"
#include "kernels/source_sets.hpp"
#include "seakeeping/rigid_body_modes.hpp"
#include "seakeeping/unsteady_domain.hpp"
#include "seakeeping/wave_loads.hpp"
#include "support/case_problem.hpp"

namespace seakeep {
namespace {

constexpr int heave = 2, pitch = 4;

/// Sign of a mode's potential under the mirror x -> -x at reverse speed.
real mirror_sign(int mode) { return mode == pitch ? -1.0 : 1.0; }

/// The panel whose centroid is nearest the mirror image (-x, y, z) of each panel's. The
/// mesher closes the ends with triangles that are not exact mirror images of each other,
/// so the match is nearest, and the largest distance is reported.
struct ForeAftMirror {
  std::vector<Index> panel;
  real largest_distance_m = 0;
  int inexact = 0;  ///< panels matched farther than 1e-9 m
};

ForeAftMirror fore_aft_mirror(const PanelMesh& hull) {
  ForeAftMirror mirror;
  const auto& c = hull.centroids();
  for (Index a = 0; a < hull.panel_count(); ++a) {
    const Vec3 image(-c[size_t(a)].x(), c[size_t(a)].y(), c[size_t(a)].z());
    Index best = 0;
    for (Index b = 1; b < hull.panel_count(); ++b)
      if ((c[size_t(b)] - image).norm() < (c[size_t(best)] - image).norm()) best = b;
    const real distance = (c[size_t(best)] - image).norm();
    mirror.panel.push_back(best);
    mirror.largest_distance_m = std::max(mirror.largest_distance_m, distance);
    if (distance > 1e-9) ++mirror.inexact;
  }
  return mirror;
}

/// A panel on the calm waterline: its top edge on z = 0 and the panel below it, whose
/// values extrapolate the top panel's to z = 0.
struct WaterlinePanel {
  Index panel = -1, below = -1;
  real mu_x_dl = 0;  ///< the top edge's length times mu_x, mu horizontal, into the hull
};

std::vector<WaterlinePanel> waterline_panels(const PanelMesh& hull) {
  std::map<std::pair<Index, Index>, std::vector<Index>> by_edge;
  for (Index p = 0; p < hull.panel_count(); ++p)
    for (int c = 0; c < 4; ++c) {
      const Index a = hull.panels()[size_t(p)][size_t(c)], b = hull.panels()[size_t(p)][size_t((c + 1) % 4)];
      if (a != b) by_edge[{std::min(a, b), std::max(a, b)}].push_back(p);
    }
  std::vector<WaterlinePanel> result;
  for (Index p = 0; p < hull.panel_count(); ++p) {
    const auto& v = hull.panels()[size_t(p)];
    std::vector<Index> top, bottom;
    for (int c = 0; c < 4; ++c) {
      const Index i = v[size_t(c)];
      auto& side = std::abs(hull.vertices()[size_t(i)].z()) < 1e-9 ? top : bottom;
      if (std::find(side.begin(), side.end(), i) == side.end()) side.push_back(i);
    }
    if (top.size() != 2) continue;
    const Vec3 a = hull.vertices()[size_t(top[0])], b = hull.vertices()[size_t(top[1])];
    Vec2 mu(b.y() - a.y(), a.x() - b.x());  // perpendicular to the edge, length |b - a|
    const Vec3& n = hull.normals()[size_t(p)];
    if (mu.x() * n.x() + mu.y() * n.y() > 0) mu = -mu;  // into the hull
    WaterlinePanel w{p, -1, mu.x()};
    if (bottom.size() == 2) {
      const auto& shared = by_edge[{std::min(bottom[0], bottom[1]), std::max(bottom[0], bottom[1])}];
      for (const Index q : shared)
        if (q != p) w.below = q;
    }
    result.push_back(w);
  }
  return result;
}

/// The classical problem solved as the run solves it (WaveLoadSolver), in head seas at
/// encounter frequency omega_e: its loads, and phi and phi_x of the heave and pitch
/// potentials on the y >= 0 half (columns heave, pitch) at the collocation points.
struct RadiationOnHull {
  WaveLoads loads;
  ComplexMatrix potential, potential_x;
};

RadiationOnHull solve_heave_and_pitch(WaveLoadSolver& solver, real omega_e) {
  const UnsteadyDomain& d = solver.domain();
  const real U = d.speed_m_s;
  const complex i(0, 1);
  // Head seas: omega_e = omega + omega^2 U / g.
  const real omega = d.g * (std::sqrt(1 + 4 * U * omega_e / d.g) - 1) / (2 * U);
  RadiationOnHull r{solver.solve(IncidentWave{omega, pi, d.g}, true), {}, {}};
  const Index nh = d.hull.panel_count();
  r.potential.resize(nh, 2);
  r.potential_x.resize(nh, 2);
  for (const int mode : {heave, pitch}) {
    const Index c = mode == heave ? 0 : 1;
    r.potential.col(c) = r.loads.hull_potential.col(mode).head(nh);
    // In the uniform stream p = -rho (i omega_e phi - U phi_x).
    r.potential_x.col(c) =
        (r.loads.hull_pressure.col(mode).head(nh) / d.rho + i * r.loads.omega_e * r.potential.col(c)) / U;
  }
  return r;
}

/// The hull's collocation points and normals, where the solver sets the hull condition.
struct HullPoints {
  std::vector<Vec3> points, normals;
};

HullPoints hull_points(const UnsteadyDomain& d) {
  const PanelSources panels(d.hull, ImageSystem::symmetric_in_y());
  return {panels.collocation_points(), panels.collocation_normals()};
}

struct Reciprocity {
  complex i_term, j_term, l_term;
  /// Both relative to |I| + |J|, as docs/seakeeping.md states the Timman-Newman miss.
  real residual() const { return std::abs(i_term - j_term + l_term) / (std::abs(i_term) + std::abs(j_term)); }
  /// The Timman-Newman relation in Tuck's form, without the waterline term.
  real tuck_form_miss() const { return std::abs(i_term - j_term) / (std::abs(i_term) + std::abs(j_term)); }
};

/// |F_35 + F_53| / (|F_35| + |F_53|) of the radiation forces as the run integrates them.
real pressure_form_miss(const WaveLoads& loads) {
  const complex f35 = loads.radiation_force(heave, pitch), f53 = loads.radiation_force(pitch, heave);
  return std::abs(f35 + f53) / (std::abs(f35) + std::abs(f53));
}

/// The three terms for phi = phi_k(U), psi = phi_j(-U), on the y >= 0 half.
Reciprocity reciprocity(const UnsteadyDomain& d, const HullPoints& hull, const RadiationOnHull& r,
                        const std::vector<Index>& mirror, const std::vector<WaterlinePanel>& waterline,
                        real omega_e, int j, int k) {
  const complex i(0, 1);
  const real U = d.speed_m_s, s = mirror_sign(j);
  const Index cj = j == heave ? 0 : 1, ck = k == heave ? 0 : 1;
  Reciprocity out{0, 0, 0};
  for (Index p = 0; p < d.hull.panel_count(); ++p) {
    const Vec3& x = hull.points[size_t(p)];
    const Vec3& n = hull.normals[size_t(p)];
    const Vec6 normal = generalised_normal(x, n);
    const Vec6 m = m_terms(x, n, d.hull_flow[size_t(p)].velocity, d.hull_flow[size_t(p)].hessian);
    const real area = d.hull.areas()[size_t(p)];
    const complex psi = s * r.potential(mirror[size_t(p)], cj);
    out.i_term += r.potential(p, ck) * (i * omega_e * normal[j] - m[j]) * area;
    out.j_term += psi * (i * omega_e * normal[k] + m[k]) * area;
  }
  for (const WaterlinePanel& w : waterline) {
    // Values on z = 0: linear through the centroids of the top panel and the one below.
    const real z1 = hull.points[size_t(w.panel)].z();
    auto at_waterline = [&](const ComplexMatrix& field, Index panel, Index below, Index column) {
      if (below < 0) return complex(field(panel, column));
      const real z2 = hull.points[size_t(below)].z();
      return field(panel, column) + (field(panel, column) - field(below, column)) * (0 - z1) / (z1 - z2);
    };
    const Index pm = mirror[size_t(w.panel)];
    Index bm = -1;
    if (w.below >= 0) bm = mirror[size_t(w.below)];
    const complex phi = at_waterline(r.potential, w.panel, w.below, ck);
    const complex phi_x = at_waterline(r.potential_x, w.panel, w.below, ck);
    const complex psi = s * at_waterline(r.potential, pm, bm, cj);
    const complex psi_x = -s * at_waterline(r.potential_x, pm, bm, cj);
    out.l_term += (2.0 * i * omega_e * U * phi * psi + U * U * (phi * psi_x - psi * phi_x)) * w.mu_x_dl / d.g;
  }
  return out;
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
    const testing::LoadedCase c =
        testing::load_case("examples/wigley3_journee.yaml", level.length_panels, level.girth_panels);
    SteadyOptions steady;
    steady.grid.points_per_wavelength = level.points_per_wavelength;
    WaveLoadSolver solver(classical_domain(c.problem, steady), false, Vec3::Zero());
    const UnsteadyDomain& d = solver.domain();
    const HullPoints hull = hull_points(d);
    const ForeAftMirror mirror = fore_aft_mirror(d.hull);
    const std::vector<WaterlinePanel> waterline = waterline_panels(d.hull);
    std::cout << fmt::format("hull {} x {}, {} cells per Kelvin wavelength ({} + {} unknowns on the half, "
                             "{} waterline panels; mirror centroids at most {:.1e} L apart)\n",
                             level.length_panels, level.girth_panels, level.points_per_wavelength,
                             d.hull.panel_count(), d.source_points.size(), waterline.size(), mirror.largest_distance_m / c.problem.length_m);
    for (const real w_nd : omegas_nd) {
      const real omega_e = w_nd * std::sqrt(c.problem.g / c.problem.length_m);
      const RadiationOnHull r = solve_heave_and_pitch(solver, omega_e);
      ASSERT_NEAR(r.loads.omega_e, omega_e, 1e-9 * omega_e);
      // (j, k) = (pitch, heave): the one pair the mirror does not make trivial.
      const Reciprocity t = reciprocity(d, hull, r, mirror.panel, waterline, omega_e, pitch, heave);
      std::cout << fmt::format(
          "  omega_e sqrt(L/g) {:.1f} (tau {:.2f}): |I| {:.4f}, |J| {:.4f}, |L| {:.4f}; "
          "Timman-Newman miss: pressure forces {:.3f}, Tuck's form |I - J| {:.3f}; "
          "with the waterline term |I - J + L| {:.4f} (of |I| + |J|)\n",
          w_nd, omega_e * d.speed_m_s / d.g, std::abs(t.i_term), std::abs(t.j_term), std::abs(t.l_term),
          pressure_form_miss(r.loads), t.tuck_form_miss(), t.residual());
      if (&level == &levels.back()) {
        EXPECT_GT(t.tuck_form_miss(), 0.1) << "the waterline term no longer matters: check the test";
        EXPECT_LT(t.residual(), 0.03) << "the classical problem no longer obeys the Neumann-Kelvin reciprocity";
      }
    }
  }
}

}  // namespace
}  // namespace seakeep
