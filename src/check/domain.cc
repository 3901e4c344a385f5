#include "polyaudit/check/domain.h"

#include <cmath>

#include "polyaudit/geom/project.h"
#include "polyaudit/oracle/predicates.h"

namespace polyaudit {
namespace {

/// The polygon in 2D: as given, or projected along its dominant normal axis.
Polygon2 plane_polygon(const Case& c) {
  if (is_planar_kind(c.kind)) return c.polygon2;
  Polygon2 out;
  if (c.polygon3.size() >= 3) project_polygon<double>(c.polygon3, polygon_axis<double>(c.polygon3), out);
  return out;
}

int sign(Orientation o) { return int(o); }

/// True when the closed segments ab and cd share a point.
bool segments_meet(Point2 a, Point2 b, Point2 c, Point2 d) {
  const int o1 = sign(exact_orientation(a, b, c)), o2 = sign(exact_orientation(a, b, d));
  const int o3 = sign(exact_orientation(c, d, a)), o4 = sign(exact_orientation(c, d, b));
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  auto within = [](Point2 p, Point2 q, Point2 r) {  // r on segment pq, given collinear
    return std::fmin(p.x, q.x) <= r.x && r.x <= std::fmax(p.x, q.x) && std::fmin(p.y, q.y) <= r.y &&
           r.y <= std::fmax(p.y, q.y);
  };
  return (o1 == 0 && within(a, b, c)) || (o2 == 0 && within(a, b, d)) || (o3 == 0 && within(c, d, a)) ||
         (o4 == 0 && within(c, d, b));
}

/// For p, q, r on one line: true when q and r lie on the same side of p
/// (signs of differences are exact in floating point).
bool same_way(Point2 p, Point2 q, Point2 r) {
  auto sgn = [](double a, double b) { return (a > b) - (a < b); };
  const int qx = sgn(q.x, p.x), rx = sgn(r.x, p.x);
  if (qx != 0 || rx != 0) return qx == rx;
  return sgn(q.y, p.y) == sgn(r.y, p.y);
}

}  // namespace

bool simple_polygon(const Polygon2& p) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (p[i].x == p[j].x && p[i].y == p[j].y) return false;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      const Point2 a = p[i], b = p[(i + 1) % n], c = p[j], d = p[(j + 1) % n];
      if (!adjacent) {
        if (segments_meet(a, b, c, d)) return false;
        continue;
      }
      // Consecutive edges overlap when they fold back along one line
      const Point2 shared = j == i + 1 ? b : a, before = j == i + 1 ? a : b, after = j == i + 1 ? d : c;
      if (exact_orientation(before, shared, after) == Orientation::zero && same_way(shared, before, after))
        return false;
    }
  return true;
}

namespace {

/// Simple, and every turn the same way (or straight).
bool convex(const Polygon2& p) {
  if (!simple_polygon(p)) return false;
  int turn = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int s = sign(exact_orientation(p[i], p[(i + 1) % p.size()], p[(i + 2) % p.size()]));
    if (s != 0 && turn != 0 && s != turn) return false;
    if (s != 0) turn = s;
  }
  return true;
}

/// Some three vertices are not collinear.
bool nondegenerate(const Polygon2& p) {
  for (std::size_t i = 2; i < p.size(); ++i)
    for (std::size_t j = 1; j < i; ++j)
      if (exact_orientation(p[0], p[j], p[i]) != Orientation::zero) return true;
  return false;
}

/// r on the closed segment pq (exactly: collinear, within its box).
bool on_segment(Point2 p, Point2 q, Point2 r) {
  return exact_orientation(p, q, r) == Orientation::zero && std::fmin(p.x, q.x) <= r.x && r.x <= std::fmax(p.x, q.x) &&
         std::fmin(p.y, q.y) <= r.y && r.y <= std::fmax(p.y, q.y);
}

/// Rings a and b (simple each) meet at most at one point, where neither
/// crosses the other: every contact is then a vertex of one ring on the other.
bool touch_at_most_once(const Polygon2& a, const Polygon2& b) {
  std::vector<Point2> contacts;
  const auto note = [&](Point2 p) {
    for (Point2 q : contacts)
      if (q.x == p.x && q.y == p.y) return;
    contacts.push_back(p);
  };
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) {
      const Point2 p = a[i], q = a[(i + 1) % a.size()], r = b[j], s = b[(j + 1) % b.size()];
      if (!segments_meet(p, q, r, s)) continue;
      // A contact that is no endpoint of either edge is a crossing
      const bool at_vertex = on_segment(p, q, r) || on_segment(p, q, s) || on_segment(r, s, p) || on_segment(r, s, q);
      if (!at_vertex) return false;
      // Two endpoints on the other edge: the edges overlap along a line
      const int ends = on_segment(p, q, r) + on_segment(p, q, s) + on_segment(r, s, p) + on_segment(r, s, q);
      const bool shared_end = (p == r || p == s || q == r || q == s);
      if (ends > (shared_end ? 2 : 1)) return false;
      for (Point2 v : {p, q})
        if (on_segment(r, s, v)) note(v);
      for (Point2 v : {r, s})
        if (on_segment(p, q, v)) note(v);
      if (contacts.size() > 1) return false;
    }
  return true;
}

/// The OGC rules on a multipolygon's rings (each already valid on its own).
bool valid_rings(const Case& c) {
  const std::size_t n = ring_count(c);
  std::vector<Polygon2> rings;
  for (std::size_t k = 0; k < n; ++k) rings.push_back(ring_case(c, k).polygon2);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (!touch_at_most_once(rings[i], rings[j])) return false;
  return true;
}

}  // namespace

bool float_exact(const Case& c) {
  for (double v : case_coordinates(c))
    if (std::isfinite(v) && double(float(v)) != v) return false;
  if (c.kind == Kind::affine_barycentric)
    for (const auto& row : c.transform.m)
      for (double v : row)
        if (double(float(v)) != v) return false;
  return true;
}

bool in_domain(const Domain& d, const Case& c) {
  if (d.everything()) return true;
  if (c.kind == Kind::point_in_multipolygon) {  // every ring, each judged as a polygon of its own
    for (std::size_t k = 0; k < ring_count(c); ++k)
      if (!in_domain(d, ring_case(c, k))) return false;
    return !d.valid || valid_rings(c);
  }
  for (double v : case_coordinates(c)) {
    if (d.finite && !std::isfinite(v)) return false;
    if (v != 0 && (std::fabs(v) < d.min_magnitude || std::fabs(v) > d.max_magnitude)) return false;
  }
  if (!d.simple && !d.convex && !d.nondegenerate) return true;
  const Polygon2 p = plane_polygon(c);
  if (d.nondegenerate && !nondegenerate(p)) return false;
  return d.convex ? convex(p) : (!d.simple || simple_polygon(p));
}

bool in_contract(const Impl& impl, const Case& c) {
  if (is_cells_case(c)) {
    for (std::size_t k = 0; k < c.cells.size(); ++k)
      if (!in_contract(impl, cell_case(c, k))) return false;
    return true;
  }
  if (!applies(impl, c.kind) || !in_domain(impl.domain, c)) return false;
  return impl.plugin.empty() || impl.lane != Lane::float32 || float_exact(c);
}

}  // namespace polyaudit
