// The discrete dispersion of the Kelvin condition on a lattice of raised sources, by direct
// lattice sums, against the same symbol summed by Poisson's formula from the exact Fourier
// transform of the kernel (a different route to the same number), and the behaviour
// method.md sec. 7 describes: one spacing aliases the wave, 1.5-2 spacings carry it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "steady/discrete_dispersion.hpp"

namespace seakeep {
namespace {

// Root near 1 of D(k) = sum_n F(k + 2 pi n / dx) (Poisson summation, U = g = 1).
real poisson_root(const std::function<real(real)>& symbol) {
  real lo = 0.5, hi = 1.5;
  // The exact symbol has one sign change in (0.5, 1.5) for the heights tested.
  for (int it = 0; it < 80; ++it) {
    const real mid = 0.5 * (lo + hi);
    ((symbol(lo) < 0) == (symbol(mid) < 0) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// 2-D: G = ln(r)/(2 pi) at height h: F(kappa) = (|kappa| - 1) exp(-|kappa| h) / 2.
real poisson_2d(real points_per_wavelength, real height_over_spacing) {
  const real dx = 2 * pi / points_per_wavelength, h = height_over_spacing * dx;
  return poisson_root([&](real k) {
    real sum = 0;
    for (int n = -50; n <= 50; ++n) {
      const real kappa = std::abs(k + 2 * pi * n / dx);
      sum += (kappa - 1) * std::exp(-kappa * h) / 2;
    }
    return sum;
  });
}

// 3-D: G = 1/(4 pi r), a plane wave along x on a square lattice:
// F(kx, ky) = (1 - kx^2 / |kappa|) exp(-|kappa| h) / 2.
real poisson_3d(real points_per_wavelength, real height_over_spacing) {
  const real dx = 2 * pi / points_per_wavelength, h = height_over_spacing * dx;
  return poisson_root([&](real k) {
    real sum = 0;
    for (int n = -30; n <= 30; ++n)
      for (int m = -30; m <= 30; ++m) {
        const real kx = k + 2 * pi * n / dx, ky = 2 * pi * m / dx;
        const real kappa = std::hypot(kx, ky);
        sum += (1 - kx * kx / kappa) * std::exp(-kappa * h) / 2;
      }
    return sum;
  });
}

TEST(DiscreteDispersion, LatticeSumsAgreeWithPoissonSummation) {
  for (real ppw : {12.0, 20.0})
    for (real height : {1.0, 1.5, 2.0}) {
      const real lattice_2d = discrete_kelvin_wavenumber_2d(ppw, height);
      const real lattice_3d = discrete_kelvin_wavenumber_3d(ppw, height);
      std::printf("%g points per wavelength, sources %.1f spacings up: k*/k0 2-D %.5f (Poisson %.5f), "
                  "3-D %.5f (Poisson %.5f)\n",
                  ppw, height, lattice_2d, poisson_2d(ppw, height), lattice_3d, poisson_3d(ppw, height));
      EXPECT_NEAR(lattice_2d, poisson_2d(ppw, height), 2e-5);
      EXPECT_NEAR(lattice_3d, poisson_3d(ppw, height), 2e-5);
    }
}

TEST(DiscreteDispersion, RaisedSourcesCarryTheKelvinWave) {
  // 1.5 to 2 spacings: within 1 % of g/U^2 from 12 to 30 points per wavelength.
  for (real ppw : {12.0, 30.0}) {
    EXPECT_NEAR(discrete_kelvin_wavenumber_3d(ppw, 1.5), 1.0, 0.01) << ppw;
    EXPECT_NEAR(discrete_kelvin_wavenumber_3d(ppw, 2.0), 1.0, 0.001) << ppw;
  }
  // One spacing: about 10 % too long a wave at 20 points, worse when refined.
  const real one_20 = discrete_kelvin_wavenumber_3d(20, 1.0), one_30 = discrete_kelvin_wavenumber_3d(30, 1.0);
  EXPECT_LT(one_20, 0.92);
  EXPECT_LT(one_30, one_20);
  // Half a spacing: no wave at all.
  EXPECT_TRUE(std::isnan(discrete_kelvin_wavenumber_2d(20, 0.5)));
  EXPECT_TRUE(std::isnan(discrete_kelvin_wavenumber_3d(20, 0.5)));
}

// The divergent waves. A Kelvin wave whose wavevector makes the angle theta with x has
// k = k0 / cos^2 theta. The library's symbol (Poisson's formula) against a direct lattice sum
// of the kernel U^2 G_xx + g G_z over the square grid, for an oblique plane wave: the root of
// each in a bracket, by bisection.
real real_space_oblique_symbol(real kx, real ky, real dx, real h) {
  const int m = 200;  // the kernel falls off like 1/r^3; the oscillation does the rest
  real sum = 0;
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j) {
      const real x = i * dx, y = j * dx, r2 = x * x + y * y + h * h, r = std::sqrt(r2);
      const real kernel = (3 * x * x / (r2 * r2 * r) - 1 / (r2 * r) + h / (r2 * r)) / (4 * pi);
      sum += kernel * std::cos(kx * x + ky * y);
    }
  return sum;
}

real bisect(const std::function<real(real)>& f, real lo, real hi) {
  for (int it = 0; it < 40; ++it) {
    const real mid = 0.5 * (lo + hi);
    ((f(lo) < 0) == (f(mid) < 0) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(DiscreteDispersion, ObliqueSymbolAgreesWithRealSpaceSum) {
  // Along x the Poisson symbol's root is the real-space one of discrete_kelvin_wavenumber_3d.
  for (real ppw : {15.0, 30.0})
    for (real height : {1.5, 2.0})
      EXPECT_NEAR(discrete_kelvin_wavenumber_oblique(ppw, height, 0), discrete_kelvin_wavenumber_3d(ppw, height), 2e-5);
  for (const real deg : {45.0, 70.0}) {
    const real ppw = 33, height = 1.5, theta = deg * pi / 180;
    const real dx = 2 * pi / ppw, h = height * dx, c = std::cos(theta), s = std::sin(theta), exact = 1 / (c * c);
    const real poisson = discrete_kelvin_wavenumber_oblique(ppw, height, theta);
    const real direct =
        bisect([&](real k) { return real_space_oblique_symbol(k * c, k * s, dx, h); }, (poisson - 0.02) * exact,
               (poisson + 0.02) * exact) / exact;
    std::printf("oblique Kelvin wave, %.0f deg, %g cells per Kelvin wavelength, sources %.1f spacings up: "
                "k*/k %.5f (Poisson), %.5f (real-space sum)\n", deg, ppw, height, poisson, direct);
    EXPECT_NEAR(poisson, direct, 2e-4);
  }
}

TEST(DiscreteDispersion, DivergentWavesNeedTwoSpacingsOnFineGrids) {
  // k*/k of the Kelvin waves at angle theta, and the worst over the waves with at least 8
  // cells per wavelength (the pre-solve check's measure).
  const std::vector<real> angles = {0, 30, 45, 60, 70, 75};
  for (const real height : {1.5, 2.0})
    for (const real ppw : {15.0, 20.0, 25.0, 33.0, 40.0}) {
      std::printf("sources %.1f spacings up, %2.0f cells per Kelvin wavelength: k*/k", height, ppw);
      for (const real deg : angles) {
        const real cells = ppw * std::pow(std::cos(deg * pi / 180), 2);
        if (cells < 4) continue;  // beyond what the grid carries at all
        std::printf("  %2.0f deg (%.1f cells) %.4f", deg, cells, discrete_kelvin_wavenumber_oblique(ppw, height, deg * pi / 180));
      }
      const ObliqueDispersionError e = worst_resolved_kelvin_wave(ppw, height, 8);
      std::printf("; worst with 8+ cells (to %.0f deg) %.2f %% at %.0f deg\n", e.largest_theta_rad * 180 / pi,
                  100 * e.worst_relative_error, e.at_theta_rad * 180 / pi);
      if (height == 2.0) {
        EXPECT_LT(e.worst_relative_error, 0.01) << ppw;
      }
    }
  // The default (15 cells, 1.5 spacings) carries every wave it resolves within method.md's
  // 1 %; on fine grids 1.5 spacings do not.
  EXPECT_LT(worst_resolved_kelvin_wave(15, 1.5, 8).worst_relative_error, 0.01);
  EXPECT_GT(worst_resolved_kelvin_wave(33, 1.5, 8).worst_relative_error, 0.01);
}

}  // namespace
}  // namespace seakeep
