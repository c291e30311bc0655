// `seakeep steady CASE -o DIR`: the calm-water flow at the case's speed (method.md sec. 3):
// wave resistance, dynamic sinkage and trim, wave profile and wave pattern.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "io/case_model.hpp"
#include "app/commands.hpp"
#include "app/json_values.hpp"
#include "core/errors.hpp"
#include "geometry/equilibrium.hpp"
#include "io/atomic_file.hpp"
#include "io/steady_output.hpp"
#include "io/vtk_writer.hpp"

namespace seakeep {
namespace {

using json = nlohmann::ordered_json;

SteadyOptions options_from(const CaseFile& spec, const SteadyArguments& arguments) {
  SteadyOptions options = spec.steady;
  if (arguments.mode == "linear") options.mode = SteadyMode::linear;
  if (arguments.mode == "nonlinear") options.mode = SteadyMode::nonlinear;
  if (arguments.fixed_attitude) options.free_attitude = false;
  return options;
}

void print_step(const SteadyIteration& it, const Attitude& at_rest) {
  fmt::print(stderr,
             "seakeep: step {:2d}  residual {:.3e}  sinkage {:+.4f} m  trim {:+.4f} deg  "
             "R_w {:.4e} N  {}  {:.2f} s (regrid {:.2f}, assembly {:.2f}, LU {:.2f}, evaluation {:.2f})\n",
             it.iteration, it.residual, it.attitude.sinkage_m - at_rest.sinkage_m,
             (it.attitude.trim_rad - at_rest.trim_rad) * 180 / pi, it.wave_resistance_N,
             describe_step_diagnostics(it),
             it.total_s(), it.regrid_s, it.assembly_s, it.factorisation_s, it.evaluation_s);
}

}  // namespace

int run_steady(const SteadyArguments& arguments) {
  const CaseFile spec = read_case_file(arguments.case_file);
  const real speed = forward_speed(spec, "the steady flow needs a forward speed");
  const CaseModel model = build_case_model(spec);
  const SteadyOptions options = options_from(spec, arguments);

  const Equilibrium rest = floating_position_at_rest(model);
  const SteadyProblem problem = steady_problem_for(model, rest);

  fmt::print(stderr, "seakeep: steady flow, {} mode, {}, Fn {:.4f} (U {:.4f} m/s), Kelvin wavelength {:.4g} m\n",
             options.mode == SteadyMode::nonlinear ? "nonlinear" : "linear",
             options.mode == SteadyMode::nonlinear && options.free_attitude ? "free sinkage and trim"
                                                                            : "fixed attitude",
             speed / std::sqrt(model.g() * model.length_m()), speed, kelvin_wavelength(speed, model.g()));
  for (const std::string& w : check_steady_problem(problem, options))
    fmt::print(stderr, "seakeep: warning: {}\n", w);
  const SteadySolution s = solve_steady(problem, options, [&](const SteadyIteration& it) {
    print_step(it, rest.attitude);
  });
  fmt::print(stderr, "seakeep: {} ({} hull panels and {} free-surface cells on the half)\n", s.message,
             s.hull_mesh.mesh.panel_count(), s.grid.size());

  std::vector<std::string> findings;
  if (s.wave_resistance_N < 0) {
    findings.push_back(fmt::format(
        "the wave resistance by pressure integration is negative ({:.4g} N): not physical. It is a "
        "small difference of large pressure forces, and for full sterns potential-flow "
        "stagnation spoils it (docs/validation.md sec. 4.8, docs/free-surface.md); see the wave-cut "
        "estimate (wave_cut in steady.json)",
        s.wave_resistance_N));
    fmt::print(stderr, "seakeep: warning: {}\n", findings.back());
  }

  json summary;
  summary["seakeep_output"] = "steady";
  summary["case"] = spec.name;
  summary["hull"] = model.hull->description();
  summary["conventions"] = conventions_json();
  summary.update(steady_summary_json(s));
  if (const auto cut = summary.find("wave_cut"); cut != summary.end() && cut->contains("wave_resistance_N"))
    fmt::print(stderr, "seakeep: wave resistance from the wave pattern behind the ship (wave cut): {:.4g} N, "
                       "Cw {:.4e} (planes from {:.4g} to {:.4g} N)\n",
               (*cut)["wave_resistance_N"].get<double>(), (*cut)["Cw"].get<double>(),
               (*cut)["range_N"][0].get<double>(), (*cut)["range_N"][1].get<double>());
  for (const std::string& f : findings) summary["warnings"].push_back(f);

  fmt::print("Seakeep steady flow: {}\n", spec.name);
  fmt::print("Fn {:.4f}, U {:.4f} m/s: R_w {:.5g} N, Cw {:.4e}, sinkage {:+.4f} m ({:+.5f} Lpp), "
             "trim {:+.4f} deg (+ bow down); {}\n",
             s.froude(), speed, s.wave_resistance_N, s.wave_resistance_coefficient,
             s.dynamic_sinkage_m(), s.dynamic_sinkage_m() / model.length_m(),
             s.dynamic_trim_rad() * 180 / pi, s.message);

  const auto directory = arguments.output_directory.value_or(spec.outputs.directory);
  OutputBatch batch(directory);
  const std::string title = fmt::format("seakeep steady flow: {} (Fn {:.4f}; earth frame, m){}", spec.name,
                                        s.froude(), s.converged ? "" : " NOT CONVERGED");
  batch.add("steady.json", [&](std::ostream& o) { o << summary.dump(2) << '\n'; });
  batch.add("wave_profile.csv", [&](std::ostream& o) { write_wave_profile_csv(o, s); });
  batch.add("wave_pattern.csv", [&](std::ostream& o) { write_wave_pattern_csv(o, s); });
  batch.add("wave_pattern.vtk", [&](std::ostream& o) {
    write_vtk_polydata(o, wave_pattern_mesh(s), title, {{"zeta_m", 1, s.elevation_m}});
  });
  batch.add("steady_hull.vtk", [&](std::ostream& o) {
    std::vector<real> velocity, cp;
    const real q = 0.5 * model.rho() * speed * speed;
    for (size_t i = 0; i < s.hull_velocity.size(); ++i) {
      for (int k = 0; k < 3; ++k) velocity.push_back(s.hull_velocity[i][k]);
      cp.push_back(s.hull_pressure_Pa[i] / q);
    }
    write_vtk_polydata(o, s.hull_mesh.mesh, title,
                       {{"pressure_Pa", 1, s.hull_pressure_Pa}, {"pressure_coefficient", 1, cp},
                        {"velocity_m_s", 3, velocity}});
  });
  for (const auto& written : batch.commit()) fmt::print("wrote {}\n", written.string());

  if (!s.converged) {
    std::string history;
    for (const SteadyIteration& it : s.history) history += fmt::format(" {:.3e}", it.residual);
    throw ConvergenceError(fmt::format("steady flow: {}; residual history:{} (steady.json says "
                                       "converged: false)", s.message, history));
  }
  return 0;
}

}  // namespace seakeep
