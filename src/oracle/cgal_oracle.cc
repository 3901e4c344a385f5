// The primary exact oracle, on CGAL's predicates and rational kernels.
// Tie rules (shared with the GMP oracle, so the two can be compared field by field):
//  - a query equal to several vertices is on the lowest-index one; a query on
//    several edges (and no vertex) is on the lowest-index edge;
//  - winding is counted with PNPOLY's rule: edge (a, b) counts when exactly
//    one end is strictly above q, +1 upward with q strictly left, -1 downward
//    with q strictly right. Off the boundary this is the winding number.
#include <CGAL/Barycentric_coordinates_2/triangle_coordinates_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Polygon_with_holes_2.h>

#include "exact_kernel.h"
#include "kinds/kind_module.h"
#include "oracle/kind_truths.h"
#include "oracle/oracle.h"
#include "oracle/rational.h"

namespace polyaudit {
namespace {

using oracle::Epick;
using oracle::epick;
using oracle::exact;
using oracle::Integer;
using oracle::orient;
using oracle::Rational;

// --- 2D location, written once over a CGAL kernel ---------------------------

template <class K>
void locate_2d(const std::vector<typename K::Point_2>& poly, const typename K::Point_2& q, Truth& t) {
  const std::size_t n = poly.size();
  t.boundary = Boundary::none;
  t.index = -1;
  for (std::size_t i = 0; i < n && t.boundary == Boundary::none; ++i)
    if (poly[i] == q) t.boundary = Boundary::vertex, t.index = int(i);
  for (std::size_t i = 0; i < n && t.boundary == Boundary::none; ++i) {
    const auto& a = poly[i];
    const auto& b = poly[(i + 1) % n];
    if (a != b && orient(a, b, q) == CGAL::COLLINEAR && CGAL::collinear_are_ordered_along_line(a, q, b))
      t.boundary = Boundary::edge, t.index = int(i);
  }
  long w = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = poly[i];
    const auto& b = poly[(i + 1) % n];
    const bool a_above = CGAL::compare_y(a, q) == CGAL::LARGER;
    const bool b_above = CGAL::compare_y(b, q) == CGAL::LARGER;
    if (a_above == b_above) continue;
    const CGAL::Orientation o = orient(a, b, q);
    if (!a_above && o == CGAL::LEFT_TURN) ++w;
    if (a_above && o == CGAL::RIGHT_TURN) --w;
  }
  t.half_open_winding = w;
  t.winding = t.boundary == Boundary::none ? w : 0;
  if (t.boundary == Boundary::vertex) add(t.degeneracy, Degeneracy::on_vertex);
  if (t.boundary == Boundary::edge) add(t.degeneracy, Degeneracy::on_edge);
}

// --- polygon shape classes ---------------------------------------------------

/// Consecutive repeated vertices merged, cyclically.
template <class P>
std::vector<P> merge_repeats(const std::vector<P>& poly) {
  std::vector<P> m;
  for (const P& p : poly)
    if (m.empty() || m.back() != p) m.push_back(p);
  while (m.size() > 1 && m.back() == m.front()) m.pop_back();
  return m;
}

Degeneracies shape_classes_2(const std::vector<Epick::Point_2>& poly) {
  Degeneracies d = 0;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i)
    if (poly[i] == poly[(i + 1) % n]) add(d, Degeneracy::zero_length_edge);
  const auto m = merge_repeats(poly);
  bool all_collinear = true;
  for (std::size_t i = 2; i < m.size() && all_collinear; ++i)
    if (orient(m[0], m[1], m[i]) != CGAL::COLLINEAR) all_collinear = false;
  if (all_collinear) add(d, Degeneracy::degenerate_polygon);
  if (m.size() < 3) return d;
  for (std::size_t i = 0; i < m.size(); ++i)
    if (orient(m[(i + m.size() - 1) % m.size()], m[i], m[(i + 1) % m.size()]) == CGAL::COLLINEAR)
      add(d, Degeneracy::collinear_edges);
  // CGAL's sweep (O(n log n), on Epick's exact predicates): simple means no
  // repeated vertex and no two edges meeting but consecutive ones at their vertex
  if (!CGAL::is_simple_2(m.begin(), m.end(), Epick())) add(d, Degeneracy::self_intersecting);
  return d;
}

// --- point kinds ---------------------------------------------------------------

Truth point_truth(const Case& c) {
  Truth t;
  t.kind = c.kind;
  std::vector<Epick::Point_2> poly;
  for (Point2 p : c.polygon2) poly.push_back(epick(p));
  const Epick::Point_2 q = epick(c.query2);
  t.degeneracy = shape_classes_2(poly);
  for (const auto& v : poly)
    if (CGAL::compare_y(v, q) == CGAL::EQUAL) add(t.degeneracy, Degeneracy::ray_through_vertex);
  locate_2d<Epick>(poly, q, t);

  // Cross-check with CGAL's own bounded_side_2 where its precondition (simple) holds
  const Degeneracies not_simple = Degeneracies(Degeneracy::self_intersecting) |
                                  Degeneracies(Degeneracy::degenerate_polygon) |
                                  Degeneracies(Degeneracy::zero_length_edge);
  if ((t.degeneracy & not_simple) == 0) {
    const CGAL::Bounded_side bs = CGAL::bounded_side_2(poly.begin(), poly.end(), q, Epick());
    const bool agree = bs == CGAL::ON_BOUNDARY       ? t.boundary != Boundary::none
                       : bs == CGAL::ON_BOUNDED_SIDE ? t.boundary == Boundary::none && t.winding != 0
                                                     : t.boundary == Boundary::none && t.winding == 0;
    if (!agree) t.internal_error = "cgal oracle: bounded_side_2 disagrees with winding";
  }
  return t;
}

// --- point-in-multipolygon ------------------------------------------------------

/// Every ring alone, then combined; where the rings form one CGAL
/// Polygon_with_holes_2 (a simple anticlockwise outer ring, simple clockwise
/// holes), its answer must agree: inside the outer ring and in no hole is
/// winding 1, outside the outer ring and every hole is winding 0.
Truth multipolygon_truth(const Case& c) {
  std::vector<Truth> rings;
  for (std::size_t k = 0; k < ring_count(c); ++k) rings.push_back(point_truth(ring_case(c, k)));
  Truth t = combine_rings(c, rings);
  if (!t.internal_error.empty()) return t;
  using Polygon = CGAL::Polygon_2<Epick>;
  auto ring = [&](std::size_t k) {
    Polygon p;
    const auto [first, last] = ring_span(c, k);
    for (std::size_t i = first; i < last; ++i) p.push_back(epick(c.polygon2[i]));
    return p;
  };
  const Degeneracies not_simple = Degeneracies(Degeneracy::self_intersecting) |
                                  Degeneracies(Degeneracy::degenerate_polygon) |
                                  Degeneracies(Degeneracy::zero_length_edge);
  for (const Truth& r : rings)
    if (r.degeneracy & not_simple) return t;  // Polygon_2's orientation and sides need simple rings
  const Polygon outer = ring(0);
  if (outer.orientation() != CGAL::COUNTERCLOCKWISE) return t;
  CGAL::Polygon_with_holes_2<Epick> pwh(outer);
  for (std::size_t k = 1; k < ring_count(c); ++k) {
    const Polygon hole = ring(k);
    if (hole.orientation() != CGAL::CLOCKWISE) return t;
    pwh.add_hole(hole);
  }
  const Epick::Point_2 q = epick(c.query2);
  bool on_boundary = pwh.outer_boundary().bounded_side(q) == CGAL::ON_BOUNDARY, in_hole = false;
  for (const Polygon& h : pwh.holes()) {
    const CGAL::Bounded_side s = h.bounded_side(q);
    on_boundary |= s == CGAL::ON_BOUNDARY;
    in_hole |= s == CGAL::ON_BOUNDED_SIDE;
  }
  const bool in_outer = pwh.outer_boundary().bounded_side(q) == CGAL::ON_BOUNDED_SIDE;
  bool agree = on_boundary == (t.boundary != Boundary::none);
  if (!on_boundary && in_outer && !in_hole) agree &= t.winding == 1;
  if (!on_boundary && !in_outer && !in_hole) agree &= t.winding == 0;
  if (!agree) t.internal_error = "cgal oracle: Polygon_with_holes_2 disagrees with the rings' windings";
  return t;
}

// --- ray kinds -----------------------------------------------------------------

/// The coordinates other than `axis`, in cyclic order.
template <class N>
std::pair<N, N> drop_axis(const N& x, const N& y, const N& z, int axis) {
  if (axis == 0) return {y, z};
  if (axis == 1) return {z, x};
  return {x, y};
}

/// A ray case's doubles on one power-of-two grid, as CGAL integer points:
/// every coordinate is integer * 2^low there, so the plane, t and the hit
/// point are integer expressions, with no gcd until t and the hit point are
/// stored as rationals.
struct RayIntegers {
  exact::Grid grid;
  explicit RayIntegers(const Case& c) {
    for (Point3 p : c.polygon3) grid.add(p);
    grid.add(c.ray.origin), grid.add(c.ray.direction);
  }
  Integer::Point_3 operator()(Point3 p) const {
    const exact::Z3 z = grid.integers(p);
    return {z.x, z.y, z.z};
  }
};

/// The ray against the plane through v0 with normal nrm: where it meets it,
/// t, the hit point, and the hit point's place in the polygon projected
/// along `axis`.
void meet_and_locate(const Case& c, const RayIntegers& point, const Integer::Point_3& v0, const Integer::Vector_3& nrm,
                     int axis, Truth& t) {
  const Integer::Point_3 o = point(c.ray.origin);
  const Integer::Vector_3 d = point(c.ray.direction) - CGAL::ORIGIN;
  mpz_class nd = nrm * d, num = nrm * (v0 - o);
  if (sgn(nd) == 0) {
    const bool in_plane = sgn(num) == 0;
    t.meet = in_plane ? PlaneMeet::in_plane : PlaneMeet::parallel;
    add(t.degeneracy, in_plane ? Degeneracy::ray_in_plane : Degeneracy::ray_parallel);
    return;
  }
  if (sgn(nd) < 0) nd = -nd, num = -num;  // t = num / nd with nd > 0: the hit point's weight
  t.t = mpq_class(num, nd);
  t.t.canonicalize();
  // The hit point in homogeneous integers: (nd o + num d) / nd, on the grid
  const Integer::Point_3 hit((nd * o.x() + num * d.x()), (nd * o.y() + num * d.y()), (nd * o.z() + num * d.z()));
  t.hit_point = {point.grid.value(hit.x(), nd), point.grid.value(hit.y(), nd), point.grid.value(hit.z(), nd)};
  if (sgn(num) < 0) {
    t.meet = PlaneMeet::behind;
    return;
  }
  t.meet = sgn(num) == 0 ? PlaneMeet::origin_on_plane : PlaneMeet::crosses;
  if (t.meet == PlaneMeet::origin_on_plane) add(t.degeneracy, Degeneracy::origin_on_plane);
  // Located with the polygon scaled by the weight: every point an integer, the configuration the same
  std::vector<Integer::Point_2> flat_scaled;
  for (Point3 p : c.polygon3) {
    const Integer::Point_3 v = point(p);
    const auto [x, y] = drop_axis(v.x(), v.y(), v.z(), axis);
    flat_scaled.push_back({x * nd, y * nd});
  }
  const auto [hx, hy] = drop_axis(hit.x(), hit.y(), hit.z(), axis);
  locate_2d<Integer>(flat_scaled, Integer::Point_2(hx, hy), t);
  t.half_open_winding = 0;  // depends on the projection: not part of a ray's truth
}

Truth ray_truth(const Case& c) {
  Truth t;
  t.kind = c.kind;
  std::vector<Epick::Point_3> poly;
  for (Point3 p : c.polygon3) poly.push_back(epick(p));
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i)
    if (poly[i] == poly[(i + 1) % n]) add(t.degeneracy, Degeneracy::zero_length_edge);

  // The plane through v0, the first vertex unlike it, and the first off their line
  std::size_t a = 0, b = 0;
  for (std::size_t i = 1; i < n && a == 0; ++i)
    if (poly[i] != poly[0]) a = i;
  for (std::size_t i = a + 1; a != 0 && i < n && b == 0; ++i)
    if (!CGAL::collinear(poly[0], poly[a], poly[i])) b = i;
  if (b == 0) {
    add(t.degeneracy, Degeneracy::degenerate_polygon);
    t.meet = PlaneMeet::undefined;
    return t;
  }
  for (std::size_t i = 1; i < n; ++i)  // the plane's own vertices are in it: their exact zeros cost
    if (i != a && i != b && poly[i] != poly[0] && orient(poly[0], poly[a], poly[b], poly[i]) != CGAL::COPLANAR) {
      add(t.degeneracy, Degeneracy::non_planar);
      t.meet = PlaneMeet::undefined;
      return t;
    }
  const RayIntegers point(c);
  const Integer::Point_3 v0 = point(c.polygon3[0]);
  const Integer::Vector_3 nrm = CGAL::cross_product(point(c.polygon3[a]) - v0, point(c.polygon3[b]) - v0);

  // Project by dropping the dominant axis of the exact normal (ties: lowest axis)
  const mpz_class ax = abs(nrm.x()), ay = abs(nrm.y()), az = abs(nrm.z());
  const int axis = (ax >= ay && ax >= az) ? 0 : (ay >= az ? 1 : 2);
  std::vector<Epick::Point_2> flat;
  for (Point3 p : c.polygon3) {
    const auto [x, y] = drop_axis(p.x, p.y, p.z, axis);
    flat.push_back({x, y});
  }
  t.degeneracy |= shape_classes_2(flat);
  meet_and_locate(c, point, v0, nrm, axis, t);
  return t;
}

// --- barycentric kinds -----------------------------------------------------------

Truth barycentric_truth(const Case& c) {
  Truth t;
  t.kind = c.kind;
  const auto& tri = c.polygon2;
  if (orient(epick(tri[0]), epick(tri[1]), epick(tri[2])) == CGAL::COLLINEAR) {
    t.triangle_degenerate = true;
    add(t.degeneracy, Degeneracy::degenerate_polygon);
    return t;
  }
  std::vector<mpq_class> l;
  CGAL::Barycentric_coordinates::triangle_coordinates_2(exact(tri[0]), exact(tri[1]), exact(tri[2]), exact(c.query2),
                                                        std::back_inserter(l), Rational());
  t.lambda = {l[0], l[1], l[2]};
  locate_by_lambda(t);
  return t;
}

/// Lambda of p in triangle (a, b, c) in 3D, areas signed by the normal; false if degenerate.
bool lambda_3d(const Rational::Point_3& a, const Rational::Point_3& b, const Rational::Point_3& c,
               const Rational::Point_3& p, std::array<mpq_class, 3>& out) {
  const Rational::Vector_3 n = CGAL::cross_product(b - a, c - a);
  const mpq_class nn = n * n;
  if (sgn(nn) == 0) return false;
  out = {n * CGAL::cross_product(b - p, c - p) / nn, n * CGAL::cross_product(p - a, c - a) / nn,
         n * CGAL::cross_product(b - a, p - a) / nn};
  return true;
}

Rational::Point_3 apply_exact(const Affine3& f, const Rational::Point_3& p) {
  const Rational::Aff_transformation_3 m(mpq_class(f.m[0][0]), mpq_class(f.m[0][1]), mpq_class(f.m[0][2]),
                                         mpq_class(f.m[0][3]), mpq_class(f.m[1][0]), mpq_class(f.m[1][1]),
                                         mpq_class(f.m[1][2]), mpq_class(f.m[1][3]), mpq_class(f.m[2][0]),
                                         mpq_class(f.m[2][1]), mpq_class(f.m[2][2]), mpq_class(f.m[2][3]));
  return m.transform(p);
}

Truth affine_truth(const Case& c) {
  Truth t;
  t.kind = c.kind;
  const auto& tri = c.polygon3;
  const auto a = exact(tri[0]), b = exact(tri[1]), cc = exact(tri[2]), p = exact(c.query3);
  if (!lambda_3d(a, b, cc, p, t.lambda)) {
    t.triangle_degenerate = true;
    add(t.degeneracy, Degeneracy::degenerate_polygon);
    return t;
  }
  locate_by_lambda(t);
  if (orient(epick(tri[0]), epick(tri[1]), epick(tri[2]), epick(c.query3)) != CGAL::COPLANAR)
    add(t.degeneracy, Degeneracy::non_planar);  // lambda is then that of P's projection: not affine-invariant
  // A singular map has no barycentric image to speak of, whatever the triangle's image
  const Affine3& f = c.transform;
  const Rational::Aff_transformation_3 m(mpq_class(f.m[0][0]), mpq_class(f.m[0][1]), mpq_class(f.m[0][2]),
                                         mpq_class(f.m[1][0]), mpq_class(f.m[1][1]), mpq_class(f.m[1][2]),
                                         mpq_class(f.m[2][0]), mpq_class(f.m[2][1]), mpq_class(f.m[2][2]));
  t.image_degenerate =
      sgn(m.cartesian(0, 0) * (m.cartesian(1, 1) * m.cartesian(2, 2) - m.cartesian(1, 2) * m.cartesian(2, 1)) -
          m.cartesian(0, 1) * (m.cartesian(1, 0) * m.cartesian(2, 2) - m.cartesian(1, 2) * m.cartesian(2, 0)) +
          m.cartesian(0, 2) * (m.cartesian(1, 0) * m.cartesian(2, 1) - m.cartesian(1, 1) * m.cartesian(2, 0))) == 0 ||
      !lambda_3d(apply_exact(f, a), apply_exact(f, b), apply_exact(f, cc), apply_exact(f, p), t.image_lambda);
  if (t.image_degenerate) t.image_lambda = {};
  return t;
}

}  // namespace

namespace cgal_oracle {
Truth polygon(const Case& c) { return point_truth(c); }
Truth multipolygon(const Case& c) { return multipolygon_truth(c); }
Truth ray(const Case& c) { return ray_truth(c); }
Truth barycentric(const Case& c) { return barycentric_truth(c); }
Truth affine(const Case& c) { return affine_truth(c); }
}  // namespace cgal_oracle

Truth cgal_truth(const Case& c) {
  if (is_cells_case(c)) {
    std::vector<Truth> cells;
    for (std::size_t k = 0; k < c.cells.size(); ++k) cells.push_back(cgal_truth(cell_case(c, k)));
    return cells[first_touched_cell(cells)];
  }
  return kind_module(c.kind).cgal_truth(c);
}

}  // namespace polyaudit
