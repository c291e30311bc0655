// `seakeep hydrostatics CASE`: hydrostatics at the reference draft and at the free-floating
// position, mass properties and the restoring matrix; a table on stdout and
// hydrostatics.json.
#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <variant>

#include "io/case_model.hpp"
#include "app/commands.hpp"
#include "app/json_values.hpp"
#include "core/errors.hpp"
#include "geometry/equilibrium.hpp"
#include "geometry/offsets_hull.hpp"
#include "geometry/lofted_hydrostatics.hpp"
#include "geometry/sectional_hydrostatics.hpp"
#include "io/atomic_file.hpp"

namespace seakeep {
namespace {

using json = nlohmann::ordered_json;

json hydrostatics_json(const Hydrostatics& h, const CaseModel& model, const Vec3& cog) {
  const real rho = model.rho(), g = model.g();
  const real keel = model.hull->keel_z();
  const real gm_t = h.centre_of_buoyancy_m.z() + h.transverse_metacentric_radius_m() - cog.z();
  const real gm_l = h.centre_of_buoyancy_m.z() + h.longitudinal_metacentric_radius_m() - cog.z();
  json j;
  j["volume_m3"] = h.volume_m3;
  j["displacement_t"] = rho * h.volume_m3 / 1000;
  if (model.spec.hull.beam_m)
    j["block_coefficient"] =
        h.volume_m3 / (model.length_m() * *model.spec.hull.beam_m * model.spec.hull.draft_m);
  j["wetted_surface_m2"] = h.wetted_surface_m2;
  j["centre_of_buoyancy_m"] = to_json(h.centre_of_buoyancy_m);
  j["KB_above_keel_m"] = h.centre_of_buoyancy_m.z() - keel;
  j["LCB_from_AP_m"] = h.centre_of_buoyancy_m.x() + 0.5 * model.length_m();
  j["waterplane_area_m2"] = h.waterplane_area_m2;
  j["centre_of_flotation_x_m"] = h.centre_of_flotation_m.x();
  j["LCF_from_AP_m"] = h.centre_of_flotation_m.x() + 0.5 * model.length_m();
  j["waterplane_inertia_transverse_m4"] = h.waterplane_inertia_yy_m4;
  j["waterplane_inertia_longitudinal_about_flotation_m4"] =
      h.longitudinal_metacentric_radius_m() * h.volume_m3;
  j["waterline_length_m"] = h.waterline_length_m;
  j["waterline_beam_m"] = h.waterline_beam_m;
  j["BMt_m"] = h.transverse_metacentric_radius_m();
  j["BMl_m"] = h.longitudinal_metacentric_radius_m();
  j["GMt_m"] = gm_t;
  j["GMl_m"] = gm_l;
  j["restoring_matrix_about_origin"] = {
      {"units", "N/m, N, N m (rows and columns: surge, sway, heave, roll, pitch, yaw)"},
      {"values", to_json(hydrostatic_restoring(h, rho, g, model.mass.mass_kg, cog))}};
  return j;
}

void print_row(const std::string& name, const std::string& unit, real panels,
               std::optional<real> sectional = std::nullopt) {
  if (sectional)
    fmt::print("  {:<34} {:>5} {:>14.4f} {:>14.4f} {:>9.3f} %\n", name, unit, panels, *sectional,
               100 * (panels / *sectional - 1));
  else
    fmt::print("  {:<34} {:>5} {:>14.4f}\n", name, unit, panels);
}

}  // namespace

int run_hydrostatics(const HydrostaticsArguments& arguments) {
  const CaseFile spec = read_case_file(arguments.case_file);
  const CaseModel model = build_case_model(spec);
  const Hydrostatics& h = model.reference;
  const real half_length = 0.5 * model.length_m();
  const real keel = model.hull->keel_z();
  const Vec3 cog = model.mass.centre_of_gravity_m;

  // Two independent integrations for sectional hulls: the lofted sections along x
  // (same surface as the panels, no mesh), and for offsets the plain trapezoidal rule
  // over the stations as tabulated (the classical hand calculation).
  const auto* sectional_hull = dynamic_cast<const SectionalHull*>(model.hull.get());
  const auto* offsets = dynamic_cast<const OffsetsHull*>(model.hull.get());
  std::optional<HullIntegrals> lofted;
  if (sectional_hull) lofted = integrate_lofted_sections(*sectional_hull);
  std::optional<SectionalHydrostatics> stations;
  if (offsets)
    stations = integrate_sections(offsets->table(),
                                  even_keel_waterline(offsets->table(), spec.hull.draft_m),
                                  offsets->nose_length_m());

  fmt::print(stderr, "seakeep: free-floating equilibrium (Newton on sinkage and trim)...\n");
  const Equilibrium floating = find_equilibrium(*model.hull, spec.hull_mesh, model.rho(), model.g(),
                                                model.mass.mass_kg, cog);

  fmt::print("Seakeep hydrostatics: {}\n", spec.name);
  fmt::print("hull: {}\n", model.hull->description());
  fmt::print("mesh: {} wetted panels on the y >= 0 half ({} x {} requested)\n",
             model.reference_mesh.mesh.panel_count(), spec.hull_mesh.length_panels,
             spec.hull_mesh.girth_panels);
  fmt::print("water density {} kg/m3, gravity {} m/s2; frame: x forward from Lpp/2, y to port, "
             "z up from the reference waterline\n\n",
             model.rho(), model.g());
  fmt::print("At the reference draft {:.3f} m, even keel, calm water\n", spec.hull.draft_m);
  if (lofted) fmt::print("  {:<34} {:>5} {:>14} {:>14} {:>11}\n", "", "", "panels", "sections", "difference");
  // Sectional values in the body frame; LCB and LCF are printed from the AP, KB from the keel.
  const HullIntegrals whole = lofted.value_or(HullIntegrals{});
  auto opt = [&](auto f) { return lofted ? std::optional<real>(f(whole)) : std::nullopt; };
  print_row("volume", "m3", h.volume_m3, opt([](const HullIntegrals& i) { return i.volume_m3; }));
  print_row("displacement", "t", model.rho() * h.volume_m3 / 1000,
            opt([&](const HullIntegrals& i) { return model.rho() * i.volume_m3 / 1000; }));
  if (spec.hull.beam_m) {
    const real box = model.length_m() * *spec.hull.beam_m * spec.hull.draft_m;
    print_row("block coefficient (Lpp B T)", "-", h.volume_m3 / box,
              opt([&](const HullIntegrals& i) { return i.volume_m3 / box; }));
  }
  print_row("wetted surface", "m2", h.wetted_surface_m2,
            opt([](const HullIntegrals& i) { return i.wetted_surface_m2; }));
  print_row("LCB from AP", "m", h.centre_of_buoyancy_m.x() + half_length,
            opt([&](const HullIntegrals& i) { return i.lcb_m() + half_length; }));
  print_row("KB above keel", "m", h.centre_of_buoyancy_m.z() - keel,
            opt([&](const HullIntegrals& i) { return i.kb_m() - keel; }));
  print_row("waterplane area", "m2", h.waterplane_area_m2,
            opt([](const HullIntegrals& i) { return i.waterplane_area_m2; }));
  print_row("LCF from AP", "m", h.centre_of_flotation_m.x() + half_length,
            opt([&](const HullIntegrals& i) { return i.lcf_m() + half_length; }));
  print_row("BMt", "m", h.transverse_metacentric_radius_m(),
            opt([](const HullIntegrals& i) { return i.bm_t_m(); }));
  print_row("BMl", "m", h.longitudinal_metacentric_radius_m(),
            opt([](const HullIntegrals& i) { return i.bm_l_m(); }));
  print_row("GMt (with the case's KG)", "m",
            h.centre_of_buoyancy_m.z() + h.transverse_metacentric_radius_m() - cog.z());
  print_row("GMl (with the case's KG)", "m",
            h.centre_of_buoyancy_m.z() + h.longitudinal_metacentric_radius_m() - cog.z());
  if (stations) {
    const HullIntegrals t = stations->stations;
    fmt::print("  trapezoidal rule over the tabulated stations (to the foremost one): volume {:.2f} m3, "
               "LCB {:.3f} m from AP, KB {:.4f} m, waterplane {:.2f} m2, BMt {:.4f} m\n",
               t.volume_m3, t.lcb_m(), t.kb_m(), t.waterplane_area_m2, t.bm_t_m());
    if (stations->nose_length_m > 0)
      fmt::print("  bow closure: elliptic nose {:.3f} m ahead of the foremost station, {:.2f} m3\n",
                 stations->nose_length_m, stations->nose.volume_m3);
  }

  fmt::print("\nMass properties (body frame)\n");
  print_row("mass", "t", model.mass.mass_kg / 1000);
  fmt::print("  {:<34} {:>5} {:>14.4f} {:>14.4f} {:>14.4f}\n", "centre of gravity x, y, z", "m",
             cog.x(), cog.y(), cog.z());
  print_row("KG above keel", "m", cog.z() - keel);
  const Vec3 radii = model.mass.radii_of_gyration_m();
  fmt::print("  {:<34} {:>5} {:>14.4f} {:>14.4f} {:>14.4f}\n", "radii of gyration about CG", "m",
             radii.x(), radii.y(), radii.z());

  fmt::print("\nFree floating in calm water ({}, {} Newton steps)\n",
             floating.converged ? "converged" : "NOT CONVERGED", floating.history.size() - 1);
  print_row("sinkage (+ deeper)", "m", floating.attitude.sinkage_m);
  print_row("trim (+ bow down)", "deg", floating.attitude.trim_rad * 180 / pi);
  print_row("volume", "m3", floating.hydrostatics.volume_m3);

  const Mat6 c = hydrostatic_restoring(h, model.rho(), model.g(), model.mass.mass_kg, cog);
  fmt::print("\nRestoring coefficients about the origin at the reference draft\n");
  fmt::print("  C33 {:.6e} N/m, C35 {:.6e} N, C44 {:.6e} N m, C55 {:.6e} N m\n", c(2, 2), c(2, 4),
             c(3, 3), c(4, 4));

  json out;
  out["seakeep_output"] = "hydrostatics";
  out["case"] = spec.name;
  out["case_file"] = spec.path.string();
  out["hull"] = model.hull->description();
  out["conventions"] = conventions_json();
  out["water_density_kg_m3"] = model.rho();
  out["gravity_m_s2"] = model.g();
  out["mesh"] = {{"wetted_panels_half", model.reference_mesh.mesh.panel_count()},
                 {"length_panels", spec.hull_mesh.length_panels},
                 {"girth_panels", spec.hull_mesh.girth_panels}};
  out["reference_draft_m"] = spec.hull.draft_m;
  out["at_reference_draft"] = hydrostatics_json(h, model, cog);
  if (lofted) {
    const HullIntegrals& w = *lofted;
    out["sectional_integration"] = {
        {"method", "the lofted sections integrated exactly across and by Gauss quadrature along x; "
                   "no panel mesh"},
        {"volume_m3", w.volume_m3},
        {"LCB_from_AP_m", w.lcb_m() + half_length},
        {"KB_above_keel_m", w.kb_m() - keel},
        {"waterplane_area_m2", w.waterplane_area_m2},
        {"LCF_from_AP_m", w.lcf_m() + half_length},
        {"BMt_m", w.bm_t_m()},
        {"BMl_m", w.bm_l_m()},
        {"wetted_surface_m2", w.wetted_surface_m2}};
  }
  if (stations) {
    const HullIntegrals& t = stations->stations;
    out["station_trapezoidal_rule"] = {
        {"method", "trapezoidal rule over the tabulated stations, to the foremost station only"},
        {"volume_m3", t.volume_m3},
        {"LCB_from_AP_m", t.lcb_m()},
        {"KB_above_baseline_m", t.kb_m()},
        {"waterplane_area_m2", t.waterplane_area_m2},
        {"BMt_m", t.bm_t_m()},
        {"bow_nose_length_m", stations->nose_length_m},
        {"bow_nose_volume_m3", stations->nose.volume_m3}};
  }
  out["mass_properties"] = mass_properties_json(model.mass);
  out["free_floating"] = {
      {"converged", floating.converged},
      {"newton_steps", floating.history.size() - 1},
      {"sinkage_m", floating.attitude.sinkage_m},
      {"trim_rad", floating.attitude.trim_rad},
      {"trim_deg", floating.attitude.trim_rad * 180 / pi},
      {"residual_vertical_force_N", floating.history.back().vertical_force_N},
      {"residual_pitch_moment_N_m", floating.history.back().pitch_moment_N_m},
      {"hydrostatics", hydrostatics_json(floating.hydrostatics, model,
                                         floating.attitude.to_earth(cog))}};

  const auto directory = arguments.output_directory.value_or(spec.outputs.directory);
  OutputBatch batch(directory);
  batch.add("hydrostatics.json", [&](std::ostream& o) { o << out.dump(2) << '\n'; });
  for (const auto& written : batch.commit()) fmt::print("\nwrote {}\n", written.string());
  if (!floating.converged) {
    fmt::print(stderr, "seakeep: the free-floating equilibrium did not converge in {} steps\n",
               floating.history.size() - 1);
    return 3;
  }
  return 0;
}

}  // namespace seakeep
