#pragma once
// The lecture's half-space test for convex polygons: "a point p is inside a
// polygon if it is in the negative half-space of all the line segments".
#include <span>

#include "geom/answer.h"
#include "geom/types.h"
#include "impl/lane.h"

namespace polyaudit::impl {
inline namespace POLYAUDIT_FP_LANE {

/// Half-space test in either orientation: with s_i = cross(v_{i+1} - v_i, q - v_i),
/// inside iff no s_i is negative or no s_i is positive (so clockwise and
/// anticlockwise polygons both work).
/// Boundary convention: closed (s_i = 0 counts as inside the half-space).
/// Only meaningful on convex polygons.
template <class T>
Side halfspace_convex(std::span<const Vec2<T>> poly, Vec2<T> q) {
  bool any_negative = false, any_positive = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2<T> a = poly[i], b = poly[(i + 1) % n];
    const T s = cross(b - a, q - a);
    any_negative |= s < 0;
    any_positive |= s > 0;
  }
  return any_negative && any_positive ? Side::outside : Side::inside;
}

}  // namespace POLYAUDIT_FP_LANE
}  // namespace polyaudit::impl
