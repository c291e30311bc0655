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
// The residual I - J + L is measured against |I| + |J|. For comparison the test also prints
// the Timman-Newman miss of the forces as the code integrates them (the pressure
// -rho (i omega - U d/dx) phi over the hull, method.md sec. 4.6), F_35 = -F_53 by the mirror.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <stdexcept>

#include "bem/dense_lu.hpp"
#include "bem/double_body.hpp"
#include "seakeeping/rigid_body_modes.hpp"
#include "seakeeping/unsteady_domain.hpp"
#include "seakeeping/unsteady_operator.hpp"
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

/// phi and phi_x of every unit radiation potential on the hull, at encounter frequency
/// omega_e, classical base flow; columns heave, pitch.
struct RadiationOnHull {
  ComplexMatrix potential, potential_x;
};

RadiationOnHull solve_heave_and_pitch(const UnsteadyDomain& d, const UnsteadyOperator& op, real omega_e) {
  const complex i(0, 1);
  const ComplexDenseLu lu(op.system(omega_e));
  ComplexMatrix rhs = ComplexMatrix::Zero(op.size(), 2);
  for (Index k = 0; k < op.hull_count; ++k) {
    const Vec3& x = op.hull_points[size_t(k)];
    const Vec3& n = op.hull_normals[size_t(k)];
    const Vec6 normal = generalised_normal(x, n);
    const Vec6 m = m_terms(x, n, d.hull_flow[size_t(k)].velocity, d.hull_flow[size_t(k)].hessian);
    rhs(k, 0) = i * omega_e * normal[heave] + m[heave];
    rhs(k, 1) = i * omega_e * normal[pitch] + m[pitch];
  }
  const ComplexMatrix strengths = lu.solve(rhs);
  // V . grad phi = -U phi_x in the uniform stream.
  return {op.hull_potential_t.transpose().cast<complex>() * strengths,
          -op.hull_convective_t.transpose().cast<complex>() * strengths / d.speed_m_s};
}

struct Reciprocity {
  complex i_term, j_term, l_term;
  /// Both relative to |I| + |J|, as docs/seakeeping.md states the Timman-Newman miss.
  real residual() const { return std::abs(i_term - j_term + l_term) / (std::abs(i_term) + std::abs(j_term)); }
  /// The Timman-Newman relation in Tuck's form, without the waterline term.
  real tuck_form_miss() const { return std::abs(i_term - j_term) / (std::abs(i_term) + std::abs(j_term)); }
};

/// |F_35 + F_53| / (|F_35| + |F_53|) of the pressure-integrated radiation forces
/// F_jk = rho int (i omega phi_k - U phi_k,x) n_j dS (n into the fluid).
real pressure_form_miss(const UnsteadyDomain& d, const UnsteadyOperator& op, const RadiationOnHull& r, real omega_e) {
  const complex i(0, 1);
  complex f35 = 0, f53 = 0;
  for (Index p = 0; p < op.hull_count; ++p) {
    const Vec6 normal = generalised_normal(op.hull_points[size_t(p)], op.hull_normals[size_t(p)]);
    const real area = d.hull.areas()[size_t(p)];
    auto pressure_over_rho = [&](Index column) {
      return i * omega_e * r.potential(p, column) - d.speed_m_s * r.potential_x(p, column);
    };
    f53 += pressure_over_rho(0) * normal[pitch] * area;
    f35 += pressure_over_rho(1) * normal[heave] * area;
  }
  return std::abs(f35 + f53) / (std::abs(f35) + std::abs(f53));
}

/// The three terms for phi = phi_k(U), psi = phi_j(-U), on the y >= 0 half.
Reciprocity reciprocity(const UnsteadyDomain& d, const UnsteadyOperator& op, const RadiationOnHull& r,
                        const std::vector<Index>& mirror, const std::vector<WaterlinePanel>& waterline,
                        real omega_e, int j, int k) {
  const complex i(0, 1);
  const real U = d.speed_m_s, s = mirror_sign(j);
  const Index cj = j == heave ? 0 : 1, ck = k == heave ? 0 : 1;
  Reciprocity out{0, 0, 0};
  for (Index p = 0; p < op.hull_count; ++p) {
    const Vec3& x = op.hull_points[size_t(p)];
    const Vec3& n = op.hull_normals[size_t(p)];
    const Vec6 normal = generalised_normal(x, n);
    const Vec6 m = m_terms(x, n, d.hull_flow[size_t(p)].velocity, d.hull_flow[size_t(p)].hessian);
    const real area = d.hull.areas()[size_t(p)];
    const complex psi = s * r.potential(mirror[size_t(p)], cj);
    out.i_term += r.potential(p, ck) * (i * omega_e * normal[j] - m[j]) * area;
    out.j_term += psi * (i * omega_e * normal[k] + m[k]) * area;
  }
  for (const WaterlinePanel& w : waterline) {
    // Values on z = 0: linear through the centroids of the top panel and the one below.
    const real z1 = op.hull_points[size_t(w.panel)].z();
    auto at_waterline = [&](const ComplexMatrix& field, Index panel, Index below, Index column) {
      if (below < 0) return complex(field(panel, column));
      const real z2 = op.hull_points[size_t(below)].z();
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
    const UnsteadyDomain d = classical_domain(c.problem, steady);
    const UnsteadyOperator op = assemble_unsteady_operator(d, ImageSystem::symmetric_in_y());
    const ForeAftMirror mirror = fore_aft_mirror(d.hull);
    const std::vector<WaterlinePanel> waterline = waterline_panels(d.hull);
    std::cout << fmt::format("hull {} x {}, {} cells per Kelvin wavelength ({} + {} unknowns on the half, "
                             "{} waterline panels; mirror centroids at most {:.1e} L apart)\n",
                             level.length_panels, level.girth_panels, level.points_per_wavelength, op.hull_count,
                             op.surface_count, waterline.size(), mirror.largest_distance_m / c.problem.length_m);
    for (const real w_nd : omegas_nd) {
      const real omega_e = w_nd * std::sqrt(c.problem.g / c.problem.length_m);
      const RadiationOnHull r = solve_heave_and_pitch(d, op, omega_e);
      // (j, k) = (pitch, heave): the one pair the mirror does not make trivial.
      const Reciprocity t = reciprocity(d, op, r, mirror.panel, waterline, omega_e, pitch, heave);
      std::cout << fmt::format(
          "  omega_e sqrt(L/g) {:.1f} (tau {:.2f}): |I| {:.4f}, |J| {:.4f}, |L| {:.4f}; "
          "Timman-Newman miss: pressure forces {:.3f}, Tuck's form |I - J| {:.3f}; "
          "with the waterline term |I - J + L| {:.4f} (of |I| + |J|)\n",
          w_nd, omega_e * d.speed_m_s / d.g, std::abs(t.i_term), std::abs(t.j_term), std::abs(t.l_term),
          pressure_form_miss(d, op, r, omega_e), t.tuck_form_miss(), t.residual());
      if (&level == &levels.back()) {
        EXPECT_GT(t.tuck_form_miss(), 0.1) << "the waterline term no longer matters: check the test";
        EXPECT_LT(t.residual(), 0.03) << "the classical problem no longer obeys the Neumann-Kelvin reciprocity";
      }
    }
  }
}

}  // namespace
}  // namespace seakeep
