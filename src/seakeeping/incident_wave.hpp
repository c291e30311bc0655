#pragma once
// The incident regular wave in deep water (method.md sec. 4.2), z up, time factor
// exp(+i omega_e t) in the steady frame.
#include <utility>

#include "core/types.hpp"

namespace seakeep {

/// A wave of unit amplitude travelling in direction (cos mu, sin mu):
///   phi_w = (i g / omega) exp(k z) exp(-i k (x cos mu + y sin mu)),
///   zeta_w = exp(-i k (x cos mu + y sin mu)), k = omega^2 / g.
/// omega is the wave frequency in the earth frame; omega_e = omega - k U cos mu.
struct IncidentWave {
  real omega_rad_s = 0;
  real heading_rad = 0;
  real g = 9.81;

  real wavenumber() const { return omega_rad_s * omega_rad_s / g; }
  real encounter_frequency(real speed_m_s) const;

  /// Part of the wave: `full`, or its y-even or y-odd half (cos and -i sin of k y sin mu),
  /// which the symmetric and antisymmetric problems carry (method.md sec. 4.5).
  enum class Part { full, even_in_y, odd_in_y };

  complex elevation(const Vec3& x, Part part = Part::full) const;
  complex potential(const Vec3& x, Part part = Part::full) const;
  Eigen::Vector3cd gradient(const Vec3& x, Part part = Part::full) const;
  Eigen::Matrix3cd hessian(const Vec3& x, Part part = Part::full) const;

 private:
  /// exp(-i k (x cos mu + y sin mu)) or its even / odd part in y, and its y-derivative.
  std::pair<complex, complex> phase_and_y_derivative(const Vec3& x, Part part) const;
};

}  // namespace seakeep
