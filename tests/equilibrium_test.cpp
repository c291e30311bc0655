// Free-floating equilibrium of the S-175 by Newton iteration: it returns to the draft it
// was loaded for, and responds to added mass and a shifted LCG as the restoring matrix
// predicts.
#include <gtest/gtest.h>

#include "geometry/equilibrium.hpp"
#include "geometry/offsets_hull.hpp"
#include "io/case_file.hpp"
#include "io/offsets_reader.hpp"
#include "support/test_paths.hpp"

namespace seakeep {
namespace {

class S175Equilibrium : public ::testing::Test {
 protected:
  // 60 x 20 panels: the mesh these checks were set on (the example runs at the paper's 35 x 18).
  CaseFile spec = [] {
    CaseFile s = read_case_file(testing::source_dir() / "examples/s175.yaml");
    s.hull_mesh.length_panels = 60;
    s.hull_mesh.girth_panels = 20;
    return s;
  }();
  OffsetsHull hull{read_offsets_csv(testing::source_dir() / "examples/s175_offsets_seaway.csv"),
                   spec.hull.length_m, spec.hull.draft_m};
  real rho = spec.environment.water_density_kg_m3, g = spec.environment.gravity_m_s2;
  HullMesh at_rest = hull.mesh(Attitude{}, Waterline{}, spec.hull_mesh);
  Hydrostatics rest = compute_hydrostatics(at_rest.mesh);
  real mass = rho * rest.volume_m3;
  Vec3 cog{rest.centre_of_buoyancy_m.x(), 0.0, spec.loading.centre_of_gravity_m.z()};
};

TEST_F(S175Equilibrium, FloatsAtTheDraftItWasLoadedFor) {
  EquilibriumOptions options;
  options.start = Attitude{0.4, 0.004};  // start well away from the answer
  const Equilibrium e = find_equilibrium(hull, spec.hull_mesh, rho, g, mass, cog, options);
  ASSERT_TRUE(e.converged);
  std::printf("from (0.4 m, 0.004 rad): sinkage %.2e m, trim %.2e rad after %zu Newton steps\n",
              e.attitude.sinkage_m, e.attitude.trim_rad, e.history.size() - 1);
  EXPECT_NEAR(e.attitude.sinkage_m, 0.0, 1e-3);
  EXPECT_NEAR(e.attitude.trim_rad, 0.0, 1e-5);
  EXPECT_LT(e.history.size(), 8u);
}

TEST_F(S175Equilibrium, OnePercentMoreMassSinksItByTheWaterplaneEstimate) {
  const Equilibrium e = find_equilibrium(hull, spec.hull_mesh, rho, g, 1.01 * mass, cog);
  ASSERT_TRUE(e.converged);
  // Parallel sinkage is measured at the centre of flotation (the ship also trims a
  // little, since LCF and LCB differ); a point at x sinks by s + x * trim.
  const real at_flotation = e.attitude.sinkage_m + rest.centre_of_flotation_m.x() * e.attitude.trim_rad;
  const real estimate = 0.01 * rest.volume_m3 / rest.waterplane_area_m2;
  std::printf("+1 %% mass: sinkage at the centre of flotation %.4f m, 0.01 V / Awp = %.4f m\n",
              at_flotation, estimate);
  EXPECT_NEAR(at_flotation / estimate, 1.0, 0.03);
}

TEST_F(S175Equilibrium, ShiftedCentreOfGravityTrimsAsTheRestoringMatrixPredicts) {
  const real shift = 1.0;  // LCG 1 m forward
  const Equilibrium e =
      find_equilibrium(hull, spec.hull_mesh, rho, g, mass, cog + Vec3(shift, 0, 0));
  ASSERT_TRUE(e.converged);
  // Linear prediction: [C33 -C35; C53 -C55] (s, trim) = -(0, m g shift).
  const Mat6 c = hydrostatic_restoring(rest, rho, g, mass, cog);
  Eigen::Matrix2d k;
  k << c(2, 2), -c(2, 4), c(4, 2), -c(4, 4);
  const Eigen::Vector2d predicted = k.inverse() * Eigen::Vector2d(0, -mass * g * shift);
  std::printf("LCG +1 m: trim %.6f rad, predicted by the restoring matrix %.6f rad\n",
              e.attitude.trim_rad, predicted.y());
  EXPECT_GT(e.attitude.trim_rad, 0);  // bow down
  EXPECT_NEAR(e.attitude.trim_rad / predicted.y(), 1.0, 0.02);
}

}  // namespace
}  // namespace seakeep
