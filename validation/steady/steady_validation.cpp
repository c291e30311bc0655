// Steady-flow validation (method.md sec. 3 and 7): the calm-water solver against Michell's
// thin-ship integral, the IHI wave profile on the Wigley hull, its own grid convergence, and
// the S-175 at about the resolution of Bertram & Thiart (1998).
//
// Usage: steady_validation OUTPUT_FOLDER [--quick] [--part NAME]
//                          [--max-cell-width-spacings W] [--transverse-growth G]
//                          [--source-height-spacings H]
// Writes into OUTPUT_FOLDER: thin_ship.csv, thin_ship_beam.csv, thin_ship_sheet.csv, discrete_michell.csv,
// wigley_cw.csv, wigley_profile_fn025.csv,
// wigley_profile_summary.csv, grid_convergence.csv, wigley_trim_split.csv, s175_paper.csv,
// s175_paper_history.csv and run_times.csv. --quick runs coarser grids and fewer cases, to try the program out;
// its numbers are not validation results. --part runs one part (thin_ship, thin_ship_beam, thin_ship_sheet,
// discrete_michell, wigley_cw,
// wigley_profile_fn025, grid_convergence, wigley_trim_split, s175_paper). The last three
// options change the free-surface cells of the grid-convergence levels and of the trim split
// only (docs/validation.md sec. 4.7).
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "geometry/equilibrium.hpp"
#include "geometry/hydrostatics.hpp"
#include "geometry/wigley_hull.hpp"
#include "io/case_file.hpp"
#include "io/case_model.hpp"
#include "io/hull_loader.hpp"
#include "steady/steady_solver.hpp"
#include "steady/wave_cut.hpp"
#include "support/discrete_michell.hpp"
#include "support/michell_integral.hpp"
#include "support/thin_ship_grid.hpp"

namespace {

using namespace seakeep;
namespace fs = std::filesystem;
using Row = std::vector<std::string>;

constexpr real nan_value = std::numeric_limits<real>::quiet_NaN();

const fs::path source_dir = SEAKEEP_SOURCE_DIR;
const fs::path michell_table_file =
    source_dir / "validation/reference/wigley/michell_thin_ship_cw_numerical.csv";
const fs::path ihi_profile_file =
    source_dir / "validation/reference/wigley/ittc1984_IHI_wave_profile_fn025.csv";
const fs::path s175_case_file = source_dir / "examples/s175.yaml";

// Bertram & Thiart (1998) on the S-175 at Fn 0.275, as quoted in method.md sec. 3: "converged
// in three steps; sinkage 0.0025 Lpp, trim 0.00045 aft (no unit given, presumably radians)".
// Aft = stern down, so -0.00045 in our bow-down-positive convention. Resolution from method.md
// sec. 7: hull 631 panels, free surface 1430 (steady) on one half.
constexpr real paper_sinkage_over_lpp = 0.0025;
constexpr real paper_trim_rad_bow_down = -0.00045;
constexpr int paper_iterations = 3;
constexpr int paper_hull_panels = 631;
constexpr int paper_free_surface_panels = 1430;

// ---------------------------------------------------------------------------------------
// Small utilities: timing, CSV in and out, interpolation.

class Stopwatch {
 public:
  real seconds() const {
    return std::chrono::duration<real>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

std::string num(real v, int digits = 6) {
  return std::isfinite(v) ? fmt::format("{:.{}g}", v, digits) : std::string();
}

std::string quoted_if_needed(const std::string& cell) {
  if (cell.find_first_of(",\"") == std::string::npos) return cell;
  std::string out = "\"";
  for (const char c : cell) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

/// A CSV file with a `#` comment header: what, units, sources.
void write_csv(const fs::path& file, const std::vector<std::string>& comments, const Row& columns,
               const std::vector<Row>& rows) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  for (const std::string& c : comments) out << "# " << c << '\n';
  auto line = [&](const Row& cells) {
    for (size_t i = 0; i < cells.size(); ++i) out << (i ? "," : "") << quoted_if_needed(cells[i]);
    out << '\n';
  };
  line(columns);
  for (const Row& r : rows) line(r);
  if (!out) throw std::runtime_error("error writing " + file.string());
  std::cout << "  wrote " << file.string() << '\n';
}

/// A numeric CSV table as the reference files have it: `#` comments, one header line, empty
/// fields read as NaN.
struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<real>> rows;

  size_t column(const std::string& name) const {
    const auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end()) throw std::runtime_error("reference table has no column " + name);
    return size_t(it - columns.begin());
  }
};

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream s(line);
  std::string field;
  while (std::getline(s, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

Table read_table(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  Table t;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line.front() == '#') continue;
    const std::vector<std::string> fields = split_commas(line);
    if (t.columns.empty()) {
      t.columns = fields;
      continue;
    }
    std::vector<real> values(t.columns.size(), nan_value);
    for (size_t i = 0; i < fields.size() && i < values.size(); ++i)
      if (!fields[i].empty()) values[i] = std::stod(fields[i]);
    t.rows.push_back(values);
  }
  if (t.columns.empty() || t.rows.empty()) throw std::runtime_error("no data in " + file.string());
  return t;
}

/// Linear interpolation in a table sorted by x, extrapolated linearly from the end pairs.
real interpolate(const std::vector<Vec2>& xy, real x) {
  if (xy.size() < 2) return nan_value;
  size_t i = 1;
  while (i + 1 < xy.size() && xy[i].x() < x) ++i;
  const Vec2 &a = xy[i - 1], &b = xy[i];
  return a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x());
}

// ---------------------------------------------------------------------------------------
// The steady runs: one solve with progress lines and its wall time.

struct Run {
  SteadySolution s;
  real seconds = 0;
};

/// Cw from the momentum of the wave pattern behind the ship (the pressure integral's
/// cross-check).
real wake_cut_cw(const SteadySolution& s) {
  return s.resistance_coefficient(wave_resistance_from_wake_cuts(s).mean_N);
}

const char* mode_name(SteadyMode mode) { return mode == SteadyMode::linear ? "linear" : "nonlinear"; }

/// Cells per Kelvin wavelength of the grid actually made: more than requested where the
/// floor of cells_along_hull (FreeSurfaceGridOptions) sets the spacing.
real actual_points_per_wavelength(const SteadySolution& s) {
  return s.grid.points_per_wavelength(kelvin_wavelength(s.problem.speed_m_s, s.problem.g));
}

Run solve(const SteadyProblem& problem, const SteadyOptions& options, const std::string& label) {
  std::cout << label << " ..." << std::endl;
  const Stopwatch clock;
  Run run;
  run.s = solve_steady(problem, options, [&](const SteadyIteration& it) {
    fmt::print("    step {:2d}  residual {:.3e}  sinkage {:+.3e} m  trim {:+.3e} rad  R_w {:.4e} N  "
               "{:.1f} s\n",
               it.iteration, it.residual, it.attitude.sinkage_m - problem.static_attitude.sinkage_m,
               it.attitude.trim_rad - problem.static_attitude.trim_rad, it.wave_resistance_N,
               it.total_s());
    std::cout.flush();
  });
  run.seconds = clock.seconds();
  for (const std::string& w : run.s.warnings) std::cout << "    warning: " << w << '\n';
  fmt::print("    {}: Cw {:.5e}, {} hull panels, {} free-surface cells, {:.1f} s\n", run.s.message,
             run.s.wave_resistance_coefficient, run.s.hull_mesh.mesh.panel_count(), run.s.grid.size(),
             run.seconds);
  std::cout.flush();
  return run;
}

// ---------------------------------------------------------------------------------------
// Problems: the classic Wigley hull and the S-175 of the example case.

constexpr real wigley_length_m = 1.0;
constexpr real wigley_rho = 1000, wigley_g = 9.81;

struct WigleyCase {
  std::unique_ptr<WigleyHull> hull;
  SteadyProblem problem;
  real beam_over_length = 0, draft_over_length = 0;
};

/// Classic Wigley hull, L = 1 m, floating freely at its design draft (mass = rho * panel
/// volume, CG over the centre of buoyancy). The Cw reference area is the exact wetted
/// surface (the Michell header's own quadrature), the one Michell's Cw uses, so that
/// Cw / Cw_Michell is the ratio of the resistances themselves.
WigleyCase classic_wigley(real length_over_beam, real beam_over_draft, real froude, int length_panels,
                          int girth_panels) {
  WigleyCase c;
  c.beam_over_length = 1 / length_over_beam;
  c.draft_over_length = c.beam_over_length / beam_over_draft;
  const real L = wigley_length_m;
  c.hull = std::make_unique<WigleyHull>(
      WigleyHull::classic(L, c.beam_over_length * L, c.draft_over_length * L, 0.05 * L));
  SteadyProblem& p = c.problem;
  p.hull = c.hull.get();
  p.hull_mesh.length_panels = length_panels;
  p.hull_mesh.girth_panels = girth_panels;
  p.length_m = L;
  p.speed_m_s = froude * std::sqrt(wigley_g * L);
  p.rho = wigley_rho;
  p.g = wigley_g;
  const Hydrostatics h = compute_hydrostatics(c.hull->mesh({}, Waterline{}, p.hull_mesh).mesh);
  p.mass_kg = p.rho * h.volume_m3;
  p.centre_of_gravity_body_m = Vec3(h.centre_of_buoyancy_m.x(), 0, 0);
  p.reference_wetted_surface_m2 =
      testing::wigley_wetted_surface(c.beam_over_length, c.draft_over_length) * L * L;
  return c;
}

real michell_cw(const WigleyCase& c, real froude) {
  return testing::michell_wave_resistance_coefficient(froude, c.beam_over_length, c.draft_over_length);
}

struct S175Case {
  CaseFile spec;
  std::shared_ptr<const Hull> hull;  ///< read once, shared by every grid level
};

/// examples/s175.yaml, with the hull above the waterline as `above` says
/// (docs/geometry.md, "Wall-sided above the waterline").
S175Case load_s175(AboveWaterline above = AboveWaterline::offsets) {
  S175Case c;
  c.spec = read_case_file(s175_case_file);
  std::get<OffsetsHullSpec>(c.spec.hull.source).above_waterline = above;
  c.hull = load_hull(c.spec.hull);
  return c;
}

/// The S-175 steady problem with `length_panels` x `girth_panels` hull panels (the case's
/// clustering): mass and static floating position from that mesh, as the commands make
/// them (io/case_model.hpp); the Cw reference area is that position's wetted surface.
SteadyProblem s175_problem(const S175Case& c, int length_panels, int girth_panels) {
  CaseFile spec = c.spec;
  spec.hull_mesh.length_panels = length_panels;
  spec.hull_mesh.girth_panels = girth_panels;
  const CaseModel model = build_case_model(spec, c.hull);
  return steady_problem_for(model, floating_position_at_rest(model));  // the hull outlives model
}

/// Free-surface cells the solver will make for this problem at `points_per_wavelength`
/// (the grid depends only on the waterline ends at rest, the wavelength and the options).
Index free_surface_cells(const SteadyProblem& p, FreeSurfaceGridOptions grid, real points_per_wavelength) {
  const HullMesh rest = p.hull->mesh(p.static_attitude, Waterline{}, p.hull_mesh);
  real x_min = rest.waterline.front().x(), x_max = x_min;
  for (const Vec3& w : rest.waterline) {
    x_min = std::min(x_min, w.x());
    x_max = std::max(x_max, w.x());
  }
  grid.points_per_wavelength = points_per_wavelength;
  return FreeSurfaceGrid(p.length_m, x_min, x_max, kelvin_wavelength(p.speed_m_s, p.g), grid).size();
}

// ---------------------------------------------------------------------------------------
// What to run: the full validation or the quick try-out.

struct ThinShipSweep {
  real froude;
  std::vector<real> points_per_wavelength;
};

struct GridLevel {
  real points_per_wavelength;
  int length_panels, girth_panels;
};

/// Changes to the free-surface cells of the grid-convergence levels (command-line options;
/// 0 keeps the default).
struct GridOverrides {
  real width_cap = 0;          ///< FreeSurfaceGridOptions::max_width_spacings (no cap by default)
  real transverse_growth = 0;  ///< FreeSurfaceGridOptions::transverse_growth; 1 = square cells
  real source_height = 0;      ///< FreeSurfaceGridOptions::source_height_spacings

  void apply(FreeSurfaceGridOptions& grid) const {
    if (width_cap > 0) grid.max_width_spacings = width_cap;
    if (transverse_growth > 0) grid.transverse_growth = transverse_growth;
    if (source_height > 0) grid.source_height_spacings = source_height;
  }
  /// For the result file's header.
  std::string describe() const {
    return (width_cap > 0 ? fmt::format("free-surface cell widths capped at {} spacings (--max-cell-width-spacings), ",
                                        width_cap)
                          : std::string("no cap on the free-surface cell widths, ")) +
           (transverse_growth > 0 ? fmt::format("transverse growth {} (--transverse-growth), ", transverse_growth)
                                  : std::string()) +
           (source_height > 0 ? fmt::format("sources {} spacings high (--source-height-spacings), ", source_height)
                              : std::string());
  }
};

struct Plan {
  bool quick = false;
  std::vector<ThinShipSweep> thin_ship;
  size_t wigley_cw_row_stride = 1;  ///< every n-th row of the Michell table
  std::vector<real> wigley_cw_points_per_wavelength;
  real profile_points_per_wavelength = 25;
  std::vector<GridLevel> wigley_levels, s175_levels;
  /// The S-175 wall-sided above the waterline: its stern wave wets no overhang and no
  /// transom, and the iteration converges one level further.
  std::vector<GridLevel> s175_wall_sided_levels;
  /// The Wigley's trim with one thing refined at a time: (name, levels).
  std::vector<std::pair<std::string, std::vector<GridLevel>>> wigley_trim_split;
  /// The thin-ship limit itself: Fn, cells per wavelength and the L/B values (draft kept).
  real thin_beam_froude = 0.30;
  std::vector<real> thin_beam_points_per_wavelength{90, 130};
  std::vector<real> thin_beam_length_over_beam;
  /// Michell's sheet under the discrete surface: per Fn, the cells per wavelength, on the
  /// thin-ship grid, on the thin_ship_beam part's, and on the thin-ship grid with its inner
  /// edge on the hull's waterline.
  std::vector<ThinShipSweep> discrete_michell, discrete_michell_beam_grid, discrete_michell_waterline_edge;
  /// The thin ship with the hull's sheet continued above the waterline: the sweeps at
  /// thin_sheet_spacings, and at thin_sheet_height_froude on thin_sheet_height_grid the
  /// heights of thin_sheet_heights.
  std::vector<ThinShipSweep> thin_sheet;
  real thin_sheet_spacings = 2;
  real thin_sheet_height_froude = 0.30, thin_sheet_height_grid = 90;
  std::vector<real> thin_sheet_heights;
  GridLevel s175_paper{0, 35, 18};  ///< points per wavelength chosen to match the paper's cells
  GridOverrides grid_convergence_grid;  ///< the grid-convergence levels only
};

Plan full_plan() {
  Plan p;
  p.thin_ship = {{0.30, {30, 60, 90, 130}}, {0.35, {30, 60, 90, 130}}, {0.40, {30, 60, 90, 130}}};
  p.wigley_cw_points_per_wavelength = {15, 25};
  p.profile_points_per_wavelength = 25;
  p.wigley_levels = {{12, 28, 6}, {17, 40, 8}, {24, 56, 11}, {34, 80, 16}};
  p.s175_levels = {{10, 40, 14}, {14, 60, 20}, {20, 84, 28}};
  p.s175_wall_sided_levels = {{10, 40, 14}, {14, 60, 20}, {20, 84, 28}, {28, 118, 39}};
  p.wigley_trim_split = {{"hull_length", {{24, 56, 16}, {24, 80, 16}, {24, 112, 16}, {24, 160, 16}}},
                         {"hull_girth", {{24, 112, 11}, {24, 112, 16}, {24, 112, 22}, {24, 112, 32}}},
                         {"free_surface", {{17, 80, 16}, {24, 80, 16}, {34, 80, 16}}}};
  p.thin_beam_length_over_beam = {20, 40, 80, 160};
  p.discrete_michell = p.thin_ship;
  p.discrete_michell_beam_grid = {{0.30, {60, 90, 130}}};
  p.discrete_michell_waterline_edge = {{0.30, {60, 90, 130}}, {0.35, {60, 90, 130}}, {0.40, {60, 90, 130}}};
  p.thin_sheet = p.thin_ship;
  p.thin_sheet_heights = {0.25, 0.5, 1, 3};
  return p;
}

Plan quick_plan() {
  Plan p;
  p.quick = true;
  p.thin_ship = {{0.35, {20, 30}}, {0.40, {20, 30}}};
  p.wigley_cw_row_stride = 3;
  p.wigley_cw_points_per_wavelength = {12};
  p.profile_points_per_wavelength = 15;
  p.wigley_levels = {{8, 20, 5}, {10, 28, 6}, {12, 34, 7}};
  p.s175_levels = {{8, 30, 10}, {10, 36, 12}, {12, 40, 14}};
  p.s175_wall_sided_levels = p.s175_levels;
  p.wigley_trim_split = {{"hull_length", {{8, 20, 5}, {8, 28, 5}}}, {"free_surface", {{8, 20, 5}, {10, 20, 5}}}};
  p.thin_beam_points_per_wavelength = {30};
  p.thin_beam_length_over_beam = {40, 80};
  p.discrete_michell = {{0.35, {20, 30}}};
  p.thin_sheet = {{0.35, {20, 30}}};
  p.thin_sheet_height_grid = 20;
  p.thin_sheet_heights = {1};
  return p;
}

std::string quick_note(const Plan& plan) {
  return plan.quick ? "QUICK RUN (--quick): coarse grids and few cases, NOT validation results"
                    : "full run";
}

// ---------------------------------------------------------------------------------------
// 1. Thin ship: the linear solver against Michell's integral on a very thin Wigley hull.

/// Zero-spacing limit of two results at spacings h ~ 1/ppw, assuming the error is first
/// order in the spacing: Cw(h) = Cw0 + c h.
real richardson_first_order(real ppw_coarse, real cw_coarse, real ppw_fine, real cw_fine) {
  const real hc = 1 / ppw_coarse, hf = 1 / ppw_fine;
  return (hc * cw_fine - hf * cw_coarse) / (hc - hf);
}

/// The thin-ship parts' solve: linear mode (one Kelvin step on z = 0, fixed attitude) on
/// `grid`.
SteadyOptions linear_on(const FreeSurfaceGridOptions& grid) {
  SteadyOptions options;
  options.mode = SteadyMode::linear;
  options.grid = grid;
  return options;
}

std::vector<std::string> run_thin_ship(const Plan& plan, const fs::path& folder) {
  std::vector<Row> rows;
  std::vector<std::string> summary;
  for (const ThinShipSweep& sweep : plan.thin_ship) {
    WigleyCase c = classic_wigley(40, 1.6, sweep.froude, 40, 8);
    const real reference = michell_cw(c, sweep.froude);
    std::vector<real> cws;
    for (const real ppw : sweep.points_per_wavelength) {
      const Run r = solve(c.problem, linear_on(testing::compact_thin_ship_grid(ppw)),
                          fmt::format("thin ship Fn {:.2f}, {} points per wavelength",
                                                          sweep.froude, ppw));
      const real cw = r.s.wave_resistance_coefficient;
      cws.push_back(cw);
      rows.push_back({num(sweep.froude, 4), "computed", num(ppw, 4), num(actual_points_per_wavelength(r.s), 4),
                      std::to_string(r.s.grid.size()),
                      std::to_string(r.s.hull_mesh.mesh.panel_count()), num(cw), num(reference),
                      num(cw / reference - 1, 4), num(r.seconds, 4)});
      summary.push_back(fmt::format("thin ship Fn {:.2f} ppw {:>3}: Cw {:.4e}, Michell {:.4e}, {:+.1f} %",
                                    sweep.froude, ppw, cw, reference, 100 * (cw / reference - 1)));
    }
    const size_t n = cws.size();
    if (n >= 2) {
      const real coarse = sweep.points_per_wavelength[n - 2], fine = sweep.points_per_wavelength[n - 1];
      const real extrapolated = richardson_first_order(coarse, cws[n - 2], fine, cws[n - 1]);
      rows.push_back({num(sweep.froude, 4),
                      fmt::format("richardson_extrapolation_first_order_from_{}_and_{}", coarse, fine),
                      "inf", "", "", "", num(extrapolated), num(reference), num(extrapolated / reference - 1, 4),
                      ""});
      summary.push_back(fmt::format("thin ship Fn {:.2f} extrapolated ({}, {}): Cw {:.4e}, {:+.1f} %",
                                    sweep.froude, coarse, fine, extrapolated,
                                    100 * (extrapolated / reference - 1)));
    }
  }
  write_csv(folder / "thin_ship.csv",
            {"Seakeep steady validation: thin-ship limit, " + quick_note(plan),
             "Hull: classic Wigley y = (B/2)(1-(2x/L)^2)(1-(z/T)^2), L = 1 m, L/B = 40, B/T = 1.6, 40 x 8 "
             "panels on the half hull, fixed at its design draft (linear mode: one Kelvin step on z = 0)",
             "Free-surface grid: transverse_growth 1.1, side 0.4 L, behind 0.5 L, ahead 0.3 L; "
             "points_per_wavelength = cells per Kelvin wavelength 2 pi U^2/g along x",
             "Cw = R_w / (rho/2 U^2 S), S the exact wetted surface of both sides to z = 0 (Gauss quadrature "
             "of tests/support/michell_integral.hpp, the same S as Michell's Cw), dimensionless",
             "Cw_michell: Michell's thin-ship integral by the independent quadrature of "
             "tests/support/michell_integral.hpp (Wehausen 1973; Tuck 1989)",
             "points_per_wavelength requested; actual_points_per_wavelength = Kelvin wavelength / the grid's "
             "spacing (whole cells along the waterline)",
             "relative_difference = Cw / Cw_michell - 1; seconds = wall time of the solve",
             "kind = computed: a solve; kind = richardson_extrapolation_first_order_from_A_and_B: NOT a solve, "
             "the zero-spacing limit from the two finest grids A and B assuming the error is FIRST ORDER in "
             "the spacing, Cw0 = (h_A Cw_B - h_B Cw_A)/(h_A - h_B), h = 1/points_per_wavelength"},
            {"froude", "kind", "points_per_wavelength", "actual_points_per_wavelength", "free_surface_cells",
             "hull_panels", "Cw",
             "Cw_michell", "relative_difference", "seconds"},
            rows);
  return summary;
}

/// The thin ship of run_thin_ship with the hull's source sheet continued above the
/// waterline (FreeSurfaceGridOptions::hull_sheet_above_waterline_spacings): its sweeps,
/// then other heights on one grid.
std::vector<std::string> run_thin_ship_sheet(const Plan& plan, const fs::path& folder) {
  std::vector<Row> rows;
  std::vector<std::string> summary;
  auto run = [&](real froude, real ppw, real spacings) {
    WigleyCase c = classic_wigley(40, 1.6, froude, 40, 8);
    const real reference = michell_cw(c, froude);
    FreeSurfaceGridOptions grid = testing::compact_thin_ship_grid(ppw);
    grid.hull_sheet_above_waterline_spacings = spacings;
    const Run r = solve(c.problem, linear_on(grid),
                        fmt::format("thin ship Fn {:.2f}, {} points per wavelength, sheet {} spacings above the "
                                    "waterline", froude, ppw, spacings));
    const real cw = r.s.wave_resistance_coefficient;
    rows.push_back({num(froude, 4), num(spacings, 4), num(ppw, 4), std::to_string(r.s.grid.size()),
                    std::to_string(r.s.hull_mesh.mesh.panel_count()), num(cw), num(reference),
                    num(cw / reference - 1, 4), num(r.seconds, 4)});
    summary.push_back(fmt::format("thin ship Fn {:.2f} ppw {:>3}, sheet {} spacings above: Cw {:.4e}, Michell "
                                  "{:.4e}, {:+.1f} %", froude, ppw, spacings, cw, reference,
                                  100 * (cw / reference - 1)));
  };
  for (const ThinShipSweep& sweep : plan.thin_sheet)
    for (const real ppw : sweep.points_per_wavelength) run(sweep.froude, ppw, plan.thin_sheet_spacings);
  for (const real spacings : plan.thin_sheet_heights)
    run(plan.thin_sheet_height_froude, plan.thin_sheet_height_grid, spacings);
  write_csv(folder / "thin_ship_sheet.csv",
            {"Seakeep steady validation: thin-ship limit with the hull's source sheet continued above the "
             "waterline, " + quick_note(plan),
             "Hull, grid, Cw and Cw_michell as in thin_ship.csv (the same runs but for the sheet)",
             "sheet_above_waterline_spacings: the hull's source sheet continues this many free-surface spacings "
             "straight up from the waterline, each top panel's strength carried on "
             "(steady.free_surface.hull_sheet_above_waterline_spacings; 0 in thin_ship.csv)",
             "relative_difference = Cw / Cw_michell - 1; seconds = wall time of the solve"},
            {"froude", "sheet_above_waterline_spacings", "points_per_wavelength", "free_surface_cells",
             "hull_panels", "Cw", "Cw_michell", "relative_difference", "seconds"},
            rows);
  return summary;
}

/// The thin-ship grid whose every resolved wave is within 1 % (sources 2 spacings high,
/// widths capped at 2; docs/free-surface.md): the beam study's, hull and sheet alike.
FreeSurfaceGridOptions thin_ship_beam_grid(real points_per_wavelength) {
  FreeSurfaceGridOptions grid = testing::compact_thin_ship_grid(points_per_wavelength);
  grid.source_height_spacings = 2;
  grid.max_width_spacings = 2;
  return grid;
}

/// Thin-ship theory is the limit B -> 0: the same draft (the L/B = 40, B/T = 1.6 hull's) and
/// thinner and thinner hulls, on thin_ship_beam_grid.
std::vector<std::string> run_thin_ship_beam(const Plan& plan, const fs::path& folder) {
  std::vector<Row> rows;
  std::vector<std::string> summary;
  constexpr real draft_over_length = 1.0 / 64;  // the L/B = 40, B/T = 1.6 hull's
  const real fn = plan.thin_beam_froude;
  for (const real ppw : plan.thin_beam_points_per_wavelength) {
    for (const real length_over_beam : plan.thin_beam_length_over_beam) {
      WigleyCase c = classic_wigley(length_over_beam, 1 / (length_over_beam * draft_over_length), fn, 40, 8);
      const real reference = michell_cw(c, fn);
      const Run r = solve(c.problem, linear_on(thin_ship_beam_grid(ppw)),
                          fmt::format("thin ship L/B {}, Fn {:.2f}, {} points per wavelength", length_over_beam, fn, ppw));
      const real cw = r.s.wave_resistance_coefficient;
      rows.push_back({num(length_over_beam, 4), num(fn, 4), num(ppw, 4), std::to_string(r.s.grid.size()),
                      std::to_string(r.s.hull_mesh.mesh.panel_count()), num(cw), num(reference),
                      num(cw / reference - 1, 4), num(r.seconds, 4)});
      summary.push_back(fmt::format("thin ship L/B {:>3}, ppw {:>3}: Cw {:.4e}, Michell {:.4e}, {:+.1f} %",
                                    length_over_beam, ppw, cw, reference, 100 * (cw / reference - 1)));
    }
  }
  write_csv(folder / "thin_ship_beam.csv",
            {"Seakeep steady validation: thin-ship limit in the beam, " + quick_note(plan),
             "Hull: classic Wigley, L = 1 m, T/L = 1/64 (the thin_ship.csv hull's draft), L/B as given, 40 x 8 "
             "panels on the half hull, fixed at its design draft (linear mode: one Kelvin step on z = 0)",
             "Free-surface grid: as thin_ship.csv (transverse_growth 1.1, side 0.4 L, behind 0.5 L, ahead 0.3 L) "
             "but sources 2 spacings high and cell widths capped at 2 spacings",
             "Cw and Cw_michell as in thin_ship.csv; relative_difference = Cw / Cw_michell - 1; seconds = wall "
             "time of the solve"},
            {"length_over_beam", "froude", "points_per_wavelength", "free_surface_cells", "hull_panels", "Cw",
             "Cw_michell", "relative_difference", "seconds"},
            rows);
  return summary;
}

/// Michell's centre-plane sheet under the thin-ship grids, no hull: the free-surface
/// discretisation's own error against Michell's integral (tests/support/discrete_michell.hpp).
std::vector<std::string> run_discrete_michell(const Plan& plan, const fs::path& folder) {
  std::vector<Row> rows;
  std::vector<std::string> summary;
  constexpr real beam_over_length = 1.0 / 40, draft_over_length = beam_over_length / 1.6, rho = wigley_rho;
  const real L = wigley_length_m;
  enum class Grid { thin_ship, beam, thin_ship_waterline_edge };
  auto sweep = [&](const std::vector<ThinShipSweep>& sweeps, Grid which) {
    const bool beam_grid = which == Grid::beam, waterline_edge = which == Grid::thin_ship_waterline_edge;
    for (const ThinShipSweep& fn_sweep : sweeps) {
      const real fn = fn_sweep.froude, speed = fn * std::sqrt(wigley_g * L);
      const real michell = testing::michell_wave_resistance(fn, beam_over_length, draft_over_length).rw_nondimensional *
                           rho * wigley_g * L * L * L;
      for (const real ppw : fn_sweep.points_per_wavelength) {
        const FreeSurfaceGridOptions grid = beam_grid ? thin_ship_beam_grid(ppw) : testing::compact_thin_ship_grid(ppw);
        const Stopwatch clock;
        const testing::DiscreteMichellResult d = testing::discrete_michell_resistance(
            L, beam_over_length * L, draft_over_length * L, speed, rho, wigley_g, grid, 8, waterline_edge);
        const std::string kind = beam_grid        ? "sources_2_spacings_widths_capped_2"
                                 : waterline_edge ? "thin_ship_inner_edge_on_waterline"
                                                  : "thin_ship";
        rows.push_back({num(fn, 4), kind, num(ppw, 4), std::to_string(d.free_surface_cells),
                        std::to_string(d.sheet_sources), num(d.resistance_N), num(michell),
                        num(d.resistance_N / michell - 1, 4), num(clock.seconds(), 4)});
        summary.push_back(fmt::format("sheet Fn {:.2f} ppw {:>3} ({}): R/R_Michell - 1 = {:+.1f} %", fn, ppw, kind,
                                      100 * (d.resistance_N / michell - 1)));
        std::cout << "  " << summary.back() << '\n';
      }
    }
  };
  sweep(plan.discrete_michell, Grid::thin_ship);
  sweep(plan.discrete_michell_beam_grid, Grid::beam);
  sweep(plan.discrete_michell_waterline_edge, Grid::thin_ship_waterline_edge);
  write_csv(folder / "discrete_michell.csv",
            {"Seakeep steady validation: Michell's thin ship on the discrete free surface, " + quick_note(plan),
             "Sheet: the centre-plane source sheet of thin-ship theory for the classic Wigley, L = 1 m, L/B = 40, "
             "B/T = 1.6 (flux density -2 U Y_x), as 8 point sources per free-surface spacing in x and z; no hull",
             "Free surface: the steady solver's grid with its inner edge on the centreline, raised and staggered "
             "point sources, the Kelvin condition on z = 0 (tests/support/discrete_michell.hpp); "
             "grid = thin_ship: as thin_ship.csv; grid = sources_2_spacings_widths_capped_2: as thin_ship_beam.csv; "
             "grid = thin_ship_inner_edge_on_waterline: as thin_ship.csv but the inner edge on the hull's waterline "
             "y = (B/2)(1 - (2x/L)^2), as the hull's own grid has it (the sheet still in y = 0)",
             "resistance_N: the Lagally force on the sheet, R = rho sum Q u_x, u the free-surface sources' velocity; "
             "michell_resistance_N: Michell's integral for the same sheet (tests/support/michell_integral.hpp), "
             "rho = 1000 kg/m3, g = 9.81 m/s2",
             "relative_difference = resistance_N / michell_resistance_N - 1; seconds = wall time"},
            {"froude", "grid", "points_per_wavelength", "free_surface_cells", "sheet_sources", "resistance_N",
             "michell_resistance_N", "relative_difference", "seconds"},
            rows);
  return summary;
}

// ---------------------------------------------------------------------------------------
// 2. Wigley Cw against Fn: linear and nonlinear, two grids, against the Michell table.

/// Michell's Cw of the L/B = 10 Wigley on a fine Fn grid, so the figure can draw the curve
/// with its humps and hollows rather than straight lines between the table's few points.
void write_michell_curve(const fs::path& folder, const Plan& plan) {
  const WigleyCase c = classic_wigley(10, 1.6, 0.3, 40, 8);
  std::vector<Row> rows;
  for (int i = 0; i <= 350; ++i) {
    const real froude = 0.18 + 0.001 * i;
    rows.push_back({num(froude, 4), num(michell_cw(c, froude))});
  }
  write_csv(folder / "wigley_cw_michell_curve.csv",
            {"Michell thin-ship Cw of the classic Wigley hull, L/B = 10, B/T = 1.6, by the quadrature of "
             "tests/support/michell_integral.hpp, for drawing; " + quick_note(plan),
             "Cw = R_w / (rho/2 U^2 S), S the exact wetted surface of both sides to z = 0, dimensionless"},
            {"froude", "Cw_michell_ours"}, rows);
}

std::vector<std::string> run_wigley_cw(const Plan& plan, const fs::path& folder) {
  const Table table = read_table(michell_table_file);
  const size_t fn_column = table.column("Fn"), reference_column = table.column("Cw_A_hookprobe");
  // The default grid's floor of cells along the hull sets the spacing at high Fn; scaling it
  // with the points per wavelength keeps the second grid finer there too.
  const FreeSurfaceGridOptions defaults;
  auto floor_for = [&](real ppw) {
    return int(std::lround(defaults.cells_along_hull * ppw / defaults.points_per_wavelength));
  };
  std::vector<Row> rows;
  std::vector<std::string> summary;
  for (size_t r = 0; r < table.rows.size(); r += plan.wigley_cw_row_stride) {
    const real froude = table.rows[r][fn_column];
    const real hookprobe = table.rows[r][reference_column];
    WigleyCase c = classic_wigley(10, 1.6, froude, 40, 8);
    const real ours_michell = michell_cw(c, froude);
    for (const SteadyMode mode : {SteadyMode::linear, SteadyMode::nonlinear}) {
      for (const real ppw : plan.wigley_cw_points_per_wavelength) {
        SteadyOptions options;
        options.mode = mode;
        options.grid.points_per_wavelength = ppw;
        options.grid.cells_along_hull = floor_for(ppw);
        const Run run = solve(c.problem, options,
                              fmt::format("Wigley Fn {:.4g}, {}, {} points per wavelength", froude,
                                          mode_name(mode), ppw));
        const SteadySolution& s = run.s;
        rows.push_back({num(froude, 4), mode_name(mode), num(ppw, 4), std::to_string(options.grid.cells_along_hull),
                        num(actual_points_per_wavelength(s), 4),
                        std::to_string(s.grid.size()),
                        num(s.wave_resistance_coefficient), num(hookprobe), num(ours_michell),
                        num(s.dynamic_sinkage_m() / c.problem.length_m), num(s.dynamic_trim_rad()),
                        std::to_string(s.history.size()), s.converged ? "true" : "false",
                        num(run.seconds, 4), s.message});
        summary.push_back(fmt::format("Wigley Fn {:.4g} {:9} ppw {:>2}: Cw {:.4e} (Michell {:.4e}), "
                                      "sinkage/L {:+.2e}, trim {:+.2e} rad, {} it., {}",
                                      froude, mode_name(mode), ppw, s.wave_resistance_coefficient,
                                      ours_michell, s.dynamic_sinkage_m() / c.problem.length_m,
                                      s.dynamic_trim_rad(), s.history.size(),
                                      s.converged ? "converged" : "NOT CONVERGED"));
      }
    }
  }
  write_csv(folder / "wigley_cw.csv",
            {"Seakeep steady validation: wave resistance of the classic Wigley hull against Fn, " +
                 quick_note(plan),
             "Hull: classic Wigley, L = 1 m, L/B = 10, B/T = 1.6, 40 x 8 panels on the half hull; "
             "free-surface grid options default except points_per_wavelength (requested) and the floor "
             "cells_along_hull, scaled with it from the defaults (15 and 30) so that the finer grid is finer at "
             "every Fn (25 and 50); actual_points_per_wavelength is higher than requested where that floor sets "
             "the spacing (high Fn)",
             "mode linear: one Kelvin step on z = 0 at the design draft; nonlinear: Jensen's iteration, free "
             "sinkage and trim (default SteadyOptions)",
             "Cw = R_w / (rho/2 U^2 S), S the exact wetted surface at rest (both sides), dimensionless",
             "sinkage_over_L: dynamic sinkage / L, + deeper; trim_rad: dynamic trim, + bow down",
             "Cw_michell_hookprobe: column Cw_A_hookprobe of validation/reference/wigley/"
             "michell_thin_ship_cw_numerical.csv (read at run time; empty where that table has none)",
             "Cw_michell_ours: Michell's integral by tests/support/michell_integral.hpp (independent quadrature)",
             "The Fn values are every row of that table; seconds = wall time of the solve"},
            {"froude", "mode", "points_per_wavelength", "cells_along_hull", "actual_points_per_wavelength",
             "free_surface_cells", "Cw",
             "Cw_michell_hookprobe",
             "Cw_michell_ours", "sinkage_over_L", "trim_rad", "iterations", "converged", "seconds", "message"},
            rows);
  write_michell_curve(folder, plan);
  return summary;
}

// ---------------------------------------------------------------------------------------
// 3. Wigley wave profile at Fn 0.25 against the IHI experiment.

/// Our profile as (x from the FP over L, g zeta / U^2), sorted from the bow aft.
std::vector<Vec2> profile_from_fp(const SteadySolution& s) {
  const real L = s.problem.length_m, U = s.problem.speed_m_s, g = s.problem.g;
  std::vector<Vec2> out;
  for (const Vec2& p : s.wave_profile) out.emplace_back((0.5 * L - p.x()) / L, g * p.y() / (U * U));
  std::sort(out.begin(), out.end(), [](const Vec2& a, const Vec2& b) { return a.x() < b.x(); });
  return out;
}

/// The highest point within the forward 20 % of the hull: (x from FP / L, height).
Vec2 bow_crest(const std::vector<Vec2>& profile) {
  Vec2 best(nan_value, -std::numeric_limits<real>::infinity());
  for (const Vec2& p : profile)
    if (p.x() <= 0.2 && p.y() > best.y()) best = p;
  return best;
}

struct ProfileComparison {
  real rms = 0;                ///< of ours - IHI at the IHI points
  real rms_reversed = 0;       ///< the same if the IHI x axis ran from the AP instead
  real rms_if_doubled = 0;     ///< the same if the IHI values were 2 g zeta/U^2 (IHI / 2)
  real best_fit_scale = 0;     ///< s minimising |ours - s IHI|: 1 if both are g zeta/U^2
  int points = 0, extrapolated = 0;
};

ProfileComparison compare_profiles(const std::vector<Vec2>& ours, const std::vector<Vec2>& ihi) {
  ProfileComparison c;
  real sum = 0, sum_reversed = 0, sum_doubled = 0, cross = 0, ihi_squared = 0;
  for (const Vec2& e : ihi) {
    const real o = interpolate(ours, e.x()), o_reversed = interpolate(ours, 1 - e.x());
    if (e.x() < ours.front().x() || e.x() > ours.back().x()) ++c.extrapolated;
    sum += (o - e.y()) * (o - e.y());
    sum_reversed += (o_reversed - e.y()) * (o_reversed - e.y());
    sum_doubled += (o - 0.5 * e.y()) * (o - 0.5 * e.y());
    cross += o * e.y();
    ihi_squared += e.y() * e.y();
    ++c.points;
  }
  c.rms = std::sqrt(sum / c.points);
  c.rms_reversed = std::sqrt(sum_reversed / c.points);
  c.rms_if_doubled = std::sqrt(sum_doubled / c.points);
  c.best_fit_scale = cross / ihi_squared;
  return c;
}

/// The IHI table as (x from the FP over L, g eta / U^2): its header says x/L = (x_IHI + 1)/2
/// (column x_over_L_script) with x_IHI = -1 probably the FP, and g*eta/U^2 (uncertain).
std::vector<Vec2> read_ihi_profile() {
  const Table t = read_table(ihi_profile_file);
  const size_t x = t.column("x_over_L_script"), eta = t.column("eta_g_over_U2");
  std::vector<Vec2> out;
  for (const auto& r : t.rows) out.emplace_back(r[x], r[eta]);
  std::sort(out.begin(), out.end(), [](const Vec2& a, const Vec2& b) { return a.x() < b.x(); });
  return out;
}

std::vector<std::string> run_wigley_profile(const Plan& plan, const fs::path& folder) {
  constexpr real froude = 0.25;
  const real ppw = plan.profile_points_per_wavelength;
  const std::vector<Vec2> ihi = read_ihi_profile();
  const Vec2 ihi_crest = bow_crest(ihi);
  WigleyCase c = classic_wigley(10, 1.6, froude, 40, 8);
  std::vector<Row> profile_rows, summary_rows;
  std::vector<std::string> summary;
  for (const SteadyMode mode : {SteadyMode::linear, SteadyMode::nonlinear}) {
    SteadyOptions options;
    options.mode = mode;
    options.grid.points_per_wavelength = ppw;
    const Run run =
        solve(c.problem, options, fmt::format("Wigley profile Fn 0.25, {}, {} points per wavelength",
                                              mode_name(mode), ppw));
    const std::vector<Vec2> ours = profile_from_fp(run.s);
    for (const Vec2& p : ours) profile_rows.push_back({mode_name(mode), num(p.x()), num(p.y())});
    const ProfileComparison cmp = compare_profiles(ours, ihi);
    const Vec2 crest = bow_crest(ours);
    summary_rows.push_back({std::string("ours_") + mode_name(mode), num(ppw, 4), num(cmp.rms, 4),
                            std::to_string(cmp.points), std::to_string(cmp.extrapolated),
                            num(cmp.rms_reversed, 4), num(cmp.rms_if_doubled, 4), num(cmp.best_fit_scale, 4),
                            num(crest.y(), 4),
                            num(crest.x(), 4), run.s.converged ? "true" : "false"});
    summary.push_back(fmt::format("profile {:9}: RMS vs IHI {:.4f} (x reversed {:.4f}, IHI / 2 {:.4f}), "
                                  "best-fit scale of IHI {:.3f}, bow crest {:.4f} at x/L {:.4f} (IHI {:.3f} "
                                  "at {:.3f})",
                                  mode_name(mode), cmp.rms, cmp.rms_reversed, cmp.rms_if_doubled,
                                  cmp.best_fit_scale, crest.y(),
                                  crest.x(), ihi_crest.y(), ihi_crest.x()));
  }
  summary_rows.push_back({"IHI_experiment", "", "", std::to_string(ihi.size()), "", "", "", "",
                          num(ihi_crest.y(), 4), num(ihi_crest.x(), 4), ""});
  const std::string hull = "Hull: classic Wigley, L = 1 m, L/B = 10, B/T = 1.6, 40 x 8 panels on the half hull; "
                           "Fn 0.25; free-surface grid default options but points_per_wavelength " + num(ppw, 4);
  const std::string modes = "mode linear: one Kelvin step on z = 0 at the design draft; nonlinear: Jensen's "
                            "iteration, free sinkage and trim";
  write_csv(folder / "wigley_profile_fn025.csv",
            {"Seakeep steady validation: wave profile along the hull, " + quick_note(plan), hull, modes,
             "x_over_L_from_FP: (L/2 - x)/L, 0 at the bow (FP), 1 at the stern (AP), x the earth-frame "
             "position of the free-surface column centre next to the hull",
             "g_zeta_over_U2: g zeta / U^2, zeta the steady elevation above the calm water (earth frame, "
             "extrapolated from the first two rows of cells to the hull), dimensionless"},
            {"mode", "x_over_L_from_FP", "g_zeta_over_U2"}, profile_rows);
  write_csv(folder / "wigley_profile_summary.csv",
            {"Seakeep steady validation: wave profile at Fn 0.25 against the IHI experiment, " + quick_note(plan),
             hull, modes,
             "Experiment: validation/reference/wigley/ittc1984_IHI_wave_profile_fn025.csv (copied unchanged; "
             "read its header): x from the FP / L taken as its column x_over_L_script = (x_IHI + 1)/2, its "
             "header saying x_IHI = -1 is probably the FP; its eta_g_over_U2 compared as it stands with our "
             "g zeta/U^2 (the file says the convention is uncertain)",
             "rms_difference: RMS of ours - IHI at the IHI x positions (ours interpolated linearly; "
             "points_extrapolated of them lie beyond our outermost column centres, half a cell from the "
             "ends, and use linear extrapolation), in g zeta/U^2",
             "DIAGNOSTICS, not results: rms_if_x_reversed = the same RMS if the IHI x axis ran from the AP; "
             "rms_if_IHI_were_2g_zeta_over_U2 = the same RMS against IHI / 2 (the data are NOT rescaled "
             "anywhere else); best_fit_scale = s minimising sum (ours - s IHI)^2 (about 1 if the IHI values are g zeta/U^2 "
             "like ours, about 0.5 if they were 2 g zeta/U^2)",
             "bow crest: the maximum of the tabulated points within the forward 20 % of the hull "
             "(x_over_L_from_FP <= 0.2): height g zeta/U^2 and position x/L from the FP"},
            {"source", "points_per_wavelength", "rms_difference", "points", "points_extrapolated",
             "rms_if_x_reversed", "rms_if_IHI_were_2g_zeta_over_U2", "best_fit_scale", "bow_crest_g_zeta_over_U2", "bow_crest_x_over_L_from_FP",
             "converged"},
            summary_rows);
  return summary;
}

// ---------------------------------------------------------------------------------------
// 4. Grid convergence of the nonlinear solution: Wigley Fn 0.30 and the S-175.

struct LevelResult {
  real cw, sinkage_m, trim_rad;
};

real relative_change(real value, real previous) { return (value - previous) / value; }

/// The columns of add_level_row.
std::vector<std::string> level_columns() {
  return {"case", "level", "points_per_wavelength", "actual_points_per_wavelength", "hull_panels", "hull_panels_wetted",
          "free_surface_cells", "Cw", "Cw_wave_cut", "sinkage_m", "sinkage_over_L", "trim_deg", "trim_rad",
          "iterations", "converged", "seconds", "Cw_change_vs_previous_level", "sinkage_change_vs_previous_level",
          "trim_change_vs_previous_level", "message"};
}

void add_level_row(std::vector<Row>& rows, std::vector<std::string>& summary, const std::string& name,
                   int level, const GridLevel& grid, const Run& run,
                   const std::optional<LevelResult>& previous) {
  const SteadySolution& s = run.s;
  const real L = s.problem.length_m;
  const LevelResult now{s.wave_resistance_coefficient, s.dynamic_sinkage_m(), s.dynamic_trim_rad()};
  auto change = [&](real LevelResult::*q) {
    return previous ? num(relative_change(now.*q, *previous.*q), 4) : std::string();
  };
  rows.push_back({name, std::to_string(level), num(grid.points_per_wavelength, 4),
                  num(actual_points_per_wavelength(s), 4),
                  fmt::format("{}x{}", grid.length_panels, grid.girth_panels),
                  std::to_string(s.hull_mesh.mesh.panel_count()), std::to_string(s.grid.size()), num(now.cw),
                  s.converged ? num(wake_cut_cw(s)) : std::string(),
                  num(now.sinkage_m), num(now.sinkage_m / L), num(now.trim_rad * 180 / pi), num(now.trim_rad),
                  std::to_string(s.history.size()), s.converged ? "true" : "false", num(run.seconds, 4),
                  change(&LevelResult::cw), change(&LevelResult::sinkage_m), change(&LevelResult::trim_rad),
                  s.message});
  summary.push_back(fmt::format("{} level {}: Cw {:.4e}, sinkage/L {:+.3e}, trim {:+.3e} rad, {} it., {}, "
                                "{:.0f} s",
                                name, level, now.cw, now.sinkage_m / L, now.trim_rad, s.history.size(),
                                s.converged ? "converged" : "NOT CONVERGED", run.seconds));
}

void grid_convergence_sweep(std::vector<Row>& rows, std::vector<std::string>& summary,
                            const std::string& name, const std::vector<GridLevel>& levels,
                            const std::function<SteadyProblem(const GridLevel&)>& problem_for,
                            const SteadyOptions& base, const GridOverrides& overrides) {
  std::optional<LevelResult> previous;
  for (size_t i = 0; i < levels.size(); ++i) {
    const SteadyProblem problem = problem_for(levels[i]);
    SteadyOptions options = base;
    options.mode = SteadyMode::nonlinear;
    options.grid.points_per_wavelength = levels[i].points_per_wavelength;
    // The levels are set by points per wavelength alone: the default floor of 30 cells along
    // the hull would give the two coarse levels the same free surface.
    options.grid.cells_along_hull = 0;
    overrides.apply(options.grid);
    const Run run = solve(problem, options,
                          fmt::format("grid convergence {} level {} ({} ppw, hull {}x{})", name, i + 1,
                                      levels[i].points_per_wavelength, levels[i].length_panels,
                                      levels[i].girth_panels));
    add_level_row(rows, summary, name, int(i + 1), levels[i], run, previous);
    previous = LevelResult{run.s.wave_resistance_coefficient, run.s.dynamic_sinkage_m(),
                           run.s.dynamic_trim_rad()};
  }
}

/// The grid study's classic Wigley (L/B 10, B/T 1.6, Fn 0.30) with a level's hull panels;
/// `holder` keeps each level's case alive for its solve.
std::function<SteadyProblem(const GridLevel&)> wigley_fn030_at(std::unique_ptr<WigleyCase>& holder) {
  return [&holder](const GridLevel& l) {
    holder = std::make_unique<WigleyCase>(classic_wigley(10, 1.6, 0.30, l.length_panels, l.girth_panels));
    return holder->problem;
  };
}

std::vector<std::string> run_grid_convergence(const Plan& plan, const fs::path& folder) {
  std::vector<Row> rows;
  std::vector<std::string> summary;
  std::unique_ptr<WigleyCase> wigley;
  grid_convergence_sweep(rows, summary, "wigley_fn030", plan.wigley_levels, wigley_fn030_at(wigley),
                         SteadyOptions{}, plan.grid_convergence_grid);
  // The S-175 as the offsets give it, then wall-sided above the waterline.
  for (const auto& [name, above, levels] :
       {std::tuple{"s175_fn0275", AboveWaterline::offsets, plan.s175_levels},
        std::tuple{"s175_fn0275_wall_sided", AboveWaterline::wall_sided, plan.s175_wall_sided_levels}}) {
    const S175Case s175 = load_s175(above);
    grid_convergence_sweep(rows, summary, name, levels,
                           [&](const GridLevel& l) { return s175_problem(s175, l.length_panels, l.girth_panels); },
                           s175.spec.steady, plan.grid_convergence_grid);
  }
  write_csv(folder / "grid_convergence.csv",
            {"Seakeep steady validation: grid convergence of the nonlinear solution (free sinkage and trim, "
             "default SteadyOptions but points_per_wavelength, and no floor on the cells along the hull "
             "(cells_along_hull 0, so that points_per_wavelength alone sets each level)), " +
                 plan.grid_convergence_grid.describe() + quick_note(plan),
             "wigley_fn030: classic Wigley, L = 1 m, L/B = 10, B/T = 1.6, Fn 0.30; mass rho * panel volume, CG "
             "over the centre of buoyancy; Cw reference area the exact wetted surface",
             "s175_fn0275: examples/s175.yaml (read_case_file, load_hull; its Fn, environment and CG); mass "
             "as the case says (displacement at the reference draft: rho * volume of the hull meshed even "
             "keel at z = 0 with the level's own panels); static attitude by find_equilibrium; Cw reference "
             "area the wetted surface at that attitude",
             "s175_fn0275_wall_sided: the same with hull.offsets.above_waterline: wall_sided (the sides "
             "vertical above the reference waterline; below it the hull is the same)",
             "hull_panels: length x girth requested; hull_panels_wetted: panels of the final wetted mesh "
             "(half hull); free_surface_cells: half",
             "Cw_wave_cut: the same from the wave pattern behind the ship (wave_resistance_from_wake_cuts, docs/free-surface.md), empty if not converged", "Cw = R_w / (rho/2 U^2 S); sinkage: dynamic, m and / Lpp, + deeper; trim: dynamic, deg and rad, "
             "+ bow down; seconds = wall time of the solve",
             "*_change_vs_previous_level: (this level - previous level) / this level; the last level's "
             "values are the relative change between the two finest grids"},
            level_columns(),
            rows);
  return summary;
}

/// The Wigley's trim falls level by level in the grid study; refining the hull panels (along
/// and around) and the free surface one at a time says which of them moves it.
std::vector<std::string> run_wigley_trim_split(const Plan& plan, const fs::path& folder) {
  std::vector<Row> rows;
  std::vector<std::string> summary;
  std::unique_ptr<WigleyCase> wigley;
  for (const auto& [name, levels] : plan.wigley_trim_split)
    grid_convergence_sweep(rows, summary, name, levels, wigley_fn030_at(wigley), SteadyOptions{},
                           plan.grid_convergence_grid);
  write_csv(folder / "wigley_trim_split.csv",
            {"Seakeep steady validation: the classic Wigley of the grid-convergence study (L = 1 m, L/B = 10, "
             "B/T = 1.6, Fn 0.30, nonlinear, free sinkage and trim, the same problem and options) with one "
             "thing refined at a time: hull_length (panels along the hull), hull_girth (panels around it), "
             "free_surface (cells per Kelvin wavelength); " +
                 plan.grid_convergence_grid.describe() + quick_note(plan),
             "columns as grid_convergence.csv; case = the sweep, *_change_vs_previous_level within it"},
            level_columns(),
            rows);
  return summary;
}

// ---------------------------------------------------------------------------------------
// 5. The S-175 at about the paper's resolution.

/// The points per wavelength (to 0.05) whose default-domain grid has the cell count
/// nearest the paper's.
real points_per_wavelength_for_cells(const SteadyProblem& p, const FreeSurfaceGridOptions& grid,
                                     Index target) {
  real best = 0;
  Index best_miss = std::numeric_limits<Index>::max();
  for (real ppw = 6; ppw <= 30; ppw += 0.05) {
    const Index miss = std::abs(free_surface_cells(p, grid, ppw) - target);
    if (miss < best_miss) best = ppw, best_miss = miss;
  }
  return best;
}

/// The S-175 at the paper's resolution, nonlinear with free attitude: the hull panels of
/// plan.s175_paper and the cells per wavelength that give about the paper's cell count.
struct PaperResolutionRun {
  SteadyProblem problem;
  SteadyOptions options;
  Run run;
};

PaperResolutionRun solve_at_paper_resolution(const Plan& plan, const S175Case& s175, const std::string& label) {
  PaperResolutionRun r{s175_problem(s175, plan.s175_paper.length_panels, plan.s175_paper.girth_panels),
                       s175.spec.steady, {}};
  r.options.mode = SteadyMode::nonlinear;
  r.options.free_attitude = true;
  r.options.grid.points_per_wavelength =
      points_per_wavelength_for_cells(r.problem, r.options.grid, paper_free_surface_panels);
  r.run = solve(r.problem, r.options,
                fmt::format("S-175{} at the paper's resolution ({:.2f} points per wavelength, hull {}x{})", label,
                            r.options.grid.points_per_wavelength, plan.s175_paper.length_panels,
                            plan.s175_paper.girth_panels));
  return r;
}

std::vector<std::string> run_s175_paper(const Plan& plan, const fs::path& folder) {
  const PaperResolutionRun paper_run = solve_at_paper_resolution(plan, load_s175(), "");
  const PaperResolutionRun wall_run =
      solve_at_paper_resolution(plan, load_s175(AboveWaterline::wall_sided), ", wall-sided above the waterline,");
  const SteadyProblem& problem = paper_run.problem;
  const SteadyOptions& options = paper_run.options;
  const Run& run = paper_run.run;
  const SteadySolution& s = run.s;
  const SteadySolution& w = wall_run.run.s;
  const real L = problem.length_m;

  real regrid = 0, assembly = 0, factorisation = 0, evaluation = 0;
  std::vector<Row> history;
  for (const SteadyIteration& it : s.history) {
    regrid += it.regrid_s, assembly += it.assembly_s, factorisation += it.factorisation_s,
        evaluation += it.evaluation_s;
    const real sinkage = it.attitude.sinkage_m - problem.static_attitude.sinkage_m;
    const real trim = it.attitude.trim_rad - problem.static_attitude.trim_rad;
    history.push_back({std::to_string(it.iteration), num(it.residual), num(it.elevation_change_m),
                       num(sinkage / L), num(trim), num(it.wave_resistance_N),
                       num(s.resistance_coefficient(it.wave_resistance_N)), num(it.regrid_s, 4),
                       num(it.assembly_s, 4), num(it.factorisation_s, 4), num(it.evaluation_s, 4),
                       num(it.total_s(), 4)});
  }
  const real n = real(std::max<size_t>(1, s.history.size()));
  const std::vector<Row> rows = {
      {"hull_panels_half", std::to_string(s.hull_mesh.mesh.panel_count()), std::to_string(paper_hull_panels),
       "-", "final wetted mesh; requested 35 x 18", std::to_string(w.hull_mesh.mesh.panel_count())},
      {"free_surface_cells_half", std::to_string(s.grid.size()), std::to_string(paper_free_surface_panels), "-",
       "default domain", std::to_string(w.grid.size())},
      {"points_per_wavelength", num(options.grid.points_per_wavelength, 4), "", "-",
       "chosen to give the cell count nearest the paper's", num(wall_run.options.grid.points_per_wavelength, 4)},
      {"sinkage_over_Lpp", num(s.dynamic_sinkage_m() / L), num(paper_sinkage_over_lpp), "-", "+ deeper",
       num(w.dynamic_sinkage_m() / L)},
      {"sinkage", num(s.dynamic_sinkage_m()), num(paper_sinkage_over_lpp * L), "m", "+ deeper",
       num(w.dynamic_sinkage_m())},
      {"trim", num(s.dynamic_trim_rad()), num(paper_trim_rad_bow_down), "rad",
       "+ bow down; paper: 0.00045 aft, unit presumed rad", num(w.dynamic_trim_rad())},
      {"trim_deg", num(s.dynamic_trim_rad() * 180 / pi), num(paper_trim_rad_bow_down * 180 / pi), "deg",
       "+ bow down", num(w.dynamic_trim_rad() * 180 / pi)},
      {"Cw", num(s.wave_resistance_coefficient), "", "-", "R_w / (rho/2 U^2 S), S wetted surface at rest",
       num(w.wave_resistance_coefficient)},
      {"Cw_wave_cut", num(wake_cut_cw(s)), "", "-",
       "the same from the wave pattern behind the ship (wave_resistance_from_wake_cuts)", num(wake_cut_cw(w))},
      {"wave_resistance", num(s.wave_resistance_N), "", "N", "", num(w.wave_resistance_N)},
      {"iterations", std::to_string(s.history.size()), std::to_string(paper_iterations), "-", s.message,
       std::to_string(w.history.size())},
      {"converged", s.converged ? "true" : "false", "true", "-", "", w.converged ? "true" : "false"},
      {"regrid_per_iteration", num(regrid / n, 4), "", "s", "mean wall time", ""},
      {"assembly_per_iteration", num(assembly / n, 4), "", "s", "mean wall time", ""},
      {"factorisation_per_iteration", num(factorisation / n, 4), "", "s", "mean wall time", ""},
      {"evaluation_per_iteration", num(evaluation / n, 4), "", "s", "mean wall time", ""},
      {"total_seconds", num(run.seconds, 4), "", "s", "wall time of the whole solve", ""},
  };
  const std::string setup =
      "Case: examples/s175.yaml (its Fn, environment, CG; mass rho * volume at the reference draft), hull "
      "35 x 18 panels, nonlinear, free sinkage and trim, default free-surface domain";
  write_csv(folder / "s175_paper.csv",
            {"Seakeep steady validation: S-175 at about the resolution of Bertram & Thiart (1998), " +
                 quick_note(plan),
             setup,
             "paper: Bertram & Thiart (1998) as quoted in /work/shared/method.md sec. 3 (sinkage 0.0025 Lpp, "
             "trim 0.00045 aft, no unit given, presumably rad, i.e. -0.00045 rad bow-down positive; converged "
             "in three steps; no experiment) and sec. 7 (631 hull, 1430 free-surface panels on one half)",
             "sinkage and trim dynamic (from the floating position at rest); residual history and per-step "
             "times in s175_paper_history.csv (of the ours column)",
             "ours_wall_sided: the same with hull.offsets.above_waterline: wall_sided (the sides vertical above "
             "the reference waterline, docs/geometry.md)"},
            {"quantity", "ours", "paper", "unit", "note", "ours_wall_sided"}, rows);
  write_csv(folder / "s175_paper_history.csv",
            {"Seakeep steady validation: S-175 at the paper's resolution, residual history, " + quick_note(plan),
             setup,
             "residual: max |zeta_new - zeta| over the linear solution's max |zeta| (SteadyIteration::residual); "
             "elevation_change in m",
             "sinkage_over_L (+ deeper), trim_rad (+ bow down): the dynamic floating position the step was solved "
             "at; R_w and Cw of that step",
             "regrid, assembly, factorisation, evaluation, total: wall time of the step in s"},
            {"iteration", "residual", "elevation_change_m", "sinkage_over_L", "trim_rad", "wave_resistance_N", "Cw",
             "regrid_s", "assembly_s", "factorisation_s", "evaluation_s", "total_s"},
            history);
  return {fmt::format("S-175 paper resolution ({} hull, {} free-surface cells, {:.2f} ppw): sinkage/L {:.5f} "
                      "(paper {}), trim {:+.5f} rad (paper {:+}), Cw {:.4e}, {} it., {}; per iteration "
                      "regrid {:.1f} s, assembly {:.1f} s, LU {:.1f} s, evaluation {:.1f} s",
                      s.hull_mesh.mesh.panel_count(), s.grid.size(), options.grid.points_per_wavelength,
                      s.dynamic_sinkage_m() / L, paper_sinkage_over_lpp, s.dynamic_trim_rad(),
                      paper_trim_rad_bow_down, s.wave_resistance_coefficient, s.history.size(),
                      s.converged ? "converged" : "NOT CONVERGED", regrid / n, assembly / n, factorisation / n,
                      evaluation / n),
          fmt::format("  wall-sided above the waterline: sinkage/L {:.5f}, trim {:+.5f} rad, Cw {:.4e}, {} it., {}",
                      w.dynamic_sinkage_m() / L, w.dynamic_trim_rad(), w.wave_resistance_coefficient,
                      w.history.size(), w.converged ? "converged" : "NOT CONVERGED")};
}

// ---------------------------------------------------------------------------------------

struct Part {
  std::string name;
  std::function<std::vector<std::string>(const Plan&, const fs::path&)> run;
};

struct PartOutcome {
  std::string name;
  real seconds = 0;
  std::string status;
  std::vector<std::string> summary;
};

/// A --part run's times in place of that part's row of an earlier run_times.csv, the
/// other parts' rows kept, so one rerun part does not wipe the record of the others.
std::vector<Row> merged_with_earlier_times(const fs::path& file, const std::vector<Row>& rerun) {
  std::vector<Row> merged;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("part,", 0) == 0 || line.rfind("total,", 0) == 0) continue;
    Row row;
    std::istringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) row.push_back(field);
    if (row.size() != 3) continue;
    const auto again = std::find_if(rerun.begin(), rerun.end(), [&](const Row& r) { return r[0] == row[0]; });
    merged.push_back(again == rerun.end() ? row : *again);
  }
  for (const Row& r : rerun)
    if (std::none_of(merged.begin(), merged.end(), [&](const Row& m) { return m[0] == r[0]; })) merged.push_back(r);
  return merged;
}

}  // namespace

int main(int argc, char** argv) {
  fs::path folder;
  bool quick = false;
  std::string only;
  GridOverrides overrides;
  const char* usage =
      "usage: steady_validation OUTPUT_FOLDER [--quick] [--part NAME] "
      "[--max-cell-width-spacings W] [--transverse-growth G] [--source-height-spacings H]\n";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--quick") quick = true;
    else if (arg == "--part" && i + 1 < argc) only = argv[++i];
    else if (arg == "--max-cell-width-spacings" && i + 1 < argc) overrides.width_cap = std::stod(argv[++i]);
    else if (arg == "--transverse-growth" && i + 1 < argc) overrides.transverse_growth = std::stod(argv[++i]);
    else if (arg == "--source-height-spacings" && i + 1 < argc) overrides.source_height = std::stod(argv[++i]);
    else if (folder.empty() && !arg.empty() && arg[0] != '-') folder = arg;
    else {
      std::cerr << usage;
      return 2;
    }
  }
  if (folder.empty()) {
    std::cerr << usage;
    return 2;
  }
  fs::create_directories(folder);
  Plan plan = quick ? quick_plan() : full_plan();
  plan.grid_convergence_grid = overrides;
  std::cout << "Seakeep steady validation into " << folder.string() << " (" << quick_note(plan) << ")\n";

  const std::vector<Part> parts = {{"thin_ship", run_thin_ship},
                                   {"thin_ship_beam", run_thin_ship_beam},
                                   {"thin_ship_sheet", run_thin_ship_sheet},
                                   {"discrete_michell", run_discrete_michell},
                                   {"wigley_cw", run_wigley_cw},
                                   {"wigley_profile_fn025", run_wigley_profile},
                                   {"grid_convergence", run_grid_convergence},
                                   {"wigley_trim_split", run_wigley_trim_split},
                                   {"s175_paper", run_s175_paper}};
  std::vector<PartOutcome> outcomes;
  bool failed = false;
  const Stopwatch total;
  if (!only.empty() && std::none_of(parts.begin(), parts.end(), [&](const Part& p) { return p.name == only; })) {
    std::cerr << "steady_validation: no part named '" << only << "'\n";
    return 2;
  }
  for (const Part& part : parts) {
    if (!only.empty() && part.name != only) continue;
    std::cout << "\n== " << part.name << " ==\n";
    const Stopwatch clock;
    PartOutcome outcome{part.name, 0, "ok", {}};
    try {
      outcome.summary = part.run(plan, folder);
    } catch (const std::exception& e) {
      // One part failing (a missing file, a singular system) should not lose the others.
      outcome.status = std::string("FAILED: ") + e.what();
      failed = true;
      std::cout << "  " << outcome.status << '\n';
    }
    outcome.seconds = clock.seconds();
    outcomes.push_back(outcome);
  }

  std::vector<Row> times;
  for (const PartOutcome& o : outcomes) times.push_back({o.name, num(o.seconds, 4), o.status});
  if (!only.empty()) times = merged_with_earlier_times(folder / "run_times.csv", times);
  real total_seconds = 0;
  bool all_ok = true;
  for (const Row& t : times) {
    total_seconds += std::stod(t[1]);
    all_ok = all_ok && t[2] == "ok";
  }
  times.push_back({"total", num(total_seconds, 4), all_ok ? "ok" : "some parts failed"});
  write_csv(folder / "run_times.csv",
            {"Seakeep steady validation: wall time of each part, s (" + quick_note(plan) + ")"},
            {"part", "seconds", "status"}, times);

  std::cout << "\n== summary ==\n";
  for (const PartOutcome& o : outcomes) {
    fmt::print("{} ({:.0f} s): {}\n", o.name, o.seconds, o.status);
    for (const std::string& line : o.summary) std::cout << "  " << line << '\n';
  }
  fmt::print("total {:.0f} s\n", total.seconds());
  return failed ? 1 : 0;
}
