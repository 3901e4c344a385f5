#pragma once
// The lecture's winding number test: "sum the angles subtended by the
// vertices. If sum is zero, then outside. If sum is +/-2 pi, inside", with
// +/-4 pi, +/-6 pi for non-simple polygons.
#include <cmath>
#include <numbers>
#include <span>

#include "geom/types.h"
#include "impl/lane.h"

namespace polyaudit::impl {
inline namespace POLYAUDIT_FP_LANE {

/// Winding number in 2D by summed subtended angles: sum over edges of
/// atan2(cross(a, b), dot(a, b)), a = v_i - q, b = v_{i+1} - q, divided by 2 pi
/// and rounded to the nearest integer.
/// Boundary convention: any. On an edge the edge's angle is +pi or -pi
/// depending on the sign of a rounded zero; on a vertex atan2(0, 0) = 0.
template <class T>
long winding_number_angles(std::span<const Vec2<T>> poly, Vec2<T> q) {
  T sum = 0;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2<T> a = poly[i] - q, b = poly[(i + 1) % n] - q;
    sum += std::atan2(cross(a, b), a.x * b.x + a.y * b.y);
  }
  return std::lround(sum / (2 * std::numbers::pi_v<T>));
}

/// Winding number in 3D, with the angles between the vectors from p to
/// consecutive vertices, signed by the polygon normal nrm:
/// sum of atan2(nrm . (a x b), |nrm| (a . b)) over edges, divided by 2 pi, rounded.
/// Boundary convention: any (as in 2D).
template <class T>
long winding_number_angles_3d(std::span<const Vec3<T>> poly, Vec3<T> p, Vec3<T> nrm) {
  T sum = 0;
  const T len = std::sqrt(dot(nrm, nrm));
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3<T> a = poly[i] - p, b = poly[(i + 1) % n] - p;
    sum += std::atan2(dot(nrm, cross(a, b)), len * dot(a, b));
  }
  return std::lround(sum / (2 * std::numbers::pi_v<T>));
}

}  // namespace POLYAUDIT_FP_LANE
}  // namespace polyaudit::impl
