// `seakeep mesh CASE -o DIR`: the hull mesh as VTK for ParaView, and its quality report.
#include <fmt/format.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "io/case_model.hpp"
#include "app/commands.hpp"
#include "app/json_values.hpp"
#include "geometry/equilibrium.hpp"
#include "geometry/mesh_quality.hpp"
#include "io/atomic_file.hpp"
#include "io/vtk_writer.hpp"

namespace seakeep {
namespace {

using json = nlohmann::ordered_json;

json quality_json(const MeshQualityReport& q) {
  auto first = [](const std::vector<Index>& v) {
    return std::vector<Index>(v.begin(), v.begin() + std::min<std::size_t>(v.size(), 20));
  };
  return {{"panels", q.panels},
          {"wetted_panels", q.wetted_panels},
          {"above_waterline_panels", q.above_waterline_panels},
          {"triangles", q.triangles},
          {"area_min_m2", q.min_area_m2},
          {"area_median_m2", q.median_area_m2},
          {"area_max_m2", q.max_area_m2},
          {"degenerate_panels", q.degenerate.size()},
          {"degenerate_first", first(q.degenerate)},
          {"warped_panels", q.warped.size()},
          {"warped_first", first(q.warped)},
          {"max_warp", q.max_warp},
          {"elongated_panels", q.elongated.size()},
          {"max_aspect_ratio", q.max_aspect_ratio},
          {"inconsistent_edges", q.inconsistent_edges},
          {"non_manifold_edges", q.non_manifold_edges},
          {"open_edges", q.open_edges},
          {"enclosed_volume_m3", q.enclosed_volume_m3},
          {"normals_into_fluid", q.normals_into_fluid},
          {"closure_sum_n_dS_m2", to_json(q.closure_m2)},
          {"closure_relative", q.closure_relative},
          {"findings", q.findings}};
}

}  // namespace

int run_mesh(const MeshArguments& arguments) {
  const CaseFile spec = read_case_file(arguments.case_file);
  const CaseModel model = build_case_model(spec);
  Attitude attitude{arguments.sinkage_m, arguments.trim_deg * pi / 180};
  if (arguments.at_equilibrium)
    attitude = find_equilibrium(*model.hull, spec.hull_mesh, model.rho(), model.g(),
                                model.mass.mass_kg, model.mass.centre_of_gravity_m)
                   .attitude;

  const auto start = std::chrono::steady_clock::now();
  const HullMesh mesh = model.hull->mesh(attitude, Waterline{}, spec.hull_mesh);
  const double milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const MeshQualityReport quality = assess_mesh_quality(mesh.mesh);

  fmt::print("Seakeep mesh: {}\nhull: {}\n", spec.name, model.hull->description());
  fmt::print("attitude: sinkage {:.4f} m, trim {:.5f} deg (bow down +)\n", attitude.sinkage_m,
             attitude.trim_rad * 180 / pi);
  fmt::print("panels: {} ({} wetted, {} above the waterline, {} triangles) on the y >= 0 half, "
             "meshed in {:.2f} ms\n",
             quality.panels, quality.wetted_panels, quality.above_waterline_panels,
             quality.triangles, milliseconds);
  fmt::print("areas: min {:.4g} m2, median {:.4g} m2, max {:.4g} m2; max warp {:.3g}, max aspect {:.3g}\n",
             quality.min_area_m2, quality.median_area_m2, quality.max_area_m2, quality.max_warp,
             quality.max_aspect_ratio);
  fmt::print("normals into the fluid: {}; open edges {}; closure |sum n dS|/S = {:.2e}\n",
             quality.normals_into_fluid ? "yes" : "NO", quality.open_edges, quality.closure_relative);
  for (const auto& w : mesh.warnings) fmt::print("warning: {}\n", w);
  for (const auto& f : quality.findings) fmt::print("finding: {}\n", f);

  json report;
  report["seakeep_output"] = "mesh_quality";
  report["case"] = spec.name;
  report["hull"] = model.hull->description();
  report["conventions"] = conventions_json();
  report["attitude"] = {{"sinkage_m", attitude.sinkage_m}, {"trim_rad", attitude.trim_rad},
                        {"trim_deg", attitude.trim_rad * 180 / pi}};
  report["quality"] = quality_json(quality);
  report["warnings"] = mesh.warnings;

  const auto directory = arguments.output_directory.value_or(spec.outputs.directory);
  OutputBatch batch(directory);
  batch.add("hull_mesh.vtk", [&](std::ostream& o) {
    write_vtk_polydata(o, mesh.mesh,
                       fmt::format("seakeep hull mesh: {} (earth frame, m; role 0 wetted, 1 above waterline)",
                                   spec.name));
  });
  batch.add("mesh_quality.json", [&](std::ostream& o) { o << report.dump(2) << '\n'; });
  for (const auto& written : batch.commit()) fmt::print("wrote {}\n", written.string());
  return 0;
}

}  // namespace seakeep
