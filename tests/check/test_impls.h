#pragma once
// Implementations for the tests: an exact one built on the oracle, and
// deliberately broken ones, each producing one mismatch class.
#include <cmath>
#include <limits>

#include "impl/registry.h"
#include "oracle/oracle.h"

namespace polyaudit::testing {

inline Case point_case(Kind k, const Polygon2& poly, Point2 q) {
  Case c;
  c.kind = k;
  c.polygon2 = poly;
  c.query2 = q;
  return c;
}
inline Case ray_case(const Polygon3& poly, const Ray3& r) {
  Case c;
  c.kind = poly.size() == 3 ? Kind::ray_triangle : Kind::ray_polygon;
  c.polygon3 = poly;
  c.ray = r;
  return c;
}

/// Exact answers, boundary reported: never a mismatch.
inline Side exact_point(const Polygon2& p, Point2 q, Scratch&) {
  return exact_side(cgal_truth(point_case(Kind::point_in_polygon, p, q)), FillRule::evenodd);
}
inline RayAnswer exact_ray(const Polygon3& p, const Ray3& r, Scratch&) {
  const Truth t = cgal_truth(ray_case(p, r));
  return {exact_hit(t, FillRule::evenodd), t.t.get_d()};
}
inline BarycentricAnswer exact_lambda(const Polygon2& tri, Point2 q, Scratch&) {
  const Truth t = cgal_truth(point_case(Kind::barycentric, tri, q));
  if (t.triangle_degenerate) return {true, {}};
  return {false, {t.lambda[0].get_d(), t.lambda[1].get_d(), t.lambda[2].get_d()}};
}
inline BarycentricAnswer exact_affine_lambda(const Polygon3& tri, Point3 q, const Affine3& f, Scratch&) {
  Case c;
  c.kind = Kind::affine_barycentric;
  c.polygon3 = tri, c.query3 = q, c.transform = f;
  const Truth t = cgal_truth(c);
  if (t.triangle_degenerate) return {true, {}};
  return {false, {t.lambda[0].get_d(), t.lambda[1].get_d(), t.lambda[2].get_d()}};
}

/// Crossing test with <= at both ends: a vertex on the ray counts twice.
inline Side crossing_both_ends(const Polygon2& p, Point2 q, Scratch&) {
  bool odd = false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point2 a = p[i], b = p[(i + 1) % p.size()];
    const bool spans = (a.y <= q.y && q.y <= b.y) || (b.y <= q.y && q.y <= a.y);
    if (spans && a.y != b.y && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x) odd = !odd;
  }
  return odd ? Side::inside : Side::outside;
}
/// Says "boundary" whenever the query shares a y with a vertex.
inline Side boundary_on_vertex_rows(const Polygon2& p, Point2 q, Scratch& s) {
  for (Point2 v : p)
    if (v.y == q.y) return Side::boundary;
  return exact_point(p, q, s);
}
/// Boundary points as outside (an open test), under a closed or half-open label.
inline Side open_point(const Polygon2& p, Point2 q, Scratch& s) {
  const Side e = exact_point(p, q, s);
  return e == Side::boundary ? Side::outside : e;
}
/// Boundary points as inside (a closed test), under a half-open label.
inline Side closed_point(const Polygon2& p, Point2 q, Scratch& s) {
  const Side e = exact_point(p, q, s);
  return e == Side::boundary ? Side::inside : e;
}
/// Exact, except that it depends on which way the vertices are listed.
inline Side order_dependent(const Polygon2& p, Point2 q, Scratch& s) {
  const Side e = exact_point(p, q, s);
  if (e == Side::boundary || !(p[0].x < p[1].x)) return e;
  return e == Side::inside ? Side::outside : Side::inside;
}
/// A value outside the answer set.
inline Side out_of_range(const Polygon2&, Point2, Scratch&) { return static_cast<Side>(7); }
/// Boundary hits as misses (an open test) under a closed label.
inline RayAnswer open_ray(const Polygon3& p, const Ray3& r, Scratch& s) {
  RayAnswer a = exact_ray(p, r, s);
  if (a.hit == Hit::boundary) a.hit = Hit::miss;
  return a;
}
/// Lambda off by 1e-9.
inline BarycentricAnswer lambda_off(const Polygon2& tri, Point2 q, Scratch& s) {
  BarycentricAnswer a = exact_lambda(tri, q, s);
  for (double& l : a.lambda) l += 1e-9;
  return a;
}
/// NaN lambda.
inline BarycentricAnswer lambda_nan(const Polygon2& tri, Point2 q, Scratch& s) {
  BarycentricAnswer a = exact_lambda(tri, q, s);
  a.lambda[1] = std::numeric_limits<double>::quiet_NaN();
  return a;
}
/// Affine pipeline that loses the sign of the first coordinate.
inline BarycentricAnswer affine_sign_lost(const Polygon3& tri, Point3 q, const Affine3& f, Scratch& s) {
  BarycentricAnswer a = exact_affine_lambda(tri, q, f, s);
  a.lambda[0] = std::fabs(a.lambda[0]);
  return a;
}

inline Impl make_impl(std::string name, std::vector<Kind> kinds, Policy policy) {
  Impl i;
  i.name = i.algorithm = std::move(name);
  i.kinds = std::move(kinds);
  i.policy = policy;
  i.fill_rule = FillRule::evenodd;
  return i;
}

}  // namespace polyaudit::testing
