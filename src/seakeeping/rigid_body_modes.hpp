#pragma once
// The six rigid-body modes (surge, sway, heave, roll, pitch, yaw) at a hull point, and
// the mirror image in y that the half-domain integrals add for the other side.
#include "core/types.hpp"

namespace seakeep {

/// (n, x cross n): the generalised normal n_1..n_6 of method.md sec. 2.
inline Vec6 generalised_normal(const Vec3& x, const Vec3& n) {
  Vec6 g;
  g << n, x.cross(n);
  return g;
}

/// A point or vector mirrored in the plane y = 0.
inline Vec3 mirrored_in_y(const Vec3& v) { return {v.x(), -v.y(), v.z()}; }

}  // namespace seakeep
