#pragma once
// The lecture's infinite ray test: "draw a line from the test point to the
// outside; count +1 if you cross an edge in an anti-clockwise sense, -1 if
// clockwise" (the winding number, nonzero rule), or "just count the number of
// crossings" (parity, even-odd rule). The ray is horizontal, towards +x.
#include <span>

#include "geom/types.h"
#include "impl/lane.h"

namespace polyaudit::impl {
inline namespace POLYAUDIT_FP_LANE {

/// True when edge (a, b) crosses the ray from q towards +x, with PNPOLY's
/// tie rule: an edge spans q.y when exactly one end is strictly above it,
/// and the crossing must lie strictly right of q.
/// Source: W. R. Franklin, PNPOLY (1970s), the classic C form.
template <class T>
bool crosses_ray(Vec2<T> a, Vec2<T> b, Vec2<T> q) {
  if ((a.y > q.y) == (b.y > q.y)) return false;
  const T x_cross = (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x;
  return q.x < x_cross;
}

/// Infinite ray test, unsigned: the parity of the number of crossings.
/// Returns true for an odd count (inside under the even-odd rule).
/// Boundary convention: half-open (PNPOLY's rule), in exact arithmetic.
template <class T>
bool crossing_number_parity(std::span<const Vec2<T>> poly, Vec2<T> q) {
  bool odd = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i)
    if (crosses_ray(poly[i], poly[(i + 1) % n], q)) odd = !odd;
  return odd;
}

/// Infinite ray test, signed: +1 for an upward (anticlockwise) crossing, -1
/// for a downward one. Returns the winding number (inside iff nonzero).
/// Boundary convention: half-open, the same tie rule as the parity form.
template <class T>
long crossing_number_signed(std::span<const Vec2<T>> poly, Vec2<T> q) {
  long w = 0;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2<T> a = poly[i], b = poly[(i + 1) % n];
    if (crosses_ray(a, b, q)) w += b.y > a.y ? 1 : -1;
  }
  return w;
}

}  // namespace POLYAUDIT_FP_LANE
}  // namespace polyaudit::impl
