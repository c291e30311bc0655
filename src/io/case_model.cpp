#include "io/case_model.hpp"

#include <fmt/format.h>

#include "io/hull_loader.hpp"

namespace seakeep {

CaseModel build_case_model(const CaseFile& spec) { return build_case_model(spec, load_hull(spec.hull)); }

CaseModel build_case_model(const CaseFile& spec, std::shared_ptr<const Hull> hull) {
  CaseModel model;
  model.spec = spec;
  model.hull = std::move(hull);
  model.reference_mesh = model.hull->mesh(Attitude{}, Waterline{}, spec.hull_mesh);
  model.reference = compute_hydrostatics(model.reference_mesh.mesh);

  const LoadingSpec& loading = spec.loading;
  real mass = 0;
  switch (loading.mass_source) {
    case MassSource::mass_kg: mass = loading.mass_value; break;
    case MassSource::displaced_volume_m3: mass = model.rho() * loading.mass_value; break;
    case MassSource::displacement_at_reference_draft:
      mass = model.rho() * model.reference.volume_m3;
      break;
  }
  model.mass.mass_kg = mass;
  model.mass.centre_of_gravity_m = loading.centre_of_gravity_m;
  if (loading.inertia_kg_m2) {
    model.mass.inertia_about_cog_kg_m2 = *loading.inertia_kg_m2;
  } else {
    const Vec3 radii = loading.radii_of_gyration_m.value_or(Vec3::Zero());
    model.mass = MassProperties::from_radii_of_gyration(mass, loading.centre_of_gravity_m, radii);
  }
  return model;
}

real forward_speed(const CaseFile& spec, const std::string& why) {
  const real speed = spec.speed_m_s();
  if (!(speed > 0)) {
    SourceLocation where = spec.speed.where;
    if (where.file.empty()) where = {spec.path.string(), 0, 0, "speed"};
    throw InputError(where, fmt::format("{}: speed.froude or speed.m_s must be > 0 (got {})", why, speed));
  }
  return speed;
}

Equilibrium floating_position_at_rest(const CaseModel& model) {
  const Equilibrium rest = find_equilibrium(*model.hull, model.spec.hull_mesh, model.rho(), model.g(),
                                            model.mass.mass_kg, model.mass.centre_of_gravity_m);
  if (!rest.converged) throw ConvergenceError("the floating position at rest was not found");
  return rest;
}

SteadyProblem steady_problem_for(const CaseModel& model, const Equilibrium& rest) {
  SteadyProblem problem;
  problem.hull = model.hull.get();
  problem.hull_mesh = model.spec.hull_mesh;
  problem.length_m = model.length_m();
  problem.speed_m_s = model.spec.speed_m_s();
  problem.rho = model.rho();
  problem.g = model.g();
  problem.mass_kg = model.mass.mass_kg;
  problem.centre_of_gravity_body_m = model.mass.centre_of_gravity_m;
  problem.static_attitude = rest.attitude;
  problem.reference_wetted_surface_m2 = rest.hydrostatics.wetted_surface_m2;
  return problem;
}

}  // namespace seakeep
