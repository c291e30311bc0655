#include "seakeeping/steady_pressure_gradient_load.hpp"

#include "seakeeping/rigid_body_modes.hpp"

namespace seakeep {
namespace {

/// s_j . a_g at x for the six unit modes: translations e_j, rotations e_j x x
/// ((e x x) . a = e . (x x a)).
Vec6 displacement_along_acceleration(const Vec3& x, const Vec3& a) {
  Vec6 s;
  s << a, x.cross(a);
  return s;
}

/// rho int (s_j . a_g) N_k dS over one flat triangle, N = (n, x cross n): both factors
/// are linear in x, so the edge-midpoint rule is exact. The triangle's own normal (not
/// its panel's, which differs on a warped quadrilateral) keeps the integrals those of one
/// closed surface with the waterplane, as the hydrostatics takes them.
void add_triangle(Mat6& r, const std::array<Vec3, 3>& t, const Vec3& panel_normal, const Vec3& a, real rho) {
  Vec3 area_vector = 0.5 * (t[1] - t[0]).cross(t[2] - t[0]);
  const real area = area_vector.norm();
  if (area <= 0) return;
  if (area_vector.dot(panel_normal) < 0) area_vector = -area_vector;
  const Vec3 n = area_vector / area;
  for (int e = 0; e < 3; ++e) {
    const Vec3 x = 0.5 * (t[size_t(e)] + t[size_t((e + 1) % 3)]);
    r += (rho * area / 3) * generalised_normal(x, n) * displacement_along_acceleration(x, a).transpose();
  }
}

Mat6 load_of_acceleration(const UnsteadyDomain& d, real g) {
  Mat6 r = Mat6::Zero();
  for (Index i = 0; i < d.hull.panel_count(); ++i) {
    const Vec3& n = d.hull.normals()[size_t(i)];
    const Vec3 a = steady_acceleration_minus_gravity(d.hull_flow[size_t(i)], g);
    for (const auto& t : d.hull.triangles(i)) {
      add_triangle(r, t, n, a, d.rho);
      if (d.half_domain)
        add_triangle(r, {mirrored_in_y(t[0]), mirrored_in_y(t[2]), mirrored_in_y(t[1])}, mirrored_in_y(n),
                     mirrored_in_y(a), d.rho);
    }
  }
  return r;
}

}  // namespace

Vec3 steady_acceleration_minus_gravity(const HullBaseFlow& base, real g) {
  return base.hessian * base.velocity + Vec3(0, 0, g);
}

Mat6 steady_pressure_gradient_load(const UnsteadyDomain& d) { return load_of_acceleration(d, d.g); }

Mat6 steady_convective_acceleration_load(const UnsteadyDomain& d) { return load_of_acceleration(d, 0.0); }

}  // namespace seakeep
