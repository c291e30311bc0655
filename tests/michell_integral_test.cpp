// Michell's thin-ship wave resistance of Wigley hulls by an independent quadrature
// (support/michell_integral.hpp): the closed-form hull integrals against brute quadrature, the
// lambda quadrature's convergence, and the classic hull against three published codes.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/gauss_legendre.hpp"
#include "support/michell_integral.hpp"
#include "support/test_paths.hpp"

namespace seakeep {
namespace {

using testing::MichellOptions;
using testing::michell_wave_resistance;

constexpr real classic_b = 1.0 / 10, classic_t = classic_b / 1.6;  // L/B 10, B/T 1.6
constexpr real thin_b = 1.0 / 40, thin_t = thin_b / 1.6;           // L/B 40, B/T 1.6

std::filesystem::path csv_path() {
  return testing::source_dir() / "validation/reference/wigley/michell_thin_ship_cw_numerical.csv";
}

struct CsvRow {
  real froude;
  std::map<std::string, real> values;  ///< only the cells that are filled
};

struct Csv {
  std::vector<std::string> header_comments;
  std::vector<CsvRow> rows;
};

Csv read_csv() {
  std::ifstream in(csv_path());
  EXPECT_TRUE(in) << csv_path();
  Csv csv;
  std::vector<std::string> columns;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      csv.header_comments.push_back(line);
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream stream(line);
    for (std::string cell; std::getline(stream, cell, ',');) cells.push_back(cell);
    if (line.back() == ',') cells.emplace_back();
    if (columns.empty()) {
      columns = cells;
      continue;
    }
    CsvRow row{std::stod(cells.at(0)), {}};
    for (std::size_t i = 1; i < cells.size() && i < columns.size(); ++i)
      if (!cells[i].empty()) row.values[columns[i]] = std::stod(cells[i]);
    csv.rows.push_back(row);
  }
  return csv;
}

MichellOptions doubled(const MichellOptions& o) {
  MichellOptions d = o;
  d.points_per_panel *= 2;
  d.panels_per_half_period *= 2;
  d.max_panel_width /= 2;
  d.tail_tolerance /= 16;  // the tail falls like Lambda^-4: this doubles Lambda
  d.surface_order *= 2;
  return d;
}

TEST(MichellIntegral, ClosedFormHullIntegralMatchesBruteQuadrature) {
  for (const real fn : {0.2, 0.35, 0.5})
    for (const auto& [b, t] : {std::pair{classic_b, classic_t}, std::pair{thin_b, thin_t}})
      for (const real lambda : {1.0, 1.001, 1.3, 2.0, 3.5, 8.0}) {
        const real k0 = 1 / (fn * fn);
        const real closed = testing::michell_amplitude_squared(lambda, k0, b, t);
        const std::complex<real> brute = testing::michell_amplitude_by_quadrature(lambda, k0, b, t, 200, 80);
        // Only Q survives: the hull is fore-aft symmetric, so Y_x is odd in x.
        EXPECT_LT(std::abs(brute.real()), 1e-12 * std::abs(brute));
        EXPECT_NEAR(std::norm(brute) / closed, 1.0, 1e-10) << "Fn " << fn << " lambda " << lambda;
      }
  // The small-argument series and the closed forms, on both sides of where they hand over,
  // against brute Gauss-Legendre quadrature of their defining integrals.
  using testing::michell_detail::depth_factor;
  using testing::michell_detail::length_factor;
  const QuadratureRule rule = gauss_legendre(40);
  for (const real delta : {-1e-9, 1e-9}) {
    const real q = 0.05 + delta, s = 2 + delta;
    real length_brute = 0, depth_brute = 0;
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
      const real v = 0.5 * (1 + rule.nodes[i]);
      length_brute += 0.5 * rule.weights[i] * v * std::sin(q * v);
      depth_brute += 0.5 * rule.weights[i] * (1 - v * v) * std::exp(-s * v);
    }
    EXPECT_NEAR(length_factor(q) / length_brute, 1.0, 1e-12) << q;
    EXPECT_NEAR(depth_factor(s) / depth_brute, 1.0, 1e-13) << s;
  }
  EXPECT_NEAR(depth_factor(0.0), 2.0 / 3, 1e-15);
}

TEST(MichellIntegral, WettedSurfaceMatchesSourceA) {
  // Source A quotes its S for L = 10 m in the CSV header; read it rather than retype it.
  const Csv csv = read_csv();
  std::optional<real> source_a_s;
  const std::regex pattern(R"(S = ([0-9.]+) m\^2)");
  for (const auto& line : csv.header_comments) {
    std::smatch match;
    if (line.find(" A:") != std::string::npos && std::regex_search(line, match, pattern))
      source_a_s = std::stod(match[1]);
  }
  ASSERT_TRUE(source_a_s.has_value());
  const real s = testing::wigley_wetted_surface(classic_b, classic_t);
  std::printf("wetted surface, classic Wigley, L = 10 m: %.6f m2 (source A %.5f m2)\n", 100 * s, *source_a_s);
  EXPECT_NEAR(100 * s / *source_a_s, 1.0, 1e-5);
  EXPECT_NEAR(testing::wigley_wetted_surface(classic_b, classic_t, 48) / s, 1.0, 1e-13);
}

TEST(MichellIntegral, ClassicWigleyMatchesPublishedCodes) {
  const auto start = std::chrono::steady_clock::now();
  const Csv csv = read_csv();
  int compared_a = 0;
  for (const auto& row : csv.rows) {
    const auto r = michell_wave_resistance(row.froude, classic_b, classic_t);
    std::printf("Fn %.4f: Cw %.6e (Lambda %.0f, %ld evaluations, tail bound %.1e)", row.froude, r.cw,
                r.lambda_max, r.evaluations, r.tail_bound);
    for (const auto& [column, value] : row.values)
      std::printf("  %s %.6e (%+.3f %%)", column.c_str(), value, 100 * (r.cw / value - 1));
    std::printf("\n");
    if (auto it = row.values.find("Cw_A_hookprobe"); it != row.values.end()) {
      EXPECT_NEAR(r.cw / it->second, 1.0, 0.01) << "Fn " << row.froude;
      ++compared_a;
    }
    // B and C are independent codes too; C enters through its dimensional force (in newtons)
    // divided by source A's S, which checks the constant of Michell's integral on its own.
    for (const char* column : {"Cw_B_thiru51", "Cw_C_michell_derived"}) {
      if (auto it = row.values.find(column); it != row.values.end()) {
        EXPECT_NEAR(r.cw / it->second, 1.0, 0.01) << column << " Fn " << row.froude;
      }
    }
  }
  EXPECT_EQ(compared_a, 7);
  const real seconds = std::chrono::duration<real>(std::chrono::steady_clock::now() - start).count();
  std::printf("classic Wigley, %zu Froude numbers: %.3f s\n", csv.rows.size(), seconds);
}

TEST(MichellIntegral, QuadratureIsConvergedUnderDoubling) {
  const MichellOptions base;
  for (const auto& [b, t] : {std::pair{classic_b, classic_t}, std::pair{thin_b, thin_t}})
    for (const real fn : {0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5}) {
      const real coarse = michell_wave_resistance(fn, b, t, base).cw;
      const real fine = michell_wave_resistance(fn, b, t, doubled(base)).cw;
      const real finer = michell_wave_resistance(fn, b, t, doubled(doubled(base))).cw;
      std::printf("L/B %.0f Fn %.2f: Cw %.10e, doubled %+.2e, doubled twice %+.2e (relative)\n", 1 / b, fn,
                  coarse, fine / coarse - 1, finer / coarse - 1);
      EXPECT_NEAR(fine / coarse, 1.0, 1e-4) << "L/B " << 1 / b << " Fn " << fn;
      EXPECT_NEAR(finer / fine, 1.0, 1e-4) << "L/B " << 1 / b << " Fn " << fn;
    }
  // A deliberately coarse rule (a full half period per 4-point panel, loose tail) is still
  // within 1e-3: the default has a wide margin.
  MichellOptions rough;
  rough.points_per_panel = 4;
  rough.panels_per_half_period = 1;
  rough.tail_tolerance = 1e-4;
  const real reference = michell_wave_resistance(0.3, classic_b, classic_t).cw;
  EXPECT_NEAR(michell_wave_resistance(0.3, classic_b, classic_t, rough).cw / reference, 1.0, 1e-3);
}

TEST(MichellIntegral, ResistanceScalesWithBeamSquared) {
  // Y is linear in B, so R_w is exactly quadratic in B at fixed L, T and Fn.
  for (const real fn : {0.25, 0.4}) {
    const real r10 = michell_wave_resistance(fn, 1.0 / 10, 1.0 / 16).rw_nondimensional;
    const real r40 = michell_wave_resistance(fn, 1.0 / 40, 1.0 / 16).rw_nondimensional;
    EXPECT_NEAR(16 * r40 / r10, 1.0, 1e-9) << "Fn " << fn;
  }
}

TEST(MichellIntegral, ThinWigleyValues) {
  // Thin hull L/B 40, B/T 1.6: printed (and recorded) for the steady solver's thin-ship check.
  for (const real fn : {0.30, 0.35, 0.40}) {
    const auto r = michell_wave_resistance(fn, thin_b, thin_t);
    const real check = michell_wave_resistance(fn, thin_b, thin_t, doubled(MichellOptions{})).cw;
    std::printf("thin Wigley L/B 40, B/T 1.6, Fn %.2f: Cw %.6e (S/L^2 %.6f, Rw/(rho g L^3) %.6e; doubled %+.1e)\n",
                fn, r.cw, r.wetted_surface, r.rw_nondimensional, check / r.cw - 1);
    char key[32];
    std::snprintf(key, sizeof key, "cw_thin_fn_%.2f", fn);
    char value[32];
    std::snprintf(value, sizeof value, "%.6e", r.cw);
    RecordProperty(key, value);
    EXPECT_GT(r.cw, 0);
    EXPECT_NEAR(check / r.cw, 1.0, 1e-4);
  }
}

TEST(MichellIntegral, ShareOfTheShortDivergentWaves) {
  // How much of the thin hull's Michell resistance lies in waves a free-surface grid can
  // carry: a wave of wavenumber k = k0 lambda^2 (lambda = sec theta) has ppw / lambda^2 cells
  // per wavelength on a grid of ppw cells per Kelvin wavelength, and the pre-solve check
  // counts it resolved from 8 on, so up to k = ppw / 8 k0 (docs/validation.md sec. 4.3).
  // The share is the integral in s = acosh(lambda) (integrand cosh^2 s |F|^2) up to the
  // cut, over the whole; the whole is checked against michell_wave_resistance.
  for (const real fn : {0.30, 0.35, 0.40}) {
    const real k0 = 1 / (fn * fn);
    auto integrand = [&](real s) {
      const real lambda = std::cosh(s);
      return lambda * lambda * testing::michell_amplitude_squared(lambda, k0, thin_b, thin_t);
    };
    const real s_max = std::acosh(40.0);  // k up to 1600 k0; the rest is below 1e-6
    const int steps = 400000;
    const real ds = s_max / steps;
    std::vector<real> below(steps + 1, 0.0);  // integral from 0 to s_i
    for (int i = 0; i < steps; ++i) below[size_t(i) + 1] = below[size_t(i)] + ds * integrand((i + 0.5) * ds);
    const real whole = below.back();
    EXPECT_NEAR(4 * k0 * whole / pi / michell_wave_resistance(fn, thin_b, thin_t).rw_nondimensional, 1.0, 1e-4)
        << "Fn " << fn;
    real previous = 0;
    for (const real cells : {60.0, 90.0, 130.0}) {
      const real k_cut = cells / 8;
      const int i = int(std::acosh(std::sqrt(k_cut)) / ds);
      const real share = below[size_t(i)] / whole;
      std::printf("thin Wigley L/B 40, Fn %.2f: waves up to %.2f k0 (%g cells per Kelvin wavelength) carry %.1f %% "
                  "of Michell's resistance\n",
                  fn, k_cut, cells, 100 * share);
      EXPECT_GT(share, previous);
      EXPECT_LT(share, 1.0);
      previous = share;
    }
  }
}

}  // namespace
}  // namespace seakeep
