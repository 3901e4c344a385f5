#pragma once
// Private to src/impl: adapts the lecture's templates to the registry's
// double-stored cases for one scalar type T. Included once per lane TU, inside
// that lane's namespace, so each lane gets its own instantiations.
#include <span>

#include "geom/affine.h"
#include "impl/barycentric.h"
#include "impl/crossing_number.h"
#include "impl/halfspace_convex.h"
#include "impl/moller_trumbore.h"
#include "impl/point_in_polyhedron.h"
#include "impl/ray_box.h"
#include "impl/ray_mesh.h"
#include "impl/ray_plane.h"
#include "impl/registry.h"
#include "impl/winding_number.h"
#include "impl/woop_watertight.h"

namespace polyaudit::impl {
inline namespace POLYAUDIT_FP_LANE {

template <class T>
std::vector<Vec2<T>>& buf2(Scratch& s);
template <>
inline std::vector<Vec2<float>>& buf2<float>(Scratch& s) {
  return s.f2;
}
template <>
inline std::vector<Vec2<double>>& buf2<double>(Scratch& s) {
  return s.d2;
}
template <class T>
std::vector<Vec2<T>>& buf2b(Scratch& s);
template <>
inline std::vector<Vec2<float>>& buf2b<float>(Scratch& s) {
  return s.f2b;
}
template <>
inline std::vector<Vec2<double>>& buf2b<double>(Scratch& s) {
  return s.d2b;
}
template <class T>
std::vector<Vec3<T>>& buf3(Scratch& s);
template <>
inline std::vector<Vec3<float>>& buf3<float>(Scratch& s) {
  return s.f3;
}
template <>
inline std::vector<Vec3<double>>& buf3<double>(Scratch& s) {
  return s.d3;
}

/// The case's 2D polygon rounded to T, in scratch space.
template <class T>
std::span<const Vec2<T>> lane_polygon(const Polygon2& poly, Scratch& s) {
  auto& out = buf2<T>(s);
  out.resize(poly.size());
  for (std::size_t i = 0; i < poly.size(); ++i) out[i] = to_lane<T>(poly[i]);
  return out;
}
template <class T>
std::span<const Vec3<T>> lane_polygon(const Polygon3& poly, Scratch& s) {
  auto& out = buf3<T>(s);
  out.resize(poly.size());
  for (std::size_t i = 0; i < poly.size(); ++i) out[i] = to_lane<T>(poly[i]);
  return out;
}

// --- 2D point tests, as Side under their fill rule --------------------------

template <class T>
Side winding_nonzero(std::span<const Vec2<T>> p, Vec2<T> q) {
  return winding_number_angles(p, q) != 0 ? Side::inside : Side::outside;
}
template <class T>
Side winding_evenodd(std::span<const Vec2<T>> p, Vec2<T> q) {
  return winding_number_angles(p, q) % 2 != 0 ? Side::inside : Side::outside;
}
template <class T>
Side crossing_nonzero(std::span<const Vec2<T>> p, Vec2<T> q) {
  return crossing_number_signed(p, q) != 0 ? Side::inside : Side::outside;
}
template <class T>
Side crossing_evenodd(std::span<const Vec2<T>> p, Vec2<T> q) {
  return crossing_number_parity(p, q) ? Side::inside : Side::outside;
}
template <class T>
Side halfspace(std::span<const Vec2<T>> p, Vec2<T> q) {
  return halfspace_convex(p, q);
}
template <class T>
Side barycentric_side(std::span<const Vec2<T>> p, Vec2<T> q) {
  return barycentric_inside(p[0], p[1], p[2], q);
}

template <class T>
using Test2D = Side (*)(std::span<const Vec2<T>>, Vec2<T>);

template <class T, Test2D<T> Test>
Side point_entry(const Polygon2& poly, Point2 q, Scratch& s) {
  return Test(lane_polygon<T>(poly, s), to_lane<T>(q));
}

// --- the same tests over every ring of a multipolygon --------------------------

/// Crossings over all rings: their parity (even-odd), or their signed sum
/// (non-zero); or the winding numbers of all rings summed.
template <class T>
Side rings_crossing_evenodd(std::span<const Vec2<T>> p, const std::vector<std::size_t>& starts, Vec2<T> q) {
  bool odd = false;
  for (std::size_t k = 0; k + 1 < starts.size(); ++k)
    odd ^= crossing_number_parity(p.subspan(starts[k], starts[k + 1] - starts[k]), q);
  return odd ? Side::inside : Side::outside;
}
template <class T>
Side rings_crossing_nonzero(std::span<const Vec2<T>> p, const std::vector<std::size_t>& starts, Vec2<T> q) {
  long sum = 0;
  for (std::size_t k = 0; k + 1 < starts.size(); ++k)
    sum += crossing_number_signed(p.subspan(starts[k], starts[k + 1] - starts[k]), q);
  return sum != 0 ? Side::inside : Side::outside;
}
/// The sum wraps instead of overflowing: a NaN angle sum rounds to LONG_MIN.
template <class T>
long rings_winding(std::span<const Vec2<T>> p, const std::vector<std::size_t>& starts, Vec2<T> q) {
  unsigned long sum = 0;
  for (std::size_t k = 0; k + 1 < starts.size(); ++k)
    sum += static_cast<unsigned long>(winding_number_angles(p.subspan(starts[k], starts[k + 1] - starts[k]), q));
  return static_cast<long>(sum);
}
template <class T>
Side rings_winding_nonzero(std::span<const Vec2<T>> p, const std::vector<std::size_t>& starts, Vec2<T> q) {
  return rings_winding(p, starts, q) != 0 ? Side::inside : Side::outside;
}
template <class T>
Side rings_winding_evenodd(std::span<const Vec2<T>> p, const std::vector<std::size_t>& starts, Vec2<T> q) {
  return rings_winding(p, starts, q) % 2 != 0 ? Side::inside : Side::outside;
}

template <class T>
using RingsTest = Side (*)(std::span<const Vec2<T>>, const std::vector<std::size_t>&, Vec2<T>);

template <class T, RingsTest<T> Test>
Side multipolygon_entry(const Polygon2& xy, const std::vector<std::size_t>& starts, Point2 q, Scratch& s) {
  return Test(lane_polygon<T>(xy, s), starts, to_lane<T>(q));
}

// --- ray tests --------------------------------------------------------------

/// Ray/plane intersection, projection by the dominant normal axis, then Test.
template <class T, Test2D<T> Test>
RayAnswer ray_via_projection(const Polygon3& poly, const Ray3& ray, Scratch& s) {
  const auto p = lane_polygon<T>(poly, s);
  const Plane<T> pl = polygon_plane(p);
  const auto h = ray_plane_intersect(pl, to_lane<T>(ray.origin), to_lane<T>(ray.direction));
  if (!h) return {};
  const int axis = dominant_axis(pl.n);
  auto& flat = buf2b<T>(s);
  project_polygon(p, axis, flat);
  const Side side = Test(flat, drop_axis(h->point, axis));
  if (side == Side::outside) return {};
  return {side == Side::inside ? Hit::hit : Hit::boundary, double(h->t)};
}

/// Ray/plane intersection, then the 3D winding number (angles signed by the normal).
template <class T>
RayAnswer ray_winding_3d(const Polygon3& poly, const Ray3& ray, Scratch& s) {
  const auto p = lane_polygon<T>(poly, s);
  const Plane<T> pl = polygon_plane(p);
  const auto h = ray_plane_intersect(pl, to_lane<T>(ray.origin), to_lane<T>(ray.direction));
  if (!h || winding_number_angles_3d(p, h->point, pl.n) == 0) return {};
  return {Hit::hit, double(h->t)};
}

/// Ray/plane intersection, then the 3D barycentric inside test (all lambda >= 0).
template <class T>
RayAnswer ray_barycentric_3d(const Polygon3& poly, const Ray3& ray, Scratch& s) {
  const auto p = lane_polygon<T>(poly, s);
  const auto h = ray_plane_intersect(polygon_plane(p), to_lane<T>(ray.origin), to_lane<T>(ray.direction));
  if (!h) return {};
  const auto l = barycentric_coordinates_3d(p[0], p[1], p[2], h->point);
  if (!l || (*l)[0] < 0 || (*l)[1] < 0 || (*l)[2] < 0) return {};
  return {Hit::hit, double(h->t)};
}

template <class T>
using TriangleRayTest = std::optional<T> (*)(Vec3<T>, Vec3<T>, Vec3<T>, Vec3<T>, Vec3<T>);

template <class T, TriangleRayTest<T> Test>
RayAnswer triangle_ray_entry(const Polygon3& tri, const Ray3& ray, Scratch&) {
  const auto t = Test(to_lane<T>(tri[0]), to_lane<T>(tri[1]), to_lane<T>(tri[2]), to_lane<T>(ray.origin),
                      to_lane<T>(ray.direction));
  if (!t) return {};
  return {Hit::hit, double(*t)};
}

// --- barycentric coordinates ------------------------------------------------

template <class T, class L>
BarycentricAnswer as_answer(const L& l) {
  if (!l) return {true, {}};
  return {false, {double((*l)[0]), double((*l)[1]), double((*l)[2])}};
}

template <class T>
BarycentricAnswer barycentric_entry(const Polygon2& tri, Point2 p, Scratch&) {
  return as_answer<T>(
      barycentric_coordinates(to_lane<T>(tri[0]), to_lane<T>(tri[1]), to_lane<T>(tri[2]), to_lane<T>(p)));
}

/// The transform stage alone, rounded in T, returned as doubles.
template <class T>
Point3 affine_transform_entry(const Affine3& f, Point3 p) {
  const Vec3<T> q = apply_affine(f, to_lane<T>(p));
  return {double(q.x), double(q.y), double(q.z)};
}

/// The affine pipeline: transform triangle and point in T, then 3D barycentric.
template <class T>
BarycentricAnswer affine_barycentric_entry(const Polygon3& tri, Point3 p, const Affine3& f, Scratch&) {
  auto map = [&](Point3 x) { return apply_affine(f, to_lane<T>(x)); };
  return as_answer<T>(barycentric_coordinates_3d(map(tri[0]), map(tri[1]), map(tri[2]), map(p)));
}

// --- point in polyhedron -----------------------------------------------------

template <class T>
Side crossing_signed_nonzero_3d(std::span<const Vec3<T>> v, std::span<const Face> f, Vec3<T> q) {
  return polyhedron_crossing_signed(v, f, q) != 0 ? Side::inside : Side::outside;
}

template <class T>
using MeshTest = Side (*)(std::span<const Vec3<T>>, std::span<const Face>, Vec3<T>);

template <class T, MeshTest<T> Test>
Side polyhedron_entry(const Polygon3& vertices, const std::vector<Face>& faces, Point3 q, Scratch& s) {
  return Test(lane_polygon<T>(vertices, s), faces, to_lane<T>(q));
}

}  // namespace POLYAUDIT_FP_LANE
}  // namespace polyaudit::impl

namespace polyaudit::impl {
inline namespace POLYAUDIT_FP_LANE {

/// The implementations of one lane, appended in a stable order.
struct LaneTable {
  std::vector<Impl>& out;
  Lane lane;
  bool available;

  Impl& add(std::string algorithm, std::string summary, std::vector<Kind> kinds, Policy p, FillRule f) const {
    Impl& i = out.emplace_back();
    i.name = algorithm + "/" + std::string(name(lane));
    i.algorithm = std::move(algorithm);
    i.summary = std::move(summary);
    i.kinds = std::move(kinds);
    i.policy = p;
    i.fill_rule = f;
    i.lane = lane;
    // Every built-in ray test rejects only t < 0: t = 0 is a hit (see each header)
    i.t_range = RayRange{0, true};
    i.available = available;
    return i;
  }
};

/// The lecture's 2D point-in-polygon tests.
template <class T>
void add_point_tests(const LaneTable& t) {
  // The crossing and winding tests also answer multipolygons: over every ring
  const std::vector<Kind> any_polygon{Kind::point_in_polygon, Kind::point_in_convex_polygon, Kind::point_in_triangle,
                                      Kind::point_in_multipolygon};
  const std::vector<Kind> convex{Kind::point_in_convex_polygon, Kind::point_in_triangle};
  Impl* i = &t.add("winding-angles-nonzero", "winding number by summed atan2 angles (over all rings), nonzero rule",
                   any_polygon, Policy::any, FillRule::nonzero);
  i->point = point_entry<T, winding_nonzero<T>>, i->multipolygon = multipolygon_entry<T, rings_winding_nonzero<T>>;
  i = &t.add("winding-angles-evenodd", "winding number by summed atan2 angles (over all rings), even-odd rule",
             any_polygon, Policy::any, FillRule::evenodd);
  i->point = point_entry<T, winding_evenodd<T>>, i->multipolygon = multipolygon_entry<T, rings_winding_evenodd<T>>;
  i = &t.add("crossing-signed", "infinite ray test, +1/-1 per crossing of any ring (PNPOLY tie rule), nonzero rule",
             any_polygon, Policy::half_open, FillRule::nonzero);
  i->point = point_entry<T, crossing_nonzero<T>>, i->multipolygon = multipolygon_entry<T, rings_crossing_nonzero<T>>;
  i = &t.add("crossing-parity", "infinite ray test, crossing parity over all rings (PNPOLY), even-odd rule",
             any_polygon, Policy::half_open, FillRule::evenodd);
  i->point = point_entry<T, crossing_evenodd<T>>, i->multipolygon = multipolygon_entry<T, rings_crossing_evenodd<T>>;
  t.add("halfspace-convex", "half-space test for convex polygons, either orientation", convex, Policy::closed,
        FillRule::evenodd)
      .point = point_entry<T, halfspace<T>>;
  t.add("barycentric-inside", "barycentric coordinates by Cramer's rule, inside iff all >= 0",
        {Kind::point_in_triangle}, Policy::closed, FillRule::evenodd)
      .point = point_entry<T, barycentric_side<T>>;
}

/// The lecture's 3D pipeline (ray/plane, then projection and a 2D test), and
/// the two ray/triangle anchors.
template <class T>
void add_ray_tests(const LaneTable& t) {
  const std::vector<Kind> ray_any{Kind::ray_polygon, Kind::ray_triangle};
  const std::vector<Kind> ray_tri{Kind::ray_triangle};
  t.add("ray-plane+crossing-parity", "ray/plane, drop dominant axis, crossing parity", ray_any, Policy::half_open,
        FillRule::evenodd)
      .ray = ray_via_projection<T, crossing_evenodd<T>>;
  t.add("ray-plane+crossing-signed", "ray/plane, drop dominant axis, signed crossings", ray_any, Policy::half_open,
        FillRule::nonzero)
      .ray = ray_via_projection<T, crossing_nonzero<T>>;
  t.add("ray-plane+winding-angles", "ray/plane, drop dominant axis, 2D winding angles", ray_any, Policy::any,
        FillRule::nonzero)
      .ray = ray_via_projection<T, winding_nonzero<T>>;
  t.add("ray-plane+winding-angles-3d", "ray/plane, 3D winding angles signed by the normal", ray_any, Policy::any,
        FillRule::nonzero)
      .ray = ray_winding_3d<T>;
  t.add("ray-plane+halfspace", "ray/plane, drop dominant axis, half-space test", ray_tri, Policy::closed,
        FillRule::evenodd)
      .ray = ray_via_projection<T, halfspace<T>>;
  t.add("ray-plane+barycentric-3d", "ray/plane, 3D barycentric coordinates signed by the normal", ray_tri,
        Policy::closed, FillRule::evenodd)
      .ray = ray_barycentric_3d<T>;

  // The two ray/triangle anchors
  t.add("moller-trumbore", "Moller & Trumbore 1997, non-culling, det == 0 as parallel test", ray_tri, Policy::closed,
        FillRule::evenodd)
      .ray = triangle_ray_entry<T, moller_trumbore<T>>;
  t.add("woop-watertight", "Woop, Benthin & Wald 2013 watertight test, non-culling", ray_tri, Policy::closed,
        FillRule::evenodd)
      .ray = triangle_ray_entry<T, woop_watertight<T>>;
}

/// Barycentric coordinates, plain and after an affine transform.
template <class T>
void add_barycentric_tests(const LaneTable& t) {
  t.add("barycentric-cramer", "barycentric coordinates by Cramer's rule (signed areas)", {Kind::barycentric},
        Policy::closed, FillRule::evenodd)
      .barycentric = barycentric_entry<T>;
  Impl& affine = t.add("affine+barycentric-3d", "transform triangle and point, then 3D barycentric coordinates",
                       {Kind::affine_barycentric}, Policy::closed, FillRule::evenodd);
  affine.affine_barycentric = affine_barycentric_entry<T>;
  affine.affine_transform = affine_transform_entry<T>;
}

/// Point in polyhedron: crossings along +x, and the winding number by solid angles.
template <class T>
void add_polyhedron_tests(const LaneTable& t) {
  const std::vector<Kind> mesh{Kind::point_in_polyhedron};
  t.add("mesh-crossing-parity", "ray/triangle per face along +x, hits at t > 0 counted, parity (trimesh-style)", mesh,
        Policy::any, FillRule::evenodd)
      .polyhedron = polyhedron_entry<T, polyhedron_crossing_parity<T>>;
  t.add("mesh-crossing-signed", "signed crossings along +x with a half-open tie rule in yz, nonzero rule", mesh,
        Policy::half_open, FillRule::nonzero)
      .polyhedron = polyhedron_entry<T, crossing_signed_nonzero_3d<T>>;
  t.add("mesh-solid-angle", "winding number as summed solid angles (van Oosterom-Strackee), |sum| > 2 pi", mesh,
        Policy::any, FillRule::nonzero)
      .polyhedron = polyhedron_entry<T, polyhedron_solid_angle<T>>;
  t.add("mesh-generalized-winding", "generalized winding number (Jacobson et al. 2013), |w| >= 1/2", mesh, Policy::any,
        FillRule::nonzero)
      .polyhedron = polyhedron_entry<T, polyhedron_generalized_winding<T>>;
}

template <class T, MeshRayLoop<T> Loop>
RayAnswer ray_mesh_entry(const Polygon3& vertices, const std::vector<Face>& faces, const Ray3& ray,
                         std::int64_t spawn_face, Scratch& s) {
  return Loop(lane_polygon<T>(vertices, s), faces, to_lane<T>(ray.origin), to_lane<T>(ray.direction), spawn_face);
}

/// The nearest hit on a mesh: the two ray/triangle anchors in a loop, and the last-hit-wins mutant.
template <class T>
void add_ray_mesh_tests(const LaneTable& t) {
  const std::vector<Kind> mesh{Kind::ray_mesh};
  t.add("mesh-nearest-moller-trumbore", "every face by Moller & Trumbore 1997, the smallest t wins", mesh,
        Policy::closed, FillRule::evenodd)
      .ray_mesh = ray_mesh_entry<T, nearest_hit<T, moller_trumbore<T>>>;
  t.add("mesh-nearest-woop", "every face by Woop, Benthin & Wald 2013, the smallest t wins", mesh, Policy::closed,
        FillRule::evenodd)
      .ray_mesh = ray_mesh_entry<T, nearest_hit<T, woop_watertight<T>>>;
  t.add("mesh-last-hit-moller-trumbore", "mutant: every face by Moller & Trumbore, the last face hit wins", mesh,
        Policy::closed, FillRule::evenodd)
      .ray_mesh = ray_mesh_entry<T, last_hit<T, moller_trumbore<T>>>;
  // The spawn check's two cures of self-intersection: a fixed t_min, and the origin moved off the face
  Impl& epsilon = t.add("mesh-spawn-epsilon-moller-trumbore",
                        "hits at t > 0.001 only (Ray Tracing in One Weekend's acne cure), faces by Moller & Trumbore",
                        mesh, Policy::closed, FillRule::evenodd);
  epsilon.ray_mesh = ray_mesh_entry<T, nearest_past_epsilon<T, moller_trumbore<T>>>;
  epsilon.t_range = RayRange{double(kAcneEpsilon<T>), false};
  Impl& offset = t.add("mesh-spawn-offset-moller-trumbore",
                       "secondary rays moved off their face (Waechter & Binder 2019), faces by Moller & Trumbore", mesh,
                       Policy::closed, FillRule::evenodd);
  offset.ray_mesh = ray_mesh_entry<T, nearest_from_offset<T, moller_trumbore<T>>>;
  offset.spawn_face = true;
}

/// Ray against a box, the BVH node test: each conservative (impl/ray_box.h).
template <class T>
void add_box_tests(const LaneTable& t) {
  const std::vector<Kind> box{Kind::ray_box};
  t.add("slab-divide", "slab test by division, ordered by d >= 0, folded from the x slab (Smits 1998)", box,
        Policy::conservative, FillRule::evenodd)
      .ray_box = slab_divide_entry<T>;
  t.add("slab-williams", "inverse direction and its sign bits (Williams et al. 2005)", box, Policy::conservative,
        FillRule::evenodd)
      .ray_box = slab_williams_entry<T, 0>;
  t.add("slab-williams-1ulp", "Williams et al. 2005, far t padded by 1 ulp (Ize 2013)", box, Policy::conservative,
        FillRule::evenodd)
      .ray_box = slab_williams_entry<T, 1>;
  t.add("slab-williams-2ulp", "Williams et al. 2005, far t padded by 2 ulps (Ize 2013)", box, Policy::conservative,
        FillRule::evenodd)
      .ray_box = slab_williams_entry<T, 2>;
  t.add("slab-pbrt", "pbrt-v4 Bounds3::IntersectP: reciprocal, swap, far t times 1 + 2 gamma(3), NaN-safe folds", box,
        Policy::conservative, FillRule::evenodd)
      .ray_box = slab_pbrt_entry<T>;
}

/// Appends every algorithm in lane `lane`, run in scalar T.
template <class T>
void add_lane(std::vector<Impl>& out, Lane lane, bool available) {
  const LaneTable table{out, lane, available};
  add_point_tests<T>(table);
  add_ray_tests<T>(table);
  add_barycentric_tests<T>(table);
  add_polyhedron_tests<T>(table);
  add_box_tests<T>(table);
  add_ray_mesh_tests<T>(table);
}

}  // namespace POLYAUDIT_FP_LANE
}  // namespace polyaudit::impl
