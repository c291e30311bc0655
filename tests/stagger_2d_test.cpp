// The staggered grid of method.md sec. 7 in 2-D, with the solver's own free-surface
// condition (steady/free_surface_condition.hpp) linearised about the uniform stream: a
// submerged source-sink pair under the Kelvin condition U^2 phi_xx + g phi_z = 0, raised
// line sources over collocation points on z = 0. Sources one spacing downstream of their
// collocation points must give the exact linear wave behind the pair and none ahead of
// it; shifted one spacing upstream they must not (the negative control). The exact
// amplitude is checked against the Rayleigh-damped Fourier integral it comes from.
// Frame: x forward (upstream), z up, stream (-U, 0); U = g = 1, so k0 = 1.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <vector>

#include "steady/discrete_dispersion.hpp"
#include "steady/free_surface_condition.hpp"

namespace seakeep {
namespace {

constexpr real U = 1, g = 1, k0 = g / (U * U), lambda = 2 * pi / k0;
constexpr real depth = 1, half_gap = 0.3;  // pair: unit source at x = +a, sink at x = -a
constexpr real dx = lambda / 20;

// The far-downstream wave of the pair from the residues at k = +-k0: a unit-outflow line
// source at (x_s, -d) gives zeta = (2/U) exp(-k0 d) cos(k0 (x - x_s)) behind it, so the
// pair gives (4/U) exp(-k0 d) sin(k0 a) sin(k0 x).
const real exact_amplitude = 4 * std::exp(-k0 * depth) * std::sin(k0 * half_gap) / U;

// Gradient and Hessian of G = ln(r) / (2 pi) (a line source along y) at (x, z) from a
// source at (xs, zs), as 3-D objects with the y components zero.
struct SourceDerivatives {
  Vec3 gradient = Vec3::Zero();
  Mat3 hessian = Mat3::Zero();
};

SourceDerivatives line_source(real x, real z, real xs, real zs) {
  const real X = x - xs, Z = z - zs, r2 = X * X + Z * Z, c = 1 / (2 * pi * r2), c2 = c / r2;
  SourceDerivatives s;
  s.gradient << c * X, 0, c * Z;
  const real xx = (Z * Z - X * X) * c2, xz = -2 * X * Z * c2;
  s.hessian << xx, 0, xz, 0, 0, 0, xz, 0, -xx;
  return s;
}

SourceDerivatives pair(real x) {
  SourceDerivatives plus = line_source(x, 0, half_gap, -depth);
  const SourceDerivatives minus = line_source(x, 0, -half_gap, -depth);
  plus.gradient -= minus.gradient;
  plus.hessian -= minus.hessian;
  return plus;
}

// The condition at a point of z = 0 in the undisturbed stream: V = (-U, 0, 0), H = 0.
LinearisedFreeSurfaceCondition kelvin_condition() {
  OldFlowAtPoint old;
  old.velocity = Vec3(-U, 0, 0);
  return linearise_free_surface_condition(old, U, g);
}

struct Elevation {
  std::vector<real> x, zeta;
};

// Collocation points x_c on z = 0 from -6 lambda to +3 lambda; source j at
// (x_c,j + shift * dx, h). shift = -1 is the staggered grid of method.md (downstream).
Elevation solve(real height_over_spacing, int shift) {
  const LinearisedFreeSurfaceCondition condition = kelvin_condition();
  const int n = static_cast<int>(std::lround(9 * lambda / dx)) + 1;
  std::vector<real> xc(n);
  for (int i = 0; i < n; ++i) xc[i] = -6 * lambda + i * dx;
  const real h = height_over_spacing * dx;
  Eigen::MatrixXd matrix(n, n), source_x(n, n);
  Eigen::VectorXd rhs(n), disturbance_x(n);
  for (int i = 0; i < n; ++i) {
    const SourceDerivatives p = pair(xc[i]);
    rhs(i) = condition.rhs - condition.apply(p.gradient, p.hessian);
    disturbance_x(i) = p.gradient.x();
    for (int j = 0; j < n; ++j) {
      const SourceDerivatives s = line_source(xc[i], 0, xc[j] + shift * dx, h);
      matrix(i, j) = condition.apply(s.gradient, s.hessian);
      source_x(i, j) = s.gradient.x();
    }
  }
  const Eigen::VectorXd sigma = matrix.partialPivLu().solve(rhs);
  const Eigen::VectorXd phi_x = source_x * sigma + disturbance_x;
  Elevation e;
  e.x = xc;
  e.zeta.resize(n);
  for (int i = 0; i < n; ++i) e.zeta[i] = U * phi_x(i) / g;  // linearised dynamic condition
  return e;
}

// Least-squares fit zeta = A cos(k x) + B sin(k x) + C over lo <= x <= hi.
struct WaveFit {
  real k = 0, a = 0, b = 0, c = 0, residual = 0;
  real amplitude() const { return std::hypot(a, b); }
};

WaveFit fit_at(const Elevation& e, real lo, real hi, real k) {
  std::vector<int> rows;
  for (int i = 0; i < static_cast<int>(e.x.size()); ++i)
    if (e.x[i] >= lo - 1e-9 && e.x[i] <= hi + 1e-9) rows.push_back(i);
  const auto m = static_cast<Index>(rows.size());
  Eigen::MatrixXd basis(m, 3);
  Eigen::VectorXd values(m);
  for (Index r = 0; r < m; ++r) {
    const real x = e.x[rows[r]];
    basis.row(r) << std::cos(k * x), std::sin(k * x), 1;
    values(r) = e.zeta[rows[r]];
  }
  const Eigen::Vector3d coef = basis.colPivHouseholderQr().solve(values);
  return {k, coef(0), coef(1), coef(2), (basis * coef - values).norm()};
}

// The k minimising the fit's residual: a coarse scan over +-10 % of k0, then golden section.
WaveFit fit_free(const Elevation& e, real lo, real hi) {
  real best = 0.9 * k0, best_res = fit_at(e, lo, hi, best).residual;
  for (real k = 0.9 * k0; k <= 1.1 * k0; k += 0.002 * k0)
    if (const real res = fit_at(e, lo, hi, k).residual; res < best_res) best = k, best_res = res;
  const real ratio = (std::sqrt(5.0) - 1) / 2;
  real a = best - 0.002 * k0, b = best + 0.002 * k0;
  for (int it = 0; it < 60; ++it) {
    const real c = b - ratio * (b - a), d = a + ratio * (b - a);
    if (fit_at(e, lo, hi, c).residual < fit_at(e, lo, hi, d).residual)
      b = d;
    else
      a = c;
  }
  return fit_at(e, lo, hi, (a + b) / 2);
}

struct Peak {
  real value = 0, x = 0;
};

Peak max_abs_above(const Elevation& e, real lo) {
  Peak p;
  for (std::size_t i = 0; i < e.x.size(); ++i)
    if (e.x[i] > lo && std::abs(e.zeta[i]) > p.value) p = {std::abs(e.zeta[i]), e.x[i]};
  return p;
}

// Phase of the fitted wave relative to the exact sin(k0 x) of the pair, in (-pi, pi].
real phase_error(const WaveFit& f) { return std::atan2(-f.a, f.b); }

TEST(Stagger2D, ExactAmplitudeMatchesRayleighDampedFourierIntegral) {
  // zeta(x) = int (U/g) i k phi^(k) e^{ikx} dk, phi^ = F + A with F the pair's transform
  // on z = 0 (z > -d) and A e^{|k| z} the free-surface part from
  // -U^2 k^2 (F + A) - i mu U k (F + A) + g |k| (A - F) = 0 (Rayleigh damping mu, the
  // -i mu U k on phi only moves the poles below the real axis, so the waves go downstream).
  // phi^(-k) = conj(phi^(k)), so zeta = 2 Re int_0^inf. The poles sit at k = k0 - i mu/U:
  // the wave decays like exp(mu x / U) downstream, undone before the fit.
  const real mu = 1e-3, dk = 1e-4, k_max = 40;
  const int nk = static_cast<int>(k_max / dk);
  std::vector<std::complex<real>> integrand(nk + 1, 0.0);  // k = 0 term is zero
  for (int j = 1; j <= nk; ++j) {
    const real k = j * dk;
    const auto F = [&](real xs) {
      return -std::exp(-k * depth) / (4 * pi * k) * std::exp(complex(0, -k * xs));
    };
    const complex f = F(half_gap) - F(-half_gap);
    const complex a = f * (U * U * k * k + g * k) / complex(g * k - U * U * k * k, -mu * U * k);
    integrand[j] = (U / g) * complex(0, k) * (f + a) * dk;
  }
  Elevation e;
  for (real x = -4.5 * lambda; x <= -1.5 * lambda + 1e-9; x += lambda / 10) {
    real sum = 0;
    for (int j = 1; j <= nk; ++j) {
      const real kx = j * dk * x;
      sum += integrand[j].real() * std::cos(kx) - integrand[j].imag() * std::sin(kx);
    }
    e.x.push_back(x);
    e.zeta.push_back(2 * sum * std::exp(-mu * x / U));
  }
  const WaveFit f = fit_at(e, -4.5 * lambda, -1.5 * lambda, k0);
  std::cout << std::setprecision(5) << "Fourier integral (mu " << mu << "), fit at k0 over [-4.5, -1.5] lambda: "
            << "amplitude " << f.amplitude() << " (residue formula " << exact_amplitude << ", ratio "
            << f.amplitude() / exact_amplitude << "), cos/sin coefficients " << f.a << " / " << f.b
            << ", offset " << f.c << "\n";
  EXPECT_NEAR(f.b, exact_amplitude, 0.005 * exact_amplitude);
  EXPECT_NEAR(f.a, 0, 0.005 * exact_amplitude);
  // Upstream: no wave, only the pair's local field.
  real upstream = 0;
  for (real x = 1.5 * lambda; x <= 3 * lambda; x += lambda / 10) {
    real sum = 0;
    for (int j = 1; j <= nk; ++j) {
      const real kx = j * dk * x;
      sum += integrand[j].real() * std::cos(kx) - integrand[j].imag() * std::sin(kx);
    }
    upstream = std::max(upstream, std::abs(2 * sum));
  }
  std::cout << "Fourier integral upstream (x > 1.5 lambda): max |zeta| " << upstream << " ("
            << 100 * upstream / exact_amplitude << " % of the amplitude)\n";
  EXPECT_LT(upstream, 0.01 * exact_amplitude);
}

class Stagger2DHeight : public ::testing::TestWithParam<real> {};

TEST_P(Stagger2DHeight, DownstreamShiftRadiatesTheExactWaveBehindOnly) {
  const real height = GetParam();
  const Elevation e = solve(height, -1);
  const WaveFit exact_k = fit_at(e, -4.5 * lambda, -1.5 * lambda, k0);
  const WaveFit free_k = fit_free(e, -4.5 * lambda, -1.5 * lambda);
  const Peak upstream = max_abs_above(e, 1.5 * lambda);
  const real lattice_k = discrete_kelvin_wavenumber_2d(lambda / dx, height);
  std::cout << std::setprecision(5) << "sources " << height << " dx up, one dx downstream, 20 points per wavelength:\n"
            << "  fit at k0:      amplitude " << exact_k.amplitude() << " = " << exact_k.amplitude() / exact_amplitude
            << " x exact " << exact_amplitude << ", phase error " << phase_error(exact_k) << " rad\n"
            << "  fit with free k: k/k0 " << free_k.k / k0 << " (lattice dispersion " << lattice_k
            << "), wavelength " << 2 * pi / free_k.k << " = " << k0 / free_k.k << " x 2 pi U^2/g, amplitude "
            << free_k.amplitude()
            << " = " << free_k.amplitude() / exact_amplitude << " x exact, phase error " << phase_error(free_k)
            << " rad\n"
            << "  upstream (x > 1.5 lambda) max |zeta| " << upstream.value << " = "
            << 100 * upstream.value / exact_amplitude << " % of the exact amplitude, at x = "
            << upstream.x / lambda << " lambda\n";
  EXPECT_NEAR(exact_k.amplitude(), exact_amplitude, 0.05 * exact_amplitude);
  EXPECT_NEAR(free_k.amplitude(), exact_amplitude, 0.05 * exact_amplitude);
  EXPECT_NEAR(k0 / free_k.k, 1, 0.02);  // wavelength against 2 pi U^2 / g
  EXPECT_NEAR(phase_error(free_k), 0, 0.05);  // the sign of the wave, not just its size
  EXPECT_LT(upstream.value, 0.03 * exact_amplitude);
}

TEST_P(Stagger2DHeight, UpstreamShiftRadiatesAheadNegativeControl) {
  const real height = GetParam();
  const Elevation e = solve(height, +1);
  const Peak upstream = max_abs_above(e, 1.5 * lambda);
  const WaveFit downstream = fit_at(e, -4.5 * lambda, -1.5 * lambda, k0);
  std::cout << std::setprecision(5) << "sources " << height << " dx up, one dx UPSTREAM: upstream max |zeta| "
            << upstream.value << " = " << upstream.value / exact_amplitude
            << " x exact amplitude; downstream fitted amplitude " << downstream.amplitude() << "\n";
  EXPECT_GT(upstream.value, 0.5 * exact_amplitude);
}

INSTANTIATE_TEST_SUITE_P(SourceHeights, Stagger2DHeight, ::testing::Values(1.5, 2.0));

}  // namespace
}  // namespace seakeep
