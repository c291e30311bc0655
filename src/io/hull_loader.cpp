#include "io/hull_loader.hpp"

#include <type_traits>

#include "geometry/mesh_hull.hpp"
#include "geometry/offsets_hull.hpp"
#include "geometry/wall_sided_offsets.hpp"
#include "geometry/wigley_hull.hpp"
#include "io/gdf_io.hpp"
#include "io/offsets_reader.hpp"
#include "io/stl_io.hpp"

namespace seakeep {
namespace {

PanelMesh with_symmetry(PanelMesh mesh, MeshSymmetry declared) {
  Symmetry symmetry = mesh.symmetry();
  if (declared == MeshSymmetry::half) symmetry = Symmetry::half_y;
  if (declared == MeshSymmetry::full) symmetry = Symmetry::none;
  if (declared == MeshSymmetry::automatic && symmetry == Symmetry::none)
    symmetry = detect_symmetry(mesh);
  return PanelMesh(mesh.vertices(), mesh.panels(), mesh.roles(), symmetry);
}

PanelMesh translated(const PanelMesh& mesh, const Vec3& shift) {
  std::vector<Vec3> vertices = mesh.vertices();
  for (auto& v : vertices) v += shift;
  return PanelMesh(std::move(vertices), mesh.panels(), mesh.roles(), mesh.symmetry());
}

}  // namespace

std::unique_ptr<Hull> load_hull(const HullSpec& spec) {
  return std::visit(
      [&](const auto& source) -> std::unique_ptr<Hull> {
        using S = std::decay_t<decltype(source)>;
        if constexpr (std::is_same_v<S, OffsetsHullSpec>) {
          OffsetTable table = read_offsets_csv(source.file);
          // The reference waterline is draft_m above the baseline (OffsetsHull's frame).
          if (source.above_waterline == AboveWaterline::wall_sided)
            table = wall_sided_above(table, spec.draft_m);
          return std::make_unique<OffsetsHull>(std::move(table), spec.length_m, spec.draft_m,
                                               source.bow_nose_length_m);
        } else if constexpr (std::is_same_v<S, WigleyHullSpec>) {
          const real beam = spec.beam_m.value_or(source.beam_m);
          if (source.family == WigleyFamily::classic)
            return std::make_unique<WigleyHull>(
                WigleyHull::classic(spec.length_m, beam, spec.draft_m, source.freeboard_m));
          return std::make_unique<WigleyHull>(WigleyHull::journee(
              source.journee_variant, spec.length_m, beam, spec.draft_m, source.freeboard_m));
        } else {
          PanelMesh mesh = source.format == MeshFormat::gdf ? read_gdf(source.file).mesh
                                                            : read_stl(source.file);
          mesh = translated(with_symmetry(std::move(mesh), source.symmetry), source.translate_m);
          return std::make_unique<MeshHull>(mesh, source.file.string());
        }
      },
      spec.source);
}

}  // namespace seakeep
