// The zero-frequency limit of the full variant against the steady solver's derivative, on
// three grids of Journee's Wigley III (Fn 0.3) and four of the S-175 (Fn 0.275):
// docs/validation.md sec. 5.3b. tests/support/quasi_steady_stiffness.hpp says how each
// side is computed; tests/quasi_steady_stiffness_test.cpp asserts the coarsest Wigley grid.
//
// Usage: stiffness_validation [OUTPUT_FOLDER] [STEP]
//        stiffness_validation --scan-trim [wigley|wall-sided]
//        stiffness_validation --translation
//        stiffness_validation --moved-all
//        stiffness_validation --wall-sided [STEP]
//        stiffness_validation --no-cap
// Prints a markdown table of the speed effects (each side's stiffness minus the restoring
// with the gravity part of a_g alone) and writes OUTPUT_FOLDER/quasi_steady_stiffness.csv
// (every entry of both sides), for the three Wigley III grids and four S-175 grids, the
// fourth the level between fine and finer of sec. 5.7. STEP: the steady side's steps, in
// Lpp of sinkage and in rad of trim (default 1e-3). About 9 min. Each grid's surge-force
// speed effects go to stderr.
//
// --scan-trim: the S-175's medium level held at its equilibrium trim plus -4 ... 4 steps of
// 2.5e-4 rad, the pitch moment and its change per step (1 min; `wigley`: the coarsest
// Wigley III level; `wall-sided`: the S-175 medium level wall-sided above the waterline).
//
// --translation: the zero-frequency surge and sway problems against their exact solution,
// the steady flow moved along x or y, phi_j = -d Phi / dx_j, on the three grids of each
// hull (2 min): the free-surface condition applied to -d Phi / dx; with the hull Hessian's
// m-terms (RadiationSteadyFlow::hull_hessian) the surge pressure -rho V . grad phi_1 +
// s . grad p0 (zero for the exact solution) in ten bands along the hull; for both forms the
// hull potentials against -d Phi / dx_j and the radiation force against the restoring's
// pressure part it must cancel; the roll stiffness's parts.
//
// --moved-all: the table on the three grids of each hull with a second linear side, every
// mode's radiation as the moved steady flow (RadiationSteadyFlow::moved_all_modes), and the
// size of its heave forcing on the surface, L0 psi_3 = -g B, beside the hull and away from
// it (about 7 min).
//
// --wall-sided: the --moved-all table for the S-175's four grids and the finer level of
// sec. 5.7 (70 x 35 panels, 30 cells), the hull wall-sided above the waterline
// (hull.offsets.above_waterline: wall_sided); STEP as above (10 min).
//
// --no-cap: the table's seven grids and the first four wall-sided ones, the m-term form
// without the aft-body cap on the hull Hessian's x-derivatives (method.md sec. 4.4), which
// the steady side does not have (15 min).
#include <fmt/format.h>

#include <algorithm>
#include <exception>
#include <filesystem>
#include <functional>
#include <iostream>
#include <numeric>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "geometry/equilibrium.hpp"
#include "io/atomic_file.hpp"
#include "io/case_file.hpp"
#include "io/case_model.hpp"
#include "seakeeping/steady_pressure_gradient_load.hpp"
#include "support/quasi_steady_stiffness.hpp"

namespace fs = std::filesystem;
using namespace seakeep;

namespace {

struct Level {
  const char* label;
  const char* example;
  int length_panels, girth_panels;
  real points_per_wavelength;
  bool wall_sided = false;  ///< hull.offsets.above_waterline: wall_sided
};

const char* row_names[] = {"surge force", "heave force", "pitch moment"};

/// The three grids of each hull, hull and free surface refined together.
std::vector<Level> study_levels() {
  return {
      {"Wigley III", "examples/wigley3_journee.yaml", 30, 8, 12},
      {"Wigley III", "examples/wigley3_journee.yaml", 45, 12, 17},
      {"Wigley III", "examples/wigley3_journee.yaml", 60, 16, 24},
      {"S-175", "examples/s175.yaml", 25, 13, 10},
      {"S-175", "examples/s175.yaml", 35, 18, 15},
      {"S-175", "examples/s175.yaml", 49, 25, 21},
  };
}
const char* column_names[] = {"heave", "pitch"};

SteadyProblem problem_at(const Level& level, CaseModel& model) {
  CaseFile spec = read_case_file(fs::path(SEAKEEP_SOURCE_DIR) / level.example);
  spec.hull_mesh.length_panels = level.length_panels;
  spec.hull_mesh.girth_panels = level.girth_panels;
  if (level.wall_sided) std::get<OffsetsHullSpec>(spec.hull.source).above_waterline = AboveWaterline::wall_sided;
  model = build_case_model(spec);
  return steady_problem_for(model, floating_position_at_rest(model));
}

SteadyOptions options_at(const Level& level) { return testing::tightly_converged_options(level.points_per_wavelength); }

/// How smooth the steady side's pitch moment is in trim: the held ship at the
/// equilibrium's trim plus k steps, k = -4 ... 4.
int scan_trim(const Level& level) {
  CaseModel model;
  const SteadyProblem problem = problem_at(level, model);
  const SteadyOptions options = options_at(level);
  const SteadySolution equilibrium = testing::free_floating_equilibrium(problem, options);
  constexpr real step = 2.5e-4;
  const real weight = problem.mass_kg * problem.g;
  const real own_moment = equilibrium.pitch_moment_N_m + weight * equilibrium.attitude.to_earth(model.mass.centre_of_gravity_m).x();
  std::cout << fmt::format("{}, {} x {} panels, {} cells per wavelength, held at trim {:.4e} rad + k {} rad "
                           "(the free-floating solution's own moment {:.4e} N m, heave force {:.4e} N)\n",
                           level.label, level.length_panels, level.girth_panels, level.points_per_wavelength,
                           equilibrium.attitude.trim_rad, step, own_moment, equilibrium.pressure_force_N.z() - weight);
  real last = 0;
  for (int k = -4; k <= 4; ++k) {
    Attitude at = equilibrium.attitude;
    at.trim_rad += k * step;
    std::string failure;
    const real moment = testing::detail::held_steady_load(problem, options, model.mass, at, failure)(2);
    if (!failure.empty()) throw std::runtime_error(failure);
    std::cout << fmt::format("  k {:+d}: pitch moment {:.6e} N m", k, moment);
    if (k > -4) std::cout << fmt::format(", change {:+.4e}", moment - last);
    std::cout << '\n';
    last = moment;
  }
  return 0;
}

constexpr real bow_quartering_rad = 150 * M_PI / 180;  // so that both symmetry classes are solved

/// One form of the surge and sway problems (RadiationSteadyFlow) at omega_e -> 0, from its
/// `loads` (bow-quartering seas, hull potential kept): its hull potential against
/// -d Phi / dx_j, and its radiation force against the restoring's pressure part `pressure`
/// (rho int a_j N dS), which it must cancel.
void print_translation_form(const UnsteadyDomain& domain, const WaveLoads& loads, const Mat6& pressure) {
  const char* names[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  const Mat6 radiation = loads.radiation_force.real();
  std::cout << fmt::format("  {} (omega_e -> 0, 150 deg):\n", domain.radiation_steady_flow == RadiationSteadyFlow::moved_translations
                                                                  ? "surge and sway as the moved steady flow (the run's)"
                                                                  : "surge and sway from the hull Hessian's m-terms");
  const Index n = domain.hull.panel_count();
  for (int mode : {0, 1}) {
    // The hull potential against -d Phi / dx_j, each less its area-weighted mean (the
    // potential's constant is free).
    real mean_exact = 0, mean_got = 0, area_sum = 0;
    for (Index i = 0; i < n; ++i) {
      const real area = domain.hull.areas()[size_t(i)];
      mean_exact -= area * domain.hull_flow[size_t(i)].velocity(mode);
      mean_got += area * loads.hull_potential(i, mode).real();
      area_sum += area;
    }
    real miss = 0, size = 0;
    for (Index i = 0; i < n; ++i) {
      const real area = domain.hull.areas()[size_t(i)];
      const real exact = -domain.hull_flow[size_t(i)].velocity(mode) - mean_exact / area_sum;
      const real got = loads.hull_potential(i, mode).real() - mean_got / area_sum;
      miss += area * (got - exact) * (got - exact);
      size += area * exact * exact;
    }
    std::cout << fmt::format("    {}: hull potential misses -d Phi/d{} by {:.3f} of its rms; per unit {}:\n", names[mode],
                             mode == 0 ? "x" : "y", std::sqrt(miss / size), names[mode]);
    for (int row : mode == 0 ? std::vector<int>{0, 2, 4} : std::vector<int>{1, 3, 5})
      std::cout << fmt::format("      {} row: radiation {:+.4e}, restoring's pressure part {:+.4e}, sum (zero exactly) {:+.4e}\n",
                               names[row], radiation(row, mode), pressure(row, mode),
                               radiation(row, mode) + pressure(row, mode));
  }
}

/// The zero-frequency surge problem against its exact solution, the steady flow moved
/// along x: phi_1 = -d Phi / dx (up to a constant), for which the pressure
/// -rho V . grad phi_1 - rho a_g,x on the hull vanishes (method.md sec. 4.6).
int translation(const Level& level) {
  CaseModel model;
  const SteadyProblem problem = problem_at(level, model);
  const SteadySolution equilibrium = testing::free_floating_equilibrium(problem, options_at(level));
  // The pointwise figures below are those of the hull Hessian's m-terms: the moved steady
  // flow the run takes meets them by construction.
  UnsteadyDomain domain = steady_domain(equilibrium);
  domain.radiation_steady_flow = RadiationSteadyFlow::hull_hessian;
  std::cout << fmt::format("{}, {} x {} panels, {} cells per wavelength (Kelvin wavelength {:.3g} m):\n", level.label,
                           level.length_panels, level.girth_panels, level.points_per_wavelength,
                           kelvin_wavelength(problem.speed_m_s, problem.g));

  // The free-surface condition at omega_e = 0 (method.md sec. 4.3) applied to -d Phi / dx,
  // with the third derivatives of the steady flow; each term's size for the scale.
  const std::vector<Influence> third = equilibrium.flow->evaluate(domain.surface_points, {false, true, true, true});
  real residual_sum = 0, scale_sum = 0;
  int above = 0;
  for (size_t i = 0; i < domain.surface_points.size(); ++i) {
    const FreeSurfaceBaseFlow& b = domain.surface_flow[i];
    const Vec3 gradient = -b.hessian.row(0).transpose();
    Mat3 hessian;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) hessian(r, c) = -third[i].third[size_t(third_index(0, r, c))];
    const Vec3 a = b.hessian * b.velocity;
    const real second = b.velocity.dot(hessian * b.velocity);
    const real residual = second + (2 * a + Vec3(0, 0, problem.g) + b.b * b.velocity).dot(gradient);
    const real scale = std::abs(second) + std::abs(2 * a.dot(gradient)) + std::abs(problem.g * gradient.z()) +
                       std::abs(b.b * b.velocity.dot(gradient));
    residual_sum += std::abs(residual);
    scale_sum += scale;
    if (std::abs(residual) > 0.1 * scale) ++above;
  }
  std::cout << fmt::format("  free-surface condition on -d Phi/dx: sum of |residual| {:.3f} of the sum of its terms' sizes; "
                           "{} of {} points above 10 %\n",
                           residual_sum / scale_sum, above, domain.surface_points.size());

  const WaveLoads loads = testing::zero_frequency_loads(domain, problem.length_m, true, bow_quartering_rad);
  const Index n = domain.hull.panel_count();
  real x_min = 1e300, x_max = -1e300;
  for (const Vec3& c : domain.hull.centroids()) {
    x_min = std::min(x_min, c.x());
    x_max = std::max(x_max, c.x());
  }
  // How well the hull's a_x itself is known: the fitted surface Hessian the run uses
  // (steady_domain) against the sources' Hessian a quarter of a panel's size off the panel.
  std::vector<Vec3> off_surface;
  for (Index i = 0; i < n; ++i)
    off_surface.push_back(domain.hull.centroids()[size_t(i)] +
                          0.25 * std::sqrt(domain.hull.areas()[size_t(i)]) * domain.hull.normals()[size_t(i)]);
  const std::vector<Influence> off = equilibrium.flow->evaluate(off_surface, {false, true, true, false});
  real fit_off = 0, fit_size = 0;
  for (Index i = 0; i < n; ++i) {
    const HullBaseFlow& b = domain.hull_flow[size_t(i)];
    const real fitted = (b.hessian * b.velocity).x(), sources = (off[size_t(i)].hessian * b.velocity).x();
    fit_off += std::abs(fitted - sources) * domain.hull.areas()[size_t(i)];
    fit_size += std::abs(fitted) * domain.hull.areas()[size_t(i)];
  }
  std::cout << fmt::format("  a_x on the hull, fitted against the sources' a quarter panel off: int |difference| dS {:.3f} of int |a_x| dS\n",
                           fit_off / fit_size);
  constexpr int bands = 10;
  std::vector<real> force(bands, 0), size(bands, 0), uncertainty(bands, 0);
  real absolute = 0, reference = 0;
  for (Index i = 0; i < n; ++i) {
    const Vec3& c = domain.hull.centroids()[size_t(i)];
    const real area = domain.hull.areas()[size_t(i)], nz = domain.hull.normals()[size_t(i)].z();
    const real steady_part = problem.rho * steady_acceleration_minus_gravity(domain.hull_flow[size_t(i)], problem.g).x();
    const real p1 = loads.hull_pressure(i, 0).real() - steady_part;
    const int band = std::min(bands - 1, int(bands * (c.x() - x_min) / (x_max - x_min)));
    // Both sides: the vertical force -int p n_z dS per unit surge.
    force[size_t(band)] -= 2 * p1 * nz * area;
    const real sources_part = problem.rho * (off[size_t(i)].hessian * domain.hull_flow[size_t(i)].velocity).x();
    uncertainty[size_t(band)] -= 2 * (steady_part - sources_part) * nz * area;
    size[size_t(band)] += 2 * std::abs(steady_part * nz) * area;
    absolute += std::abs(p1) * area;
    reference += std::abs(steady_part) * area;
  }
  std::cout << fmt::format("  surge pressure with the hull Hessian's m-terms (zero exactly): int |p1| dS {:.3f} of int |rho a_g,x| dS; heave force per unit surge "
                           "{:.4e} N/m, by band from stern to bow ({:.3g} m each):\n",
                           absolute / reference, std::accumulate(force.begin(), force.end(), 0.0), (x_max - x_min) / bands);
  for (int b = 0; b < bands; ++b)
    std::cout << fmt::format("    x {:8.3g} to {:8.3g} m: {:+.3e} N/m (int |rho a_g,x n_z| dS {:.3e}; the same force of "
                             "the fitted a_x less the sources' {:+.3e})\n",
                             x_min + b * (x_max - x_min) / bands, x_min + (b + 1) * (x_max - x_min) / bands,
                             force[size_t(b)], size[size_t(b)], uncertainty[size_t(b)]);

  // Both forms side by side, then the roll stiffness's parts, which no independent figure
  // checks.
  const UnsteadyDomain moved_domain = steady_domain(equilibrium);
  const WaveLoads moved = testing::zero_frequency_loads(moved_domain, problem.length_m, true, bow_quartering_rad);
  const Mat6 pressure = steady_pressure_gradient_load(moved_domain);
  print_translation_form(moved_domain, moved, pressure);
  UnsteadyDomain still = moved_domain;
  for (HullBaseFlow& f : still.hull_flow) f.velocity.setZero();
  std::cout << fmt::format("    roll stiffness: restoring's pressure part {:+.4e} N m/rad, of which speed {:+.4e}; "
                           "radiation {:+.4e}\n",
                           pressure(3, 3), pressure(3, 3) - steady_pressure_gradient_load(still)(3, 3),
                           moved.radiation_force(3, 3).real());
  print_translation_form(domain, loads, pressure);
  return 0;
}

/// L0 psi_3 = -g B, the moved steady flow's heave forcing on the surface: its rms over the
/// first row of cells along the hull, over the other cells, and its largest value.
void print_heave_forcing(const UnsteadyDomain& d, real g) {
  real first_sum = 0, rest_sum = 0, largest = 0;
  int first = 0, rest = 0;
  const auto [x_stern, x_bow] = std::minmax_element(d.hull.centroids().begin(), d.hull.centroids().end(),
                                                    [](const Vec3& a, const Vec3& b) { return a.x() < b.x(); });
  for (int i = 0; i < d.grid.columns(); ++i)
    for (int j = 0; j < d.grid.rows(); ++j) {
      const size_t k = size_t(i * d.grid.rows() + j);
      const real f = g * d.surface_flow[k].b, x = d.surface_points[k].x();
      largest = std::max(largest, std::abs(f));
      if (j == 0 && x >= x_stern->x() && x <= x_bow->x()) {
        first_sum += f * f;
        ++first;
      } else {
        rest_sum += f * f;
        ++rest;
      }
    }
  std::cerr << fmt::format("  moved steady flow's heave forcing -g B on the surface: rms {:.4g} m/s^2 over the {} cells of the first "
                           "row along the hull, {:.4g} over the other {}; largest {:.4g}\n",
                           std::sqrt(first_sum / std::max(first, 1)), first, std::sqrt(rest_sum / std::max(rest, 1)), rest,
                           largest);
}

/// The study's grids and a fourth S-175 grid, the level between fine and finer of sec. 5.7
/// (60 x 30 panels, 25 cells): the table and CSV's grids.
std::vector<Level> sweep_levels() {
  std::vector<Level> levels = study_levels();
  levels.push_back({"S-175", "examples/s175.yaml", 60, 30, 25});
  return levels;
}

/// The S-175's four grids of the sweep and the finer level of sec. 5.7, with the hull
/// wall-sided above the waterline.
std::vector<Level> wall_sided_levels() {
  std::vector<Level> levels;
  for (Level level : sweep_levels())
    if (std::string(level.label) == "S-175") levels.push_back(level);
  levels.push_back({"S-175", "examples/s175.yaml", 70, 35, 30});
  for (Level& level : levels) {
    level.label = "S-175, wall-sided";
    level.wall_sided = true;
  }
  return levels;
}

/// Which linear sides a sweep computes.
struct LinearForms {
  bool moved_all_modes = false;  ///< also the moved steady flow in every mode, beside the run's (no CSV)
  bool aft_body_cap = true;      ///< false: the m-term form without the aft-body cap
};

/// The table and CSV over `levels`; `out` empty: the table only.
int sweep(const std::vector<Level>& levels, const fs::path& out, real step, LinearForms forms = {}) {
  const bool moved_all_modes = forms.moved_all_modes;
  std::string csv =
      "# The zero-frequency limit of the full variant against the steady solver's derivative (docs/validation.md\n"
      "# sec. 5.3b), written by validation/seakeeping/stiffness_validation.cpp. Rows: force or moment (N, N m about\n"
      "# the earth origin); per_unit: heave u3 (m, up) or pitch u5 (rad, bow down); steady: central differences of\n"
      "# held nonlinear solves; linear: radiation at omega_e -> 0 plus restoring; gravity_part: the restoring with\n"
      "# the gravity part of a_g alone; speed_effect_error = (linear - steady) / (steady - gravity_part).\n"
      "hull,length_panels,girth_panels,cells_per_kelvin_wavelength,hull_panels_half,surface_cells_half,row,per_unit,"
      "steady,linear,radiation,gravity_part,speed_effect_error\n";
  std::cout << fmt::format("| hull | hull panels / cells per λ | K33 speed effect, steady / linear{0} | K55 | K35 (heave per pitch) "
                           "| K53 (pitch per heave) |\n|---|---|---|---|---|---|\n",
                           moved_all_modes ? " (hull Hessian's m-terms) / linear (moved steady flow, all modes)" : "");
  for (const Level& level : levels) {
    CaseModel model;
    const SteadyProblem problem = problem_at(level, model);
    const SteadyOptions options = options_at(level);
    std::cerr << fmt::format("{}, {} x {} panels, {} cells per wavelength ...\n", level.label, level.length_panels,
                             level.girth_panels, level.points_per_wavelength);
    std::function<void(const UnsteadyDomain&)> inspect;
    if (moved_all_modes) inspect = [&](const UnsteadyDomain& d) { print_heave_forcing(d, problem.g); };
    const testing::QuasiSteadyStiffness k =
        testing::quasi_steady_stiffness(problem, model.mass, options, step, moved_all_modes, inspect, forms.aft_body_cap);
    const std::string grid = fmt::format("{} x {} / {}", level.length_panels, level.girth_panels, level.points_per_wavelength);
    if (!k.failure.empty()) {
      std::cout << fmt::format("| {} | {} | a steady solve {} | | | |\n", level.label, grid, k.failure);
      continue;
    }
    std::cerr << fmt::format("  the linear model per unit surge (zero exactly): heave force {:.4e} N/m, pitch moment {:.4e} N m/m; "
                             "body origin {:.4f} m below the earth origin\n",
                             k.surge_column(0), k.surge_column(1), k.origin_depth_m);
    // The surge force per unit heave and pitch (the couplings that set the long-wave surge,
    // docs/validation.md sec. 5.6): speed effect, steady / linear.
    std::cerr << fmt::format("  surge force speed effect, steady / linear: per unit heave {:.4e} / {:.4e} N/m, per unit pitch "
                             "{:.4e} / {:.4e} N/rad\n",
                             k.steady(0, 0) - k.gravity(0, 0), k.linear(0, 0) - k.gravity(0, 0),
                             k.steady(0, 1) - k.gravity(0, 1), k.linear(0, 1) - k.gravity(0, 1));
    auto cell = [&](int r, int c) {
      std::string text = fmt::format("{:.4g} / {:.4g} ({:+.1f} %)", k.steady(r, c) - k.gravity(r, c),
                                     k.linear(r, c) - k.gravity(r, c), 100 * k.speed_effect_error(r, c));
      if (moved_all_modes)
        text += fmt::format(" / {:.4g} ({:+.1f} %)", k.linear_moved_all(r, c) - k.gravity(r, c),
                            100 * k.speed_effect_error(r, c, &k.linear_moved_all));
      return text;
    };
    std::cout << fmt::format("| {} | {} | {} | {} | {} | {} |\n", level.label, grid, cell(1, 0), cell(2, 1), cell(1, 1),
                             cell(2, 0));
    for (int c = 0; c < 2; ++c)
      for (int r = 0; r < 3; ++r)
        csv += fmt::format("{},{},{},{},{},{},{},{},{:.10e},{:.10e},{:.10e},{:.10e},{:.6e}\n", level.label,
                           level.length_panels, level.girth_panels, level.points_per_wavelength, k.hull_panels,
                           k.surface_cells, row_names[r], column_names[c], k.steady(r, c), k.linear(r, c),
                           k.radiation(r, c), k.gravity(r, c), k.speed_effect_error(r, c));
  }
  if (!out.empty()) {
    fs::create_directories(out);
    write_file_atomically(out / "quasi_steady_stiffness.csv", [&](std::ostream& o) { o << csv; });
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string first = argc >= 2 ? argv[1] : "";
  const bool known_mode = first == "--scan-trim" || first == "--translation" || first == "--moved-all" ||
                          first == "--wall-sided" || first == "--no-cap";
  // An option it does not know is not an output folder.
  if (argc > 3 || (first.starts_with("--") && !known_mode) ||
      ((first == "--translation" || first == "--moved-all" || first == "--no-cap") && argc != 2)) {
    std::cerr << "usage: stiffness_validation [OUTPUT_FOLDER] [STEP] | --scan-trim [wigley|wall-sided] | --translation | --moved-all | "
                 "--wall-sided [STEP] | --no-cap\n";
    return 2;
  }
  try {
    const std::vector<Level> levels = study_levels();
    if (first == "--translation") {
      for (const Level& level : levels) translation(level);
      return 0;
    }
    if (first == "--moved-all") return sweep(levels, fs::path(), 1e-3, {.moved_all_modes = true});
    if (first == "--wall-sided")
      return sweep(wall_sided_levels(), fs::path(), argc == 3 ? std::stod(argv[2]) : 1e-3, {.moved_all_modes = true});
    if (first == "--no-cap") {
      std::vector<Level> uncapped = sweep_levels();
      const std::vector<Level> wall_sided = wall_sided_levels();
      uncapped.insert(uncapped.end(), wall_sided.begin(), wall_sided.end() - 1);  // the finest's held solves diverge
      return sweep(uncapped, fs::path(), 1e-3, {.aft_body_cap = false});
    }
    // The coarsest Wigley III level, or the S-175's medium one (as given or wall-sided).
    if (first == "--scan-trim") {
      const std::string which = argc == 3 ? argv[2] : "";
      return scan_trim(which == "wigley" ? levels[0] : which == "wall-sided" ? wall_sided_levels()[1] : levels[4]);
    }
    return sweep(sweep_levels(), first.empty() ? fs::path() : fs::path(first), argc == 3 ? std::stod(argv[2]) : 1e-3);
  } catch (const std::exception& e) {
    std::cerr << "stiffness_validation: " << e.what() << '\n';
    return 1;
  }
}
