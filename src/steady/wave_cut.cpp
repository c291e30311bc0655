#include "steady/wave_cut.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "core/gauss_legendre.hpp"

namespace seakeep {
namespace {

/// The aftmost point of the wetted hull.
real stern_x(const SteadySolution& s) {
  real x_stern = std::numeric_limits<real>::infinity();
  for (const Vec3& v : s.hull_mesh.mesh.vertices()) x_stern = std::min(x_stern, v.x());
  return x_stern;
}

}  // namespace

WaveCutResistance wave_resistance_from_transverse_cut(const SteadySolution& s, real x_cut) {
  if (!s.flow) throw std::invalid_argument("wave cut: the steady solution has no flow");
  const FreeSurfaceGrid& grid = s.grid;
  const real x_aft = grid.centre(0, 0).x();
  const real x_stern = stern_x(s);
  if (!(x_cut > x_aft && x_cut < x_stern))
    throw std::invalid_argument(fmt::format("wave cut: x = {:.4g} m is not between the grid's aft edge "
                                            "({:.4g} m) and the stern ({:.4g} m)", x_cut, x_aft, x_stern));
  int i = 0;
  while (i + 1 < grid.columns() && grid.centre(i + 1, 0).x() <= x_cut) ++i;
  const real xa = grid.centre(i, 0).x(), xb = grid.centre(i + 1, 0).x();
  const real t = (x_cut - xa) / (xb - xa);

  const real U = s.problem.speed_m_s, g = s.problem.g, rho = s.problem.rho;
  WaveCutResistance cut;
  cut.x_cut_m = x_cut;
  cut.depth_m = kelvin_wavelength(U, g);
  // Two panels in depth: the short divergent waves live in the top few per cent.
  const QuadratureRule rule = gauss_legendre(16);
  const real split = 0.1 * cut.depth_m;
  std::vector<std::pair<real, real>> depth;  // (z, weight)
  for (const auto& [top, bottom] : {std::pair{0.0, -split}, std::pair{-split, -cut.depth_m}})
    for (size_t q = 0; q < rule.nodes.size(); ++q)
      depth.emplace_back(0.5 * (top + bottom) + 0.5 * (top - bottom) * rule.nodes[q],
                         0.5 * (top - bottom) * rule.weights[q]);

  std::vector<Vec3> points;
  std::vector<real> widths, zetas;
  for (int j = 0; j < grid.rows(); ++j) {
    const real y = (1 - t) * grid.centre(i, j).y() + t * grid.centre(i + 1, j).y();
    widths.push_back((1 - t) * grid.cell_width(i, j) + t * grid.cell_width(i + 1, j));
    zetas.push_back((1 - t) * s.elevation_m[size_t(grid.cell(i, j))] +
                    t * s.elevation_m[size_t(grid.cell(i + 1, j))]);
    for (const auto& [z, w] : depth) points.emplace_back(x_cut, y, z);
  }
  const std::vector<Influence> values = s.flow->evaluate(points, {false, true, false, false});
  size_t k = 0;
  for (int j = 0; j < grid.rows(); ++j) {
    real kinetic = 0;
    for (const auto& [z, w] : depth) {
      const Vec3 v = values[k++].gradient + Vec3(U, 0, 0);  // perturbation velocity
      kinetic += w * (v.y() * v.y() + v.z() * v.z() - v.x() * v.x());
    }
    const real zeta = zetas[size_t(j)];
    // Both sides of the track.
    cut.elevation_part_N += 2 * widths[size_t(j)] * 0.5 * rho * g * zeta * zeta;
    cut.velocity_part_N += 2 * widths[size_t(j)] * 0.5 * rho * kinetic;
  }
  cut.resistance_N = cut.elevation_part_N + cut.velocity_part_N;
  return cut;
}

WakeCutResistance wave_resistance_from_wake_cuts(const SteadySolution& s, int cuts) {
  if (!s.flow) throw std::invalid_argument("wave cut: the steady solution has no flow");
  const real x_aft = s.grid.centre(0, 0).x(), x_stern = stern_x(s);
  const real x_from = x_stern - 0.25 * (x_stern - x_aft), x_to = x_stern - 0.75 * (x_stern - x_aft);
  WakeCutResistance wake;
  cuts = std::max(1, cuts);
  for (int n = 0; n < cuts; ++n) {
    const real x = cuts == 1 ? 0.5 * (x_from + x_to) : x_from + (x_to - x_from) * n / (cuts - 1);
    wake.planes.push_back(wave_resistance_from_transverse_cut(s, x));
    wake.mean_N += wake.planes.back().resistance_N / cuts;
  }
  return wake;
}

real WakeCutResistance::min_N() const {
  real m = std::numeric_limits<real>::infinity();
  for (const WaveCutResistance& p : planes) m = std::min(m, p.resistance_N);
  return m;
}

real WakeCutResistance::max_N() const {
  real m = -std::numeric_limits<real>::infinity();
  for (const WaveCutResistance& p : planes) m = std::max(m, p.resistance_N);
  return m;
}

}  // namespace seakeep
