// Restoring consistency (method.md sec. 4.7): the equations of motion carry no separate
// hydrostatic matrix; restoring comes out of the pressure gradient -rho s . a_g on the
// hull and the weight terms. With the uniform-flow base flow (a_g = (0, 0, g), hydrostatic
// p0) and the centre of gravity above the centre of buoyancy, it must equal the classical
// hydrostatic matrix about the origin, computed independently from the waterplane
// (geometry/hydrostatics), for the S-175 and a Wigley hull.
#include <gtest/gtest.h>

#include <iostream>

#include "geometry/hydrostatics.hpp"
#include "motions/restoring.hpp"
#include "seakeeping/unsteady_domain.hpp"
#include "support/case_problem.hpp"

namespace seakeep {
namespace {

void expect_restoring_is_hydrostatic(const char* example, real tolerance) {
  const testing::LoadedCase loaded = testing::load_case(example);
  const CaseModel& model = loaded.model;
  const Equilibrium& rest = loaded.rest;
  const SteadyProblem& problem = loaded.problem;
  const UnsteadyDomain domain = classical_domain(problem, SteadyOptions{});

  const Hydrostatics h = compute_hydrostatics(domain.hull);
  MassProperties mass = model.mass.in_earth_frame(rest.attitude);
  mass.centre_of_gravity_m.x() = h.centre_of_buoyancy_m.x();  // x_g = x_b
  mass.centre_of_gravity_m.y() = 0;
  const Mat6 c = hydrostatic_restoring(h, problem.rho, problem.g, mass.mass_kg, mass.centre_of_gravity_m);
  const Mat6 r = restoring_matrix(domain, mass, WeightTerms::equilibrium);

  // Relative to each entry's natural scale: rho g A_wp for forces per metre, times L for
  // moments per metre and per radian, times L^2 for moments per radian.
  const real scale = problem.rho * problem.g * h.waterplane_area_m2, length = problem.length_m;
  real worst = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const real s = scale * std::pow(length, (i >= 3) + (j >= 3));
      worst = std::max(worst, std::abs(r(i, j) + c(i, j)) / s);
    }
  std::cout << example << ": C33 " << c(2, 2) << " vs " << -r(2, 2) << ", C35 " << c(2, 4) << " vs "
            << -r(2, 4) << ", C44 " << c(3, 3) << " vs " << -r(3, 3) << ", C55 " << c(4, 4) << " vs "
            << -r(4, 4) << "; largest difference " << worst << " of the entry's scale\n";
  EXPECT_LT(worst, tolerance);
}

TEST(RestoringConsistency, S175PressureAndWeightTermsGiveTheHydrostaticMatrix) {
  expect_restoring_is_hydrostatic("examples/s175.yaml", 1e-6);
}

TEST(RestoringConsistency, WigleyPressureAndWeightTermsGiveTheHydrostaticMatrix) {
  expect_restoring_is_hydrostatic("examples/wigley_classic.yaml", 1e-6);
}

}  // namespace
}  // namespace seakeep

namespace seakeep {
namespace {

// The general weight terms (fixed attitude at speed, method.md sec. 4.7) must reduce to the
// equilibrium form when the steady force and moment balance the weight: F0 = -G,
// M0 = -x_g x G. A check of their algebra (the Jacobi identity), off the centre of buoyancy.
TEST(RestoringConsistency, GeneralWeightTermsReduceToTheEquilibriumFormAtEquilibrium) {
  const testing::LoadedCase loaded = testing::load_case("examples/s175.yaml");
  UnsteadyDomain domain = classical_domain(loaded.problem, SteadyOptions{});
  const MassProperties mass = loaded.model.mass.in_earth_frame(loaded.rest.attitude);
  const Vec3 weight(0, 0, -mass.mass_kg * domain.g);
  domain.steady_force_N = -weight;
  domain.steady_moment_N_m = -mass.centre_of_gravity_m.cross(weight);
  const Mat6 equilibrium = restoring_matrix(domain, mass, WeightTerms::equilibrium);
  const Mat6 general = restoring_matrix(domain, mass, WeightTerms::general);
  const real difference = (general - equilibrium).norm() / equilibrium.norm();
  std::cout << "general vs equilibrium weight terms at equilibrium: " << difference << " relative\n";
  EXPECT_LT(difference, 1e-12);
}

}  // namespace
}  // namespace seakeep
