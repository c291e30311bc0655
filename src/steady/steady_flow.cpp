#include "steady/steady_flow.hpp"

#include <cmath>

namespace seakeep {

SteadyFlow::SteadyFlow(real speed_m_s, PanelSources hull, DenseVector hull_strengths,
                       PointSources surface, DenseVector surface_strengths)
    : speed_m_s_(speed_m_s),
      hull_(std::move(hull)),
      hull_strengths_(std::move(hull_strengths)),
      surface_(std::move(surface)),
      surface_strengths_(std::move(surface_strengths)) {
  // A small fraction of the typical panel size: the difference error ~ (step / distance)^2.
  real area = 0;
  for (Index j = 0; j < hull_.size(); ++j) area += hull_.panel(j).area;
  difference_step_m_ = hull_.size() > 0 ? 1e-3 * std::sqrt(area / real(hull_.size())) : 1e-6;
}

Influence SteadyFlow::evaluate(const Vec3& point, DerivativeSet which, Index self_hull_panel) const {
  DerivativeSet panel_set = which;
  panel_set.third = false;
  Influence total;
  for (Index j = 0; j < hull_.size(); ++j) {
    Influence f = hull_.influence(j, point, panel_set, j == self_hull_panel);
    f *= hull_strengths_[j];
    total += f;
  }
  if (which.third) {
    // d/dx_k of the panels' Hessian by central differences; T_ijk is symmetric, so each
    // component is taken from the difference along its last index.
    const DerivativeSet hessian_only{false, false, true, false};
    std::array<Mat3, 3> d_hessian;
    for (int k = 0; k < 3; ++k) {
      Vec3 step = Vec3::Zero();
      step[k] = difference_step_m_;
      Mat3 plus = Mat3::Zero(), minus = Mat3::Zero();
      for (Index j = 0; j < hull_.size(); ++j) {
        plus += hull_strengths_[j] * hull_.influence(j, point + step, hessian_only, false).hessian;
        minus += hull_strengths_[j] * hull_.influence(j, point - step, hessian_only, false).hessian;
      }
      d_hessian[k] = (plus - minus) / (2 * difference_step_m_);
    }
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j)
        for (int k = j; k < 3; ++k) total.third[third_index(i, j, k)] = d_hessian[k](i, j);
  }
  for (Index j = 0; j < surface_.size(); ++j) {
    Influence f = surface_.influence(j, point, which, false);
    f *= surface_strengths_[j];
    total += f;
  }
  if (which.potential) total.potential += -speed_m_s_ * point.x();
  if (which.gradient) total.gradient.x() += -speed_m_s_;
  return total;
}

std::vector<Influence> SteadyFlow::evaluate(std::span<const Vec3> points, DerivativeSet which,
                                            std::span<const Index> self_hull_panel) const {
  std::vector<Influence> values(points.size());
  const long n = long(points.size());
#pragma omp parallel for schedule(dynamic, 16)
  for (long i = 0; i < n; ++i)
    values[size_t(i)] = evaluate(points[size_t(i)], which,
                                 self_hull_panel.empty() ? Index(-1) : self_hull_panel[size_t(i)]);
  return values;
}

}  // namespace seakeep
