#include "check/domain.h"

#include <algorithm>
#include <cmath>

#include "check/kind_comparisons.h"
#include "geom/project.h"
#include "geom/ring_sweep.h"
#include "kinds/kind_module.h"
#include "oracle/predicates.h"

namespace polyaudit {
namespace {

int sign(Orientation o) { return int(o); }

/// The exact predicates of the sweep, on doubles (finite ones: the caller checks).
struct DoubleGeometry {
  int orient(Point2 a, Point2 b, Point2 c) const { return sign(exact_orientation(a, b, c)); }
  bool less(Point2 a, Point2 b) const { return a.x < b.x || (a.x == b.x && a.y < b.y); }
  bool equal(Point2 a, Point2 b) const { return a.x == b.x && a.y == b.y; }
};

bool finite(const Polygon2& p) {
  return std::all_of(p.begin(), p.end(), [](Point2 v) { return std::isfinite(v.x) && std::isfinite(v.y); });
}

}  // namespace

bool simple_polygon(const Polygon2& p) { return finite(p) && simple_ring(p, DoubleGeometry{}); }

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

/// Some three vertices are not collinear: against the line through the
/// first vertex and the first one distinct from it.
bool nondegenerate(const Polygon2& p) {
  if (p.size() < 3) return false;
  const auto other = std::find_if(p.begin(), p.end(), [&](Point2 v) { return !(v == p.front()); });
  if (other == p.end()) return false;
  return std::any_of(other + 1, p.end(),
                     [&](Point2 v) { return exact_orientation(p.front(), *other, v) != Orientation::zero; });
}

/// The OGC rules on a multipolygon's rings (each already valid on its own).
bool valid_rings(const Case& c) {
  std::vector<Polygon2> rings;
  rings.reserve(ring_count(c));
  for (std::size_t k = 0; k < ring_count(c); ++k) rings.push_back(ring_case(c, k).polygon2);
  std::vector<const Polygon2*> views;
  views.reserve(rings.size());
  for (const Polygon2& r : rings) views.push_back(&r);
  return rings_touch_at_most_once(views, DoubleGeometry{});
}

/// c's coordinates in this thread's reused buffer (valid until its next
/// call): the contract is asked per target-case.
const std::vector<double>& coordinates_of(const Case& c) {
  thread_local std::vector<double> v;
  v.clear();
  append_coordinates(c, v);
  return v;
}

}  // namespace

bool float_exact(const Case& c) {
  for (double v : coordinates_of(c))
    if (std::isfinite(v) && double(float(v)) != v) return false;
  if (is_transform_kind(c.kind))
    for (const auto& row : c.transform.m)
      for (double v : row)
        if (double(float(v)) != v) return false;
  return true;
}

bool in_domain(const Domain& d, const Case& c) { return d.everything() || kind_module(c.kind).in_domain(d, c); }

namespace {

/// The coordinates within the declared magnitudes (and finite), then the
/// polygon p (the case's, in its plane) simple, convex, non-degenerate as declared.
bool coordinates_and_polygon_in_domain(const Domain& d, const Case& c, const Polygon2& p) {
  for (double v : coordinates_of(c)) {
    if (d.finite && !std::isfinite(v)) return false;
    if (v != 0 && (std::fabs(v) < d.min_magnitude || std::fabs(v) > d.max_magnitude)) return false;
  }
  if (!d.simple && !d.convex && !d.nondegenerate) return true;
  if (d.nondegenerate && !nondegenerate(p)) return false;
  return d.convex ? convex(p) : (!d.simple || simple_polygon(p));
}

}  // namespace

namespace kind_domains {

bool planar(const Domain& d, const Case& c) { return coordinates_and_polygon_in_domain(d, c, c.polygon2); }

bool spatial(const Domain& d, const Case& c) {  // the polygon projected along its dominant normal axis
  Polygon2 p;
  if (c.polygon3.size() >= 3) project_polygon<double>(c.polygon3, polygon_axis<double>(c.polygon3), p);
  return coordinates_and_polygon_in_domain(d, c, p);
}

bool rings(const Domain& d, const Case& c) {  // every ring, each judged as a polygon of its own
  for (std::size_t k = 0; k < ring_count(c); ++k)
    if (!in_domain(d, ring_case(c, k))) return false;
  return !d.valid || valid_rings(c);
}

bool mesh(const Domain& d, const Case& c) {
  if (d.simple || d.convex || d.valid) return false;
  Domain coordinates = d;  // the coordinates' items only: the faces are judged below
  coordinates.nondegenerate = false;
  if (!coordinates_and_polygon_in_domain(coordinates, c, {})) return false;
  if (!d.nondegenerate) return true;
  for (const Face& f : c.faces) {  // collinear iff every axis projection has zero area
    const Polygon3 tri{c.polygon3[f[0]], c.polygon3[f[1]], c.polygon3[f[2]]};
    bool flat = true;
    for (int axis = 0; axis < 3 && flat; ++axis) {
      Polygon2 p;
      project_polygon<double>(tri, axis, p);
      flat = !nondegenerate(p);
    }
    if (flat) return false;
  }
  return true;
}

bool box(const Domain& d, const Case& c) {
  // A box is simple, convex and valid; nondegenerate means not flat. The
  // coordinates are the box's and the ray's: t_max = inf is no coordinate.
  for (Point3 p : {c.box.lo, c.box.hi, c.ray.origin, c.ray.direction})
    for (double v : {p.x, p.y, p.z}) {
      if (d.finite && !std::isfinite(v)) return false;
      if (v != 0 && (std::fabs(v) < d.min_magnitude || std::fabs(v) > d.max_magnitude)) return false;
    }
  return !d.nondegenerate || (c.box.lo.x < c.box.hi.x && c.box.lo.y < c.box.hi.y && c.box.lo.z < c.box.hi.z);
}

}  // namespace kind_domains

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
