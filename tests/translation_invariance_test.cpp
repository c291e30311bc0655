// Moved along x or y, the ship at speed is in the same steady flow: at omega_e -> 0 a
// surge or sway displacement changes no hydrodynamic force or moment. The radiation force of
// the zero-frequency surge and sway problems must then cancel the restoring's pressure part
// rho int a_j N dS (method.md sec. 4.6: -rho s . a_g with s = e_j) in every row.
//
// With the m-terms of the hull Hessian in the hull condition (RadiationSteadyFlow::hull_hessian,
// method.md sec. 4.4 as written) the linear model misses this on Journee's Wigley III at
// Fn 0.3 by more than the term itself: per unit sway a sway force of -633 N/m where the parts
// are -457 (restoring) and -175 (radiation), the same sign. So the model had a sway stiffness
// that does not exist. The hull Hessian is not known well enough for it: at the hull's sharp
// edges the flow is singular, and on a classic Wigley's double body the sway problem misses
// its own moved flow by 0.83-0.95 (surge_translation_test). The default,
// RadiationSteadyFlow::moved_translations, takes phi_j = -d phi_s / dx_j + chi_j and meets it:
// the largest row of the sum is 8.9e-7 of the largest part, the added-mass part left at
// omega_e sqrt(L/g) = 1e-3 (of order omega_e^2). Asserted: below 1e-5, and the Hessian form
// above half (1.38), so that the test still shows what the default removes.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "seakeeping/steady_pressure_gradient_load.hpp"
#include "support/case_problem.hpp"
#include "support/quasi_steady_stiffness.hpp"  // the zero-frequency checks' options and loads

namespace seakeep {
namespace {

constexpr int surge = 0, sway = 1;
const char* mode_names[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

/// The largest |radiation + restoring| over the rows of the surge and sway columns, over
/// the largest |restoring| there.
real translation_miss(const UnsteadyDomain& domain, real length_m, const char* label) {
  const Mat6 pressure = steady_pressure_gradient_load(domain);  // rho int a_j N dS
  // Bow-quartering seas, so that both classes are solved.
  const Mat6 radiation = testing::zero_frequency_loads(domain, length_m, false, 150 * M_PI / 180).radiation_force.real();
  real miss = 0, size = 0;
  std::cout << label << ":\n";
  for (int column : {surge, sway})
    for (int row = 0; row < 6; ++row) {
      const real sum = radiation(row, column) + pressure(row, column);
      miss = std::max(miss, std::abs(sum));
      size = std::max(size, std::abs(pressure(row, column)));
      if (row % 2 == column)  // the other class's rows are zero by symmetry
        std::cout << fmt::format("  per unit {}, {} row: radiation {:+.4e}, restoring {:+.4e}, sum {:+.4e}\n",
                                 mode_names[column], mode_names[row], radiation(row, column), pressure(row, column), sum);
    }
  return miss / size;
}

TEST(TranslationInvariance, ZeroFrequencySurgeAndSwayChangeNoForce) {
  const testing::LoadedCase wigley = testing::load_case("examples/wigley3_journee.yaml", 30, 8);
  const SteadySolution steady = testing::free_floating_equilibrium(wigley.problem, testing::tightly_converged_options(12));
  UnsteadyDomain domain = steady_domain(steady);

  const real moved = translation_miss(domain, wigley.problem.length_m, "Wigley III, Fn 0.3, the moved steady flow");
  domain.radiation_steady_flow = RadiationSteadyFlow::hull_hessian;
  const real hessian = translation_miss(domain, wigley.problem.length_m, "the same with the hull Hessian's m-terms");
  std::cout << fmt::format("largest row of the sum over the largest restoring: {:.2e} (moved steady flow), "
                           "{:.3f} (hull Hessian)\n",
                           moved, hessian);
  EXPECT_LT(moved, 1e-5);
  EXPECT_GT(hessian, 0.5);
}

}  // namespace
}  // namespace seakeep
