#include "cases/case_layouts.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "cases/hexfloat.h"

namespace polyaudit::case_layouts {
namespace {

using nlohmann::json;

json num(double d) { return hexfloat(d); }
json point(Point2 p) { return json::array({num(p.x), num(p.y)}); }
json point(Point3 p) { return json::array({num(p.x), num(p.y), num(p.z)}); }
template <class P>
json points(const std::vector<P>& ps) {
  json a = json::array();
  for (const P& p : ps) a.push_back(point(p));
  return a;
}

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
bool same(Point2 a, Point2 b) { return same_bits(a.x, b.x) && same_bits(a.y, b.y); }
bool same(Point3 a, Point3 b) { return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z); }

}  // namespace

bool same_polygon(const Polygon2& a, const Polygon2& b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [](Point2 p, Point2 q) { return same(p, q); });
}
bool same_polygon(const Polygon3& a, const Polygon3& b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [](Point3 p, Point3 q) { return same(p, q); });
}

const std::vector<std::string> kPoint2Fields{"query"}, kRayFields{"ray"}, kAffineFields{"query", "transform"},
    kPoint3Fields{"query"};

std::string_view one_ring_field(Kind kind) { return is_triangle_kind(kind) ? "triangle" : "polygon"; }
std::string_view rings_field(Kind) { return "rings"; }
std::string_view mesh_field(Kind) { return "mesh"; }

// --- the polygon ---------------------------------------------------------------

json write_polygon2(const Case& c) { return points(c.polygon2); }
json write_polygon3(const Case& c) { return points(c.polygon3); }

json write_rings(const Case& c) {  // [[[x, y], ...], ...]
  json a = json::array();
  for (std::size_t k = 0; k < ring_count(c); ++k) {
    const auto [first, last] = ring_span(c, k);
    a.push_back(
        points(Polygon2(c.polygon2.begin() + std::ptrdiff_t(first), c.polygon2.begin() + std::ptrdiff_t(last))));
  }
  return a;
}

json write_mesh(const Case& c) {
  json faces = json::array();
  for (const Face& f : c.faces) faces.push_back(json::array({f[0], f[1], f[2]}));
  return {{"vertices", points(c.polygon3)}, {"faces", faces}};
}

bool read_polygon2(const CaseReader& r, const json& j, const std::string& field, Case* c) {
  return r.vertices(j, field, c->kind, &c->polygon2, &CaseReader::point2);
}

bool read_polygon3(const CaseReader& r, const json& j, const std::string& field, Case* c) {
  return r.vertices(j, field, c->kind, &c->polygon3, &CaseReader::point3);
}

bool read_rings(const CaseReader& r, const json& j, const std::string& field, Case* c) {
  if (!j.is_array()) return r.fail(field, fmt::format("expected an array of rings, got {}", j.type_name()));
  if (j.empty()) return r.fail(field, "need at least 1 ring");
  c->polygon2.clear();
  c->ring_start = {0};
  for (std::size_t k = 0; k < j.size(); ++k) {
    Polygon2 ring;
    if (!r.vertices(j[k], fmt::format("{}[{}]", field, k), kind_row(c->kind).one_ring, &ring, &CaseReader::point2))
      return false;
    if (c->polygon2.size() + ring.size() > kMaxCaseVertices)
      return r.fail(field, fmt::format("more than the limit of {} vertices in all", kMaxCaseVertices));
    c->polygon2.insert(c->polygon2.end(), ring.begin(), ring.end());
    c->ring_start.push_back(c->polygon2.size());
  }
  return true;
}

bool read_triangles(const CaseReader& r, const json& j, const std::string& field, Case* c) {
  if (!j.is_object())
    return r.fail(field, fmt::format("expected an object with vertices and faces, got {}", j.type_name()));
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key() != "vertices" && it.key() != "faces") return r.fail(field + "." + it.key(), "unknown field");
  const json* v = r.member(j, "vertices");
  if (!v) return r.fail(field + ".vertices", "missing");
  if (!r.vertices(*v, field + ".vertices", c->kind, &c->polygon3, &CaseReader::point3)) return false;
  const json* f = r.member(j, "faces");
  if (!f) return r.fail(field + ".faces", "missing");
  const std::string faces = field + ".faces";
  if (!f->is_array()) return r.fail(faces, fmt::format("expected an array of faces, got {}", f->type_name()));
  if (f->empty()) return r.fail(faces, "need at least 1 face");
  if (f->size() > 2 * kMaxCaseVertices)
    return r.fail(faces, fmt::format("more than the limit of {} faces", 2 * kMaxCaseVertices));
  c->faces.resize(f->size());
  for (std::size_t i = 0; i < f->size(); ++i) {
    const json& face = (*f)[i];
    const std::string at = fmt::format("{}[{}]", faces, i);
    if (!face.is_array() || face.size() != 3) return r.fail(at, "expected 3 vertex indices");
    for (std::size_t k = 0; k < 3; ++k) {
      if (!face[k].is_number_unsigned() || face[k].get<std::uint64_t>() >= c->polygon3.size())
        return r.fail(fmt::format("{}[{}]", at, k),
                      fmt::format("expected a vertex index below {}", c->polygon3.size()));
      c->faces[i][k] = face[k].get<unsigned>();
    }
  }
  return true;
}

bool read_mesh(const CaseReader& r, const json& j, const std::string& field, Case* c) {
  if (!read_triangles(r, j, field, c)) return false;
  const std::string defect = mesh_defect(c->faces, c->polygon3.size());
  return defect.empty() || r.fail(field + ".faces", defect);
}

// --- the query -----------------------------------------------------------------

void write_point2(const Case& c, json& j) { j["query"] = point(c.query2); }

void write_ray(const Case& c, json& j) {
  j["ray"] = {{"origin", point(c.ray.origin)}, {"direction", point(c.ray.direction)}};
}

void write_mesh_ray(const Case& c, json& j) {
  write_ray(c, j);
  if (c.spawn_face >= 0) j["ray"]["spawn_face"] = c.spawn_face;
}

void write_affine(const Case& c, json& j) {
  j["query"] = point(c.query3);
  json rows = json::array();
  for (const auto& row : c.transform.m)
    rows.push_back(json::array({num(row[0]), num(row[1]), num(row[2]), num(row[3])}));
  j["transform"] = rows;
}

void write_point3(const Case& c, json& j) { j["query"] = point(c.query3); }

bool read_point3(const CaseReader& r, const json& j, Case* c) {
  const json* q = r.member(j, "query");
  return q && r.point3(*q, "query", &c->query3);
}

bool read_point2(const CaseReader& r, const json& j, Case* c) {
  const json* q = r.member(j, "query");
  return q && r.point2(*q, "query", &c->query2);
}

namespace {

bool read_origin_direction(const CaseReader& r, const json& ray, Case* c) {
  const json* o = r.member(ray, "origin");
  if (!o) return r.fail("ray.origin", "missing");
  if (!r.point3(*o, "ray.origin", &c->ray.origin)) return false;
  const json* d = r.member(ray, "direction");
  if (!d) return r.fail("ray.direction", "missing");
  return r.point3(*d, "ray.direction", &c->ray.direction);
}

/// The "ray" object's origin and direction, and `more` (a field name, or null), which the caller reads.
const json* ray_object(const CaseReader& r, const json& j, const char* more) {
  const json* ray = r.member(j, "ray");
  if (!ray) return nullptr;
  if (!ray->is_object()) return r.fail("ray", fmt::format("expected an object, got {}", ray->type_name())), nullptr;
  for (auto it = ray->begin(); it != ray->end(); ++it)
    if (it.key() != "origin" && it.key() != "direction" && (!more || it.key() != more))
      return r.fail("ray." + it.key(), "unknown field"), nullptr;
  return ray;
}

}  // namespace

bool read_ray(const CaseReader& r, const json& j, Case* c) {
  const json* ray = ray_object(r, j, nullptr);
  return ray && read_origin_direction(r, *ray, c);
}

bool read_mesh_ray(const CaseReader& r, const json& j, Case* c) {
  const json* ray = ray_object(r, j, "spawn_face");
  if (!ray || !read_origin_direction(r, *ray, c)) return false;
  const auto spawn = ray->find("spawn_face");
  if (spawn == ray->end()) return true;
  if (!spawn->is_number_unsigned() || spawn->get<std::uint64_t>() >= c->faces.size())
    return r.fail("ray.spawn_face",
                  fmt::format("expected the index of a face (below {}), got {}", c->faces.size(), spawn->dump()));
  c->spawn_face = spawn->get<std::int64_t>();
  return true;
}

bool read_affine(const CaseReader& r, const json& j, Case* c) {
  const json* q = r.member(j, "query");
  if (!q || !r.point3(*q, "query", &c->query3)) return false;
  const json* t = r.member(j, "transform");
  if (!t) return false;
  if (!t->is_array() || t->size() != 3) return r.fail("transform", "expected 3 rows of 4 numbers ([A | d])");
  for (std::size_t i = 0; i < 3; ++i)
    if (!r.coords((*t)[i], fmt::format("transform[{}]", i), 4, c->transform.m[i].data())) return false;
  return true;
}

// --- coordinates, size, bits ---------------------------------------------------

void coordinates_point2(const Case& c, std::vector<double>& v) {
  for (Point2 p : c.polygon2) v.insert(v.end(), {p.x, p.y});
  v.insert(v.end(), {c.query2.x, c.query2.y});
}

void coordinates_ray(const Case& c, std::vector<double>& v) {
  for (Point3 p : c.polygon3) v.insert(v.end(), {p.x, p.y, p.z});
  v.insert(v.end(),
           {c.ray.origin.x, c.ray.origin.y, c.ray.origin.z, c.ray.direction.x, c.ray.direction.y, c.ray.direction.z});
}

void coordinates_affine(const Case& c, std::vector<double>& v) {
  for (Point3 p : c.polygon3) v.insert(v.end(), {p.x, p.y, p.z});
  v.insert(v.end(), {c.query3.x, c.query3.y, c.query3.z});
}

std::size_t vertices2(const Case& c) { return c.polygon2.size(); }
std::size_t vertices3(const Case& c) { return c.polygon3.size(); }

bool same_point2(const Case& a, const Case& b) {
  return same_polygon(a.polygon2, b.polygon2) && same(a.query2, b.query2);
}

bool same_ray(const Case& a, const Case& b) {
  return same_polygon(a.polygon3, b.polygon3) && same(a.ray.origin, b.ray.origin) &&
         same(a.ray.direction, b.ray.direction);
}

bool same_ray_mesh(const Case& a, const Case& b) {
  return same_ray(a, b) && a.faces == b.faces && a.spawn_face == b.spawn_face;
}

bool same_mesh(const Case& a, const Case& b) {
  return same_polygon(a.polygon3, b.polygon3) && a.faces == b.faces && same(a.query3, b.query3);
}

bool same_affine(const Case& a, const Case& b) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j)
      if (!same_bits(a.transform.m[i][j], b.transform.m[i][j])) return false;
  return same_polygon(a.polygon3, b.polygon3) && same(a.query3, b.query3);
}

}  // namespace polyaudit::case_layouts

// --- ray-box: a box, a ray with its t range --------------------------------------

namespace polyaudit::case_layouts {

std::string_view box_field(Kind) { return "box"; }

json write_box(const Case& c) { return {{"min", point(c.box.lo)}, {"max", point(c.box.hi)}}; }

bool read_box(const CaseReader& r, const json& j, const std::string& field, Case* c) {
  if (!j.is_object())
    return r.fail(field, fmt::format("expected an object {{\"min\", \"max\"}}, got {}", j.type_name()));
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key() != "min" && it.key() != "max") return r.fail(field + "." + it.key(), "unknown field");
  for (const char* corner : {"min", "max"}) {
    const json* p = r.member(j, corner);
    if (!p) return r.fail(field + "." + corner, "missing");
    if (!r.point3(*p, field + "." + corner, corner[1] == 'i' ? &c->box.lo : &c->box.hi)) return false;
  }
  const std::array<double, 3> lo{c->box.lo.x, c->box.lo.y, c->box.lo.z}, hi{c->box.hi.x, c->box.hi.y, c->box.hi.z};
  for (int k = 0; k < 3; ++k)
    if (!(lo[k] <= hi[k]))
      return r.fail(fmt::format("{}.max[{}]", field, k), fmt::format("below min[{}] ({} < {})", k, hi[k], lo[k]));
  return true;
}

void write_box_ray(const Case& c, json& j) {
  j["ray"] = {{"origin", point(c.ray.origin)},
              {"direction", point(c.ray.direction)},
              {"t_range", json::array({num(c.t_range.min), num(c.t_range.max)})}};
  if (is_cells_case(c)) j["triangle"] = points(c.polygon3);
}

namespace {

/// The t range [min, max]: min finite, max > min (+inf allowed; the reader allows no other infinity).
bool read_t_range(const CaseReader& r, const json& ray, Case* c) {
  const json* t = r.member(ray, "t_range");
  if (!t) return r.fail("ray.t_range", "missing");
  if (!t->is_array() || t->size() != 2) return r.fail("ray.t_range", "expected [t_min, t_max]");
  const json& max = (*t)[1];
  const bool infinite = max.is_string() && (max.get<std::string>() == "inf" || max.get<std::string>() == "+inf");
  if (!r.number((*t)[0], "ray.t_range[0]", &c->t_range.min)) return false;
  if (infinite)
    c->t_range.max = std::numeric_limits<double>::infinity();
  else if (!r.number(max, "ray.t_range[1]", &c->t_range.max))
    return false;
  c->t_range.min_inclusive = true;
  if (!(c->t_range.max > c->t_range.min))
    return r.fail("ray.t_range[1]", fmt::format("not above t_min ({} <= {})", c->t_range.max, c->t_range.min));
  return true;
}

}  // namespace

bool read_box_ray(const CaseReader& r, const json& j, Case* c) {
  const json* ray = r.member(j, "ray");
  if (!ray) return false;
  if (!ray->is_object()) return r.fail("ray", fmt::format("expected an object, got {}", ray->type_name()));
  for (auto it = ray->begin(); it != ray->end(); ++it)
    if (it.key() != "origin" && it.key() != "direction" && it.key() != "t_range")
      return r.fail("ray." + it.key(), "unknown field");
  const json* o = r.member(*ray, "origin");
  if (!o) return r.fail("ray.origin", "missing");
  if (!r.point3(*o, "ray.origin", &c->ray.origin)) return false;
  const json* d = r.member(*ray, "direction");
  if (!d) return r.fail("ray.direction", "missing");
  if (!r.point3(*d, "ray.direction", &c->ray.direction)) return false;
  if (c->ray.direction == Point3{}) return r.fail("ray.direction", "is zero: a ray needs a direction");
  if (!read_t_range(r, *ray, c)) return false;
  // A cells case (the conservative check) names the triangle its boxes hold
  const bool has_triangle = j.contains("triangle");
  if (has_triangle != is_cells_case(*c))
    return r.fail("triangle", has_triangle ? "only a cells case (nested boxes) has a triangle" : "missing");
  if (!has_triangle) return true;
  c->polygon3.clear();
  const json& tri = j["triangle"];
  if (!tri.is_array() || tri.size() != 3) return r.fail("triangle", "expected 3 vertices");
  c->polygon3.resize(3);
  for (std::size_t i = 0; i < 3; ++i)
    if (!r.point3(tri[i], fmt::format("triangle[{}]", i), &c->polygon3[i])) return false;
  return true;
}

const std::vector<std::string> kBoxRayFields{"ray", "triangle"};

void coordinates_box(const Case& c, std::vector<double>& v) {
  const auto add = [&v](Point3 p) { v.insert(v.end(), {p.x, p.y, p.z}); };
  if (is_cells_case(c)) {
    for (const Case& cell : c.cells) add(cell.box.lo), add(cell.box.hi);
    for (Point3 p : c.polygon3) add(p);
  } else {
    add(c.box.lo), add(c.box.hi);
  }
  add(c.ray.origin), add(c.ray.direction);
  v.insert(v.end(), {c.t_range.min, c.t_range.max});
}

std::size_t vertices_box(const Case& c) { return c.polygon3.size() + (is_cells_case(c) ? 0 : 2); }

bool same_box(const Box3& a, const Box3& b) { return same(a.lo, b.lo) && same(a.hi, b.hi); }

bool same_box_ray(const Case& a, const Case& b) {
  return same_box(a.box, b.box) && same_polygon(a.polygon3, b.polygon3) && same(a.ray.origin, b.ray.origin) &&
         same(a.ray.direction, b.ray.direction) && same_bits(a.t_range.min, b.t_range.min) &&
         same_bits(a.t_range.max, b.t_range.max);
}

}  // namespace polyaudit::case_layouts

namespace polyaudit::case_layouts {

std::string box_defect(const Case& c) {
  const auto finite = [](Point3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); };
  const auto ordered = [&finite](const Box3& b) {
    return finite(b.lo) && finite(b.hi) && b.lo.x <= b.hi.x && b.lo.y <= b.hi.y && b.lo.z <= b.hi.z;
  };
  if (is_cells_case(c)) {
    for (const Case& cell : c.cells)
      if (!ordered(cell.box)) return "a box is not finite with min <= max";
    for (Point3 p : c.polygon3)
      if (!finite(p)) return "the triangle is not finite";
  } else if (!ordered(c.box)) {
    return "the box is not finite with min <= max";
  }
  if (!finite(c.ray.origin) || !finite(c.ray.direction)) return "the ray is not finite";
  if (c.ray.direction == Point3{}) return "the ray has no direction";
  if (!std::isfinite(c.t_range.min) || !(c.t_range.max > c.t_range.min) || std::isnan(c.t_range.max))
    return "the t range is not [finite t_min, t_max > t_min]";
  return "";
}

}  // namespace polyaudit::case_layouts
