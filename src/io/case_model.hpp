#pragma once
// A case file turned into the objects the commands work with: the hull, its mesh and
// hydrostatics at the reference draft, and the ship's mass properties.
#include <memory>

#include "geometry/hull.hpp"
#include "geometry/hydrostatics.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/equilibrium.hpp"
#include "io/case_file.hpp"
#include "steady/steady_solver.hpp"

namespace seakeep {

struct CaseModel {
  CaseFile spec;
  std::shared_ptr<const Hull> hull;  ///< immutable, so models of one case may share it
  HullMesh reference_mesh;           ///< even keel at the reference draft, calm water
  Hydrostatics reference;            ///< of reference_mesh
  MassProperties mass;               ///< body frame
  real length_m() const { return spec.hull.length_m; }
  real rho() const { return spec.environment.water_density_kg_m3; }
  real g() const { return spec.environment.gravity_m_s2; }
};

/// Reads the hull, meshes it at the reference draft and resolves the loading.
CaseModel build_case_model(const CaseFile& spec);
/// The same with a hull already read (a study that changes only the mesh options).
CaseModel build_case_model(const CaseFile& spec, std::shared_ptr<const Hull> hull);

/// The case's speed; InputError at the speed line (or the file) if it is not > 0.
/// `why` ends the message: what needs the forward speed.
real forward_speed(const CaseFile& spec, const std::string& why);

/// The floating position at rest in calm water (throws ConvergenceError if not found).
Equilibrium floating_position_at_rest(const CaseModel& model);

/// The steady problem of the case at its speed, starting from the position at rest.
SteadyProblem steady_problem_for(const CaseModel& model, const Equilibrium& rest);

}  // namespace seakeep
