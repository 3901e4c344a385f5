#include "generate/trivial.h"

#include <cmath>

#include <fmt/format.h>

namespace polyaudit {

double trivial_t(const RayRange& r) {
  if (r.min < 2 && 2 <= r.max) return 2;
  const double t = std::isfinite(r.max) ? r.min / 2 + r.max / 2 : 2 * r.min + 2;
  const double f = double(float(t));  // float-exact where that stays inside
  return f > r.min && f <= r.max ? f : t;
}

std::vector<Case> trivial_cases(Kind kind, const RayRange& range) {
  std::vector<Case> out;
  for (const double q : {1.0, 9.0}) {
    Case c;
    c.kind = kind;
    if (is_ray_kind(kind)) {  // the plane z = 0 from height t, straight down
      c.polygon3 = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}};
      c.ray = Ray3{{q, 1, trivial_t(range)}, {0, 0, -1}};
    } else if (is_transform_kind(kind)) {
      c.polygon3 = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}};
      c.query3 = {q, 1, 0};
    } else if (is_rings_kind(kind)) {  // a square with a square hole: inside, then in the hole
      c.polygon2 = {{0, 0}, {8, 0}, {8, 8}, {0, 8}, {2, 2}, {2, 6}, {6, 6}, {6, 2}};
      c.ring_start = {0, 4, 8};
      c.query2 = q == 1 ? Point2{1, 1} : Point2{4, 4};
    } else {
      c.polygon2 = {{0, 0}, {4, 0}, {0, 4}};
      c.query2 = {q, 1};
    }
    out.push_back(c);
  }
  return out;
}

std::string describe_trivial(const Case& c) {
  if (is_ray_kind(c.kind))
    return fmt::format("the ray from ({}, {}, {}) straight down onto the triangle (0,0,0), (4,0,0), (0,4,0)",
                       c.ray.origin.x, c.ray.origin.y, c.ray.origin.z);
  if (is_rings_kind(c.kind))
    return fmt::format("the point ({}, {}) and the square (0,0)..(8,8) with the hole (2,2)..(6,6)", c.query2.x,
                       c.query2.y);
  const Point2 q = is_transform_kind(c.kind) ? Point2{c.query3.x, c.query3.y} : c.query2;
  return fmt::format("the point ({}, {}) and the triangle (0,0), (4,0), (0,4)", q.x, q.y);
}

}  // namespace polyaudit
