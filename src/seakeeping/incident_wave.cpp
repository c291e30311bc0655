#include "seakeeping/incident_wave.hpp"

#include <cmath>

namespace seakeep {

real IncidentWave::encounter_frequency(real speed_m_s) const {
  return omega_rad_s - wavenumber() * speed_m_s * std::cos(heading_rad);
}

std::pair<complex, complex> IncidentWave::phase_and_y_derivative(const Vec3& x, Part part) const {
  const real k = wavenumber(), c = std::cos(heading_rad), s = std::sin(heading_rad);
  const complex i(0, 1);
  const complex along = std::exp(-i * k * c * x.x());
  const real ky = k * s * x.y();
  switch (part) {
    case Part::even_in_y:
      return {along * std::cos(ky), along * (-k * s * std::sin(ky))};
    case Part::odd_in_y:
      return {along * (-i * std::sin(ky)), along * (-i * k * s * std::cos(ky))};
    case Part::full:
      break;
  }
  const complex p = along * std::exp(-i * ky);
  return {p, -i * k * s * p};
}

complex IncidentWave::elevation(const Vec3& x, Part part) const {
  return phase_and_y_derivative(x, part).first;
}

complex IncidentWave::potential(const Vec3& x, Part part) const {
  const complex i(0, 1);
  return i * g / omega_rad_s * std::exp(wavenumber() * x.z()) * phase_and_y_derivative(x, part).first;
}

Eigen::Vector3cd IncidentWave::gradient(const Vec3& x, Part part) const {
  const real k = wavenumber(), c = std::cos(heading_rad);
  const complex i(0, 1);
  const auto [p, py] = phase_and_y_derivative(x, part);
  const complex amplitude = i * g / omega_rad_s * std::exp(k * x.z());
  return amplitude * Eigen::Vector3cd(-i * k * c * p, py, k * p);
}

Eigen::Matrix3cd IncidentWave::hessian(const Vec3& x, Part part) const {
  const real k = wavenumber(), c = std::cos(heading_rad), s = std::sin(heading_rad);
  const complex i(0, 1);
  const auto [p, py] = phase_and_y_derivative(x, part);
  const complex amplitude = i * g / omega_rad_s * std::exp(k * x.z());
  const complex px = -i * k * c * p;
  Eigen::Matrix3cd h;
  h(0, 0) = -k * k * c * c * p;
  h(1, 1) = -k * k * s * s * p;  // both parts of cos / sin in y obey d2/dy2 = -(k s)^2
  h(2, 2) = k * k * p;
  h(0, 1) = h(1, 0) = -i * k * c * py;
  h(0, 2) = h(2, 0) = k * px;
  h(1, 2) = h(2, 1) = k * py;
  return amplitude * h;
}

}  // namespace seakeep
