#pragma once
// The steady flow as a value: Phi = -U x + phi, phi from the hull panels and the raised
// free-surface sources with their strengths. What the seakeeping problem is linearised
// about (method.md sec. 3, 4.3).
#include <span>
#include <vector>

#include "bem/neumann_solver.hpp"
#include "kernels/source_sets.hpp"

namespace seakeep {

class SteadyFlow {
 public:
  SteadyFlow(real speed_m_s, PanelSources hull, DenseVector hull_strengths, PointSources surface,
             DenseVector surface_strengths);

  real speed_m_s() const { return speed_m_s_; }
  const PanelSources& hull_sources() const { return hull_; }
  const PointSources& surface_sources() const { return surface_; }
  const DenseVector& hull_strengths() const { return hull_strengths_; }
  const DenseVector& surface_strengths() const { return surface_strengths_; }

  /// Phi and its derivatives at a point in the fluid (stream included). Third derivatives
  /// are exact for the free-surface sources and, for the hull panels, central differences
  /// of their exact Hessians. `self_hull_panel`: the hull panel whose collocation point
  /// `point` is (its on-panel limit on the fluid side), or -1.
  Influence evaluate(const Vec3& point, DerivativeSet which, Index self_hull_panel = -1) const;
  /// The same at many points, in parallel; `self_hull_panel` empty or one per point.
  std::vector<Influence> evaluate(std::span<const Vec3> points, DerivativeSet which,
                                  std::span<const Index> self_hull_panel = {}) const;

 private:
  real speed_m_s_;
  PanelSources hull_;
  DenseVector hull_strengths_;
  PointSources surface_;
  DenseVector surface_strengths_;
  real difference_step_m_;
};

}  // namespace seakeep
