// The zero-frequency limit of the full variant against the steady solver's own derivative
// (support/quasi_steady_stiffness.hpp says how each side is computed): Journee's Wigley III
// at Fn 0.3, heave and pitch. This checks the m-terms, the steady-flow terms of the
// pressure and the restoring at speed, which restoring_consistency_test checks only at
// U = 0.
//
// What is compared is the speed effect: each side's stiffness minus the restoring with the
// gravity part of a_g alone on the same hull, which both share. On this hull it is 4 % of
// the heave stiffness and 11 % of the pitch stiffness. Over three grids (docs/validation.md
// sec. 5.3b) the linear model's speed effect is within 3.4-10 % of the steady solver's in
// heave, 1.7-2.8 % in pitch and 6-10.5 % in the heave force per unit pitch; the pitch moment
// per unit heave, a few newtons, is 3-4 times the steady solver's and is not asserted.
// Asserted on this, the coarsest grid: 10 % in heave and pitch, 15 % for the coupling.
// Without the translational m-terms the heave speed effect is -137 N/m against +248.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <iostream>
#include <string>

#include "support/case_problem.hpp"
#include "support/quasi_steady_stiffness.hpp"

namespace seakeep {
namespace {

TEST(QuasiSteadyStiffness, ZeroFrequencyLimitMatchesTheSteadySolversDerivative) {
  const testing::LoadedCase wigley = testing::load_case("examples/wigley3_journee.yaml", 30, 8);
  const SteadyOptions options = testing::tightly_converged_options(12);
  const testing::QuasiSteadyStiffness k = testing::quasi_steady_stiffness(wigley.problem, wigley.model.mass, options);
  ASSERT_EQ(k.failure, "");

  std::cout << fmt::format("Wigley III, Fn 0.3, {} hull panels, {} free-surface cells on the half:\n", k.hull_panels,
                           k.surface_cells);
  const char* rows[] = {"surge force", "heave force", "pitch moment"};
  const char* columns[] = {"per unit heave", "per unit pitch"};
  for (int c = 0; c < 2; ++c)
    for (int r = 0; r < 3; ++r) {
      // The steady surge force hardly changes with heave beyond its gravity part, so no
      // ratio is printed for the surge rows.
      const std::string error = r == 0 ? "" : fmt::format(" ({:+.1f} %)", 100 * k.speed_effect_error(r, c));
      std::cout << fmt::format("  {} {}: steady {:+.4e}, linear {:+.4e} (radiation {:+.4e}), gravity part {:+.4e}; "
                               "speed effect {:+.4e} against {:+.4e}{}\n",
                               rows[r], columns[c], k.steady(r, c), k.linear(r, c), k.radiation(r, c),
                               k.gravity(r, c), k.linear(r, c) - k.gravity(r, c), k.steady(r, c) - k.gravity(r, c),
                               error);
    }
  std::cout << fmt::format("  per unit surge (zero exactly): heave force {:+.3e}, pitch moment {:+.3e}\n",
                           k.surge_column(0), k.surge_column(1));

  constexpr int heave_force = 1, pitch_moment = 2, per_heave = 0, per_pitch = 1;
  EXPECT_LT(std::abs(k.speed_effect_error(heave_force, per_heave)), 0.10);
  EXPECT_LT(std::abs(k.speed_effect_error(pitch_moment, per_pitch)), 0.10);
  EXPECT_LT(std::abs(k.speed_effect_error(heave_force, per_pitch)), 0.15);
}

}  // namespace
}  // namespace seakeep
