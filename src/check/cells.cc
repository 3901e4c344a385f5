#include "check/cells.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <tuple>

#include "check/domain.h"
#include "check/kind_comparisons.h"
#include "kinds/kind_module.h"
#include "oracle/lazy_truth.h"
#include "oracle/oracle.h"
#include "oracle/predicates.h"
#include "oracle/rational.h"

namespace polyaudit {
namespace {

/// The kind's cells are faces of a mesh crossed by a ray (watertight), not
/// cells of a planar partition around a point.
bool ray_cells(Kind k) { return kind_row(k).cells == CellsCheck::watertight; }

/// Vertices of cell k as points of the plane or of space, for edge matching.
template <class P>
const std::vector<P>& vertices(const Case& cell);
template <>
const std::vector<Point2>& vertices<Point2>(const Case& cell) {
  return cell.polygon2;
}
template <>
const std::vector<Point3>& vertices<Point3>(const Case& cell) {
  return cell.polygon3;
}

/// A point's coordinates as a sort key, with -0 as +0 (so equal points have
/// equal keys); nullopt with a NaN, which equals no point.
std::optional<std::array<double, 2>> key(Point2 p) {
  if (std::isnan(p.x) || std::isnan(p.y)) return std::nullopt;
  return std::array<double, 2>{p.x + 0.0, p.y + 0.0};
}
std::optional<std::array<double, 3>> key(Point3 p) {
  if (std::isnan(p.x) || std::isnan(p.y) || std::isnan(p.z)) return std::nullopt;
  return std::array<double, 3>{p.x + 0.0, p.y + 0.0, p.z + 0.0};
}

/// Every directed edge of every cell, sorted: which cells run an edge a
/// given way, in O(log E).
template <class P>
class EdgeIndex {
 public:
  explicit EdgeIndex(const Case& c) {
    for (std::size_t k = 0; k < c.cells.size(); ++k) {
      const Case& cell = c.cells[k];
      const std::vector<P>& v = vertices<P>(cell);
      for (std::size_t i = 0; i < v.size(); ++i) {
        const auto from = key(v[i]), to = key(v[ring_next(cell, i)]);
        if (from && to) edges_.push_back({*from, *to, k});
      }
    }
    std::sort(edges_.begin(), edges_.end());
  }

  /// Some cell other than `self` runs the edge a -> b.
  bool runs(const P& a, const P& b, std::size_t self) const {
    const auto from = key(a), to = key(b);
    if (!from || !to) return false;
    auto it = std::lower_bound(edges_.begin(), edges_.end(), Edge{*from, *to, 0});
    for (; it != edges_.end() && it->from == *from && it->to == *to; ++it)
      if (it->cell != self) return true;
    return false;
  }

  /// Two cells run one edge the same way.
  bool edge_repeated() const {
    for (std::size_t e = 1; e < edges_.size(); ++e)
      if (edges_[e].from == edges_[e - 1].from && edges_[e].to == edges_[e - 1].to &&
          edges_[e].cell != edges_[e - 1].cell)
        return true;
    return false;
  }

 private:
  using Key = typename decltype(key(P{}))::value_type;
  struct Edge {
    Key from, to;
    std::size_t cell;
    bool operator<(const Edge& o) const { return std::tie(from, to, cell) < std::tie(o.from, o.to, o.cell); }
  };
  std::vector<Edge> edges_;
};

/// True when the cells are consistently oriented pieces of one surface: no
/// edge runs the same way in two cells (they would overlap there), and every
/// cell has an edge that another cell runs the other way.
template <class P>
bool consistent_seams(const Case& c) {
  const EdgeIndex<P> index(c);
  if (index.edge_repeated()) return false;
  for (std::size_t k = 0; k < c.cells.size(); ++k) {
    const Case& cell = c.cells[k];
    const std::vector<P>& v = vertices<P>(cell);
    bool seamed = false;
    for (std::size_t i = 0; i < v.size() && !seamed; ++i) seamed = index.runs(v[ring_next(cell, i)], v[i], k);
    if (!seamed) return false;
  }
  return true;
}

/// The point lies on cell k's boundary at truth.index: every edge of every
/// cell through it must be shared (some other cell runs it the other way),
/// or it is on the union's outer boundary.
template <class P>
bool inside_union(const Case& c, const std::vector<Truth>& truths) {
  const EdgeIndex<P> index(c);
  for (std::size_t k = 0; k < c.cells.size(); ++k) {
    const Truth& t = truths[k];
    if (t.boundary == Boundary::none) continue;
    const Case& cell = c.cells[k];
    const std::vector<P>& v = vertices<P>(cell);
    const std::size_t i = std::size_t(t.index), next = ring_next(cell, i), prev = ring_prev(cell, i);
    if (!index.runs(v[next], v[i], k)) return false;
    if (t.boundary == Boundary::vertex && !index.runs(v[i], v[prev], k)) return false;
  }
  return true;
}

/// Which way the direction d crosses a planar cell: at its lowest vertex in
/// (x, y, z) order, a convex corner, unless its neighbours are collinear with it.
Orientation crossing_sign(const Polygon3& cell, Point3 d) {
  const auto lowest = std::min_element(
      cell.begin(), cell.end(), [](Point3 a, Point3 b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); });
  const std::size_t n = cell.size(), i = std::size_t(lowest - cell.begin());
  return crossing_direction(cell[(i + n - 1) % n], cell[i], cell[(i + 1) % n], d);
}

// --- how many times the cells turn around a shared point ----------------------

using exact::cross;
using exact::dot;
using exact::Q2;
using exact::q3;
using exact::Q3;
using exact::sub;

int half(const Q2& v) { return v.y > 0 || (v.y == 0 && v.x > 0) ? 0 : 1; }  // [0, pi) or [pi, 2 pi)
/// Angle order of two directions in [0, 2 pi), exactly.
bool angle_less(const Q2& a, const Q2& b) {
  if (half(a) != half(b)) return half(a) < half(b);
  return a.x * b.y - a.y * b.x > 0;
}

/// The plane of a cells case: the plane itself, or space seen along the ray
/// (coordinates on two exact axes u, w perpendicular to its direction).
struct View {
  bool rays = false;
  Q3 u, w;
  Q2 operator()(const Q3& p) const { return {dot(p, u), dot(p, w)}; }
  std::vector<Q2> cell(const Case& cell) const {
    std::vector<Q2> out;
    if (!rays)
      for (Point2 p : cell.polygon2) out.push_back({p.x, p.y});
    else
      for (Point3 p : cell.polygon3) out.push_back((*this)(q3(p)));
    return out;
  }
};

View view_of(const Case& c) {
  View v;
  v.rays = ray_cells(c.kind);
  if (!v.rays) return v;
  const Point3 d = c.ray.direction;
  const double ax = std::fabs(d.x), ay = std::fabs(d.y), az = std::fabs(d.z);
  const Q3 axis = ax <= ay && ax <= az ? Q3{1, 0, 0} : ay <= az ? Q3{0, 1, 0} : Q3{0, 0, 1};
  v.u = cross(q3(d), axis);
  v.w = cross(q3(d), v.u);
  return v;
}

/// True when the cells around a shared point cover a neighbourhood of it
/// exactly once: each cell's corner (or half plane, on an edge) there, taken
/// anticlockwise from its interior side, and the angle 0 is in exactly one.
/// In 3D the cells are seen along the ray. Degenerate corners fail.
bool covers_once(const Case& c, const std::vector<Truth>& truths) {
  const View view = view_of(c);
  Q2 q{c.query2.x, c.query2.y};
  int turns = 0;
  for (std::size_t k = 0; k < c.cells.size(); ++k) {
    const Truth& t = truths[k];
    if (t.boundary == Boundary::none) continue;
    const std::vector<Q2> v = view.cell(c.cells[k]);
    if (view.rays) q = view(Q3{t.hit_point[0], t.hit_point[1], t.hit_point[2]});
    const Case& cell = c.cells[k];
    const std::size_t i = std::size_t(t.index);
    // One corner per cell: the point on exactly one edge, or on the two edges of one vertex
    std::size_t edges_through = 0;
    for (std::size_t j = 0; j < v.size(); ++j) {
      const Q2 a = sub(v[j], q), b = sub(v[ring_next(cell, j)], q);
      edges_through += a.x * b.y - a.y * b.x == 0 && a.x * b.x + a.y * b.y <= 0;
    }
    if (edges_through != (t.boundary == Boundary::edge ? 1u : 2u)) return false;
    // The cell's orientation: its first ring's, at its lowest vertex (a convex
    // corner of a simple ring). Its interior is left of every edge of every
    // ring when anticlockwise (GeoJSON's holes run clockwise), else right
    const auto [first, last] = ring_span(cell, 0);
    std::size_t low = first;
    for (std::size_t j = first + 1; j < last; ++j)
      if (v[j].x < v[low].x || (v[j].x == v[low].x && v[j].y < v[low].y)) low = j;
    const Q2 pl = sub(v[ring_prev(cell, low)], v[low]), nl = sub(v[ring_next(cell, low)], v[low]);
    const mpq_class turn = nl.x * pl.y - nl.y * pl.x;  // > 0: anticlockwise
    if (turn == 0) return false;
    Q2 next = sub(v[ring_next(cell, i)], q), prev = sub(t.boundary == Boundary::edge ? v[i] : v[ring_prev(cell, i)], q);
    if (turn < 0) std::swap(next, prev);
    // The interior corner runs anticlockwise from `next` to `prev`
    if (angle_less(next, prev) == angle_less(prev, next)) return false;  // a corner of angle 0
    const bool next_at_zero = next.y == 0 && next.x > 0, prev_at_zero = prev.y == 0 && prev.x > 0;
    if (next_at_zero || (angle_less(prev, next) && !prev_at_zero)) ++turns;
  }
  return turns == 1;
}

}  // namespace

bool claims(Kind kind, const ImplAnswer& a) { return kind_module(kind).answer_side(a) != Side::outside; }

Mismatches cells_class(Kind k) {
  switch (kind_row(k).cells) {
    case CellsCheck::partition: return Mismatches(Mismatch::partition);
    case CellsCheck::watertight: return Mismatches(Mismatch::watertight);
    case CellsCheck::conservative: return Mismatches(Mismatch::leak);
    case CellsCheck::none: return 0;
  }
  return 0;
}

CellsTruth cells_truth(const Case& c, CellsOracles oracles) {
  CellsTruth out;
  const bool rays = ray_cells(c.kind);
  int sharing = 0, covering = 0;
  QuickTruth quick;
  for (std::size_t k = 0; k < c.cells.size(); ++k) {
    const Case cell = cell_case(c, k);
    // The lazy truth where it decides and no rational of the truth is read:
    // a point cell (it always decides); a ray cell off its boundary, but not
    // the first (the range check reads its t). The covering check reads a
    // boundary cell's hit point.
    const bool lazy = oracles == CellsOracles::lazy && (!rays || k > 0);
    if (lazy) quick_truth(cell, &quick);
    const bool quick_will_do = lazy && quick.decided && (!rays || quick.location.boundary == Boundary::none);
    out.cells.push_back(quick_will_do ? quick.location : cgal_truth(cell));
    const Truth& t = out.cells.back();
    if (!t.internal_error.empty()) return out.premise = Premise::oracles_disagree, out;
    if (oracles == CellsOracles::both && !truth_difference(t, gmp_truth(cell)).empty())
      return out.premise = Premise::oracles_disagree, out;
    if (rays && t.meet != PlaneMeet::crosses) return out;
    if (t.boundary != Boundary::none)
      ++sharing;
    else if (covered(t.winding, FillRule::evenodd))
      ++covering;
  }
  const auto premise = kind_module(c.kind).cells_premise;
  if (premise && premise(c, out.cells, sharing, covering, &out.shared)) out.premise = Premise::holds;
  return out;
}

namespace kind_cells {

bool surface(const Case& c, const std::vector<Truth>& cells, int sharing, int covering, bool* shared) {
  const bool rays = ray_cells(c.kind);
  if (rays) {
    // The ray must cross the surface there, not graze a fold: every cell's
    // plane crossed the same way (a flat fan always is)
    const Orientation first = crossing_sign(c.cells[0].polygon3, c.ray.direction);
    for (const Case& cell : c.cells)
      if (first == Orientation::zero || crossing_sign(cell.polygon3, c.ray.direction) != first) return false;
  }
  // Every cell a genuine region: no ring of zero area, repeated vertex or self-crossing
  if (!rays)
    for (const Case& cell : c.cells)
      for (std::size_t r = 0; r < ring_count(cell); ++r)
        if (!simple_polygon(ring_case(cell, r).polygon2)) return false;
  if (!(rays ? consistent_seams<Point3>(c) : consistent_seams<Point2>(c))) return false;
  if (covering == 1 && sharing == 0) return true;
  if (covering != 0 || sharing < 2) return false;
  *shared = true;
  const bool inner = rays ? inside_union<Point3>(c, cells) : inside_union<Point2>(c, cells);
  return inner && covers_once(c, cells);
}

bool solids(const Case& c, const std::vector<Truth>&, int sharing, int covering, bool* shared) {
  // Each cell convex and outward: every vertex on or below every face's plane, some strictly
  for (const Case& cell : c.cells) {
    bool solid = false;
    for (const Face& f : cell.faces)
      for (Point3 v : cell.polygon3) {
        const Orientation o = exact_orientation(cell.polygon3[f[0]], cell.polygon3[f[1]], cell.polygon3[f[2]], v);
        if (o == Orientation::positive) return false;
        solid |= o == Orientation::negative;
      }
    if (!solid) return false;
  }
  if (covering == 1 && sharing == 0) return true;
  if (covering != 0 || sharing < 2) return false;
  *shared = true;
  // Their union: every face of every cell, less each face whose reverse another cell has
  Case all;
  all.kind = c.kind, all.query3 = c.query3;
  std::map<std::array<double, 3>, unsigned> index;
  std::map<Face, int> faces;  // by its corners rotated to start at the lowest index; the count net of reverses
  for (const Case& cell : c.cells)
    for (const Face& f : cell.faces) {
      Face g;
      for (int k = 0; k < 3; ++k) {
        const Point3 p = cell.polygon3[f[k]];
        const auto at = key(p);
        if (!at) return false;  // a NaN vertex: no union to speak of
        const auto [it, added] = index.try_emplace(*at, unsigned(all.polygon3.size()));
        if (added) all.polygon3.push_back(p);
        g[k] = it->second;
      }
      std::rotate(g.begin(), std::min_element(g.begin(), g.end()), g.end());
      const Face reverse{g[0], g[2], g[1]};
      if (auto r = faces.find(reverse); r != faces.end() && r->second > 0)
        --r->second;
      else
        ++faces[g];
    }
  for (const auto& [f, n] : faces)
    for (int k = 0; k < n; ++k) all.faces.push_back(f);
  if (all.faces.empty()) return false;
  const Truth u = cgal_truth(all);
  return u.internal_error.empty() && u.boundary == Boundary::none && u.winding == 1;
}

bool boxes(const Case& c, const std::vector<Truth>&, int, int, bool*) {
  if (c.polygon3.size() != 3) return false;
  for (const Case& cell : c.cells)
    for (Point3 v : c.polygon3)
      if (!(cell.box.lo.x <= v.x && v.x <= cell.box.hi.x && cell.box.lo.y <= v.y && v.y <= cell.box.hi.y &&
            cell.box.lo.z <= v.z && v.z <= cell.box.hi.z))
        return false;
  Case triangle;  // the ray against the triangle, as a ray-triangle case: its exact hit, closed, in [t_min, t_max]
  triangle.kind = Kind::ray_triangle, triangle.polygon3 = c.polygon3, triangle.ray = c.ray;
  const Truth t = cgal_truth(triangle);
  return t.internal_error.empty() && exact_hit(t, FillRule::evenodd, c.t_range) != Hit::miss;
}

}  // namespace kind_cells

CellsVerdict check_cells(const Impl& impl, const Case& c, const CellsTruth& truth, Scratch& s) {
  CellsVerdict v;
  if (truth.premise != Premise::holds || !applies(impl, c.kind)) return v;
  const bool rays = ray_cells(c.kind);
  // A ray hit outside the implementation's t range promises nothing
  if (rays && range_place(truth.cells[0], impl.t_range) != RangePlace::within) return v;
  int boundary_answers_on_shared = 0, sharing = 0;
  for (std::size_t k = 0; k < c.cells.size(); ++k) {
    v.answers.push_back(run_impl(impl, cell_case(c, k), s));
    const ImplAnswer& a = v.answers.back();
    // A non-answer is never compared: the per-case check reports it, in its own class
    if (!answered(a)) return v.unanswered = true, v;
    if (claims(c.kind, a)) ++v.claims;
    if (truth.cells[k].boundary != Boundary::none) {
      ++sharing;
      if (a.side == Side::boundary) ++boundary_answers_on_shared;
    }
  }
  bool ok = true;
  if (kind_row(c.kind).cells == CellsCheck::conservative) {
    if (impl.policy == Policy::open) return v;  // an open test may miss a ray that only grazes a box
    ok = v.claims == int(c.cells.size());
  } else if (!truth.shared) {
    ok = v.claims == 1;
  } else if (rays) {
    if (impl.policy == Policy::open) return v;
    ok = impl.policy == Policy::half_open ? v.claims == 1 : v.claims >= 1;
  } else {
    switch (impl.policy) {
      case Policy::half_open: ok = v.claims == 1; break;
      case Policy::closed:
      case Policy::conservative: ok = v.claims >= 1; break;
      case Policy::open: ok = v.claims == 0; break;
      case Policy::reports_boundary: ok = boundary_answers_on_shared == sharing && v.claims == sharing; break;
      case Policy::any: return v;
    }
  }
  v.judged = true;
  if (!ok) v.mismatch = cells_class(c.kind);
  return v;
}

}  // namespace polyaudit
