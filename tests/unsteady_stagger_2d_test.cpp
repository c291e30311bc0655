// The unsteady free-surface condition of method.md sec. 4.3 (seakeeping/
// unsteady_free_surface_condition.hpp) in its uniform-flow limit, the Neumann-Kelvin
// condition -omega_e^2 phi - 2 i omega_e U phi_x + U^2 phi_xx + g phi_z = 0, two ways:
// 1. the incident wave (seakeeping/incident_wave.hpp) satisfies it exactly on z = 0, and
//    its gradient, Hessian and y-even / y-odd parts are what its potential says;
// 2. the staggered grid of method.md sec. 7 radiates correctly at tau = omega_e U / g = 0.8:
//    a submerged oscillating line source, raised line sources over collocation points on
//    z = 0, rows built from the project's (L0, L1, L2). Sources one spacing downstream of
//    their collocation points give the exact two-wave field behind the source and none
//    ahead; shifted one spacing upstream they radiate ahead (the negative control).
// Frame: x forward (upstream), z up, stream (-U, 0), time factor exp(+i omega_e t).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <vector>

#include "seakeeping/incident_wave.hpp"
#include "seakeeping/unsteady_free_surface_condition.hpp"
#include "steady/free_surface_grid.hpp"

namespace seakeep {
namespace {

const complex imaginary_unit(0, 1);

// The condition at a point of z = 0 in the undisturbed stream: V = (-U, 0, 0), H = 0, B = 0.
UnsteadyFreeSurfaceCondition neumann_kelvin_condition(real speed, real gravity) {
  FreeSurfaceBaseFlow stream;
  stream.velocity = Vec3(-speed, 0, 0);
  return unsteady_free_surface_condition(stream, gravity);
}

// ---------------------------------------------------------------------------------------
// 1. The incident wave, full scale: U = 10 m/s, g = 9.81 m/s^2.

constexpr real ship_speed = 10, earth_gravity = 9.81;
constexpr std::array<real, 3> wave_frequencies{0.4, 0.6, 1.0};  // rad/s, lambda 385-62 m
constexpr std::array<real, 3> headings_deg{180, 150, 0};        // head, bow quartering, following

std::vector<Vec3> points_on_mean_surface() {
  return {Vec3(0, 0, 0), Vec3(17.3, -4.1, 0), Vec3(-61.0, 23.7, 0), Vec3(140.2, 88.8, 0),
          Vec3(-9.4, -130.5, 0)};
}

IncidentWave wave(real omega, real heading_deg) {
  IncidentWave w;
  w.omega_rad_s = omega;
  w.heading_rad = heading_deg * pi / 180;
  w.g = earth_gravity;
  return w;
}

TEST(IncidentWave, SatisfiesTheUniformFlowConditionOnTheMeanSurface) {
  const UnsteadyFreeSurfaceCondition condition = neumann_kelvin_condition(ship_speed, earth_gravity);
  real worst = 0;
  for (const real heading : headings_deg)
    for (const real omega : wave_frequencies) {
      const IncidentWave w = wave(omega, heading);
      const real omega_e = w.encounter_frequency(ship_speed);
      for (const Vec3& x : points_on_mean_surface())
        for (const auto part : {IncidentWave::Part::full, IncidentWave::Part::even_in_y,
                                IncidentWave::Part::odd_in_y}) {
          const complex phi = w.potential(x, part);
          const Eigen::Vector3cd grad = w.gradient(x, part);
          const Eigen::Matrix3cd hess = w.hessian(x, part);
          // Round-off is relative to the largest single term of the full wave, not to their
          // (zero) sum; the full wave, since the odd part vanishes in head and following seas.
          const real k = w.wavenumber();
          const real term_size = std::abs(w.potential(x)) * std::max({omega_e * omega_e,
                                                                      2 * std::abs(omega_e) * ship_speed * k,
                                                                      ship_speed * ship_speed * k * k,
                                                                      earth_gravity * k});
          const real residual = std::abs(condition.apply(omega_e, phi, grad, hess)) / term_size;
          worst = std::max(worst, residual);
          EXPECT_LT(residual, 1e-13) << "heading " << heading << " deg, omega " << omega << " rad/s, x "
                                     << x.transpose() << ", part " << static_cast<int>(part);
          // The dynamic condition gives back the wave's own elevation (unit amplitude).
          const complex zeta = unsteady_elevation(condition, omega_e, phi, grad);
          EXPECT_LT(std::abs(zeta - w.elevation(x, part)), 1e-13);
        }
    }
  std::cout << "incident wave in the Neumann-Kelvin condition: worst |L(omega_e) phi_w| / largest term "
            << worst << "\n";
}

TEST(IncidentWave, GradientAndHessianMatchFiniteDifferencesOfThePotential) {
  real worst_gradient = 0, worst_hessian = 0;
  for (const real heading : headings_deg)
    for (const real omega : wave_frequencies) {
      const IncidentWave w = wave(omega, heading);
      const real k = w.wavenumber();
      const real step = 1e-3 / k;  // truncation ~(k step)^2 / 6, round-off ~1e-16 / (k step)^2
      for (Vec3 x : points_on_mean_surface()) {
        x.z() = -0.3 / k;  // below the surface, so the z-differences are centred in the fluid
        for (const auto part : {IncidentWave::Part::full, IncidentWave::Part::even_in_y,
                                IncidentWave::Part::odd_in_y}) {
          const auto phi = [&](const Vec3& p) { return w.potential(p, part); };
          const real scale = std::abs(w.potential(x, IncidentWave::Part::full));  // |phi| of the full wave
          const Eigen::Vector3cd grad = w.gradient(x, part);
          const Eigen::Matrix3cd hess = w.hessian(x, part);
          for (int a = 0; a < 3; ++a) {
            const Vec3 ea = step * Vec3::Unit(a);
            const complex fd = (phi(x + ea) - phi(x - ea)) / (2 * step);
            const real error = std::abs(fd - grad(a)) / (k * scale);
            worst_gradient = std::max(worst_gradient, error);
            EXPECT_LT(error, 1e-6) << "d/dx" << a << ", heading " << heading << ", omega " << omega;
            for (int b = 0; b < 3; ++b) {
              const Vec3 eb = step * Vec3::Unit(b);
              const complex fd2 = (phi(x + ea + eb) - phi(x + ea - eb) - phi(x - ea + eb) + phi(x - ea - eb)) /
                                  (4 * step * step);
              const real error2 = std::abs(fd2 - hess(a, b)) / (k * k * scale);
              worst_hessian = std::max(worst_hessian, error2);
              EXPECT_LT(error2, 1e-5) << "d2/dx" << a << "dx" << b << ", heading " << heading << ", omega "
                                      << omega;
            }
          }
        }
      }
    }
  std::cout << "incident wave against central differences of its potential: gradient " << worst_gradient
            << " (of k |phi|), Hessian " << worst_hessian << " (of k^2 |phi|)\n";
}

TEST(IncidentWave, EvenAndOddPartsAddUpToTheWaveAndHaveTheirParityInY) {
  using Part = IncidentWave::Part;
  constexpr real tolerance = 1e-12;
  for (const real heading : headings_deg)
    for (const real omega : wave_frequencies) {
      const IncidentWave w = wave(omega, heading);
      const real k = w.wavenumber(), phi_scale = earth_gravity / omega;
      for (Vec3 x : points_on_mean_surface()) {
        x.z() = -0.2 / k;
        const Vec3 mirror(x.x(), -x.y(), x.z());
        EXPECT_LT(std::abs(w.elevation(x, Part::even_in_y) + w.elevation(x, Part::odd_in_y) - w.elevation(x)),
                  tolerance);
        EXPECT_LT(std::abs(w.potential(x, Part::even_in_y) + w.potential(x, Part::odd_in_y) - w.potential(x)),
                  tolerance * phi_scale);
        EXPECT_LT((w.gradient(x, Part::even_in_y) + w.gradient(x, Part::odd_in_y) - w.gradient(x)).norm(),
                  tolerance * k * phi_scale);
        EXPECT_LT((w.hessian(x, Part::even_in_y) + w.hessian(x, Part::odd_in_y) - w.hessian(x)).norm(),
                  tolerance * k * k * phi_scale);
        // Parity of the potential carries over to its derivatives: d/dy flips it.
        const Eigen::Vector3cd flip_y(1, -1, 1);
        for (const auto& [part, sign] : {std::pair{Part::even_in_y, 1.0}, std::pair{Part::odd_in_y, -1.0}}) {
          EXPECT_LT(std::abs(w.elevation(mirror, part) - sign * w.elevation(x, part)), tolerance);
          EXPECT_LT(std::abs(w.potential(mirror, part) - sign * w.potential(x, part)), tolerance * phi_scale);
          const Eigen::Vector3cd mirrored_gradient = sign * flip_y.cwiseProduct(w.gradient(x, part));
          EXPECT_LT((w.gradient(mirror, part) - mirrored_gradient).norm(), tolerance * k * phi_scale);
          const Eigen::Matrix3cd mirrored_hessian =
              sign * flip_y.asDiagonal() * w.hessian(x, part) * flip_y.asDiagonal();
          EXPECT_LT((w.hessian(mirror, part) - mirrored_hessian).norm(), tolerance * k * k * phi_scale);
        }
      }
    }
}

// ---------------------------------------------------------------------------------------
// 2. Radiation from a submerged oscillating line source, U = g = 1, tau = 0.8.

constexpr real U = 1, g = 1, tau = 0.8, omega_e = tau * g / U, depth = 1;
constexpr real kelvin_wavelength = 2 * pi * U * U / g;

// The exact linear solution, with f(x) = int f^(k) exp(i k x) dk. A unit-outflow line
// source G = ln(r) / (2 pi) at (0, -d) has f^ = -exp(-|k| (z + d)) / (4 pi |k|) above it
// (its z-derivative (z + d) / (2 pi r^2) has exp(-|k| (z + d)) / (4 pi)); adding the free-surface part
// A exp(|k| z) and imposing the condition on z = 0 for exp(i k x), where it reads
// -(omega_e - U k)^2 phi + g phi_z = 0, gives phi^ = 2 g |k| F / D(k) on z = 0 with
// F = -exp(-|k| d) / (4 pi |k|) and D(k) = g |k| - (omega_e - U k)^2. The linearised
// dynamic condition zeta = -(i omega_e phi - U phi_x) / g then gives
//   zeta(x) = int i (omega_e - U k) exp(-|k| d) exp(i k x) / (2 pi D(k)) dk.
// For tau > 1/4, D has real zeros only for k > 0, two of them,
//   k = (g / U^2) ((1 + 2 tau) -+ s) / 2,  s = sqrt(1 + 4 tau),
// with D'(k) = g + 2 U (omega_e - U k) = +-g s. Rayleigh damping (omega_e -> omega_e - i mu)
// moves both below the real axis, so closing the contour upward for x > 0 gives no wave
// ahead, and closing it downward for x < 0 gives behind the source
//   zeta -> sum_j c_j exp(i k_j x),  c_j = (omega_e - U k_j) exp(-k_j d) / D'(k_j),
// i.e. c_long = (s - 1) exp(-k_long d) / (2 U s), c_short = (s + 1) exp(-k_short d) / (2 U s),
// both real and positive. (At omega_e -> 0, c_short -> exp(-k0 d) / U, half of the steady
// wave 2 exp(-k0 d) cos(k0 x) / U of tests/stagger_2d_test.cpp, whose other half comes from
// the pole at -k0 that exists for tau < 1/4 only.) With a complex frequency the same
// formulas give the damped roots and residues.
struct FarFieldWave {
  complex wavenumber, amplitude;
};

std::array<FarFieldWave, 2> far_field(complex frequency) {
  // (frequency - U k)^2 = g k: U^2 k^2 - (2 U frequency + g) k + frequency^2 = 0.
  const complex root = std::sqrt(g * (g + 4 * U * frequency));
  std::array<FarFieldWave, 2> waves;
  for (int j = 0; j < 2; ++j) {
    const complex k = (2 * U * frequency + g + (j == 0 ? -root : root)) / (2 * U * U);
    const complex relative = frequency - U * k;
    waves[j] = {k, relative * std::exp(-k * depth) / (g + 2 * U * relative)};
  }
  return waves;
}

const std::array<FarFieldWave, 2> exact_waves = far_field(omega_e);
const real long_k = exact_waves[0].wavenumber.real(), short_k = exact_waves[1].wavenumber.real();
const real long_amplitude = exact_waves[0].amplitude.real(), short_amplitude = exact_waves[1].amplitude.real();
const real short_wavelength = 2 * pi / short_k;

// Ahead of the source the exact field has no wave, only the local disturbance, which
// decays like 1/x^2: the |k| kink of the integrand at k = 0, i (d - g / omega_e^2) |k| /
// (2 pi omega_e), transforms into zeta ~ i (g / omega_e^2 - d) / (pi omega_e x^2).
real local_field_tail(real x) { return (g / (omega_e * omega_e) - depth) / (pi * omega_e * x * x); }

struct Elevation {
  std::vector<real> x;
  std::vector<complex> zeta;
};

// The integral above by the trapezoidal rule, frequency omega_e - i mu. The damped poles
// lie 0.5 mu and 1.5 mu below the real axis; with dk a quarter of the nearer distance the
// rule's error, ~exp(-2 pi distance / dk), is negligible.
Elevation fourier_elevation(real mu, const std::vector<real>& xs) {
  const complex frequency(omega_e, -mu);
  const real dk = 0.125 * mu, k_max = 40;  // exp(-k_max d) ~ 4e-18
  const int nk = static_cast<int>(std::lround(k_max / dk));
  std::vector<complex> weighted(2 * nk + 1);
  for (int j = -nk; j <= nk; ++j) {
    const real k = j * dk;
    const complex relative = frequency - U * k;
    weighted[j + nk] = imaginary_unit * relative * std::exp(-std::abs(k) * depth) /
                       (2 * pi * (g * std::abs(k) - relative * relative)) * dk;
  }
  Elevation e;
  for (const real x : xs) {
    complex sum = 0;
    for (int j = -nk; j <= nk; ++j) sum += weighted[j + nk] * std::polar(1.0, j * dk * x);
    e.x.push_back(x);
    e.zeta.push_back(sum);
  }
  return e;
}

// Potential, gradient and Hessian of G = ln(r) / (2 pi) (unit-outflow line source along y)
// at (x, z) from a source at (xs, zs), as 3-D objects with the y components zero.
struct SourceField {
  real potential = 0;
  Vec3 gradient = Vec3::Zero();
  Mat3 hessian = Mat3::Zero();
};

SourceField line_source(real x, real z, real xs, real zs) {
  const real X = x - xs, Z = z - zs, r2 = X * X + Z * Z, c = 1 / (2 * pi * r2), c2 = c / r2;
  SourceField s;
  s.potential = std::log(r2) / (4 * pi);
  s.gradient << c * X, 0, c * Z;
  const real xx = (Z * Z - X * X) * c2, xz = -2 * X * Z * c2;
  s.hessian << xx, 0, xz, 0, 0, 0, xz, 0, -xx;
  return s;
}

// L(omega_e) G = L0 + i omega_e L1 - omega_e^2 L2 from the project's frequency-independent
// parts, the way the unsteady assembly combines them per frequency (method.md sec. 7).
complex apply_condition(const UnsteadyFreeSurfaceCondition& condition, const SourceField& s) {
  const auto [l0, l1, l2] = condition.parts(s.potential, s.gradient, s.hessian);
  return l0 + imaginary_unit * omega_e * l1 - omega_e * omega_e * l2;
}

// 20 points on the short wave (the long one gets ~170), sources at the project's height.
const real spacing = short_wavelength / 20;
const real source_height = FreeSurfaceGridOptions{}.source_height_spacings * spacing;
constexpr real grid_ahead = 5 * kelvin_wavelength;  // 1.4 long wavelengths ahead of the source

// Collocation points on z = 0 from -behind to grid_ahead; source j at
// (x_c,j + shift * spacing, source_height). shift = -1 is method.md's stagger (downstream).
Elevation solve(real behind, int shift) {
  const UnsteadyFreeSurfaceCondition condition = neumann_kelvin_condition(U, g);
  const int n = static_cast<int>(std::lround((grid_ahead + behind) / spacing)) + 1;
  std::vector<real> xc(n);
  for (int i = 0; i < n; ++i) xc[i] = -behind + i * spacing;
  Eigen::MatrixXcd matrix(n, n);
  Eigen::VectorXcd rhs(n);
  Eigen::MatrixXcd source_potential(n, n), source_x(n, n);
  Eigen::VectorXcd disturbance_potential(n), disturbance_x(n);
  for (int i = 0; i < n; ++i) {
    const SourceField d = line_source(xc[i], 0, 0, -depth);
    rhs(i) = -apply_condition(condition, d);  // the submerged source is the given part
    disturbance_potential(i) = d.potential;
    disturbance_x(i) = d.gradient.x();
    for (int j = 0; j < n; ++j) {
      const SourceField s = line_source(xc[i], 0, xc[j] + shift * spacing, source_height);
      matrix(i, j) = apply_condition(condition, s);
      source_potential(i, j) = s.potential;
      source_x(i, j) = s.gradient.x();
    }
  }
  const Eigen::VectorXcd strength = matrix.partialPivLu().solve(rhs);
  const Eigen::VectorXcd phi = source_potential * strength + disturbance_potential;
  const Eigen::VectorXcd phi_x = source_x * strength + disturbance_x;
  Elevation e;
  e.x = xc;
  e.zeta.resize(n);
  for (int i = 0; i < n; ++i)  // on z = 0 in the stream only phi and phi_x enter
    e.zeta[i] = unsteady_elevation(condition, omega_e, phi(i), Eigen::Vector3cd(phi_x(i), 0, 0));
  return e;
}

// Least-squares fit zeta = a_long exp(i k_long x) + a_short exp(i k_short x) over lo..hi.
struct TwoWaveFit {
  complex k_long, k_short, a_long, a_short;
  real residual = 0;
};

TwoWaveFit fit_two_waves(const Elevation& e, real lo, real hi, complex k_long, complex k_short) {
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < e.x.size(); ++i)
    if (e.x[i] >= lo - 1e-9 && e.x[i] <= hi + 1e-9) rows.push_back(i);
  const auto m = static_cast<Index>(rows.size());
  Eigen::MatrixXcd basis(m, 2);
  Eigen::VectorXcd values(m);
  for (Index r = 0; r < m; ++r) {
    const real x = e.x[rows[r]];
    basis(r, 0) = std::exp(imaginary_unit * k_long * x);
    basis(r, 1) = std::exp(imaginary_unit * k_short * x);
    values(r) = e.zeta[rows[r]];
  }
  const Eigen::Vector2cd coef = basis.colPivHouseholderQr().solve(values);
  return {k_long, k_short, coef(0), coef(1), (basis * coef - values).norm()};
}

// With the short wave's k free: the lattice carries it slightly shorter than exact
// (method.md sec. 7), and over 10 Kelvin wavelengths a 0.6 % error in k turns its phase by
// ~1 rad, which a fit at the exact k reads as a loss of amplitude. The long wave, at ~170
// points a wavelength, has no lattice error worth fitting. Scan over +-5 %, then golden section.
TwoWaveFit fit_free_short_wave(const Elevation& e, real lo, real hi) {
  const auto residual = [&](real k) { return fit_two_waves(e, lo, hi, long_k, k).residual; };
  const real step = 0.001 * short_k;
  real best = 0.95 * short_k, best_residual = residual(best);
  for (real k = 0.95 * short_k; k <= 1.05 * short_k; k += step)
    if (const real r = residual(k); r < best_residual) best = k, best_residual = r;
  const real ratio = (std::sqrt(5.0) - 1) / 2;
  real a = best - step, b = best + step;
  for (int it = 0; it < 60; ++it) {
    const real c = b - ratio * (b - a), d = a + ratio * (b - a);
    if (residual(c) < residual(d))
      b = d;
    else
      a = c;
  }
  return fit_two_waves(e, lo, hi, long_k, (a + b) / 2);
}

real max_abs(const Elevation& e, real lo, real hi) {
  real m = 0;
  for (std::size_t i = 0; i < e.x.size(); ++i)
    if (e.x[i] >= lo && e.x[i] <= hi) m = std::max(m, std::abs(e.zeta[i]));
  return m;
}

// Where the waves are fitted (the local field has decayed to < 0.5 % at 2 Kelvin
// wavelengths) and where "ahead" starts.
constexpr real fit_from = -12 * kelvin_wavelength, fit_to = -2 * kelvin_wavelength;
constexpr real ahead_from = 1.5 * kelvin_wavelength, behind_from = -kelvin_wavelength;

TEST(UnsteadyStagger2D, ExactFarFieldMatchesRayleighDampedFourierIntegral) {
  const real mu = 2e-3;
  std::vector<real> xs;
  for (real x = -13 * kelvin_wavelength; x <= -3 * kelvin_wavelength + 1e-9; x += kelvin_wavelength / 10)
    xs.push_back(x);
  const auto damped = far_field(complex(omega_e, -mu));
  const TwoWaveFit fit = fit_two_waves(fourier_elevation(mu, xs), xs.front(), xs.back(), damped[0].wavenumber,
                                       damped[1].wavenumber);
  std::cout << std::setprecision(5) << "tau " << tau << ": k_long " << long_k << " (wavelength "
            << 2 * pi / long_k / kelvin_wavelength << " x 2 pi U^2/g), k_short " << short_k << " (wavelength "
            << 2 * pi / short_k / kelvin_wavelength << " x 2 pi U^2/g); residues c_long " << long_amplitude
            << ", c_short " << short_amplitude << "\n"
            << "Fourier integral (mu " << mu << "), fit over [-13, -3] Kelvin wavelengths: a_long " << fit.a_long
            << " (damped residue " << damped[0].amplitude << "), a_short " << fit.a_short << " (damped residue "
            << damped[1].amplitude << ")\n";
  EXPECT_LT(std::abs(fit.a_long - damped[0].amplitude), 2e-3 * long_amplitude);
  EXPECT_LT(std::abs(fit.a_short - damped[1].amplitude), 2e-3 * short_amplitude);
  // The damping itself moves the residues by O(mu) only (1.6 mu for the short wave).
  EXPECT_LT(std::abs(damped[0].amplitude - long_amplitude), 3 * mu * long_amplitude);
  EXPECT_LT(std::abs(damped[1].amplitude - short_amplitude), 3 * mu * short_amplitude);

  // Ahead: no wave, the local field decaying like 1/x^2 onto its asymptote.
  const std::vector<real> ahead{ahead_from, 3 * kelvin_wavelength, grid_ahead};
  const Elevation upstream = fourier_elevation(mu, ahead);
  for (std::size_t i = 0; i < ahead.size(); ++i) {
    const real ratio = std::abs(upstream.zeta[i]) / local_field_tail(ahead[i]);
    const real size = std::abs(upstream.zeta[i]);
    std::cout << "Fourier integral ahead, x = " << ahead[i] / kelvin_wavelength << " Kelvin wavelengths: |zeta| "
              << size << " = " << 100 * size / (long_amplitude + short_amplitude) << " % of c_long + c_short, "
              << ratio << " x the 1/x^2 asymptote\n";
    EXPECT_NEAR(ratio, 1, 0.1);
  }
}

// The stagger's radiation condition comes from the grid's ends (method.md sec. 7), and the
// long wave, longer than 3.5 Kelvin wavelengths, feels where the aft end cuts it: the
// upstream remnant and the long wave's amplitude change with the grid's length behind the
// source with the period of the long wave. The grid lengths sample most of one period.
class UnsteadyStagger2DGridLength : public ::testing::TestWithParam<real> {};

TEST_P(UnsteadyStagger2DGridLength, DownstreamShiftRadiatesTheExactWavesBehindOnly) {
  const real behind = GetParam() * kelvin_wavelength;
  const Elevation e = solve(behind, -1);
  const TwoWaveFit exact_k = fit_two_waves(e, fit_from, fit_to, long_k, short_k);
  const TwoWaveFit free_k = fit_free_short_wave(e, fit_from, fit_to);
  const real ahead = max_abs(e, ahead_from, grid_ahead), downstream = max_abs(e, -behind, behind_from);
  const real exact_ahead = local_field_tail(ahead_from);  // the exact field ahead is largest there
  std::cout << std::setprecision(4) << "grid " << GetParam() << " Kelvin wavelengths behind, "
            << grid_ahead / kelvin_wavelength << " ahead, " << e.x.size() << " points, sources "
            << source_height / spacing << " spacings up, one spacing downstream:\n"
            << "  ahead (x > 1.5 Kelvin wavelengths) max |zeta| " << ahead << " = " << 100 * ahead / downstream
            << " % of the downstream max " << downstream << " (exact local field " << 100 * exact_ahead / downstream
            << " %)\n"
            << "  long wave:  |a| " << std::abs(free_k.a_long) / long_amplitude << " x exact " << long_amplitude
            << ", phase " << std::arg(free_k.a_long) << " rad\n"
            << "  short wave: |a| " << std::abs(free_k.a_short) / short_amplitude << " x exact " << short_amplitude
            << ", phase " << std::arg(free_k.a_short) << " rad, k / k_exact " << free_k.k_short.real() / short_k
            << " (fit at the exact k: |a| " << std::abs(exact_k.a_short) / short_amplitude << " x exact)\n";
  // Ahead: the exact local field (0.9 % of the downstream max at 1.5 Kelvin wavelengths)
  // plus a remnant of both waves, mostly the long one, that the finite grid leaves there:
  // 1.5-3.2 % in all over these grid lengths. The remnant does not shrink with the spacing
  // (15-40 points on the short wave give the same), so the bound is not a resolution
  // target; the negative control puts 120 % there.
  EXPECT_LT(ahead, 0.04 * downstream);
  EXPECT_NEAR(std::abs(free_k.a_long), long_amplitude, 0.05 * long_amplitude);
  EXPECT_NEAR(std::abs(free_k.a_short), short_amplitude, 0.05 * short_amplitude);
  // The residues are real and positive: the phase checks the sign of each wave.
  EXPECT_NEAR(std::arg(free_k.a_long), 0, 0.1);
  EXPECT_NEAR(std::arg(free_k.a_short), 0, 0.1);
  EXPECT_NEAR(free_k.k_short.real() / short_k, 1, 0.01);  // method.md: discrete k within 1 %
}

INSTANTIATE_TEST_SUITE_P(BehindTheSource, UnsteadyStagger2DGridLength, ::testing::Values(14.0, 15.0, 16.0, 17.0));

TEST(UnsteadyStagger2D, UpstreamShiftRadiatesAheadNegativeControl) {
  const real behind = 14 * kelvin_wavelength;
  const Elevation e = solve(behind, +1);
  const real ahead = max_abs(e, ahead_from, grid_ahead), downstream = max_abs(e, -behind, behind_from);
  std::cout << std::setprecision(4) << "sources one spacing UPSTREAM: ahead max |zeta| " << ahead << " = "
            << ahead / (long_amplitude + short_amplitude) << " x (c_long + c_short), behind max |zeta| "
            << downstream << "\n";
  EXPECT_GT(ahead, 0.5 * (long_amplitude + short_amplitude));
}

}  // namespace
}  // namespace seakeep
