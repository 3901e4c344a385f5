#pragma once
// The projection of 3D geometry to 2D by dropping the dominant axis of a
// normal, in floating point: the one used by the ray tests under test, the
// plugin host and the pictures. (The exact oracle projects exact points.)
#include <cmath>
#include <span>
#include <vector>

#include "geom/fp_lane.h"
#include "geom/types.h"

namespace polyaudit {
inline namespace POLYAUDIT_FP_LANE {

/// Index (0, 1, 2 for x, y, z) of the largest |component| of n; ties go to the lower axis.
template <class T>
int dominant_axis(Vec3<T> n) {
  const T ax = std::fabs(n.x), ay = std::fabs(n.y), az = std::fabs(n.z);
  if (ax >= ay && ax >= az) return 0;
  return ay >= az ? 1 : 2;
}

/// Drops coordinate `axis` of p, keeping the other two in cyclic order.
template <class T>
Vec2<T> drop_axis(Vec3<T> p, int axis) {
  if (axis == 0) return {p.y, p.z};
  if (axis == 1) return {p.z, p.x};
  return {p.x, p.y};
}

/// Projects a polygon by dropping `axis`, into out (reused scratch space).
template <class T>
void project_polygon(std::span<const Vec3<T>> poly, int axis, std::vector<Vec2<T>>& out) {
  out.resize(poly.size());
  for (std::size_t i = 0; i < poly.size(); ++i) out[i] = drop_axis(poly[i], axis);
}

/// The dominant axis of the triangle's normal (b - a) x (c - a).
template <class T>
int triangle_axis(Vec3<T> a, Vec3<T> b, Vec3<T> c) {
  return dominant_axis(cross(b - a, c - a));
}

/// The dominant axis of a polygon's first non-degenerate fan normal
/// (v1 - v0) x (vi - v0); z when every one is zero.
template <class T>
int polygon_axis(std::span<const Vec3<T>> poly) {
  for (std::size_t i = 2; i < poly.size(); ++i) {
    const Vec3<T> n = cross(poly[1] - poly[0], poly[i] - poly[0]);
    if (!(n == Vec3<T>{0, 0, 0})) return dominant_axis(n);
  }
  return 2;
}

}  // namespace POLYAUDIT_FP_LANE
}  // namespace polyaudit
