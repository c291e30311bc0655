#include "steady/free_surface_grid.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "steady/discrete_dispersion.hpp"

namespace seakeep {
namespace {

/// A wave with this many cells per wavelength counts as resolved (as for the unsteady waves,
/// which are within 1 % from 8 cells on at the default height).
constexpr int resolved_cells_per_wave = 8;

/// How far the grid carries the Kelvin waves off their wavenumber at a source height.
struct KelvinDispersion {
  real transverse = 0;        ///< discrete / exact wavenumber along x (NaN: no wave)
  real transverse_error = 0;  ///< |that - 1|, infinite where there is no wave
  ObliqueDispersionError oblique;
  real worst() const { return std::max(transverse_error, oblique.worst_relative_error); }
};

KelvinDispersion kelvin_dispersion(real cells_per_wavelength, real height_spacings) {
  KelvinDispersion d;
  d.transverse = discrete_kelvin_wavenumber_3d(cells_per_wavelength, height_spacings);
  d.transverse_error = std::isnan(d.transverse) ? std::numeric_limits<real>::infinity() : std::abs(d.transverse - 1);
  d.oblique = worst_resolved_kelvin_wave(cells_per_wavelength, height_spacings, resolved_cells_per_wave);
  return d;
}

}  // namespace

FreeSurfaceGrid::FreeSurfaceGrid(real length_m, real x_stern, real x_bow,
                                 real kelvin_wavelength_m, const FreeSurfaceGridOptions& options)
    : options_(options), x_stern_(x_stern), x_bow_(x_bow) {
  if (!(kelvin_wavelength_m > 0) || !(x_bow > x_stern))
    throw std::invalid_argument("free-surface grid: wavelength and waterline length must be > 0");
  // Whole cells along the waterline, so the grid has nodes at the bow and the stern where
  // the inner edge has its kinks.
  const int hull_cells = std::max({2, options.cells_along_hull,
                                   int(std::ceil((x_bow - x_stern) * options.points_per_wavelength /
                                                 kelvin_wavelength_m))});
  dx_ = (x_bow - x_stern) / hull_cells;
  const int ahead = std::max(1, int(std::round(options.ahead_lengths * length_m / dx_)));
  const int behind = std::max(1, int(std::round(options.behind_lengths * length_m / dx_)));
  nx_ = behind + hull_cells + ahead;
  x0_ = x_stern - behind * dx_;
  y_outer_ = options.side_lengths * length_m;

  // Transverse node fractions: a first cell one spacing wide at the hull, growing
  // geometrically outward, scaled to end exactly on the outer edge.
  std::vector<real> widths;
  real total = 0, width = dx_;
  while (total + width < y_outer_ || widths.empty()) {
    widths.push_back(width);
    total += width;
    if (total >= options.square_band_lengths * length_m) width *= options.transverse_growth;
    if (options.max_width_spacings > 0) width = std::min(width, options.max_width_spacings * dx_);
  }
  ny_ = int(widths.size());
  fractions_.assign(1, 0.0);
  real y = 0;
  for (const real w : widths) fractions_.push_back((y += w) / total);
  fractions_.back() = 1.0;
}

void FreeSurfaceGrid::set_inner_edge(const std::vector<Vec2>& waterline_xy) {
  waterline_ = waterline_xy;
}

real FreeSurfaceGrid::inner_y(real x) const {
  if (waterline_.size() < 2 || x <= waterline_.front().x() || x >= waterline_.back().x()) return 0;
  const auto upper = std::upper_bound(waterline_.begin(), waterline_.end(), x,
                                      [](real value, const Vec2& p) { return value < p.x(); });
  const Vec2& b = *upper;
  const Vec2& a = *(upper - 1);
  const real t = (x - a.x()) / (b.x() - a.x());
  return std::max(0.0, a.y() + t * (b.y() - a.y()));
}

Vec2 FreeSurfaceGrid::node(int i, int j) const {
  const real x = x0_ + i * dx_;
  const real y_in = std::min(inner_y(x), 0.5 * y_outer_);
  return {x, y_in + (y_outer_ - y_in) * fractions_[j]};
}

Vec2 FreeSurfaceGrid::centre(int i, int j) const {
  if (i < 0) {
    const Vec2 c = centre(0, j);
    return {c.x() - dx_ * (-i), c.y()};
  }
  return (node(i, j) + node(i + 1, j) + node(i, j + 1) + node(i + 1, j + 1)) / 4;
}

real FreeSurfaceGrid::cell_width(int i, int j) const {
  i = std::max(i, 0);
  return 0.5 * ((node(i, j + 1) - node(i, j)).y() + (node(i + 1, j + 1) - node(i + 1, j)).y());
}

std::vector<Vec3> FreeSurfaceGrid::collocation_points(const std::vector<real>& zeta) const {
  std::vector<Vec3> points(static_cast<size_t>(size()));
  for (int i = 0; i < nx_; ++i)
    for (int j = 0; j < ny_; ++j) {
      const Vec2 c = centre(i, j);
      points[size_t(cell(i, j))] = {c.x(), c.y(), zeta[size_t(cell(i, j))]};
    }
  return points;
}

std::vector<Vec3> FreeSurfaceGrid::source_points(const std::vector<real>& zeta) const {
  std::vector<Vec3> points(static_cast<size_t>(size()));
  for (int i = 0; i < nx_; ++i)
    for (int j = 0; j < ny_; ++j) {
      const int below = i - 1;  // one column downstream
      const Vec2 c = centre(below, j);
      const real surface = zeta[size_t(cell(std::max(below, 0), j))];
      const real height = options_.source_height_spacings * std::max(dx_, cell_width(below, j));
      points[size_t(cell(i, j))] = {c.x(), c.y(), surface + height};
    }
  return points;
}

std::vector<Vec2> FreeSurfaceGrid::profile_at_inner_edge(const std::vector<real>& zeta) const {
  std::vector<Vec2> profile;
  for (int i = 0; i < nx_; ++i) {
    const Vec2 c0 = centre(i, 0), c1 = centre(i, 1);
    if (c0.x() < x_stern_ || c0.x() > x_bow_) continue;
    const real y_in = inner_y(c0.x());
    const real z0 = zeta[size_t(cell(i, 0))], z1 = zeta[size_t(cell(i, 1))];
    profile.emplace_back(c0.x(), z0 + (z0 - z1) * (c0.y() - y_in) / (c1.y() - c0.y()));
  }
  return profile;
}

std::vector<Vec2> FreeSurfaceGrid::slopes(const std::vector<real>& zeta) const {
  std::vector<Vec2> result(static_cast<size_t>(size()));
  auto z = [&](int i, int j) { return zeta[size_t(cell(i, j))]; };
  for (int i = 0; i < nx_; ++i)
    for (int j = 0; j < ny_; ++j) {
      const int i0 = std::max(i - 1, 0), i1 = std::min(i + 1, nx_ - 1);
      const int j0 = std::max(j - 1, 0), j1 = std::min(j + 1, ny_ - 1);
      const Vec2 a = centre(i0, j), b = centre(i1, j);
      const Vec2 c = centre(i, j0), d = centre(i, j1);
      // Along a column the y spacing varies: difference over the centres' own distance.
      result[size_t(cell(i, j))] = {(z(i1, j) - z(i0, j)) / (b.x() - a.x()),
                                    (z(i, j1) - z(i, j0)) / (d.y() - c.y())};
    }
  return result;
}

std::vector<real> FreeSurfaceGrid::node_heights(const std::vector<real>& zeta) const {
  std::vector<real> heights;
  heights.reserve(size_t(nx_ + 1) * size_t(ny_ + 1));
  for (int i = 0; i <= nx_; ++i)
    for (int j = 0; j <= ny_; ++j) {
      real sum = 0;
      int count = 0;
      for (int a = i - 1; a <= i; ++a)
        for (int b = j - 1; b <= j; ++b)
          if (a >= 0 && a < nx_ && b >= 0 && b < ny_) {
            sum += zeta[size_t(cell(a, b))];
            ++count;
          }
      heights.push_back(sum / count);
    }
  return heights;
}

std::vector<std::string> FreeSurfaceGrid::check(real kelvin_wavelength_m) const {
  std::vector<std::string> findings;
  const real ppw = points_per_wavelength(kelvin_wavelength_m);
  if (ppw < 10)
    findings.push_back(fmt::format(
        "free surface: {:.1f} cells per Kelvin wavelength (2 pi U^2/g = {:.3g} m) along x; "
        "at least 10 are needed, 12-20 recommended (steady.free_surface.points_per_wavelength)",
        ppw, kelvin_wavelength_m));
  // The transverse wave and the divergent waves the square cells resolve (8 or more cells
  // per wavelength) are held to the same 1 %; at 1.5 spacings the divergent ones miss it from
  // about 20 cells per wavelength on, before the transverse one does. One finding for both,
  // with the height that would do better.
  const real h = options_.source_height_spacings;
  const KelvinDispersion now = kelvin_dispersion(ppw, h);
  const bool transverse_off = !(now.transverse_error <= 0.01);
  const bool divergent_off = !(now.oblique.worst_relative_error <= 0.01);
  if (transverse_off || divergent_off) {
    std::vector<std::string> parts;
    if (transverse_off)
      parts.push_back(fmt::format("the discrete Kelvin wavenumber is {} of g/U^2",
                                  std::isnan(now.transverse) ? std::string("none")
                                                             : fmt::format("{:.4f}", now.transverse)));
    if (divergent_off)
      parts.push_back(fmt::format("the divergent waves it resolves ({} or more cells per wavelength, up to "
                                  "{:.0f} deg off the x axis) are carried up to {:.1f} % off their wavenumber "
                                  "(at {:.0f} deg)",
                                  resolved_cells_per_wave, now.oblique.largest_theta_rad * 180 / pi,
                                  100 * now.oblique.worst_relative_error, now.oblique.at_theta_rad * 180 / pi));
    std::string text = fmt::format("free surface: at {:.1f} cells per wavelength and sources {:.2f} spacings "
                                   "high, {} (more than 1 % off; docs/free-surface.md)",
                                   ppw, h, fmt::join(parts, ", and "));
    constexpr real better_height = 2;
    if (h != better_height) {
      const real better = kelvin_dispersion(ppw, better_height).worst();
      if (better < now.worst())
        text += fmt::format("; {:g} spacings keep them within {:.2f} % (steady.free_surface.source_height_spacings: "
                            "{:g}, with max_cell_width_spacings: 2 for the outer cells)",
                            better_height, 100 * better, better_height);
    }
    findings.push_back(std::move(text));
  }
  return findings;
}

}  // namespace seakeep
