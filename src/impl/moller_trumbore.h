#pragma once
// Moller and Trumbore, "Fast, Minimum Storage Ray/Triangle Intersection",
// Journal of Graphics Tools 2(1), 1997. Non-culling variant.
#include <optional>

#include "geom/types.h"
#include "impl/lane.h"

namespace polyaudit::impl {
inline namespace POLYAUDIT_FP_LANE {

/// Ray/triangle intersection by solving o + t d = (1-u-v) v0 + u v1 + v v2 with
/// Cramer's rule in scalar triple products. Returns t on a hit.
/// Boundary convention: closed (u, v >= 0, u + v <= 1).
/// t convention: t >= 0 is a hit, t = 0 included (t range [0, inf)).
/// The paper rejects |det| < EPSILON = 1e-6, a tolerance with no derivation and
/// no scale; here the parallel test is det == 0, to show what rounding alone does.
template <class T>
std::optional<T> moller_trumbore(Vec3<T> v0, Vec3<T> v1, Vec3<T> v2, Vec3<T> o, Vec3<T> d) {
  const Vec3<T> e1 = v1 - v0, e2 = v2 - v0;
  const Vec3<T> pvec = cross(d, e2);
  const T det = dot(e1, pvec);
  if (det == 0) return std::nullopt;
  const T inv_det = T(1) / det;
  const Vec3<T> tvec = o - v0;
  const T u = dot(tvec, pvec) * inv_det;
  if (u < 0 || u > 1) return std::nullopt;
  const Vec3<T> qvec = cross(tvec, e1);
  const T v = dot(d, qvec) * inv_det;
  if (v < 0 || u + v > 1) return std::nullopt;
  const T t = dot(e2, qvec) * inv_det;
  if (t < 0) return std::nullopt;
  return t;
}

}  // namespace POLYAUDIT_FP_LANE
}  // namespace polyaudit::impl
