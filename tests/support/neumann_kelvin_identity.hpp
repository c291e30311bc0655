#pragma once
// Green's second identity for two potentials of the classical (Neumann-Kelvin) problem on a
// fore-aft symmetric hull: phi at speed U and psi at speed -U, both with the Neumann-Kelvin
// conditions (i omega - U d/dx)^2 phi + g phi_z = 0 and its reverse-speed twin on z = 0.
// Integrating the free-surface integral's x-derivatives leaves a waterline term (Timman &
// Newman 1962, with this free-surface condition):
//   I - J + L = 0,   I = int_S phi dpsi/dn dS,   J = int_S psi dphi/dn dS,
//   L = (1/g) oint_WL [2 i omega U phi psi + U^2 (phi psi_x - psi phi_x)] mu_x dl,
// n into the fluid, mu the waterline's normal out of the free surface (into the hull).
// For a hull that is its own mirror image in x the reverse-speed radiation potentials are
// the forward ones mirrored: phi_3(-U)(x) = phi_3(U)(-x), phi_5(-U)(x) = -phi_5(U)(-x), so
// one forward-speed run holds every term. Used by tests/neumann_kelvin_reciprocity_test.cpp
// (two radiation potentials) and tests/haskind_relation_test.cpp (diffraction against
// radiation).
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <vector>

#include "bem/double_body.hpp"
#include "kernels/source_sets.hpp"
#include "seakeeping/rigid_body_modes.hpp"
#include "seakeeping/unsteady_domain.hpp"
#include "seakeeping/wave_loads.hpp"
#include "support/case_problem.hpp"

namespace seakeep::testing {

inline constexpr int heave_mode = 2, pitch_mode = 4;

/// Sign of a mode's potential under the mirror x -> -x at reverse speed.
inline real mirror_sign(int mode) { return mode == pitch_mode ? -1.0 : 1.0; }

/// The panel whose centroid is nearest the mirror image (-x, y, z) of each panel's. The
/// mesher closes the ends with triangles that are not exact mirror images of each other,
/// so the match is nearest, and the largest distance is reported.
struct ForeAftMirror {
  std::vector<Index> panel;
  real largest_distance_m = 0;
  int inexact = 0;  ///< panels matched farther than 1e-9 m
};

inline ForeAftMirror fore_aft_mirror(const PanelMesh& hull) {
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

inline std::vector<WaterlinePanel> waterline_panels(const PanelMesh& hull) {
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

/// The hull's collocation points and normals, where the solver sets the hull condition.
struct HullPoints {
  std::vector<Vec3> points, normals;
};

inline HullPoints hull_points(const UnsteadyDomain& d) {
  const PanelSources panels(d.hull, ImageSystem::symmetric_in_y());
  return {panels.collocation_points(), panels.collocation_normals()};
}

/// Journee's Wigley III (examples/wigley3_journee.yaml) at its Fn in the classical problem,
/// with `length_panels` x `girth_panels` hull panels and `points_per_wavelength` cells per
/// Kelvin wavelength: the solver and what the identity needs of its hull.
struct ClassicalWigleyIII {
  LoadedCase c;
  std::unique_ptr<WaveLoadSolver> solver;
  HullPoints hull;
  ForeAftMirror mirror;
  std::vector<WaterlinePanel> waterline;
  const UnsteadyDomain& domain() const { return solver->domain(); }
};

inline ClassicalWigleyIII classical_wigley_iii(int length_panels, int girth_panels, real points_per_wavelength) {
  ClassicalWigleyIII w{load_case("examples/wigley3_journee.yaml", length_panels, girth_panels), {}, {}, {}, {}};
  SteadyOptions steady;
  steady.grid.points_per_wavelength = points_per_wavelength;
  w.solver = std::make_unique<WaveLoadSolver>(classical_domain(w.c.problem, steady), false, Vec3::Zero());
  w.hull = hull_points(w.domain());
  w.mirror = fore_aft_mirror(w.domain().hull);
  w.waterline = waterline_panels(w.domain().hull);
  return w;
}

/// dphi/dn of mode k's unit radiation potential at speed +U (`sign` +1) or -U (-1): i omega
/// n_k + sign m_k, m the uniform stream's m-terms (they change sign with the speed).
inline Eigen::VectorXcd radiation_normal_derivative(const UnsteadyDomain& d, const HullPoints& hull, real omega_e,
                                                    int mode, real sign) {
  const complex i(0, 1);
  Eigen::VectorXcd out(d.hull.panel_count());
  for (Index p = 0; p < d.hull.panel_count(); ++p) {
    const Vec3& x = hull.points[size_t(p)];
    const Vec3& n = hull.normals[size_t(p)];
    const Vec6 m = m_terms(x, n, d.hull_flow[size_t(p)].velocity, d.hull_flow[size_t(p)].hessian);
    out[p] = i * omega_e * generalised_normal(x, n)[mode] + sign * m[mode];
  }
  return out;
}

/// A potential on the y >= 0 half hull at the collocation points: its value, its
/// x-derivative and its normal derivative (n into the fluid).
struct HullField {
  Eigen::VectorXcd value, x_derivative, normal_derivative;
};

/// The potential of column `column` of a run's hull_potential, with phi_x from its
/// pressure p = -rho (i omega_e phi - U phi_x) in the uniform stream.
inline HullField field_from_loads(const UnsteadyDomain& d, const WaveLoads& loads, Index column,
                                  Eigen::VectorXcd normal_derivative) {
  const Index nh = d.hull.panel_count();
  const complex i(0, 1);
  HullField f{loads.hull_potential.col(column).head(nh), {}, std::move(normal_derivative)};
  f.x_derivative = (loads.hull_pressure.col(column).head(nh) / d.rho + i * loads.omega_e * f.value) / d.speed_m_s;
  return f;
}

/// The reverse-speed field of a fore-aft symmetric hull: `forward` mirrored in x with the
/// mode's sign (its x-derivative changes sign once more); its normal derivative is given.
inline HullField mirrored(const HullField& forward, const std::vector<Index>& mirror, real sign,
                          Eigen::VectorXcd normal_derivative) {
  HullField f{Eigen::VectorXcd(forward.value.size()), Eigen::VectorXcd(forward.value.size()), std::move(normal_derivative)};
  for (Index p = 0; p < Index(mirror.size()); ++p) {
    f.value[p] = sign * forward.value[mirror[size_t(p)]];
    f.x_derivative[p] = -sign * forward.x_derivative[mirror[size_t(p)]];
  }
  return f;
}

struct GreenIdentity {
  complex i_term, j_term, l_term;
  /// I - J + L relative to |I| + |J|.
  real residual() const { return std::abs(i_term - j_term + l_term) / (std::abs(i_term) + std::abs(j_term)); }
  /// The same without the waterline term (the Timman-Newman relation in Tuck's form).
  real without_waterline() const { return std::abs(i_term - j_term) / (std::abs(i_term) + std::abs(j_term)); }
};

/// I, J and L for phi (speed U) and psi (speed -U) on the y >= 0 half.
inline GreenIdentity green_identity(const UnsteadyDomain& d, const HullPoints& hull,
                                    const std::vector<WaterlinePanel>& waterline, real omega_e,
                                    const HullField& phi, const HullField& psi) {
  const complex i(0, 1);
  const real U = d.speed_m_s;
  GreenIdentity out{0, 0, 0};
  for (Index p = 0; p < d.hull.panel_count(); ++p) {
    const real area = d.hull.areas()[size_t(p)];
    out.i_term += phi.value[p] * psi.normal_derivative[p] * area;
    out.j_term += psi.value[p] * phi.normal_derivative[p] * area;
  }
  for (const WaterlinePanel& w : waterline) {
    // Values on z = 0: linear through the centroids of the top panel and the one below.
    const real z1 = hull.points[size_t(w.panel)].z();
    auto at_waterline = [&](const Eigen::VectorXcd& field) {
      if (w.below < 0) return complex(field[w.panel]);
      const real z2 = hull.points[size_t(w.below)].z();
      return field[w.panel] + (field[w.panel] - field[w.below]) * (0 - z1) / (z1 - z2);
    };
    const complex f = at_waterline(phi.value), f_x = at_waterline(phi.x_derivative);
    const complex g = at_waterline(psi.value), g_x = at_waterline(psi.x_derivative);
    out.l_term += (2.0 * i * omega_e * U * f * g + U * U * (f * g_x - g * f_x)) * w.mu_x_dl / d.g;
  }
  return out;
}

}  // namespace seakeep::testing
