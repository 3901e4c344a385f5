#pragma once
// Point in polyhedron: a point against a closed triangle mesh (case.h: every
// edge used as often in each direction), the lecture's "winding number can be
// done in 3D" and the crossing tests of common practice, each rounded in T.
// Faces are counterclockwise seen from outside; a mesh mirrored by its map is
// clockwise, and its winding number inside is -1 (the nonzero rule covers it).
#include <cmath>
#include <numbers>
#include <span>
#include <vector>

#include "geom/answer.h"
#include "geom/types.h"
#include "impl/lane.h"

namespace polyaudit::impl {
inline namespace POLYAUDIT_FP_LANE {

/// Crossing parity along +x, as trimesh's `contains` and most ray-cast
/// inside tests do: a ray/triangle test per face (Moller-Trumbore's
/// determinants with d = +x, closed triangles), the hits at t > 0 counted,
/// inside iff odd. A ray through an edge or a vertex hits every face there,
/// so it counts 2 or 3 where the surface is crossed once.
/// Boundary convention: none (a point on the surface is undefined, as trimesh says).
/// Fill rule: even-odd.
template <class T>
Side polyhedron_crossing_parity(std::span<const Vec3<T>> v, std::span<const Face> faces, Vec3<T> q) {
  const Vec3<T> d{T(1), T(0), T(0)};
  bool odd = false;
  for (const Face& f : faces) {
    const Vec3<T> a = v[f[0]], e1 = v[f[1]] - a, e2 = v[f[2]] - a;
    const Vec3<T> p = cross(d, e2);
    const T det = dot(e1, p);
    if (det == 0) continue;
    const Vec3<T> s = q - a;
    const T u = dot(s, p) / det;
    if (u < 0 || u > 1) continue;
    const Vec3<T> r = cross(s, e1);
    const T w = dot(d, r) / det;
    if (w < 0 || u + w > 1) continue;
    if (dot(e2, r) / det > 0) odd = !odd;
  }
  return odd ? Side::inside : Side::outside;
}

/// The sign of the yz-orientation of (u, v, q) with q moved by (0, e, e^2)
/// for an infinitesimal e: the tie rule that makes every point of the
/// projection lie inside exactly the triangles it is counted in.
template <class T>
int perturbed_yz_side(Vec3<T> u, Vec3<T> v, Vec3<T> q) {
  const T o = (v.y - u.y) * (q.z - u.z) - (v.z - u.z) * (q.y - u.y);
  if (o != 0) return o > 0 ? 1 : -1;
  if (v.z != u.z) return v.z < u.z ? 1 : -1;  // the e term: -(v.z - u.z) e
  if (v.y != u.y) return v.y > u.y ? 1 : -1;  // the e^2 term: (v.y - u.y) e^2
  return 0;
}

/// The signed crossing count along +x with a half-open tie rule: a face is
/// crossed when q's yz-projection, moved by (0, e, e^2), lies inside its
/// projection and the plane is strictly beyond q in x; it counts the sign of
/// its normal's x. Evaluated exactly this is the winding number at q moved
/// by (d, e, e^2), d >> e: every point of a shared face belongs to exactly
/// one of the solids that share it.
/// Boundary convention: half-open. Fill rule: nonzero.
template <class T>
long polyhedron_crossing_signed(std::span<const Vec3<T>> v, std::span<const Face> faces, Vec3<T> q) {
  long winding = 0;
  for (const Face& f : faces) {
    const Vec3<T> a = v[f[0]], b = v[f[1]], c = v[f[2]];
    const int s = perturbed_yz_side(a, b, q);
    if (s == 0 || perturbed_yz_side(b, c, q) != s || perturbed_yz_side(c, a, q) != s) continue;
    const T offset = dot(cross(b - a, c - a), q - a);  // n . (q - a): the plane is beyond q iff it has sign -s
    if (offset != 0 && (offset > 0) != (s > 0)) winding += s;
  }
  return winding;
}

/// The solid angle of triangle (a, b, c) seen from the origin, by van
/// Oosterom and Strackee, "The solid angle of a plane triangle" (IEEE Trans.
/// Biomed. Eng. 30(2), 1983): tan(omega / 2) = a . (b x c) / (|a||b||c| +
/// (a . b)|c| + (a . c)|b| + (b . c)|a|).
template <class T>
T solid_angle(Vec3<T> a, Vec3<T> b, Vec3<T> c) {
  using std::atan2, std::sqrt;
  const T la = sqrt(dot(a, a)), lb = sqrt(dot(b, b)), lc = sqrt(dot(c, c));
  const T num = dot(a, cross(b, c));
  const T den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
  return T(2) * atan2(num, den);
}

/// The winding number as the faces' solid angles summed, over 4 pi: inside
/// iff it rounds away from 0 (|sum| > 2 pi).
/// Boundary convention: none (on a face the sum is 2 pi, the threshold itself).
/// Fill rule: nonzero.
template <class T>
Side polyhedron_solid_angle(std::span<const Vec3<T>> v, std::span<const Face> faces, Vec3<T> q) {
  T sum = 0;
  for (const Face& f : faces) sum += solid_angle(v[f[0]] - q, v[f[1]] - q, v[f[2]] - q);
  using std::fabs;
  return fabs(sum) > T(2 * std::numbers::pi) ? Side::inside : Side::outside;
}

/// The generalized winding number of Jacobson, Kavan and Sorkine-Hornung,
/// "Robust Inside-Outside Segmentation using Generalized Winding Numbers"
/// (SIGGRAPH 2013): w(q) = sum of omega_f / (4 pi) over the faces, each
/// face's share accumulated as libigl does, and inside iff w >= 1/2 (in
/// magnitude). On a closed mesh w is the winding number.
/// Boundary convention: none (w = 1/2 on a face). Fill rule: nonzero.
template <class T>
Side polyhedron_generalized_winding(std::span<const Vec3<T>> v, std::span<const Face> faces, Vec3<T> q) {
  const T four_pi = T(4 * std::numbers::pi);
  T w = 0;
  for (const Face& f : faces) w += solid_angle(v[f[0]] - q, v[f[1]] - q, v[f[2]] - q) / four_pi;
  using std::fabs;
  return fabs(w) >= T(0.5) ? Side::inside : Side::outside;
}

}  // namespace POLYAUDIT_FP_LANE
}  // namespace polyaudit::impl
