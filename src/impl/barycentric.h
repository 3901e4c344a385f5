#pragma once
// The lecture's barycentric test for triangles (Cramer's rule on
// [A B C; 1 1 1] lambda = [P; 1]): lambda_1 = D(PBC)/D(ABC),
// lambda_2 = D(APC)/D(ABC), lambda_3 = D(ABP)/D(ABC), D the signed area.
// The slide prints lambda_1 = D(BPC)/D(ABC) and lambda_3 = D(APB)/D(ABC):
// swapping two points flips a signed area, so as printed they have the wrong
// sign (P = A gives lambda_1 = -1). Cramer's rule puts P in the place of the
// vertex whose weight it computes, which is what is implemented here.
#include <array>
#include <optional>

#include "geom/answer.h"
#include "geom/types.h"
#include "impl/lane.h"

namespace polyaudit::impl {
inline namespace POLYAUDIT_FP_LANE {

/// Barycentric coordinates of p in triangle (a, b, c) by Cramer's rule, with
/// twice the signed areas (the 1/2 cancels). nullopt when D(ABC) rounds to 0.
template <class T>
std::optional<std::array<T, 3>> barycentric_coordinates(Vec2<T> a, Vec2<T> b, Vec2<T> c, Vec2<T> p) {
  const T abc = cross(b - a, c - a);
  if (abc == 0) return std::nullopt;
  return std::array<T, 3>{cross(b - p, c - p) / abc, cross(p - a, c - a) / abc, cross(b - a, p - a) / abc};
}

/// Barycentric coordinates in 3D, areas signed by the triangle normal
/// n = (b - a) x (c - a): lambda_1 = n . ((b - p) x (c - p)) / (n . n), etc.
/// For p off the plane these are the coordinates of its orthogonal projection.
template <class T>
std::optional<std::array<T, 3>> barycentric_coordinates_3d(Vec3<T> a, Vec3<T> b, Vec3<T> c, Vec3<T> p) {
  const Vec3<T> n = cross(b - a, c - a);
  const T nn = dot(n, n);
  if (nn == 0) return std::nullopt;
  return std::array<T, 3>{dot(n, cross(b - p, c - p)) / nn, dot(n, cross(p - a, c - a)) / nn,
                          dot(n, cross(b - a, p - a)) / nn};
}

/// The lecture's inside test: inside iff all lambda >= 0.
/// Boundary convention: closed. A degenerate triangle (D(ABC) = 0) is outside.
template <class T>
Side barycentric_inside(Vec2<T> a, Vec2<T> b, Vec2<T> c, Vec2<T> p) {
  const auto l = barycentric_coordinates(a, b, c, p);
  if (!l) return Side::outside;
  return (*l)[0] >= 0 && (*l)[1] >= 0 && (*l)[2] >= 0 ? Side::inside : Side::outside;
}

}  // namespace POLYAUDIT_FP_LANE
}  // namespace polyaudit::impl
