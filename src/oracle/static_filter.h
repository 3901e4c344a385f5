#pragma once
// Shewchuk's stage-A error bounds ("Adaptive Precision Floating-Point
// Arithmetic and Fast Robust Geometric Predicates", 1997), as a filter in
// front of CGAL's predicates. No CGAL here: plain doubles, branch-light.
//
// With e = 2^-53, the computed determinant differs from the exact one by at
// most (3 + 16e)e * |products| in 2D and (7 + 56e)e * permanent in 3D, *when
// no operation overflows or underflows*. The filter therefore answers only
// when every coordinate difference is 0 or has magnitude in [2^-300, 2^300]:
// then every nonzero product of two or three differences lies in
// [2^-900, 2^900], so nothing underflows or overflows, and a zero difference
// or product is exact. (A difference that rounds to 0 is exactly 0; one that
// would be subnormal is exact but falls outside the range anyway.) Outside
// the range, on inf or NaN, and whenever |det| <= bound, it says "uncertain"
// and the caller asks CGAL.
#include <cmath>

#include "geom/types.h"

namespace polyaudit::oracle {

/// The filter's verdict: the sign of the exact determinant, or uncertain.
enum class FilteredSign { negative = -1, zero_or_uncertain = 0, positive = 1 };

inline constexpr double kFilterEps = 0x1p-53;
inline constexpr double kOrient2dBound = (3.0 + 16.0 * kFilterEps) * kFilterEps;
inline constexpr double kOrient3dBound = (7.0 + 56.0 * kFilterEps) * kFilterEps;
inline constexpr double kFilterMin = 0x1p-300, kFilterMax = 0x1p300;

/// True when d is 0 or inside the filter's exponent range (false on NaN).
inline bool in_filter_range(double d) {
  const double a = std::fabs(d);
  return a == 0 || (a >= kFilterMin && a <= kFilterMax);
}

inline FilteredSign filtered_sign(double det, double magnitude, double bound) {
  const double err = bound * magnitude;
  if (det > err) return FilteredSign::positive;
  if (det < -err) return FilteredSign::negative;
  return FilteredSign::zero_or_uncertain;
}

/// The sign of det[q - p, r - p]: positive when p, q, r turn left (CGAL's
/// orientation_2), or uncertain.
inline FilteredSign filtered_orientation(Point2 p, Point2 q, Point2 r) {
  const double ax = p.x - r.x, by = q.y - r.y, ay = p.y - r.y, bx = q.x - r.x;
  if (!(in_filter_range(ax) && in_filter_range(by) && in_filter_range(ay) && in_filter_range(bx)))
    return FilteredSign::zero_or_uncertain;
  const double left = ax * by, right = ay * bx;
  return filtered_sign(left - right, std::fabs(left) + std::fabs(right), kOrient2dBound);
}

/// The sign of det[q - p, r - p, s - p] (CGAL's orientation_3), or uncertain.
inline FilteredSign filtered_orientation(Point3 p, Point3 q, Point3 r, Point3 s) {
  const double ax = q.x - p.x, ay = q.y - p.y, az = q.z - p.z;
  const double bx = r.x - p.x, by = r.y - p.y, bz = r.z - p.z;
  const double cx = s.x - p.x, cy = s.y - p.y, cz = s.z - p.z;
  for (double d : {ax, ay, az, bx, by, bz, cx, cy, cz})
    if (!in_filter_range(d)) return FilteredSign::zero_or_uncertain;
  const double bxcy = bx * cy, cxby = cx * by;
  const double cxay = cx * ay, axcy = ax * cy;
  const double axby = ax * by, bxay = bx * ay;
  const double det = az * (bxcy - cxby) + bz * (cxay - axcy) + cz * (axby - bxay);
  const double permanent = (std::fabs(bxcy) + std::fabs(cxby)) * std::fabs(az) +
                           (std::fabs(cxay) + std::fabs(axcy)) * std::fabs(bz) +
                           (std::fabs(axby) + std::fabs(bxay)) * std::fabs(cz);
  return filtered_sign(det, permanent, kOrient3dBound);
}

}  // namespace polyaudit::oracle
