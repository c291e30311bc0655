#include "seakeeping/unsteady_domain.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "bem/surface_velocity_hessian.hpp"
#include "geometry/sheet_continuation.hpp"
#include "kernels/source_sets.hpp"
#include "seakeeping/rigid_body_modes.hpp"
#include "steady/free_surface_condition.hpp"

namespace seakeep {
namespace {

/// -int p0 n dS and -int p0 (x cross n) dS over both sides, p0 one value per panel of the
/// y >= 0 half (a y-even field).
void integrate_steady_pressure(UnsteadyDomain& d) {
  d.steady_force_N.setZero();
  d.steady_moment_N_m.setZero();
  for (Index i = 0; i < d.hull.panel_count(); ++i) {
    const Vec3& c = d.hull.centroids()[size_t(i)];
    const Vec3 f = -d.hull_flow[size_t(i)].pressure_Pa * d.hull.areas()[size_t(i)] * d.hull.normals()[size_t(i)];
    d.steady_force_N += f;
    d.steady_moment_N_m += c.cross(f);
    if (d.half_domain) {
      const Vec3 fm = mirrored_in_y(f);
      d.steady_force_N += fm;
      d.steady_moment_N_m += mirrored_in_y(c).cross(fm);
    }
  }
}

Mat3 mirror_tensor(const Mat3& h) {
  const Mat3 s = Vec3(1, -1, 1).asDiagonal();
  return s * h * s;
}

/// T_ijk mirrored in y: each y index changes the sign (order xxx, xxy, xxz, xyy, xyz,
/// xzz, yyy, yyz, yzz, zzz).
ThirdDerivatives mirror_third(const ThirdDerivatives& t) {
  static constexpr std::array<real, 10> sign{1, -1, 1, 1, -1, 1, -1, 1, -1, 1};
  ThirdDerivatives m;
  for (size_t c = 0; c < t.size(); ++c) m[c] = sign[c] * t[c];
  return m;
}

}  // namespace

std::string to_string(RadiationSteadyFlow form) {
  switch (form) {
    case RadiationSteadyFlow::moved_all_modes: return "moved_all_modes";
    case RadiationSteadyFlow::moved_translations: return "moved_translations";
    case RadiationSteadyFlow::hull_hessian: return "hull_hessian";
  }
  return "?";
}

UnsteadyDomain classical_domain(const SteadyProblem& problem, const SteadyOptions& options) {
  // The grid is sized from the Kelvin wavelength, and the staggered radiation condition
  // needs tau > 0.25: both need a forward speed.
  if (!(problem.speed_m_s > 0))
    throw std::invalid_argument(fmt::format("unsteady problem: the speed must be > 0, got {} m/s",
                                            problem.speed_m_s));
  if (!problem.hull) throw std::invalid_argument("unsteady problem: no hull");
  UnsteadyDomain d;
  d.description = "classical: uniform flow Phi = -U x, flat surface z = 0, calm waterline";
  d.speed_m_s = problem.speed_m_s;
  d.g = problem.g;
  d.rho = problem.rho;
  d.attitude = problem.static_attitude;
  d.hull = wetted_part(problem.hull->mesh(problem.static_attitude, Waterline{}, problem.hull_mesh).mesh);
  const PanelSources panels(d.hull, ImageSystem::symmetric_in_y());
  const std::vector<Vec3> points = panels.collocation_points();
  for (const Vec3& p : points)
    d.hull_flow.push_back({Vec3(-problem.speed_m_s, 0, 0), Mat3::Zero(), -problem.rho * problem.g * p.z()});
  d.grid = free_surface_grid_for(problem, options);
  const std::vector<real> flat(size_t(d.grid.size()), 0.0);
  d.surface_points = d.grid.collocation_points(flat);
  d.source_points = d.grid.source_points(flat);
  d.surface_flow.assign(d.surface_points.size(), FreeSurfaceBaseFlow{Vec3(-problem.speed_m_s, 0, 0), Mat3::Zero(), 0, {}});
  integrate_steady_pressure(d);
  return d;
}

std::vector<real> steady_elevation_at(const SteadySolution& steady, const std::vector<Vec2>& points,
                                      int newton_steps) {
  if (!steady.flow) throw std::invalid_argument("steady elevation: the steady solution has no flow");
  const real U = steady.problem.speed_m_s, g = steady.problem.g;
  std::vector<real> zeta(points.size(), 0.0);
  std::vector<Vec3> at(points.size());
  for (int step = 0; step < newton_steps; ++step) {
    for (size_t i = 0; i < points.size(); ++i) at[i] = Vec3(points[i].x(), points[i].y(), zeta[i]);
    const std::vector<Influence> f = steady.flow->evaluate(at, {false, true, true, false});
    for (size_t i = 0; i < points.size(); ++i)
      zeta[i] = dynamic_condition_newton_step(zeta[i], f[i].gradient, (f[i].hessian * f[i].gradient).z(), U, g);
  }
  return zeta;
}

UnsteadyDomain steady_domain(const SteadySolution& steady, real hull_offset_fraction,
                             const FreeSurfaceGridOptions* grid_options, bool aft_body_cap) {
  if (!steady.flow) throw std::invalid_argument("unsteady problem: the steady solution has no flow");
  const SteadyFlow& flow = *steady.flow;
  const SteadyProblem& problem = steady.problem;
  UnsteadyDomain d;
  d.description = steady.options.free_attitude
                      ? "full: linearised about the nonlinear steady flow, free sinkage and trim"
                      : "fixed attitude: nonlinear steady flow, sinkage and trim suppressed";
  d.speed_m_s = problem.speed_m_s;
  d.g = problem.g;
  d.rho = problem.rho;
  d.attitude = steady.attitude;
  d.hull = steady.hull_mesh.mesh;
  const PanelSources panels(d.hull, ImageSystem::symmetric_in_y());
  const std::vector<Vec3> points = panels.collocation_points();
  if (points.size() != steady.hull_velocity.size())
    throw std::logic_error("unsteady problem: steady hull data do not match its mesh");

  // The hull Hessian (m-terms, steady acceleration) from the steady surface velocity, not
  // from second derivatives of the sources: those carry the edge singularity of the hull's
  // source sheet at the waterline (bem/surface_velocity_hessian.hpp). Panels whose
  // neighbours do not span their plane take the sources' Hessian a little off the panel.
  const SurfaceHessians fit = hessian_from_surface_velocity(d.hull, points, d.hull.normals(), steady.hull_velocity,
                                                            ImageSystem::symmetric_in_y());
  std::vector<Vec3> off_surface;
  std::vector<size_t> unfitted;
  for (size_t i = 0; i < points.size(); ++i)
    if (!fit.fitted[i]) {
      unfitted.push_back(i);
      off_surface.push_back(points[i] + hull_offset_fraction * std::sqrt(d.hull.areas()[i]) * d.hull.normals()[i]);
    }
  const std::vector<Influence> off_values = flow.evaluate(off_surface, {false, false, true, false});
  std::vector<Mat3> hessian = fit.hessian;
  for (size_t k = 0; k < unfitted.size(); ++k) hessian[unfitted[k]] = off_values[k].hessian;
  d.hull_hessian_off_surface_panels = Index(unfitted.size());
  for (size_t i = 0; i < points.size(); ++i)
    d.hull_flow.push_back({steady.hull_velocity[i], hessian[i], steady.hull_pressure_Pa[i]});

  // The aft-body cap on the x-derivatives (method.md sec. 4.4).
  if (aft_body_cap) {
    real x_fore = -1e300;
    for (const Vec3& p : points) x_fore = std::max(x_fore, p.x());
    const real x_cap = x_fore - 0.8 * problem.length_m, band = 0.03 * problem.length_m;
    Vec3 cap = Vec3::Zero();
    for (size_t i = 0; i < points.size(); ++i)
      if (std::abs(points[i].x() - x_cap) <= band)
        for (int k = 0; k < 3; ++k) cap[k] = std::max(cap[k], std::abs(d.hull_flow[i].hessian(0, k)));
    for (size_t i = 0; i < points.size(); ++i) {
      if (points[i].x() >= x_cap) continue;
      Mat3& h = d.hull_flow[i].hessian;
      for (int k = 0; k < 3; ++k) {
        h(0, k) = std::clamp(h(0, k), -cap[k], cap[k]);
        h(k, 0) = h(0, k);
      }
    }
  }

  std::vector<real> elevation = steady.elevation_m;
  if (grid_options) {
    d.grid = free_surface_grid_for(problem, *grid_options);
    d.grid.set_inner_edge(waterline_in_plane(steady.hull_mesh));
    std::vector<Vec2> centres;
    for (int i = 0; i < d.grid.columns(); ++i)
      for (int j = 0; j < d.grid.rows(); ++j) centres.push_back(d.grid.centre(i, j));
    elevation = steady_elevation_at(steady, centres);
    d.description += "; free-surface grid of its own on the steady wave surface";
  } else {
    d.grid = steady.grid;
  }
  d.surface_points = d.grid.collocation_points(elevation);
  d.source_points = d.grid.source_points(elevation);
  const std::vector<Influence> surface_values = flow.evaluate(d.surface_points, {false, true, true, true});
  const real g = problem.g;
  for (const Influence& f : surface_values) {
    FreeSurfaceBaseFlow b;
    b.velocity = f.gradient;
    b.hessian = f.hessian;
    b.third = f.third;
    b.b = steady_b_coefficient(combined_condition_z_derivative(f.gradient, f.hessian, f.third, g), f.gradient,
                               f.hessian, g);
    d.surface_flow.push_back(b);
  }
  integrate_steady_pressure(d);
  return d;
}

UnsteadyDomain whole_domain(const UnsteadyDomain& half) {
  if (!half.half_domain) return half;
  UnsteadyDomain d = half;
  d.half_domain = false;
  d.hull = whole_mesh_from_half(half.hull);
  for (const HullBaseFlow& f : half.hull_flow)
    d.hull_flow.push_back({mirrored_in_y(f.velocity), mirror_tensor(f.hessian), f.pressure_Pa});
  for (size_t i = 0; i < half.surface_points.size(); ++i) {
    d.surface_points.push_back(mirrored_in_y(half.surface_points[i]));
    d.source_points.push_back(mirrored_in_y(half.source_points[i]));
    const FreeSurfaceBaseFlow& f = half.surface_flow[i];
    d.surface_flow.push_back({mirrored_in_y(f.velocity), mirror_tensor(f.hessian), f.b, mirror_third(f.third)});
  }
  return d;
}

PanelMesh hull_source_sheet(const UnsteadyDomain& domain) {
  return continued_above_waterline(domain.hull, domain.grid.hull_sheet_height_m());
}

}  // namespace seakeep
