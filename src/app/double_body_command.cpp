// `seakeep double-body CASE -o DIR`: the double-body flow around the hull at the reference
// draft and the case's speed: pressure coefficient, velocity and m-terms on the hull as
// VTK, and a summary. The zero-Froude-number limit of the steady flow, and the m-terms of
// the classical seakeeping variant's neighbour.
#include <fmt/format.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "io/case_model.hpp"
#include "app/commands.hpp"
#include "app/json_values.hpp"
#include "bem/double_body.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/vtk_writer.hpp"

namespace seakeep {
namespace {

using json = nlohmann::ordered_json;

}  // namespace

int run_double_body(const DoubleBodyArguments& arguments) {
  const CaseFile spec = read_case_file(arguments.case_file);
  const CaseModel model = build_case_model(spec);
  const real speed = spec.speed_m_s();
  if (!(speed > 0))
    throw InputError({spec.path.string(), 0, 0, "speed"},
                     "the double-body flow needs a forward speed (speed.froude or speed.m_s > 0)");
  if (model.reference_mesh.mesh.symmetry() != Symmetry::half_y)
    throw GeometryError("the double-body flow needs a half hull (y >= 0)");
  const PanelMesh hull = wetted_part(model.reference_mesh.mesh);

  fmt::print(stderr, "seakeep: double-body flow, {} panels on the half hull (4 images each), U = {:.4f} m/s\n",
             hull.panel_count(), speed);
  const auto start = std::chrono::steady_clock::now();
  const DoubleBodyFlow flow = solve_double_body(hull, speed);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print(stderr, "seakeep: solved in {:.2f} s\n", seconds);

  real cp_min = 1e300, cp_max = -1e300, force_x = 0, force_z = 0;
  const real q = 0.5 * model.rho() * speed * speed;
  std::vector<real> cp, velocity, m_terms;
  for (std::size_t i = 0; i < flow.points.size(); ++i) {
    const real c = flow.pressure_coefficient[i];
    cp_min = std::min(cp_min, c);
    cp_max = std::max(cp_max, c);
    // Force on the body: -integral of p n dS, both halves (x and z survive the mirror).
    const real area = hull.areas()[i];
    force_x -= 2 * q * c * flow.normals[i].x() * area;
    force_z -= 2 * q * c * flow.normals[i].z() * area;
    cp.push_back(c);
    for (int k = 0; k < 3; ++k) velocity.push_back(flow.velocity[i][k]);
    for (int k = 0; k < 6; ++k) m_terms.push_back(flow.m_terms[i][k]);
  }
  fmt::print("Seakeep double-body flow: {}\nhull: {}\n", spec.name, model.hull->description());
  fmt::print("speed {:.4f} m/s (Fn {:.4f}), {} panels on the half hull below the reference waterline\n", speed,
             speed / std::sqrt(model.g() * model.length_m()), hull.panel_count());
  fmt::print("pressure coefficient 1 - |grad Phi|^2/U^2: min {:.4f}, max {:.4f} (stagnation 1)\n", cp_min, cp_max);
  fmt::print("pressure force on the double body: x {:.4e} N (d'Alembert: 0 up to discretisation), "
             "z {:.4e} N (suction towards the mirror plane)\n",
             force_x, force_z);

  json summary;
  summary["seakeep_output"] = "double_body";
  summary["case"] = spec.name;
  summary["hull"] = model.hull->description();
  summary["conventions"] = conventions_json();
  summary["speed_m_s"] = speed;
  summary["onset_flow"] = "(-U, 0, 0) in the steady frame; Phi = -U x + phi; hull mirrored at z = 0";
  summary["panels_half_hull"] = hull.panel_count();
  summary["pressure_coefficient_min"] = cp_min;
  summary["pressure_coefficient_max"] = cp_max;
  summary["pressure_force_x_N"] = force_x;
  summary["pressure_force_z_N"] = force_z;
  summary["hull_second_derivatives"] =
      "Hessian of the panel flow at 1.5, 2, 2.5, 3 sqrt(panel area) off the hull, extrapolated "
      "to it by a cubic (docs/bem.md)";
  summary["solve_seconds"] = seconds;

  const auto directory = arguments.output_directory.value_or(spec.outputs.directory);
  OutputBatch batch(directory);
  batch.add("double_body.vtk", [&](std::ostream& o) {
    write_vtk_polydata(o, hull,
                       fmt::format("seakeep double-body flow: {} (earth frame, m; U {:.4f} m/s)", spec.name, speed),
                       {{"pressure_coefficient", 1, cp}, {"velocity_m_s", 3, velocity}, {"m_terms", 6, m_terms}});
  });
  batch.add("double_body.json", [&](std::ostream& o) { o << summary.dump(2) << '\n'; });
  for (const auto& written : batch.commit()) fmt::print("wrote {}\n", written.string());
  return 0;
}

}  // namespace seakeep
