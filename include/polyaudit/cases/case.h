#pragma once
// A Case is a test kind plus its inputs, in doubles, exactly as replayed.
#include <vector>

#include "polyaudit/geom/answer.h"
#include "polyaudit/geom/contract.h"
#include "polyaudit/geom/types.h"

namespace polyaudit {

/// One input to one test kind. Only the fields of `kind` are meaningful:
///  - point kinds, barycentric: polygon2 (a triangle has 3 vertices), query2;
///  - ray kinds: polygon3, ray;
///  - affine-barycentric: polygon3 (3 vertices), query3, transform.
struct Case {
  Kind kind = Kind::point_in_polygon;
  Polygon2 polygon2;
  Point2 query2;
  Polygon3 polygon3;
  Ray3 ray;
  Point3 query3;
  Affine3 transform;
};

/// True when the kind's polygon must have exactly three vertices.
constexpr bool is_triangle_kind(Kind k) {
  return k == Kind::point_in_triangle || k == Kind::ray_triangle || k == Kind::barycentric ||
         k == Kind::affine_barycentric;
}
/// True when the kind stores its polygon and query in 2D.
constexpr bool is_planar_kind(Kind k) { return is_point_kind(k) || k == Kind::barycentric; }

/// Every coordinate of the case, in a fixed order: the polygon, then the
/// query point or the ray's origin and direction (not an affine transform).
std::vector<double> case_coordinates(const Case& c);

/// Bitwise equality (distinguishes -0.0 from +0.0), used by round-trip checks.
bool bitwise_equal(const Case& a, const Case& b);

}  // namespace polyaudit
