// The second exact oracle, on GMP rationals alone: no CGAL, and on purpose
// different algorithms from the primary one, so that a bug in either shows as
// a disagreement. Same tie rules (see cgal_oracle.cc).
#ifdef __FAST_MATH__
#error "the exact oracle must not be compiled with -ffast-math"
#endif

#include <cmath>

#include <fmt/format.h>
#include <gmpxx.h>

#include "geom/ring_sweep.h"
#include "kinds/kind_module.h"
#include "oracle/kind_truths.h"
#include "oracle/oracle.h"
#include "oracle/rational.h"

namespace polyaudit {
namespace {

using exact::cross;
using exact::dot;
using exact::is_zero;
using exact::P2;
using exact::q2;
using exact::Q2;
using exact::q3;
using exact::Q3;
using exact::sub;
using exact::Z2;
using exact::Z3;

/// Sign of the area of (a, b, c): +1 anticlockwise.
template <class N>
int orient(const P2<N>& a, const P2<N>& b, const P2<N>& c) {
  // (b.x - a.x)(c.y - a.y) against (b.y - a.y)(c.x - a.x), in this thread's
  // reused numbers: no allocation once their limbs have grown
  thread_local N u, v, w, z;
  u = b.x - a.x, v = c.y - a.y, u *= v;
  w = b.y - a.y, z = c.x - a.x, w *= z;
  const int order = cmp(u, w);  // any sign-carrying int: callers multiply signs
  return (order > 0) - (order < 0);
}
/// For collinear a, b, c: c lies in the closed bounding box of segment ab.
template <class N>
bool in_box(const P2<N>& a, const P2<N>& b, const P2<N>& c) {
  return cmp(c.x, std::min(a.x, b.x)) >= 0 && cmp(c.x, std::max(a.x, b.x)) <= 0 && cmp(c.y, std::min(a.y, b.y)) >= 0 &&
         cmp(c.y, std::max(a.y, b.y)) <= 0;
}
// --- 2D location: quadrant counting for the winding number --------------------

/// Quadrant of v around q, half-open so every v != q has exactly one.
template <class N>
int quadrant(const P2<N>& v, const P2<N>& q) {
  if (v.x > q.x && v.y >= q.y) return 0;
  if (v.x <= q.x && v.y > q.y) return 1;
  if (v.x < q.x && v.y <= q.y) return 2;
  return 3;
}

/// Where q lies against the ring, in rationals or in integers (the same
/// configuration scaled).
template <class N>
void locate(const std::vector<P2<N>>& poly, const P2<N>& q, Truth& t) {
  const std::size_t n = poly.size();
  t.boundary = Boundary::none;
  t.index = -1;
  for (std::size_t i = 0; i < n; ++i)
    if (poly[i] == q) {
      t.boundary = Boundary::vertex, t.index = int(i);
      break;
    }
  for (std::size_t i = 0; i < n && t.boundary == Boundary::none; ++i) {
    const P2<N>&a = poly[i], &b = poly[(i + 1) % n];
    if (!(a == b) && orient(a, b, q) == 0 && in_box(a, b, q)) t.boundary = Boundary::edge, t.index = int(i);
  }
  // PNPOLY's rule, with the crossing abscissa as an exact rational
  long half_open = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const P2<N>&a = poly[i], &b = poly[(i + 1) % n];
    if ((a.y > q.y) == (b.y > q.y)) continue;
    const mpq_class x_cross = mpq_class((b.x - a.x) * (q.y - a.y)) / mpq_class(b.y - a.y) + a.x;
    if (q.x < x_cross) half_open += b.y > a.y ? 1 : -1;
  }
  t.half_open_winding = half_open;
  t.winding = 0;
  if (t.boundary != Boundary::none) {
    add(t.degeneracy, t.boundary == Boundary::vertex ? Degeneracy::on_vertex : Degeneracy::on_edge);
    return;
  }
  long quarter_turns = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const P2<N>&a = poly[i], &b = poly[(i + 1) % n];
    const int delta = (quadrant(b, q) - quadrant(a, q) + 4) % 4;
    if (delta == 1)
      quarter_turns += 1;
    else if (delta == 3)
      quarter_turns -= 1;
    else if (delta == 2)
      quarter_turns += orient(a, b, q) > 0 ? 2 : -2;
  }
  t.winding = quarter_turns / 4;
}

// --- polygon shape classes ----------------------------------------------------

/// The sweep's predicates on exact points (polyaudit/geom/ring_sweep.h).
template <class N>
struct ExactPlane {
  int orient(const P2<N>& a, const P2<N>& b, const P2<N>& c) const { return polyaudit::orient(a, b, c); }
  bool less(const P2<N>& a, const P2<N>& b) const {
    const int x = cmp(a.x, b.x);
    return x < 0 || (x == 0 && cmp(a.y, b.y) < 0);
  }
  bool equal(const P2<N>& a, const P2<N>& b) const { return a == b; }
};

template <class N>
Degeneracies shape_classes(const std::vector<P2<N>>& poly) {
  Degeneracies d = 0;
  const std::size_t n = poly.size();
  std::vector<P2<N>> m;
  for (std::size_t i = 0; i < n; ++i) {
    if (poly[i] == poly[(i + 1) % n])
      add(d, Degeneracy::zero_length_edge);
    else
      m.push_back(poly[i]);  // keep the last of each run of repeats
  }
  // every vertex of m differs from its successor, cyclically
  bool flat = true;
  for (std::size_t i = 0; i < m.size(); ++i)
    if (orient(m[0], m[m.size() > 1 ? 1 : 0], m[i]) != 0) flat = false;
  if (flat) add(d, Degeneracy::degenerate_polygon);
  const std::size_t k = m.size();
  if (k < 3) return d;
  for (std::size_t i = 0; i < k; ++i)
    if (orient(m[(i + k - 1) % k], m[i], m[(i + 1) % k]) == 0) add(d, Degeneracy::collinear_edges);
  if (!simple_ring(m, ExactPlane<N>{})) add(d, Degeneracy::self_intersecting);
  return d;
}

// --- kinds ----------------------------------------------------------------------

/// The polygon and the query on one power-of-two grid: integers in the same
/// configuration, whose products need no gcd.
Truth point_truth(const Case& c) {
  Truth t;
  t.kind = c.kind;
  exact::Grid grid;
  for (Point2 p : c.polygon2) grid.add(p);
  grid.add(c.query2);
  std::vector<Z2> poly;
  for (Point2 p : c.polygon2) poly.push_back(grid.integers(p));
  const Z2 q = grid.integers(c.query2);
  t.degeneracy = shape_classes(poly);
  for (const Z2& v : poly)
    if (v.y == q.y) add(t.degeneracy, Degeneracy::ray_through_vertex);
  locate(poly, q, t);
  return t;
}

/// Every ring alone, then combined.
Truth multipolygon_truth(const Case& c) {
  std::vector<Truth> rings;
  for (std::size_t k = 0; k < ring_count(c); ++k) rings.push_back(point_truth(ring_case(c, k)));
  return combine_rings(c, rings);
}

/// Keeps the two coordinates other than `axis`, in cyclic order.
Z2 drop(const Z3& p, int axis) {
  if (axis == 0) return {p.y, p.z};
  if (axis == 1) return {p.z, p.x};
  return {p.x, p.y};
}

/// Every coordinate of the case is integer * 2^low on one grid (the same
/// configuration in integers): the plane, t and the hit point are integer
/// expressions, with no gcd until t and the hit point are stored.
Truth ray_truth(const Case& c) {
  Truth t;
  t.kind = c.kind;
  exact::Grid grid;
  for (Point3 p : c.polygon3) grid.add(p);
  grid.add(c.ray.origin), grid.add(c.ray.direction);
  std::vector<Z3> poly;
  for (Point3 p : c.polygon3) poly.push_back(grid.integers(p));
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i)
    if (poly[i] == poly[(i + 1) % n]) add(t.degeneracy, Degeneracy::zero_length_edge);
  Z3 nrm{0, 0, 0};
  std::size_t a = 0;
  for (std::size_t i = 1; i < n && a == 0; ++i)
    if (!(poly[i] == poly[0])) a = i;
  for (std::size_t i = a + 1; a != 0 && i < n && is_zero(nrm); ++i)
    nrm = cross(sub(poly[a], poly[0]), sub(poly[i], poly[0]));
  if (is_zero(nrm)) {
    add(t.degeneracy, Degeneracy::degenerate_polygon);
    return t;
  }
  for (const Z3& v : poly)
    if (sgn(dot(nrm, sub(v, poly[0]))) != 0) {
      add(t.degeneracy, Degeneracy::non_planar);
      return t;
    }
  // Project along the first axis the plane is not parallel to (not the dominant one)
  const int axis = sgn(nrm.x) != 0 ? 0 : (sgn(nrm.y) != 0 ? 1 : 2);
  std::vector<Z2> flat;
  flat.reserve(poly.size());
  for (const Z3& v : poly) flat.push_back(drop(v, axis));
  t.degeneracy |= shape_classes(flat);

  const Z3 o = grid.integers(c.ray.origin), d = grid.integers(c.ray.direction);
  mpz_class nd = dot(nrm, d), num = dot(nrm, sub(poly[0], o));
  if (sgn(nd) == 0) {
    const bool in_plane = sgn(num) == 0;
    t.meet = in_plane ? PlaneMeet::in_plane : PlaneMeet::parallel;
    add(t.degeneracy, in_plane ? Degeneracy::ray_in_plane : Degeneracy::ray_parallel);
    return t;
  }
  if (sgn(nd) < 0) nd = -nd, num = -num;  // t = num / nd, nd > 0: the hit point's weight
  t.t = mpq_class(num, nd);
  t.t.canonicalize();
  const Z3 hit{nd * o.x + num * d.x, nd * o.y + num * d.y, nd * o.z + num * d.z};  // times nd, on the grid
  t.hit_point = {grid.value(hit.x, nd), grid.value(hit.y, nd), grid.value(hit.z, nd)};
  if (sgn(num) < 0) {
    t.meet = PlaneMeet::behind;
    return t;
  }
  t.meet = sgn(num) == 0 ? PlaneMeet::origin_on_plane : PlaneMeet::crosses;
  if (t.meet == PlaneMeet::origin_on_plane) add(t.degeneracy, Degeneracy::origin_on_plane);
  for (Z2& v : flat) v.x *= nd, v.y *= nd;  // the polygon at the hit point's weight: all integers
  locate(flat, drop(hit, axis), t);
  t.half_open_winding = 0;
  return t;
}

Truth barycentric_truth(const Case& c) {
  Truth t;
  t.kind = c.kind;
  const Q2 a = q2(c.polygon2[0]), b = q2(c.polygon2[1]), cc = q2(c.polygon2[2]), p = q2(c.query2);
  const mpq_class det = (b.x - a.x) * (cc.y - a.y) - (b.y - a.y) * (cc.x - a.x);
  if (sgn(det) == 0) {
    t.triangle_degenerate = true;
    add(t.degeneracy, Degeneracy::degenerate_polygon);
    return t;
  }
  // Solve p - a = l2 (b - a) + l3 (c - a) by Cramer, then l1 = 1 - l2 - l3
  const mpq_class l2 = ((p.x - a.x) * (cc.y - a.y) - (p.y - a.y) * (cc.x - a.x)) / det;
  const mpq_class l3 = ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / det;
  t.lambda = {1 - l2 - l3, l2, l3};
  locate_by_lambda(t);
  return t;
}

/// Lambda of the orthogonal projection of p, from the Gram system of the edges.
bool gram_lambda(const Q3& a, const Q3& b, const Q3& c, const Q3& p, std::array<mpq_class, 3>& out) {
  const Q3 e1 = sub(b, a), e2 = sub(c, a), w = sub(p, a);
  const mpq_class g11 = dot(e1, e1), g12 = dot(e1, e2), g22 = dot(e2, e2);
  const mpq_class det = g11 * g22 - g12 * g12;
  if (sgn(det) == 0) return false;
  const mpq_class r1 = dot(w, e1), r2 = dot(w, e2);
  const mpq_class l2 = (r1 * g22 - r2 * g12) / det, l3 = (g11 * r2 - g12 * r1) / det;
  out = {1 - l2 - l3, l2, l3};
  return true;
}

Q3 transform(const Affine3& f, const Q3& p) {
  mpq_class r[3];
  for (int i = 0; i < 3; ++i)
    r[i] = mpq_class(f.m[i][0]) * p.x + mpq_class(f.m[i][1]) * p.y + mpq_class(f.m[i][2]) * p.z + mpq_class(f.m[i][3]);
  return {r[0], r[1], r[2]};
}

Truth affine_truth(const Case& c) {
  Truth t;
  t.kind = c.kind;
  const Q3 a = q3(c.polygon3[0]), b = q3(c.polygon3[1]), cc = q3(c.polygon3[2]), p = q3(c.query3);
  if (!gram_lambda(a, b, cc, p, t.lambda)) {
    t.triangle_degenerate = true;
    add(t.degeneracy, Degeneracy::degenerate_polygon);
    return t;
  }
  locate_by_lambda(t);
  if (sgn(dot(cross(sub(b, a), sub(cc, a)), sub(p, a))) != 0) add(t.degeneracy, Degeneracy::non_planar);
  // det A by the rule of Sarrus (the CGAL oracle expands by cofactors)
  const Affine3& f = c.transform;
  auto e = [&](int i, int j) { return mpq_class(f.m[i][j]); };
  const mpq_class det = e(0, 0) * e(1, 1) * e(2, 2) + e(0, 1) * e(1, 2) * e(2, 0) + e(0, 2) * e(1, 0) * e(2, 1) -
                        e(0, 2) * e(1, 1) * e(2, 0) - e(0, 0) * e(1, 2) * e(2, 1) - e(0, 1) * e(1, 0) * e(2, 2);
  t.image_degenerate = sgn(det) == 0 || !gram_lambda(transform(f, a), transform(f, b), transform(f, cc),
                                                     transform(f, p), t.image_lambda);
  if (t.image_degenerate) t.image_lambda = {};
  return t;
}

}  // namespace

namespace gmp_oracle {
Truth polygon(const Case& c) { return point_truth(c); }
Truth multipolygon(const Case& c) { return multipolygon_truth(c); }
Truth ray(const Case& c) { return ray_truth(c); }
Truth barycentric(const Case& c) { return barycentric_truth(c); }
Truth affine(const Case& c) { return affine_truth(c); }
}  // namespace gmp_oracle

Truth gmp_truth(const Case& c) {
  if (is_cells_case(c)) {
    std::vector<Truth> cells;
    for (std::size_t k = 0; k < c.cells.size(); ++k) cells.push_back(gmp_truth(cell_case(c, k)));
    return cells[first_touched_cell(cells)];
  }
  return kind_module(c.kind).gmp_truth(c);
}

std::size_t first_touched_cell(const std::vector<Truth>& cells) {
  for (std::size_t k = 0; k < cells.size(); ++k)
    if (cells[k].boundary != Boundary::none || covered(cells[k].winding, FillRule::evenodd)) return k;
  return 0;
}

std::string oracles_difference(const Case& c) {
  if (is_cells_case(c)) {
    for (std::size_t k = 0; k < c.cells.size(); ++k) {
      const std::string d = oracles_difference(cell_case(c, k));
      if (!d.empty()) return fmt::format("cells[{}]: {}", k, d);
    }
    return "";
  }
  const Truth a = cgal_truth(c);
  if (!a.internal_error.empty()) return a.internal_error;
  return truth_difference(a, gmp_truth(c));
}

}  // namespace polyaudit
