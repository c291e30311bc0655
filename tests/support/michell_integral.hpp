#pragma once
// Michell's thin-ship wave resistance of the classic Wigley hull, by its own quadrature: an
// independent reference for the steady solver's thin-hull limit. Header-only, tests only.
//
// Hull (one side; the other is its mirror image):
//   y = Y(x, z) = (B/2) (1 - (2x/L)^2) (1 - (z/T)^2),   -L/2 <= x <= L/2,   -T <= z <= 0.
//
// Michell's integral, deep water, k0 = g/U^2 (Wehausen 1973 "The wave resistance of ships",
// Adv. Appl. Mech. 13, eq. for the thin ship y = +-f(x, z); Tuck 1989 J. Austral. Math. Soc. B 30):
//   R_w = (4 rho g^2 / (pi U^2)) * int_1^inf lambda^2 / sqrt(lambda^2 - 1) |F(lambda)|^2 dlambda,
//   F(lambda) = P + iQ = int int Y_x(x, z) exp(k0 lambda^2 z) exp(i k0 lambda x) dx dz.
// The constant follows from Havelock's resistance of a point source of flux m at depth f,
//   R = (rho k0^2 m^2 / pi) int_0^{pi/2} exp(-2 k0 f sec^2 th) sec^3 th dth,
// superposed over the centre-plane sheet whose flux density is the jump of the normal velocity
// across it, 2 U Y_x; then |sum|^2 carries (2U)^2 = 4U^2, k0^2 U^2 = g^2/U^2, and lambda = sec th
// turns sec^3 th dth into lambda^2 dlambda / sqrt(lambda^2 - 1). The tests check it numerically
// against three independent codes, one of them through its dimensional force in newtons, so no
// wetted-surface convention can hide a factor.
//
// For this hull F factorises exactly, F = X(k0 lambda) Z(k0 lambda^2), with
//   X(k) = int Y_x e^{ikx} dx / (1 - zeta^2) = -(8 i B / L^2) (sin ka - ka cos ka) / k^2,  a = L/2,
//   Z(kappa) = int_{-T}^0 (1 - (z/T)^2) e^{kappa z} dz = T J(kappa T),
//   J(s) = (1 - e^{-s})/s - (2 - e^{-s}(s^2 + 2s + 2))/s^3   (series for small s).
// The lambda integral: lambda = cosh t on the first panel removes the 1/sqrt(lambda^2 - 1)
// singularity; beyond it, Gauss-Legendre panels each no wider than a fraction of the half
// period pi/(k0 a) of |X|^2. The integrand does NOT decay exponentially: the waterline, where
// the hull slope is finite, makes Z ~ 1/(k0 lambda^2), so the integrand falls only like
// lambda^-5. The upper limit is therefore chosen from a rigorous bound of the tail,
//   |X| <= (8B/L^2)(1/k^2 + a/k),  |Z| <= 1/(k0 lambda^2),  lambda^2/sqrt(lambda^2-1) <= 2 lambda/sqrt 3,
// so tail(Lambda) <= (2/sqrt 3)(8 B a / (L^2 k0^2))^2 (1 + 1/(k0 a Lambda))^2 Lambda^-4 / 4, and
// the march stops once that bound is below `tail_tolerance` times the integral so far.
//
// Cw = R_w / (0.5 rho U^2 S), S = wetted surface of both sides to z = 0, computed here by its
// own tensor Gauss-Legendre quadrature of sqrt(1 + Y_x^2 + Y_z^2). Lengths are scaled by L.
#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

#include "core/gauss_legendre.hpp"
#include "core/types.hpp"

namespace seakeep::testing {

struct MichellOptions {
  int points_per_panel = 16;            ///< Gauss-Legendre order on each lambda panel
  int panels_per_half_period = 2;       ///< panels per half period pi/(k0 L/2) of |X|^2
  real max_panel_width = 0.25;          ///< cap on the lambda panel width (high Froude numbers)
  real tail_tolerance = 1e-10;          ///< relative bound on the neglected tail beyond Lambda
  real max_lambda = 1e7;                ///< safety stop; exceeding it throws
  int surface_order = 96;               ///< Gauss-Legendre order per direction for S
};

struct MichellResult {
  real cw = 0;                  ///< R_w / (0.5 rho U^2 S)
  real rw_nondimensional = 0;   ///< R_w / (rho g L^3)
  real wetted_surface = 0;      ///< S / L^2, both sides, to z = 0
  real lambda_max = 0;          ///< upper limit actually used
  real tail_bound = 0;          ///< bound on the neglected tail, relative to the integral
  long evaluations = 0;         ///< integrand evaluations in the lambda quadrature
};

namespace michell_detail {

/// int_0^1 (1 - u^2) e^{-s u} du, s >= 0.
inline real depth_factor(real s) {
  if (s < 2.0) {
    // sum_n (-s)^n / n! * 2 / ((n + 1)(n + 3)); |terms| fall below 1e-18 of 2/3 well before n = 40.
    real term = 1, sum = 0;
    for (int n = 0; n < 60; ++n) {
      sum += term * 2.0 / ((n + 1.0) * (n + 3.0));
      term *= -s / (n + 1.0);
      if (std::abs(term) < 1e-20) break;
    }
    return sum;
  }
  const real e = std::exp(-s);
  return -std::expm1(-s) / s - (2 - e * (s * s + 2 * s + 2)) / (s * s * s);
}

/// int_0^1 v sin(q v) dv = (sin q - q cos q) / q^2 (series for small q, where that cancels).
inline real length_factor(real q) {
  if (std::abs(q) < 0.05) {
    const real q2 = q * q;
    return q * (1.0 / 3 - q2 / 30 + q2 * q2 / 840 - q2 * q2 * q2 / 45360);
  }
  return (std::sin(q) - q * std::cos(q)) / (q * q);
}

}  // namespace michell_detail

/// |F(lambda)|^2 for the Wigley hull with L = 1, B = b, T = t and k0 = 1/Fn^2, in closed form.
inline real michell_amplitude_squared(real lambda, real k0, real b, real t) {
  // X(k) = -(4B/L^2) * 2i * int_0^a x sin(kx) dx = -(8iB/L^2) a^2 * length_factor(k a).
  const real a = 0.5;
  const real x_part = 8 * b * a * a * michell_detail::length_factor(k0 * lambda * a);
  const real z_part = t * michell_detail::depth_factor(k0 * lambda * lambda * t);
  const real f = x_part * z_part;
  return f * f;
}

/// F(lambda) by brute tensor Gauss-Legendre quadrature of the defining double integral, L = 1,
/// for checking the closed form: `nx` points over the length, `nz` over the depth window where
/// exp(k0 lambda^2 z) exceeds e^-60.
inline std::complex<real> michell_amplitude_by_quadrature(real lambda, real k0, real b, real t, int nx,
                                                           int nz) {
  const QuadratureRule rx = gauss_legendre(nx), rz = gauss_legendre(nz);
  const real kappa = k0 * lambda * lambda, k = k0 * lambda;
  const real depth = std::min(t, 60.0 / kappa);
  std::complex<real> sum = 0;
  for (int i = 0; i < nx; ++i) {
    const real x = 0.5 * rx.nodes[i];
    const real y_x_over_depth = -(2 * b) * (2 * x);  // Y_x / (1 - zeta^2) = (B/2)(-8x/L^2)
    const std::complex<real> phase = std::polar(1.0, k * x);
    for (int j = 0; j < nz; ++j) {
      const real z = -0.5 * depth * (1 + rz.nodes[j]);
      const real zeta = z / t;
      sum += rx.weights[i] * rz.weights[j] * y_x_over_depth * (1 - zeta * zeta) * std::exp(kappa * z) * phase;
    }
  }
  return sum * 0.5 * (0.5 * depth);
}

/// Wetted surface of both sides to z = 0, over L^2, of the Wigley hull with B/L = b, T/L = t.
inline real wigley_wetted_surface(real b, real t, int order = 96) {
  const QuadratureRule r = gauss_legendre(order);
  real sum = 0;
  for (int i = 0; i < order; ++i) {
    const real x = 0.5 * r.nodes[i], xi = 2 * x;
    for (int j = 0; j < order; ++j) {
      const real z = -0.5 * t * (1 + r.nodes[j]), zeta = z / t;
      const real y_x = 0.5 * b * (-8 * x) * (1 - zeta * zeta);
      const real y_z = 0.5 * b * (1 - xi * xi) * (-2 * z / (t * t));
      sum += r.weights[i] * r.weights[j] * std::sqrt(1 + y_x * y_x + y_z * y_z);
    }
  }
  return 2 * sum * 0.5 * (0.5 * t);
}

/// Michell's wave resistance of the classic Wigley hull; Froude number Fn = U / sqrt(g L).
inline MichellResult michell_wave_resistance(real froude, real beam_over_length, real draft_over_length,
                                             const MichellOptions& options = {}) {
  if (!(froude > 0) || !(beam_over_length > 0) || !(draft_over_length > 0))
    throw std::invalid_argument("michell_wave_resistance: Fn, B/L and T/L must be positive");
  const real k0 = 1 / (froude * froude), b = beam_over_length, t = draft_over_length, a = 0.5;
  const QuadratureRule rule = gauss_legendre(options.points_per_panel);
  const real width = std::min(options.max_panel_width, pi / (k0 * a * options.panels_per_half_period));

  MichellResult result;
  auto integrand = [&](real lambda) {
    ++result.evaluations;
    return lambda * lambda / std::sqrt(lambda * lambda - 1) * michell_amplitude_squared(lambda, k0, b, t);
  };

  // First panel [1, 1 + width] in t = acosh(lambda): dlambda / sqrt(lambda^2 - 1) = dt.
  real integral = 0;
  {
    const real t_end = std::acosh(1 + width);
    for (int i = 0; i < options.points_per_panel; ++i) {
      const real tt = 0.5 * t_end * (1 + rule.nodes[i]), lambda = std::cosh(tt);
      ++result.evaluations;
      integral += 0.5 * t_end * rule.weights[i] * lambda * lambda * michell_amplitude_squared(lambda, k0, b, t);
    }
  }
  // Then plain panels in lambda until the tail bound is small enough.
  const real tail_constant = (2 / std::sqrt(3.0)) * std::pow(8 * b * a / (k0 * k0), 2) / 4;
  auto tail_bound = [&](real lambda) {
    const real correction = 1 + 1 / (k0 * a * lambda);
    return tail_constant * correction * correction / std::pow(lambda, 4);
  };
  real lambda = 1 + width;
  while (true) {
    if (lambda >= 2 && tail_bound(lambda) <= options.tail_tolerance * integral) break;
    if (lambda > options.max_lambda)
      throw std::runtime_error("michell_wave_resistance: tail did not converge below max_lambda");
    real panel = 0;
    for (int i = 0; i < options.points_per_panel; ++i)
      panel += rule.weights[i] * integrand(lambda + 0.5 * width * (1 + rule.nodes[i]));
    integral += 0.5 * width * panel;
    lambda += width;
  }
  result.lambda_max = lambda;
  result.tail_bound = tail_bound(lambda) / integral;

  // R_w = (4 rho g^2 / (pi U^2)) I with lengths in L: R_w / (rho g L^3) = 4 k0 I / pi, and
  // Cw = R_w / (0.5 rho U^2 S) = 8 k0^2 I / (pi S).
  result.wetted_surface = wigley_wetted_surface(b, t, options.surface_order);
  result.rw_nondimensional = 4 * k0 * integral / pi;
  result.cw = 8 * k0 * k0 * integral / (pi * result.wetted_surface);
  return result;
}

/// Cw = R_w / (0.5 rho U^2 S) of the classic Wigley hull by Michell's integral.
inline real michell_wave_resistance_coefficient(real froude, real beam_over_length, real draft_over_length,
                                                const MichellOptions& options = {}) {
  return michell_wave_resistance(froude, beam_over_length, draft_over_length, options).cw;
}

}  // namespace seakeep::testing
