#pragma once
// The lecture's ray/plane intersection and the projection of a 3D polygon to
// 2D by dropping the dominant axis of its normal.
#include <cmath>
#include <optional>
#include <span>
#include <vector>

#include "polyaudit/geom/types.h"
#include "polyaudit/impl/lane.h"

namespace polyaudit::impl {
inline namespace POLYAUDIT_FP_LANE {

/// The plane n . x = k of a polygon, from its first three vertices.
template <class T>
struct Plane {
  Vec3<T> n;
  T k;
};

template <class T>
Plane<T> polygon_plane(std::span<const Vec3<T>> poly) {
  const Vec3<T> n = cross(poly[1] - poly[0], poly[2] - poly[0]);
  return {n, dot(n, poly[0])};
}

/// Where the ray meets the plane, with its parameter t.
template <class T>
struct PlaneHit {
  T t;
  Vec3<T> point;
};

/// Ray/plane intersection exactly as the lecture writes it: the ray meets the
/// plane iff n . d != 0; then t = (k - n . p0) / (n . d) and p = p0 + t d.
/// nullopt when parallel or when t < 0 (behind the origin; t = 0 is a hit).
template <class T>
std::optional<PlaneHit<T>> ray_plane_intersect(const Plane<T>& pl, Vec3<T> p0, Vec3<T> d) {
  const T nd = dot(pl.n, d);
  if (!(nd != 0)) return std::nullopt;
  const T t = (pl.k - dot(pl.n, p0)) / nd;
  if (t < 0) return std::nullopt;
  return PlaneHit<T>{t, p0 + t * d};
}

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

}  // namespace POLYAUDIT_FP_LANE
}  // namespace polyaudit::impl
