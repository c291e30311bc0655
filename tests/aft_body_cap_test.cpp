// The aft-body cap on the hull Hessian's x-derivatives (method.md sec. 4.4; steady_domain):
// aft of 80 % Lpp from the bow, H_xx, H_xy and H_xz are limited in magnitude to their
// largest value near that station, sign kept; forward of it nothing changes. Checked on
// the classic Wigley at Fn 0.3, coarse grid, against the same domain built without the
// cap (docs/validation.md sec. 5.3b measures what the cap does to the zero-frequency limit).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "kernels/source_sets.hpp"
#include "seakeeping/unsteady_domain.hpp"
#include "support/case_problem.hpp"

namespace seakeep {
namespace {

TEST(AftBodyCap, LimitsTheAftXDerivativesToTheirSizeAtEightyPerCentLength) {
  const testing::LoadedCase wigley = testing::load_case("examples/wigley_classic.yaml", 16, 4);
  const SteadySolution steady = solve_steady(wigley.problem, testing::coarse_wigley_steady_options(12));
  ASSERT_TRUE(steady.converged) << steady.message;

  const UnsteadyDomain capped = steady_domain(steady);
  const UnsteadyDomain uncapped = steady_domain(steady, default_hull_offset_fraction, nullptr, false);
  const std::vector<Vec3> points = PanelSources(capped.hull, ImageSystem::symmetric_in_y()).collocation_points();
  ASSERT_EQ(points.size(), capped.hull_flow.size());
  ASSERT_EQ(points.size(), uncapped.hull_flow.size());

  // The station 80 % Lpp aft of the foremost collocation point, and each x-derivative's
  // largest size within 3 % Lpp of it: the limits the specification gives.
  const real length = wigley.problem.length_m;
  real x_fore = -1e300;
  for (const Vec3& p : points) x_fore = std::max(x_fore, p.x());
  const real x_cap = x_fore - 0.8 * length;
  Vec3 limit = Vec3::Zero();
  for (size_t i = 0; i < points.size(); ++i)
    if (std::abs(points[i].x() - x_cap) <= 0.03 * length)
      for (int k = 0; k < 3; ++k) limit[k] = std::max(limit[k], std::abs(uncapped.hull_flow[i].hessian(0, k)));
  ASSERT_GT(limit.minCoeff(), 0);

  int aft = 0, clipped = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    const Mat3& h = capped.hull_flow[i].hessian;
    const Mat3& raw = uncapped.hull_flow[i].hessian;
    if (points[i].x() >= x_cap) {
      EXPECT_TRUE(h == raw) << "panel " << i << " forward of the cap station";
      continue;
    }
    ++aft;
    bool any = false;
    for (int k = 0; k < 3; ++k) {
      EXPECT_DOUBLE_EQ(h(0, k), std::clamp(raw(0, k), -limit[k], limit[k])) << "panel " << i << ", H(x, " << k << ")";
      EXPECT_DOUBLE_EQ(h(k, 0), h(0, k)) << "panel " << i << ": the Hessian stays symmetric";
      any = any || std::abs(raw(0, k)) > limit[k];
    }
    // The derivatives without x are the steady flow's own.
    const bool rest_unchanged = h.block<2, 2>(1, 1) == raw.block<2, 2>(1, 1);
    EXPECT_TRUE(rest_unchanged) << "panel " << i;
    clipped += any;
  }
  std::cout << "aft-body cap: " << aft << " of " << points.size() << " panels aft of x = " << x_cap << " m, " << clipped
            << " of them clipped; limits |H_xx|, |H_xy|, |H_xz| " << limit.transpose() << " 1/s\n";
  // The stern's x-derivatives exceed their size at 80 % Lpp, so the cap does something.
  EXPECT_GT(clipped, 0);
  EXPECT_GT(aft, 0);
}

}  // namespace
}  // namespace seakeep
