// The seakeep program: subcommands over one case file. Exit codes: 0 success, 1 internal
// error, 2 bad input (nothing written), 3 an iteration did not converge, 4 unusable geometry.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <exception>

#include "app/commands.hpp"
#include "core/errors.hpp"

int main(int argc, char** argv) {
  using namespace seakeep;
  CLI::App app{"Seakeep: ship motions in waves at forward speed (3-D Rankine panel method)"};
  app.require_subcommand(1);

  HydrostaticsArguments hydrostatics;
  std::string hydrostatics_output;
  auto* hydro = app.add_subcommand("hydrostatics", "hydrostatics, mass properties, free-floating position");
  hydro->add_option("case", hydrostatics.case_file, "case file (YAML)")->required();
  hydro->add_option("-o,--output", hydrostatics_output, "output folder (default: the case's outputs.directory)");

  MeshArguments mesh;
  std::string mesh_output;
  auto* mesh_command = app.add_subcommand("mesh", "hull panel mesh as VTK and its quality report");
  mesh_command->add_option("case", mesh.case_file, "case file (YAML)")->required();
  mesh_command->add_option("-o,--output", mesh_output, "output folder (default: the case's outputs.directory)");
  mesh_command->add_option("--sinkage-m", mesh.sinkage_m, "sinkage, + deeper [m]");
  mesh_command->add_option("--trim-deg", mesh.trim_deg, "trim, + bow down [deg]");
  mesh_command->add_flag("--at-equilibrium", mesh.at_equilibrium, "mesh at the free-floating position");

  DoubleBodyArguments double_body;
  std::string double_body_output;
  auto* double_body_command =
      app.add_subcommand("double-body", "double-body flow on the hull: pressure coefficient, velocity, m-terms");
  double_body_command->add_option("case", double_body.case_file, "case file (YAML)")->required();
  double_body_command->add_option("-o,--output", double_body_output,
                                  "output folder (default: the case's outputs.directory)");

  SteadyArguments steady;
  std::string steady_output;
  auto* steady_command = app.add_subcommand(
      "steady", "calm-water flow at speed: wave resistance, sinkage and trim, wave pattern");
  steady_command->add_option("case", steady.case_file, "case file (YAML)")->required();
  steady_command->add_option("-o,--output", steady_output,
                             "output folder (default: the case's outputs.directory)");
  steady_command->add_option("--mode", steady.mode, "nonlinear (default) or linear (Neumann-Kelvin)")
      ->check(CLI::IsMember({"linear", "nonlinear"}));
  steady_command->add_flag("--fixed-attitude", steady.fixed_attitude,
                           "hold sinkage and trim at the floating position at rest");

  RunArguments run;
  std::string run_output;
  auto* run_command = app.add_subcommand(
      "run", "motions in regular waves at speed: RAOs, added mass, damping, exciting forces, per variant");
  run_command->add_option("case", run.case_file, "case file (YAML)")->required();
  run_command->add_option("-o,--output", run_output, "output folder (default: the case's outputs.directory)");
  run_command->add_flag("--plots", run.plots, "also draw the figures (PNG) into OUTPUT/plots, as `seakeep plot` does");

  PlotArguments plot;
  std::string plot_output;
  auto* plot_command = app.add_subcommand(
      "plot", "figures (PNG) from a results folder of `seakeep run` or `seakeep steady`: RAOs, coefficients, "
              "wave pattern and profile, steady convergence");
  plot_command->add_option("results", plot.results_directory, "results folder")->required();
  plot_command->add_option("-o,--output", plot_output, "figure folder (default: RESULTS/plots)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (*hydro) {
      if (!hydrostatics_output.empty()) hydrostatics.output_directory = hydrostatics_output;
      return run_hydrostatics(hydrostatics);
    }
    if (*double_body_command) {
      if (!double_body_output.empty()) double_body.output_directory = double_body_output;
      return run_double_body(double_body);
    }
    if (*steady_command) {
      if (!steady_output.empty()) steady.output_directory = steady_output;
      return run_steady(steady);
    }
    if (*run_command) {
      if (!run_output.empty()) run.output_directory = run_output;
      return run_seakeeping_command(run);
    }
    if (*plot_command) {
      if (!plot_output.empty()) plot.figure_directory = plot_output;
      return run_plot(plot);
    }
    if (*mesh_command) {
      if (!mesh_output.empty()) mesh.output_directory = mesh_output;
      return run_mesh(mesh);
    }
  } catch (const InputError& e) {
    fmt::print(stderr, "seakeep: error: {}\n", e.what());
    return 2;
  } catch (const ConvergenceError& e) {
    fmt::print(stderr, "seakeep: not converged: {}\n", e.what());
    return 3;
  } catch (const GeometryError& e) {
    fmt::print(stderr, "seakeep: geometry error: {}\n", e.what());
    return 4;
  } catch (const ResourceError& e) {
    fmt::print(stderr, "seakeep: too large: {}\n", e.what());
    return 5;
  } catch (const std::exception& e) {
    fmt::print(stderr, "seakeep: internal error: {}\n", e.what());
    return 1;
  }
  return 1;
}
