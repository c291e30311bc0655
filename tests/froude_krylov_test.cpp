// The incident-wave (Froude-Krylov) part of the exciting force against an exact integral.
// Journee's Wigley III in head seas, classical variant (the hull at rest, uniform stream):
// the undisturbed wave's pressure p = rho g A e^{kz} e^{-ikx} (the encounter frequency and
// the stream's convective term combine to the wave frequency) integrated over the panels
// must equal, by the divergence theorem over the hull and its waterplane lid,
//   F3 = rho g A [ int_wp e^{-ikx} dA - k int_V e^{kz} e^{-ikx} dV ]
//   M5 = rho g A [ int_wp x e^{-ikx} dA + int_V (z p_x - x p_z)/(rho g A) dV ]  (magnitudes)
// computed here by Gauss quadrature of Journee's hull formula, written out below
// independently of geometry/wigley_hull. Magnitudes are compared: the signs and phases
// depend on the wave's direction and the moment's sense, the magnitudes do not.
// Why: the long-wave heave force of this hull is 2.9 % above Journee's experiment
// (docs/validation.md sec. 5.5); this test shows the Froude-Krylov part is not the cause.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <iostream>

#include "core/gauss_legendre.hpp"
#include "io/case_file.hpp"
#include "motions/seakeeping_run.hpp"
#include "support/case_problem.hpp"

namespace seakeep {
namespace {

struct ExactLoads {
  std::complex<double> heave, pitch;  ///< per metre of wave amplitude
};

/// Journee (1992): eta = (1 - zeta^2)(1 - xi^2)(1 + 0.2 xi^2), xi = 2x/L, zeta = z/T.
ExactLoads exact_froude_krylov(double L, double B, double T, double rho, double g, double k) {
  const QuadratureRule rx = gauss_legendre(120), rz = gauss_legendre(60);
  const std::complex<double> i(0, 1);
  auto half_breadth = [&](double x, double z) {
    const double xi = 2 * x / L, zeta = z / T;
    return 0.5 * B * (1 - zeta * zeta) * (1 - xi * xi) * (1 + 0.2 * xi * xi);
  };
  std::complex<double> heave = 0, pitch = 0;
  for (size_t a = 0; a < rx.nodes.size(); ++a) {
    const double x = 0.5 * L * rx.nodes[a], wx = 0.5 * L * rx.weights[a];
    const std::complex<double> along = std::exp(-i * k * x);
    const double width = 2 * half_breadth(x, 0);
    heave += width * along * wx;  // waterplane lid
    pitch += x * width * along * wx;
    for (size_t b = 0; b < rz.nodes.size(); ++b) {
      const double z = 0.5 * T * (rz.nodes[b] - 1), wz = 0.5 * T * rz.weights[b];
      const std::complex<double> p = std::exp(k * z) * along;  // p / (rho g A)
      const double dv = 2 * half_breadth(x, z) * wx * wz;
      heave -= k * p * dv;
      pitch += (z * (-i * k) * p - x * k * p) * dv;  // z p_x - x p_z
    }
  }
  return {rho * g * heave, rho * g * pitch};
}

TEST(FroudeKrylov, WigleyIIIHeadSeasEqualsTheExactIntegral) {
  const testing::LoadedCase c = testing::load_case("examples/wigley3_journee.yaml");
  const HullSpec hull = read_case_file(testing::source_dir() / "examples/wigley3_journee.yaml").hull;
  const double beam = std::get<WigleyHullSpec>(hull.source).beam_m, draft = hull.draft_m;
  const double rho = c.problem.rho;
  const CaseModel& model = c.model;
  const double L = model.length_m(), g = model.g();
  SteadyOptions steady;
  steady.grid.points_per_wavelength = 8;  // the free surface does not enter this part
  SeakeepingOptions options;
  options.variants = {Variant::classical};
  options.headings_deg = {180};
  for (const double lambda_over_L : {1.25, 2.0})
    options.omegas_rad_s.push_back(std::sqrt(2 * pi * g / (lambda_over_L * L)));
  options.surge.enabled = false;
  const SeakeepingRun run = run_seakeeping(c.problem, steady, model.mass, options);
  ASSERT_EQ(run.results.size(), 2u);
  for (const FrequencyResult& r : run.results) {
    ASSERT_TRUE(r.motions) << r.skipped_because;
    const ExactLoads exact = exact_froude_krylov(L, beam, draft, rho, g, r.wavenumber);
    const double heave = std::abs(r.motions->froude_krylov_force_cog[2]);
    const double pitch = std::abs(r.motions->froude_krylov_force_cog[4]);
    std::cout << "Wigley III, lambda/L " << 2 * pi / r.wavenumber / L << ": Froude-Krylov heave " << heave
              << " N/m (exact " << std::abs(exact.heave) << "), pitch " << pitch << " N m/m (exact "
              << std::abs(exact.pitch) << "); " << run.setups.front().hull_panels << " hull panels\n";
    EXPECT_NEAR(heave / std::abs(exact.heave), 1.0, 0.005);
    EXPECT_NEAR(pitch / std::abs(exact.pitch), 1.0, 0.005);
  }
}

}  // namespace
}  // namespace seakeep
