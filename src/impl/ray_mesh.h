#pragma once
// The nearest hit of a ray on a triangle mesh (open or closed): a loop over
// the faces with a ray/triangle test, as a renderer's leaf or a brute-force
// picker does, each rounded in T. The faces are the mesh's index triples.
// A secondary ray (a spawn case) also gets the face it leaves, spawn_face
// (-1 for a primary ray): only the offset loop uses it.
#include <bit>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <type_traits>
#include <vector>

#include "geom/types.h"
#include "impl/lane.h"
#include "impl/registry.h"

namespace polyaudit::impl {
inline namespace POLYAUDIT_FP_LANE {

template <class T>
using FaceRayTest = std::optional<T> (*)(Vec3<T>, Vec3<T>, Vec3<T>, Vec3<T>, Vec3<T>);

/// The nearest hit among the t the face test answers that `accept` takes:
/// every face asked, the smallest t kept (the first face of equal t: ties
/// on a shared edge go to the lower index; a first t that is NaN stays).
template <class T, FaceRayTest<T> Test, class Accept>
RayAnswer nearest_where(std::span<const Vec3<T>> v, std::span<const Face> faces, Vec3<T> o, Vec3<T> d, Accept accept) {
  RayAnswer best;
  T nearest = 0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const std::optional<T> t = Test(v[faces[f][0]], v[faces[f][1]], v[faces[f][2]], o, d);
    if (t && accept(*t) && (best.hit == Hit::miss || *t < nearest))
      nearest = *t, best = {Hit::hit, double(*t), 0, std::int64_t(f)};
  }
  return best;
}

/// Every t the face test answers.
template <class T>
bool any_t(T) {
  return true;
}

/// The nearest hit.
/// Boundary convention: the face test's (closed for Moller-Trumbore and Woop).
/// t convention: the face test's (t >= 0 a hit).
template <class T, FaceRayTest<T> Test>
RayAnswer nearest_hit(std::span<const Vec3<T>> v, std::span<const Face> faces, Vec3<T> o, Vec3<T> d, std::int64_t) {
  return nearest_where<T, Test>(v, faces, o, d, any_t<T>);
}

/// The t_min of the epsilon loop: 0.001, as Ray Tracing in One Weekend's
/// `ray_color` asks its world (a fixed distance, whatever the scene's size).
template <class T>
constexpr T kAcneEpsilon = T(0.001);

/// The nearest hit past a fixed epsilon, the classic cure of shadow acne.
/// Boundary convention: the face test's (closed).
/// t convention: t > kAcneEpsilon<T> a hit.
template <class T, FaceRayTest<T> Test>
RayAnswer nearest_past_epsilon(std::span<const Vec3<T>> v, std::span<const Face> faces, Vec3<T> o, Vec3<T> d,
                               std::int64_t) {
  return nearest_where<T, Test>(v, faces, o, d, [](T t) { return t > kAcneEpsilon<T>; });
}

/// Waechter & Binder 2019 ("A Fast and Robust Method for Avoiding
/// Self-Intersection", Ray Tracing Gems, ch. 6): p moved along the unit
/// normal n by 256 n units in the last place per coordinate (int_scale), or
/// by n / 65536 where |p| < 1/32 (float_scale, origin), their constants.
template <class T>
Vec3<T> offset_origin(Vec3<T> p, Vec3<T> n) {
  using Bits = std::conditional_t<sizeof(T) == 4, std::int32_t, std::int64_t>;
  using Word = std::make_unsigned_t<Bits>;
  const auto one = [](T x, T nx) {
    const auto steps = Bits(T(256) * nx);
    // The paper's integer add on the bits, in unsigned arithmetic: it wraps
    // (at -0 the signed add overflows; that value is not used, |x| < 1/32)
    const T moved = std::bit_cast<T>(Word(std::bit_cast<Word>(x) + Word(x < 0 ? -steps : steps)));
    return std::fabs(x) < T(1) / T(32) ? x + nx / T(65536) : moved;
  };
  return {one(p.x, n.x), one(p.y, n.y), one(p.z, n.z)};
}

/// A secondary ray's origin moved off the face it leaves, to the side its
/// direction goes (offset_origin along the face's geometric normal, in T),
/// then the nearest hit, its t turned back into the given origin's (the
/// move's length along d added); a primary ray is asked as is.
/// Boundary convention: the face test's (closed).
/// t convention: the face test's (t >= 0 a hit), from the moved origin.
template <class T, FaceRayTest<T> Test>
RayAnswer nearest_from_offset(std::span<const Vec3<T>> v, std::span<const Face> faces, Vec3<T> o, Vec3<T> d,
                              std::int64_t spawn_face) {
  Vec3<T> moved = o;
  if (spawn_face >= 0 && std::size_t(spawn_face) < faces.size()) {
    const Face& f = faces[std::size_t(spawn_face)];
    Vec3<T> n = cross(v[f[1]] - v[f[0]], v[f[2]] - v[f[0]]);
    const T length = std::sqrt(dot(n, n));
    if (length > 0 && std::isfinite(length)) {
      n = (dot(n, d) < 0 ? T(-1) / length : T(1) / length) * n;
      moved = offset_origin(o, n);
    }
  }
  RayAnswer a = nearest_where<T, Test>(v, faces, moved, d, any_t<T>);
  if (a.hit != Hit::miss && !(moved == o)) a.t = double(T(a.t) + dot(moved - o, d) / dot(d, d));
  return a;
}

/// A mutant of nearest_hit, as the bug reports have it: the last face hit
/// wins, whatever its t (a missing comparison with the closest hit so far).
template <class T, FaceRayTest<T> Test>
RayAnswer last_hit(std::span<const Vec3<T>> v, std::span<const Face> faces, Vec3<T> o, Vec3<T> d, std::int64_t) {
  RayAnswer last;
  for (std::size_t f = 0; f < faces.size(); ++f)
    if (const std::optional<T> t = Test(v[faces[f][0]], v[faces[f][1]], v[faces[f][2]], o, d))
      last = {Hit::hit, double(*t), 0, std::int64_t(f)};
  return last;
}

template <class T>
using MeshRayLoop = RayAnswer (*)(std::span<const Vec3<T>>, std::span<const Face>, Vec3<T>, Vec3<T>, std::int64_t);

}  // namespace POLYAUDIT_FP_LANE
}  // namespace polyaudit::impl
