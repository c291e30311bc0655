#pragma once
// A bundled example case loaded as the commands load it: the model (hull, mass), the
// floating position at rest and the steady problem at the case's speed, optionally with
// another hull panelling.
#include <string>

#include "io/case_model.hpp"
#include "steady/steady_solver.hpp"
#include "support/test_paths.hpp"

namespace seakeep::testing {

struct LoadedCase {
  CaseModel model;
  Equilibrium rest;
  SteadyProblem problem;  ///< points at model.hull, which the shared pointer keeps alive
};

/// `example` relative to the source tree ("examples/s175.yaml"); panel counts 0 keep the
/// case's own.
inline LoadedCase load_case(const std::string& example, int length_panels = 0, int girth_panels = 0) {
  CaseFile spec = read_case_file(source_dir() / example);
  if (length_panels > 0) spec.hull_mesh.length_panels = length_panels;
  if (girth_panels > 0) spec.hull_mesh.girth_panels = girth_panels;
  LoadedCase c{build_case_model(spec), {}, {}};
  c.rest = floating_position_at_rest(c.model);
  c.problem = steady_problem_for(c.model, c.rest);
  return c;
}

/// Steady options for the classic Wigley on a coarse, small free surface (8 cells per
/// Kelvin wavelength, 0.6 L to the side and behind): fast unit tests of the operators
/// built on it.
inline SteadyOptions coarse_wigley_steady_options(int cells_along_hull) {
  SteadyOptions options;
  options.grid.points_per_wavelength = 8;
  options.grid.cells_along_hull = cells_along_hull;
  options.grid.side_lengths = 0.6;
  options.grid.behind_lengths = 0.6;
  return options;
}

}  // namespace seakeep::testing
