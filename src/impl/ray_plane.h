#pragma once
// The lecture's ray/plane intersection (the projection to 2D that follows it
// is geom/project.h).
#include <cmath>
#include <optional>
#include <span>
#include <vector>

#include "geom/project.h"
#include "geom/types.h"
#include "impl/lane.h"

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
/// nullopt when parallel or when t < 0 (behind the origin).
/// t convention of every test built on it: t = 0 is a hit (t range [0, inf)).
template <class T>
std::optional<PlaneHit<T>> ray_plane_intersect(const Plane<T>& pl, Vec3<T> p0, Vec3<T> d) {
  const T nd = dot(pl.n, d);
  if (!(nd != 0)) return std::nullopt;
  const T t = (pl.k - dot(pl.n, p0)) / nd;
  if (t < 0) return std::nullopt;
  return PlaneHit<T>{t, p0 + t * d};
}

}  // namespace POLYAUDIT_FP_LANE
}  // namespace polyaudit::impl
