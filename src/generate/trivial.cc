#include "generate/trivial.h"

#include <cmath>

#include <fmt/format.h>

#include "generate/kind_generators.h"
#include "kinds/kind_module.h"

namespace polyaudit {

double trivial_t(const RayRange& r) {
  if (r.min < 2 && 2 <= r.max) return 2;
  const double t = std::isfinite(r.max) ? r.min / 2 + r.max / 2 : 2 * r.min + 2;
  const double f = double(float(t));  // float-exact where that stays inside
  return f > r.min && f <= r.max ? f : t;
}

namespace trivial {

void polygon(bool inside, const RayRange&, Case& c) {
  c.polygon2 = {{0, 0}, {4, 0}, {0, 4}};
  c.query2 = {inside ? 1.0 : 9.0, 1};
}

void multipolygon(bool inside, const RayRange&, Case& c) {  // a square with a square hole: inside, then in the hole
  c.polygon2 = {{0, 0}, {8, 0}, {8, 8}, {0, 8}, {2, 2}, {2, 6}, {6, 6}, {6, 2}};
  c.ring_start = {0, 4, 8};
  c.query2 = inside ? Point2{1, 1} : Point2{4, 4};
}

void ray(bool inside, const RayRange& range, Case& c) {  // the plane z = 0 from height t, straight down
  c.polygon3 = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}};
  c.ray = Ray3{{inside ? 1.0 : 9.0, 1, trivial_t(range)}, {0, 0, -1}};
}

void affine(bool inside, const RayRange&, Case& c) {
  c.polygon3 = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}};
  c.query3 = {inside ? 1.0 : 9.0, 1, 0};
}

namespace {
std::string point_and_triangle(Point2 q) {
  return fmt::format("the point ({}, {}) and the triangle (0,0), (4,0), (0,4)", q.x, q.y);
}
}  // namespace

std::string describe_polygon(const Case& c) { return point_and_triangle(c.query2); }

std::string describe_multipolygon(const Case& c) {
  return fmt::format("the point ({}, {}) and the square (0,0)..(8,8) with the hole (2,2)..(6,6)", c.query2.x,
                     c.query2.y);
}

std::string describe_ray(const Case& c) {
  return fmt::format("the ray from ({}, {}, {}) straight down onto the triangle (0,0,0), (4,0,0), (0,4,0)",
                     c.ray.origin.x, c.ray.origin.y, c.ray.origin.z);
}

std::string describe_affine(const Case& c) { return point_and_triangle({c.query3.x, c.query3.y}); }

}  // namespace trivial

std::vector<Case> trivial_cases(Kind kind, const RayRange& range) {
  std::vector<Case> out;
  for (const bool inside : {true, false}) {
    Case c;
    c.kind = kind;
    kind_module(kind).trivial_case(inside, range, c);
    out.push_back(c);
  }
  return out;
}

std::string describe_trivial(const Case& c) { return kind_module(c.kind).describe_trivial(c); }

}  // namespace polyaudit
