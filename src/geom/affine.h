#pragma once
// Homogeneous affine transforms f(p) = A p + d, applied in floating point:
// the one affine map of polyaudit, used by the affine pipelines under test,
// by the plugin host and by the pictures.
#include "geom/fp_lane.h"
#include "geom/types.h"

namespace polyaudit {
inline namespace POLYAUDIT_FP_LANE {

/// f(p) = [A | d] (p, 1): each row is rounded as a0 x + a1 y + a2 z + d, left to right.
template <class T>
Vec3<T> apply_affine(const Affine3& f, Vec3<T> p) {
  T r[3];
  for (int i = 0; i < 3; ++i) {
    const auto& m = f.m[i];
    r[i] = T(m[0]) * p.x + T(m[1]) * p.y + T(m[2]) * p.z + T(m[3]);
  }
  return {r[0], r[1], r[2]};
}

}  // namespace POLYAUDIT_FP_LANE
}  // namespace polyaudit
