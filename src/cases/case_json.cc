#include "cases/case_json.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>

#include <fmt/format.h>

#include "cases/hexfloat.h"
#include "cases/json_text.h"
#include "io/text_file.h"

namespace polyaudit {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxVertices = 100000;

// --- writing -------------------------------------------------------------

json num(double d) { return hexfloat(d); }
json point(Point2 p) { return json::array({num(p.x), num(p.y)}); }
json point(Point3 p) { return json::array({num(p.x), num(p.y), num(p.z)}); }
template <class P>
json points(const std::vector<P>& ps) {
  json a = json::array();
  for (const P& p : ps) a.push_back(point(p));
  return a;
}

const char* polygon_field(Kind k) { return is_rings_kind(k) ? "rings" : is_triangle_kind(k) ? "triangle" : "polygon"; }

/// A multipolygon's rings: [[[x, y], ...], ...].
json rings(const Case& c) {
  json a = json::array();
  for (std::size_t k = 0; k < ring_count(c); ++k) {
    const auto [first, last] = ring_span(c, k);
    a.push_back(
        points(Polygon2(c.polygon2.begin() + std::ptrdiff_t(first), c.polygon2.begin() + std::ptrdiff_t(last))));
  }
  return a;
}

/// The polygon of c as written: its vertices, or its rings.
json shape(const Case& c) {
  if (is_rings_kind(c.kind)) return rings(c);
  return is_planar_kind(c.kind) ? points(c.polygon2) : points(c.polygon3);
}

// --- reading -------------------------------------------------------------

// A reader that stops at the first error, naming the field path it was at.
struct Reader {
  std::string* err;

  bool fail(const std::string& path, const std::string& what) const {
    *err = fmt::format("field '{}': {}", path, what);
    return false;
  }
  bool number(const json& j, const std::string& path, double* out) const {
    std::string why;
    if (j.is_string()) {
      if (!parse_double(j.get_ref<const std::string&>(), out, &why)) return fail(path, why);
      return true;
    }
    if (j.is_number_float()) {
      *out = j.get<double>();
      if (!std::isfinite(*out)) return fail(path, "not a finite number");
      return true;
    }
    if (j.is_number_unsigned()) {  // JSON's positive integers
      const auto u = j.get<std::uint64_t>();
      const double d = static_cast<double>(u);
      if (d >= 18446744073709551616.0 || static_cast<std::uint64_t>(d) != u)
        return fail(path, fmt::format("integer {} is not exactly representable as a double", u));
      *out = d;
      return true;
    }
    if (j.is_number_integer()) {
      // Integers beyond 2^53 would round silently: insist on exact ones.
      const auto i = j.get<std::int64_t>();
      const double d = static_cast<double>(i);
      if (d >= 9223372036854775808.0 || static_cast<std::int64_t>(d) != i)
        return fail(path, fmt::format("integer {} is not exactly representable as a double", i));
      *out = d;
      return true;
    }
    return fail(path, fmt::format("expected a number (hexfloat string or decimal), got {}", j.type_name()));
  }
  bool coords(const json& j, const std::string& path, std::size_t dim, double* out) const {
    if (!j.is_array()) return fail(path, fmt::format("expected an array of {} numbers, got {}", dim, j.type_name()));
    if (j.size() != dim) return fail(path, fmt::format("expected {} coordinates, got {}", dim, j.size()));
    for (std::size_t i = 0; i < dim; ++i)
      if (!number(j[i], fmt::format("{}[{}]", path, i), &out[i])) return false;
    return true;
  }
  bool point2(const json& j, const std::string& path, Point2* p) const {
    double c[2];
    if (!coords(j, path, 2, c)) return false;
    *p = {c[0], c[1]};
    return true;
  }
  bool point3(const json& j, const std::string& path, Point3* p) const {
    double c[3];
    if (!coords(j, path, 3, c)) return false;
    *p = {c[0], c[1], c[2]};
    return true;
  }
  template <class P, class F>
  bool polygon(const json& obj, Kind kind, std::vector<P>* out, F read_point) const {
    const std::string field = polygon_field(kind);
    const json* j = member(obj, field);
    return j && vertices(*j, field, kind, out, read_point);
  }
  template <class P, class F>
  bool vertices(const json& vs, const std::string& field, Kind kind, std::vector<P>* out, F read_point) const {
    const json* j = &vs;
    if (!j->is_array()) return fail(field, fmt::format("expected an array of vertices, got {}", j->type_name()));
    if (is_triangle_kind(kind) && j->size() != 3)
      return fail(field, fmt::format("a triangle must have exactly 3 vertices, got {}", j->size()));
    if (j->size() < 3) return fail(field, fmt::format("need at least 3 vertices, got {}", j->size()));
    if (j->size() > kMaxVertices)
      return fail(field, fmt::format("{} vertices: more than the limit of {}", j->size(), kMaxVertices));
    out->resize(j->size());
    for (std::size_t i = 0; i < j->size(); ++i)
      if (!(this->*read_point)((*j)[i], fmt::format("{}[{}]", field, i), &(*out)[i])) return false;
    return true;
  }
  /// A multipolygon's rings at j (the field's value), into c.
  bool rings(const json& j, const std::string& field, Case* c) const {
    if (!j.is_array()) return fail(field, fmt::format("expected an array of rings, got {}", j.type_name()));
    if (j.empty()) return fail(field, "need at least 1 ring");
    c->polygon2.clear();
    c->ring_start = {0};
    for (std::size_t k = 0; k < j.size(); ++k) {
      Polygon2 ring;
      if (!vertices(j[k], fmt::format("{}[{}]", field, k), kind_row(c->kind).one_ring, &ring, &Reader::point2))
        return false;
      if (c->polygon2.size() + ring.size() > kMaxVertices)
        return fail(field, fmt::format("more than the limit of {} vertices in all", kMaxVertices));
      c->polygon2.insert(c->polygon2.end(), ring.begin(), ring.end());
      c->ring_start.push_back(c->polygon2.size());
    }
    return true;
  }
  const json* member(const json& obj, const std::string& key) const {
    auto it = obj.find(key);
    if (it == obj.end()) {
      fail(key, "missing");
      return nullptr;
    }
    return &*it;
  }
};

/// A cells case's "cells": an array of at least two polygons of the kind.
template <class P, class F>
bool read_cells(const Reader& r, const json& obj, Case* c, std::vector<P> Case::*poly, F read_point) {
  const json& cells = obj["cells"];
  if (!cells.is_array()) return r.fail("cells", fmt::format("expected an array of cells, got {}", cells.type_name()));
  if (cells.size() < 2) return r.fail("cells", fmt::format("need at least 2 cells, got {}", cells.size()));
  if (cells.size() > 4096) return r.fail("cells", fmt::format("{} cells: more than the limit of 4096", cells.size()));
  c->cells.resize(cells.size());
  std::size_t total = 0;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    c->cells[k].kind = c->kind;
    const std::string field = fmt::format("cells[{}]", k);
    if (is_rings_kind(c->kind) ? !r.rings(cells[k], field, &c->cells[k])
                               : !r.vertices(cells[k], field, c->kind, &(c->cells[k].*poly), read_point))
      return false;
    total += is_rings_kind(c->kind) ? c->cells[k].polygon2.size() : (c->cells[k].*poly).size();
    if (total > kMaxVertices)
      return r.fail(field, fmt::format("more than the limit of {} vertices in all cells", kMaxVertices));
  }
  return true;
}

std::set<std::string> allowed_fields(Kind k, bool cells) {
  std::set<std::string> f{"kind", "note"};
  f.insert(cells ? "cells" : polygon_field(k));
  if (is_ray_kind(k))
    f.insert("ray");
  else
    f.insert("query");
  if (is_transform_kind(k)) f.insert("transform");
  return f;
}

}  // namespace

nlohmann::json case_to_json(const Case& c) {
  json j;
  j["kind"] = std::string(name(c.kind));
  const char* poly = polygon_field(c.kind);
  if (is_cells_case(c)) {
    json cells = json::array();
    for (const Case& cell : c.cells) cells.push_back(shape(cell));
    j["cells"] = cells;
    if (is_planar_kind(c.kind))
      j["query"] = point(c.query2);
    else
      j["ray"] = {{"origin", point(c.ray.origin)}, {"direction", point(c.ray.direction)}};
    return j;
  }
  if (is_planar_kind(c.kind)) {
    j[poly] = shape(c);
    j["query"] = point(c.query2);
  } else if (is_ray_kind(c.kind)) {
    j[poly] = points(c.polygon3);
    j["ray"] = {{"origin", point(c.ray.origin)}, {"direction", point(c.ray.direction)}};
  } else {
    j[poly] = points(c.polygon3);
    j["query"] = point(c.query3);
    json rows = json::array();
    for (const auto& row : c.transform.m)
      rows.push_back(json::array({num(row[0]), num(row[1]), num(row[2]), num(row[3])}));
    j["transform"] = rows;
  }
  return j;
}

bool case_from_json(const nlohmann::json& in, Case* out, std::string* err) {
  Reader r{err};
  const json* jp = &in;
  if (in.is_object() && in.contains("case") && in["case"].is_object()) jp = &in["case"];
  const json& j = *jp;
  if (!j.is_object()) return r.fail("(case)", fmt::format("expected an object, got {}", j.type_name()));
  const json* kind = r.member(j, "kind");
  if (!kind) return false;
  if (!kind->is_string()) return r.fail("kind", fmt::format("expected a string, got {}", kind->type_name()));
  auto k = parse_kind(kind->get_ref<const std::string&>());
  if (!k) return r.fail("kind", fmt::format("unknown kind '{}'", kind->get<std::string>()));
  Case c;
  c.kind = *k;
  const bool cells = j.contains("cells");
  if (cells && !has_cells_checks(c.kind))
    return r.fail("cells", fmt::format("kind '{}' has no cells cases", name(c.kind)));
  const auto allowed = allowed_fields(c.kind, cells);
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!allowed.count(it.key())) return r.fail(it.key(), fmt::format("unknown field for kind '{}'", name(c.kind)));
  if (cells && !(is_planar_kind(c.kind) ? read_cells(r, j, &c, &Case::polygon2, &Reader::point2)
                                        : read_cells(r, j, &c, &Case::polygon3, &Reader::point3)))
    return false;
  if (is_rings_kind(c.kind) && !cells) {
    const json* rs = r.member(j, "rings");
    if (!rs || !r.rings(*rs, "rings", &c)) return false;
    const json* q = r.member(j, "query");
    if (!q || !r.point2(*q, "query", &c.query2)) return false;
  } else if (is_planar_kind(c.kind)) {
    if (!cells && !r.polygon(j, c.kind, &c.polygon2, &Reader::point2)) return false;
    const json* q = r.member(j, "query");
    if (!q || !r.point2(*q, "query", &c.query2)) return false;
  } else {
    if (!cells && !r.polygon(j, c.kind, &c.polygon3, &Reader::point3)) return false;
    if (is_ray_kind(c.kind)) {
      const json* ray = r.member(j, "ray");
      if (!ray) return false;
      if (!ray->is_object()) return r.fail("ray", fmt::format("expected an object, got {}", ray->type_name()));
      for (auto it = ray->begin(); it != ray->end(); ++it)
        if (it.key() != "origin" && it.key() != "direction") return r.fail("ray." + it.key(), "unknown field");
      const json* o = r.member(*ray, "origin");
      if (!o) return r.fail("ray.origin", "missing");
      if (!r.point3(*o, "ray.origin", &c.ray.origin)) return false;
      const json* d = r.member(*ray, "direction");
      if (!d) return r.fail("ray.direction", "missing");
      if (!r.point3(*d, "ray.direction", &c.ray.direction)) return false;
    } else {
      const json* q = r.member(j, "query");
      if (!q || !r.point3(*q, "query", &c.query3)) return false;
      const json* t = r.member(j, "transform");
      if (!t) return false;
      if (!t->is_array() || t->size() != 3) return r.fail("transform", "expected 3 rows of 4 numbers ([A | d])");
      for (std::size_t i = 0; i < 3; ++i)
        if (!r.coords((*t)[i], fmt::format("transform[{}]", i), 4, c.transform.m[i].data())) return false;
    }
  }
  *out = std::move(c);
  return true;
}

bool parse_case_text(const std::string& text, const std::string& path, std::vector<LocatedCase>* out,
                     std::string* err) {
  JsonRecords records;
  if (!parse_json_records(text, path, JsonReadOptions{}, &records, err)) return false;
  if (records.records.empty()) {
    *err = fmt::format("{}:1: no case in file", path);
    return false;
  }
  for (JsonRecord& r : records.records) {
    if (is_summary_record(r.value)) continue;
    LocatedCase lc;
    lc.line = r.line;
    std::string why;
    if (!case_from_json(r.value, &lc.value, &why)) {
      *err = fmt::format("{}:{}: {}", path, r.line, why);
      return false;
    }
    out->push_back(std::move(lc));
  }
  return true;
}

bool read_case_file(const std::string& path, std::vector<LocatedCase>* out, std::string* err) {
  std::string text;
  return read_text_file(path, &text, err) && parse_case_text(text, path, out, err);
}

}  // namespace polyaudit
