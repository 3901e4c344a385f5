// Meshes and rays for ray-mesh, the nearest hit: the polyhedron generator's
// solids (under their exact integer maps and rounded rotations, scaled),
// closed or opened by dropping faces, with the ray aimed at the point the
// polyhedron generator would have asked about: exactly a vertex, an edge's
// point or a face's (where the nearest hit is a set of faces, or a tie), a
// few ulps off, or anywhere near the solid. Front and back faces, and the
// faces around a vertex, make several hits per ray.
//
// The ray's origin is the target less a direction of small integers times a
// power of two near the mesh's size; the target is claimed exactly on the
// ray only when that subtraction is exact (checked by TwoSum), else the case
// is tagged near-hit.
//
// A third are spawn cases (the spawn check): the ray leaves a face, from a
// point of it as the lane computes one from barycentrics (within a few ulps,
// on either side of the plane), along a unit direction to either side, as
// a renderer's secondary ray does; half of them with a thin layer, a face
// across the ray at a distance from 2^-4 of the mesh's size down to 4 of
// the lane's ulps of the origin.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "generate/kind_generators.h"
#include "generate/rng.h"
#include "generate/trivial.h"
#include "geom/numerics.h"
#include "shapes.h"

namespace polyaudit {
namespace {

/// The power of two at or above the mesh's largest coordinate (1 for an all-zero mesh).
double mesh_scale(const Polygon3& v) {
  double m = 0;
  for (Point3 p : v) m = std::max({m, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
  return m > 0 && std::isfinite(m) ? std::ldexp(1.0, std::ilogb(m) + 1) : 1.0;
}

/// A ray from outside-ish at `target`: the direction s w for small integers
/// w (not all zero), the origin target - s w; true when that is exact.
bool aim_at(Rng& rng, const Polygon3& v, Point3 target, bool float_inputs, Ray3& ray) {
  const double s = mesh_scale(v);
  Point3 w{};
  while (w == Point3{}) w = {double(rng.range(-4, 4)), double(rng.range(-4, 4)), double(rng.range(-4, 4))};
  ray.direction = {s * w.x, s * w.y, s * w.z};
  ray.origin = target - 2.0 * ray.direction;
  if (float_inputs)
    ray.origin = {gen::float_rounded(ray.origin.x), gen::float_rounded(ray.origin.y), gen::float_rounded(ray.origin.z)};
  ray.direction = 0.5 * (target - ray.origin);  // the origin as rounded: exact when it was, else near the target
  return ray.origin + 2.0 * ray.direction == target && exact_sum(target.x, -ray.origin.x) &&
         exact_sum(target.y, -ray.origin.y) && exact_sum(target.z, -ray.origin.z);
}

/// Drops up to a third of the faces (never all): an open mesh.
void open_mesh(Rng& rng, Case& c) {
  const std::size_t drop = 1 + rng.below(std::max<std::size_t>(1, c.faces.size() / 3));
  for (std::size_t k = 0; k < drop && c.faces.size() > 1; ++k)
    c.faces.erase(c.faces.begin() + std::ptrdiff_t(rng.below(c.faces.size())));
}

/// p rounded to the lane's inputs.
Point3 lane_point(Point3 p, bool float_inputs) {
  if (!float_inputs) return p;
  return {gen::float_rounded(p.x), gen::float_rounded(p.y), gen::float_rounded(p.z)};
}

double norm(Point3 v) { return std::sqrt(dot(v, v)); }

/// A face of the mesh whose every height spans 2^10 of the lane's ulps of its
/// coordinates, so that a point an eighth of the way in from its edges stays
/// inside it once rounded (false: none found in a few tries).
bool pick_face(Rng& rng, const Case& c, bool float_inputs, std::size_t* f, Point3* n) {
  for (int tries = 0; tries < 8; ++tries) {
    *f = rng.below(c.faces.size());
    const Face& face = c.faces[*f];
    const Point3 a = c.polygon3[face[0]], b = c.polygon3[face[1]], d = c.polygon3[face[2]];
    *n = cross(b - a, d - a);
    const double longest = std::max({norm(b - a), norm(d - b), norm(a - d)});
    double at = 0;
    for (Point3 p : {a, b, d}) at = std::max({at, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
    const double height = norm(*n) / longest;
    if (std::isfinite(height) && height > 1024 * ulp(at, float_inputs)) return true;
  }
  return false;
}

/// A face across the ray at distance h from its origin: an equilateral
/// triangle of radius `radius` about origin + h d (d a unit), normal to d.
void add_layer(Case& c, double h, double radius, bool float_inputs) {
  const Point3 o = c.ray.origin, d = c.ray.direction;
  const Point3 axis = std::fabs(d.x) <= std::fabs(d.y) && std::fabs(d.x) <= std::fabs(d.z) ? Point3{1, 0, 0}
                      : std::fabs(d.y) <= std::fabs(d.z)                                   ? Point3{0, 1, 0}
                                                                                           : Point3{0, 0, 1};
  Point3 e1 = cross(d, axis);
  e1 = (1 / norm(e1)) * e1;
  const Point3 e2 = cross(d, e1), center = o + h * d;
  const auto first = unsigned(c.polygon3.size());
  for (const double angle : {0.0, 2.0943951023931953, 4.1887902047863905})
    c.polygon3.push_back(
        lane_point(center + (radius * std::cos(angle)) * e1 + (radius * std::sin(angle)) * e2, float_inputs));
  c.faces.push_back({first, first + 1, first + 2});
}

/// The spawn case on the solid in g (false: no face to leave).
bool spawn_case(Rng& rng, bool float_inputs, Generated& g) {
  Case& c = g.value;
  std::size_t f = 0;
  Point3 n{};
  if (!pick_face(rng, c, float_inputs, &f, &n)) return false;
  // An interior point, barycentrics of eighths (each at least 1/8), as the lane computes it
  const std::int64_t i = rng.range(1, 6), j = rng.range(1, 7 - i), k = 8 - i - j;
  const Face& face = c.faces[f];
  const Point3 p = (double(i) / 8) * c.polygon3[face[0]] + (double(j) / 8) * c.polygon3[face[1]] +
                   (double(k) / 8) * c.polygon3[face[2]];
  // A unit direction to the chosen side, at least 1/8 off the plane (no grazing)
  Point3 w{};
  while (w == Point3{} || std::fabs(dot(w, n)) < norm(w) * norm(n) / 8)
    w = {double(rng.range(-4, 4)), double(rng.range(-4, 4)), double(rng.range(-4, 4))};
  if ((dot(w, n) > 0) != rng.chance(1, 2)) w = -1.0 * w;
  c.ray = {lane_point(p, float_inputs), lane_point((1 / norm(w)) * w, float_inputs)};
  c.spawn_face = std::int64_t(f);
  g.classes &= ~(std::uint64_t(CaseClass::exact_vertex) | std::uint64_t(CaseClass::exact_edge) |
                 std::uint64_t(CaseClass::exact_face) | std::uint64_t(CaseClass::near_hit) |
                 std::uint64_t(CaseClass::generic) | std::uint64_t(CaseClass::ray_edge) |
                 std::uint64_t(CaseClass::ray_vertex) | std::uint64_t(CaseClass::through_vertex));
  add(g.classes, CaseClass::spawn);
  if (rng.chance(1, 2)) {
    const double s = mesh_scale(c.polygon3);
    const Point3 o = c.ray.origin;
    const double unit = ulp(std::max({std::fabs(o.x), std::fabs(o.y), std::fabs(o.z)}), float_inputs);
    const double h = rng.chance(1, 3) ? double(rng.range(4, 64)) * unit
                                      : std::max(4 * unit, std::ldexp(s, -int(rng.range(4, float_inputs ? 20 : 44))));
    if (h <= std::ldexp(s, -4)) add_layer(c, h, s / 4, float_inputs), add(g.classes, CaseClass::thin_layer);
  }
  return true;
}

}  // namespace

namespace kind_generators {

void ray_mesh(Kind kind, Rng& rng, const GenOptions& opt, Generated& g) {
  polyhedron(kind, rng, opt, g);  // a solid and a point of interest on it or near it
  Case& c = g.value;
  if (rng.chance(1, 3) && spawn_case(rng, opt.float_inputs, g)) {
    c.query3 = {};
    gen::finish(rng, g, opt.float_inputs);
    return;
  }
  if (!aim_at(rng, c.polygon3, c.query3, opt.float_inputs, c.ray))
    g.classes &= ~(std::uint64_t(CaseClass::exact_vertex) | std::uint64_t(CaseClass::exact_edge) |
                   std::uint64_t(CaseClass::exact_face)),
        add(g.classes, CaseClass::near_hit);
  c.query3 = {};
  if (rng.chance(1, 3)) {  // opened: the face at the target may be gone, so no exact claim stays
    open_mesh(rng, c);
    g.classes &= ~(std::uint64_t(CaseClass::exact_vertex) | std::uint64_t(CaseClass::exact_edge) |
                   std::uint64_t(CaseClass::exact_face));
  }
  gen::finish(rng, g, opt.float_inputs);
}

void uniform_ray_mesh(Rng& rng, bool float_inputs, Case& c) {
  uniform_polyhedron(rng, float_inputs, c);
  aim_at(rng, c.polygon3, c.query3, float_inputs, c.ray);
  c.query3 = {};
}

}  // namespace kind_generators

namespace trivial {

void ray_mesh(bool inside, const RayRange& range, Case& c) {
  // The square [0, 8]^2 at z = 0 as two triangles; the ray straight down onto face 0 at t, or beside the square
  const double t = trivial_t(range);
  c.polygon3 = {{0, 0, 0}, {8, 0, 0}, {8, 8, 0}, {0, 8, 0}};
  c.faces = {{0, 1, 2}, {0, 2, 3}};
  c.ray = {{inside ? 6.0 : 9.0, 2, t}, {0, 0, -1}};
}

std::string describe_ray_mesh(const Case& c) {
  return fmt::format("the square [0, 8]^2 at z = 0 as two triangles, and a ray from ({}, 2, {}) along -z: {}",
                     c.ray.origin.x, c.ray.origin.z, c.ray.origin.x < 8 ? "face 0 at its t" : "a miss");
}

}  // namespace trivial

namespace kind_bytes {

void decode_triangles(ByteReader& in, Case& c) {
  // Every vertex and face given (any index triple below the vertex count), then the ray and its spawn face
  auto two = [&in] {
    const std::size_t low = in.next();
    return low | std::size_t(in.next()) << 8;
  };
  const std::size_t n = 3 + two() % 4096, faces = 1 + two() % 8192;
  for (std::size_t i = 0; i < faces; ++i) {
    Face& f = c.faces.emplace_back();
    for (unsigned& v : f) v = unsigned(two() % n);
  }
  for (std::size_t i = 0; i < n; ++i) c.polygon3.push_back({in.value(), in.value(), in.value()});
  c.ray.origin = {in.value(), in.value(), in.value()};
  c.ray.direction = {in.value(), in.value(), in.value()};
  c.spawn_face = std::int64_t(two() % (faces + 1)) - 1;  // 0: a primary ray, else a spawn case's face + 1
}

void encode_triangles(const Case& c, ByteWriter& out) {
  auto two = [&](std::size_t v) { out.byte(std::uint8_t(v & 0xff)), out.byte(std::uint8_t(v >> 8)); };
  two(c.polygon3.size() - 3), two(c.faces.size() - 1);
  for (const Face& f : c.faces)
    for (unsigned v : f) two(v);
  for (Point3 p : c.polygon3) out.value(p.x), out.value(p.y), out.value(p.z);
  for (Point3 p : {c.ray.origin, c.ray.direction}) out.value(p.x), out.value(p.y), out.value(p.z);
  two(std::size_t(c.spawn_face + 1));
}

}  // namespace kind_bytes

}  // namespace polyaudit
