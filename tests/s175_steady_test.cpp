// The S-175 at Fn 0.275, nonlinear with free sinkage and trim, at about the paper's
// resolution (630 hull panels, ~1430 free-surface cells on the half): the iteration
// converges within ten steps (the paper: three). Sinkage and trim are printed next to the
// paper's computed 0.0025 Lpp and 0.00045 rad by the stern (method.md sec. 3); they are
// compared in docs/validation.md, not asserted (a computation, not an experiment).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "geometry/equilibrium.hpp"
#include "geometry/hydrostatics.hpp"
#include "geometry/offsets_hull.hpp"
#include "io/case_file.hpp"
#include "io/hull_loader.hpp"
#include "steady/steady_solver.hpp"
#include "support/test_paths.hpp"

namespace seakeep {
namespace {

TEST(S175Steady, NonlinearIterationConvergesWithinTenSteps) {
  const CaseFile spec = read_case_file(testing::source_dir() / "examples/s175.yaml");
  const auto hull = load_hull(spec.hull);
  SteadyProblem p;
  p.hull = hull.get();
  p.hull_mesh = spec.hull_mesh;
  p.hull_mesh.length_panels = 35;
  p.hull_mesh.girth_panels = 18;
  p.length_m = spec.hull.length_m;
  p.rho = spec.environment.water_density_kg_m3;
  p.g = spec.environment.gravity_m_s2;
  p.speed_m_s = spec.speed_m_s();
  ASSERT_EQ(spec.loading.mass_source, MassSource::displacement_at_reference_draft);
  p.mass_kg = p.rho * compute_hydrostatics(hull->mesh({}, Waterline{}, p.hull_mesh).mesh).volume_m3;
  p.centre_of_gravity_body_m = spec.loading.centre_of_gravity_m;
  const Equilibrium rest = find_equilibrium(*hull, p.hull_mesh, p.rho, p.g, p.mass_kg, p.centre_of_gravity_body_m);
  ASSERT_TRUE(rest.converged);
  p.static_attitude = rest.attitude;
  p.reference_wetted_surface_m2 = rest.hydrostatics.wetted_surface_m2;
  SteadyOptions options;
  options.grid.points_per_wavelength = 16;

  const SteadySolution s = solve_steady(p, options);
  std::cout << "S-175 Fn " << s.froude() << ": " << s.message << " (" << s.hull_mesh.mesh.panel_count()
            << " hull panels, " << s.grid.size() << " free-surface cells); sinkage/Lpp "
            << s.dynamic_sinkage_m() / p.length_m << " (paper 0.0025), trim " << s.dynamic_trim_rad()
            << " rad bow down (paper -0.00045), Cw " << s.wave_resistance_coefficient << "; residuals";
  for (const auto& it : s.history) std::cout << ' ' << it.residual;
  std::cout << '\n';
  ASSERT_TRUE(s.converged) << s.message;
  EXPECT_LE(s.history.size(), 10u);
  EXPECT_GT(s.dynamic_sinkage_m(), 0.0);
}

}  // namespace
}  // namespace seakeep
