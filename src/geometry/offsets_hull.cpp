#include "geometry/offsets_hull.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <limits>
#include <cmath>
#include <stdexcept>

namespace seakeep {

namespace {

// Fritsch-Carlson derivative at node k of the data (x, y) with n nodes: the weighted
// harmonic mean of the neighbouring secants, zero at a local extremum; one-sided and
// shape-preserving at the ends (Moler, Numerical Computing with MATLAB, sec. 3.6).
real monotone_slope(const real* x, const real* y, int n, int k) {
  auto secant = [&](int i) { return (y[i + 1] - y[i]) / (x[i + 1] - x[i]); };
  if (n == 2) return secant(0);
  if (k == 0 || k == n - 1) {
    const int a = k == 0 ? 0 : n - 2, b = k == 0 ? 1 : n - 3;  // near and far interval
    const real ha = x[a + 1] - x[a], hb = x[b + 1] - x[b];
    const real da = secant(a), db = secant(b);
    real d = ((2 * ha + hb) * da - ha * db) / (ha + hb);
    if (d * da <= 0) d = 0;
    else if (da * db <= 0 && std::abs(d) > 3 * std::abs(da)) d = 3 * da;
    return d;
  }
  const real h0 = x[k] - x[k - 1], h1 = x[k + 1] - x[k];
  const real d0 = secant(k - 1), d1 = secant(k);
  if (d0 * d1 <= 0) return 0;
  const real w0 = 2 * h1 + h0, w1 = h1 + 2 * h0;
  return (w0 + w1) / (w0 / d0 + w1 / d1);
}

// Hermite cubic on interval [x_at, x_at+1] with Fritsch-Carlson slopes, at t.
real monotone_cubic(const real* x, const real* y, int n, int at, real t) {
  const real h = x[at + 1] - x[at];
  const real s = std::clamp((t - x[at]) / h, 0.0, 1.0);
  const real d0 = monotone_slope(x, y, n, at), d1 = monotone_slope(x, y, n, at + 1);
  const real s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * y[at] + (s3 - 2 * s2 + s) * h * d0 + (-2 * s3 + 3 * s2) * y[at + 1] +
         (s3 - s2) * h * d1;
}

bool has_step_at(const std::vector<Vec2>& points, real z) {
  int count = 0;
  for (const auto& p : points) count += p.y() == z;
  return count > 1 || (z == points.front().y() && points.front().x() > 0);
}

}  // namespace

real section_half_breadth(const std::vector<Vec2>& points, real z, bool from_above) {
  if (z < points.front().y() || (z == points.front().y() && !from_above)) {
    return z < points.front().y() ? 0.0 : points.front().x();
  }
  if (z >= points.back().y()) return points.back().x();
  // First point strictly above z (from above) or at/above z (from below).
  const auto it = from_above
                      ? std::upper_bound(points.begin(), points.end(), z,
                                         [](real v, const Vec2& p) { return v < p.y(); })
                      : std::lower_bound(points.begin(), points.end(), z,
                                         [](const Vec2& p, real v) { return p.y() < v; });
  const Vec2& hi = *it;
  const Vec2& lo = *(it - 1);
  if (hi.y() == lo.y()) return from_above ? hi.x() : lo.x();
  const real w = (z - lo.y()) / (hi.y() - lo.y());
  return (1 - w) * lo.x() + w * hi.x();
}

OffsetsHull::OffsetsHull(OffsetTable table, real length_m, real draft_m,
                         std::optional<real> nose_length_m)
    : table_(std::move(table)), length_m_(length_m), draft_m_(draft_m) {
  if (table_.stations.size() < 2) throw std::invalid_argument("OffsetsHull: need two stations");
  for (const auto& source : table_.stations) {
    Station s;
    s.x = source.x_from_ap_m - 0.5 * length_m;
    for (const auto& p : source.points) {
      const Vec2 q(p.x(), p.y() - draft_m);
      // Repeated points add nothing to the surface and would give zero-length segments.
      if (!s.points.empty() && (q - s.points.back()).norm() <= 1e-12) continue;
      s.points.push_back(q);
    }
    if (s.points.size() < 2) throw std::invalid_argument("OffsetsHull: a station has no extent");
    stations_.push_back(std::move(s));
  }
  real end_breadth = 0;
  for (const auto& p : stations_.back().points) end_breadth = std::max(end_breadth, p.x());
  nose_length_m_ = end_breadth > 0 ? nose_length_m.value_or(end_breadth) : 0;
}

real OffsetsHull::section_keel_z(real x) const {
  if (x >= stations_.back().x) return stations_.back().points.front().y();
  if (x <= stations_.front().x) return stations_.front().points.front().y();
  const auto hi = std::upper_bound(stations_.begin(), stations_.end(), x,
                                   [](real v, const Station& s) { return v < s.x; });
  const auto lo = hi - 1;
  const real w = (x - lo->x) / (hi->x - lo->x);
  return (1 - w) * lo->points.front().y() + w * hi->points.front().y();
}

std::vector<real> OffsetsHull::breakpoints() const {
  std::vector<real> x;
  for (const auto& s : stations_) x.push_back(s.x);
  if (nose_length_m_ > 0) x.push_back(x_fore());
  return x;
}

std::vector<Vec2> OffsetsHull::section(real x) const {
  if (x >= stations_.back().x) {
    // Elliptic nose: the foremost section narrowed in y.
    std::vector<Vec2> points = stations_.back().points;
    const real xi = nose_length_m_ > 0 ? std::min((x - stations_.back().x) / nose_length_m_, 1.0) : 0;
    const real scale = std::sqrt(std::max(0.0, 1 - xi * xi));
    for (auto& p : points) p.x() *= scale;
    if (points.front().x() > 0) points.insert(points.begin(), Vec2(0, points.front().y()));
    return points;
  }
  const std::size_t n = stations_.size();
  const std::size_t hi = x <= stations_.front().x
                             ? 1
                             : static_cast<std::size_t>(
                                   std::upper_bound(stations_.begin(), stations_.end(), x,
                                                    [](real v, const Station& s) { return v < s.x; }) -
                                   stations_.begin());
  const std::size_t lo = hi - 1;
  // The stations the monotone cubic between lo and hi depends on.
  const std::size_t first = lo > 0 ? lo - 1 : lo, last = std::min(hi + 1, n - 1);

  // Waterlines are faired between stations: at every height z the half-breadth is a
  // monotone piecewise cubic in x through the stations (Fritsch-Carlson), a station being
  // y = 0 below its first point. Vertices at every height where a station involved has
  // one; two vertices where one of them has a step in y (a flat bottom).
  const real z_keel = section_keel_z(x);
  real z_top = std::numeric_limits<real>::max();
  for (std::size_t k = first; k <= last; ++k) z_top = std::min(z_top, stations_[k].points.back().y());
  std::vector<real> heights{z_keel};
  for (std::size_t k = first; k <= last; ++k)
    for (const auto& p : stations_[k].points)
      if (p.y() > z_keel && p.y() <= z_top) heights.push_back(p.y());
  std::sort(heights.begin(), heights.end());
  heights.erase(std::unique(heights.begin(), heights.end()), heights.end());

  std::array<real, 4> xs{}, ys{};
  const int count = static_cast<int>(last - first + 1);
  for (int k = 0; k < count; ++k) xs[k] = stations_[first + k].x;
  const int at = static_cast<int>(lo - first);
  auto faired = [&](real z, bool from_above) {
    for (int k = 0; k < count; ++k) ys[k] = section_half_breadth(stations_[first + k].points, z, from_above);
    return monotone_cubic(xs.data(), ys.data(), count, at, x);
  };
  std::vector<Vec2> points;
  points.reserve(2 * heights.size() + 1);
  points.emplace_back(0.0, z_keel);
  for (real z : heights) {
    bool step = false;
    for (std::size_t k = first; k <= last; ++k) step = step || has_step_at(stations_[k].points, z);
    if (step) points.emplace_back(faired(z, false), z);
    points.emplace_back(faired(z, true), z);
  }
  // Drop repeated points (the keel point again, or a step that is not one here).
  points.erase(std::unique(points.begin(), points.end(),
                           [](const Vec2& a, const Vec2& b) { return (a - b).norm() <= 1e-12; }),
               points.end());
  return points;
}

std::string OffsetsHull::description() const {
  return fmt::format("offsets '{}' ({} stations{}), Lpp {} m, reference draft {} m, bow nose {:.3f} m",
                     table_.source, table_.stations.size(), table_.note.empty() ? "" : ", " + table_.note,
                     length_m_, draft_m_, nose_length_m_);
}

}  // namespace seakeep
