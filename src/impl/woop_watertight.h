#pragma once
// Woop, Benthin and Wald, "Watertight Ray/Triangle Intersection", Journal of
// Computer Graphics Techniques 2(1), 2013. Non-culling variant.
#include <cmath>
#include <optional>
#include <utility>

#include "geom/types.h"
#include "impl/lane.h"

namespace polyaudit::impl {
inline namespace POLYAUDIT_FP_LANE {

template <class T>
T axis_value(Vec3<T> v, int k) {
  return k == 0 ? v.x : (k == 1 ? v.y : v.z);
}

/// The watertight test: translate to the ray origin, permute so the ray's
/// largest |component| is z, shear so the ray is +z, then take the 2D edge
/// functions U, V, W. Returns t on a hit.
/// t convention: t = 0 is a hit (t range [0, inf)), as the sign test below says.
/// Boundary convention: closed (an edge function of 0 counts as a hit), so a
/// ray through a shared edge hits both triangles: watertight, not half-open.
/// As in the paper, a float edge function of exactly 0 is recomputed in double.
template <class T>
std::optional<T> woop_watertight(Vec3<T> v0, Vec3<T> v1, Vec3<T> v2, Vec3<T> o, Vec3<T> d) {
  // Permute the axes so that kz is the dominant direction axis, keeping winding
  const T adx = std::fabs(d.x), ady = std::fabs(d.y), adz = std::fabs(d.z);
  const int kz = adx > ady ? (adx > adz ? 0 : 2) : (ady > adz ? 1 : 2);
  int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
  if (axis_value(d, kz) < 0) std::swap(kx, ky);

  // Shear constants that turn the ray into the +z axis
  const T sx = axis_value(d, kx) / axis_value(d, kz);
  const T sy = axis_value(d, ky) / axis_value(d, kz);
  const T sz = T(1) / axis_value(d, kz);

  const Vec3<T> a = v0 - o, b = v1 - o, c = v2 - o;
  const T ax = axis_value(a, kx) - sx * axis_value(a, kz), ay = axis_value(a, ky) - sy * axis_value(a, kz);
  const T bx = axis_value(b, kx) - sx * axis_value(b, kz), by = axis_value(b, ky) - sy * axis_value(b, kz);
  const T cx = axis_value(c, kx) - sx * axis_value(c, kz), cy = axis_value(c, ky) - sy * axis_value(c, kz);

  // Scaled barycentric coordinates (2D edge functions)
  T u = cx * by - cy * bx, v = ax * cy - ay * cx, w = bx * ay - by * ax;
  if constexpr (sizeof(T) < sizeof(double)) {
    // Fall back to double precision at edges, as the paper does for float
    if (u == 0 || v == 0 || w == 0) {
      u = T(double(cx) * double(by) - double(cy) * double(bx));
      v = T(double(ax) * double(cy) - double(ay) * double(cx));
      w = T(double(bx) * double(ay) - double(by) * double(ax));
    }
  }
  if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0)) return std::nullopt;
  const T det = u + v + w;
  if (det == 0) return std::nullopt;

  // Scaled hit distance; its sign must agree with det's for t >= 0
  const T tz = u * (sz * axis_value(a, kz)) + v * (sz * axis_value(b, kz)) + w * (sz * axis_value(c, kz));
  if ((det < 0 && tz > 0) || (det > 0 && tz < 0)) return std::nullopt;
  return tz / det;
}

}  // namespace POLYAUDIT_FP_LANE
}  // namespace polyaudit::impl
