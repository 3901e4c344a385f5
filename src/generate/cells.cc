// Cells cases (Case::cells): planar subdivisions for the point kinds, the
// same embedded in 3D and corners of closed meshes for the ray kinds. Every
// edge two cells share is given once in each, reversed; the query (or the
// ray's hit) is a shared vertex or a dyadic point of a shared edge, inside
// the union, and for point kinds sometimes a few ulps off it.
#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <map>
#include <set>

#include "generate/generators.h"
#include "generate/kind_generators.h"
#include "kinds/kind_module.h"
#include "shapes.h"

namespace polyaudit {
namespace {

using gen::IPoint;

// --- planar subdivisions on the integer grid ----------------------------------------

/// Cells over integer vertices, each an anticlockwise list of vertex indices
/// (with, for multipolygons, clockwise holes).
struct Subdivision {
  std::vector<IPoint> v;
  std::vector<std::vector<int>> cells;
  std::map<std::size_t, std::vector<std::vector<int>>> holes;  ///< by cell
  int add(IPoint p) {
    v.push_back(p);
    return int(v.size()) - 1;
  }
};

IPoint operator+(IPoint a, IPoint b) { return {a.first + b.first, a.second + b.second}; }
IPoint times(std::int64_t k, IPoint a) { return {k * a.first, k * a.second}; }

/// Spokes around the origin sorted by exact angle, each gap below a half turn.
std::vector<IPoint> spokes(Rng& rng, std::int64_t r) {
  for (;;) {
    std::vector<IPoint> s;
    const std::size_t k = 3 + rng.below(6);
    while (s.size() < k) {
      const IPoint p{rng.range(-r, r), rng.range(-r, r)};
      if (p != IPoint{0, 0}) s.push_back(p);
    }
    auto upper = [](IPoint p) { return p.second > 0 || (p.second == 0 && p.first > 0); };
    std::sort(s.begin(), s.end(), [&](IPoint a, IPoint b) {
      if (upper(a) != upper(b)) return upper(a);
      return gen::icross({0, 0}, a, b) > 0;
    });
    bool ok = true;
    for (std::size_t i = 0; i < k; ++i) ok &= gen::icross({0, 0}, s[i], s[(i + 1) % k]) > 0;
    if (ok) return s;
  }
}

enum class StarCell { triangle, parallelogram, arrowhead };

/// Cells around one centre vertex, a full turn: triangles, parallelograms
/// (convex quads), or arrowheads (quads with a reflex vertex).
Subdivision star(Rng& rng, std::int64_t r, StarCell shape) {
  Subdivision s;
  const std::vector<IPoint> sp = spokes(rng, r);
  const IPoint c{rng.range(-r, r), rng.range(-r, r)};
  const int centre = s.add(c);
  const std::int64_t reach = shape == StarCell::arrowhead ? 4 : 1;
  std::vector<int> ends;
  ends.reserve(sp.size());
  for (IPoint p : sp) ends.push_back(s.add(c + times(reach, p)));
  const std::size_t k = sp.size();
  for (std::size_t i = 0; i < k; ++i) {
    const int a = ends[i], b = ends[(i + 1) % k];
    if (shape == StarCell::triangle) {
      s.cells.push_back({centre, a, b});
    } else {  // c + a + b: beyond the edge ab (parallelogram), or inside the triangle of 4a, 4b (arrowhead)
      const int m = s.add(c + sp[i] + sp[(i + 1) % k]);
      s.cells.push_back({centre, a, m, b});
    }
  }
  return s;
}

/// A sheared grid of parallelograms, some or all split into two triangles.
Subdivision grid(Rng& rng, bool all_triangles, bool some_triangles) {
  Subdivision s;
  IPoint u, w;
  do {
    u = {rng.range(1, 8), rng.range(-3, 3)};
    w = {rng.range(-3, 3), rng.range(1, 8)};
  } while (gen::icross({0, 0}, u, w) <= 0);
  const IPoint o{rng.range(-64, 64), rng.range(-64, 64)};
  const int nx = 2 + int(rng.below(2)), ny = 2 + int(rng.below(2));
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) s.add(o + times(i, u) + times(j, w));
  auto at = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (all_triangles || (some_triangles && rng.chance(1, 3))) {
        if (rng.chance(1, 2))
          s.cells.insert(s.cells.end(), {{a, b, c}, {a, c, d}});
        else
          s.cells.insert(s.cells.end(), {{a, b, d}, {b, c, d}});
      } else {
        s.cells.push_back({a, b, c, d});
      }
    }
  return s;
}

enum class Chords { triangulate, straight, bent };

/// A convex polygon split by chords from vertex 0: into triangles, into
/// convex pieces, or in two by a chord bent at an interior point.
Subdivision chord_split(Rng& rng, Chords how) {
  std::vector<IPoint> hull;
  const std::int64_t r = std::int64_t(1) << (3 + rng.below(8));
  do {
    std::vector<IPoint> pts(12);
    for (IPoint& p : pts) p = {rng.range(-r, r), rng.range(-r, r)};
    hull = gen::convex_hull(pts);
  } while (hull.size() < 4);
  Subdivision s;
  for (IPoint p : hull) s.add(times(4, p));  // so the bent chord's point is an integer
  const int n = int(hull.size());
  auto run = [&](int from, int to) {  // vertices from..to, then 0 when to wraps
    std::vector<int> cell;
    for (int i = from; i <= to; ++i) cell.push_back(i % n);
    return cell;
  };
  if (how == Chords::triangulate) {
    for (int i = 1; i + 1 < n; ++i) s.cells.push_back({0, i, i + 1});
  } else if (how == Chords::straight) {
    int prev = 1;
    for (int b = 2; b < n - 1; ++b)
      if (rng.chance(1, 2) || (prev == 1 && b == n - 2)) {
        std::vector<int> cell = run(prev, b);
        cell.insert(cell.begin(), 0);
        s.cells.push_back(cell);
        prev = b;
      }
    std::vector<int> last = run(prev, n - 1);
    last.insert(last.begin(), 0);
    s.cells.push_back(last);
  } else {
    const int b = 2 + int(rng.below(n - 3)), x = 1 + int(rng.below(b - 1)), y = b + 1 + int(rng.below(n - b - 1));
    // The mean of four hull vertices on both sides of chord 0-b: strictly inside
    const int m = s.add(hull[0] + hull[b] + hull[x] + hull[y]);
    std::vector<int> first = run(0, b), second = run(b, n);
    first.push_back(m);
    second.push_back(m);
    s.cells = {first, second};
  }
  return s;
}

/// A rectangle with a rectangular hole, and the island that fills the hole:
/// the hole's edges are shared by the two cells (multipolygons only).
Subdivision hole_and_island(Rng& rng) {
  Subdivision s;
  const std::int64_t w = 4 * rng.range(2, 16), h = 4 * rng.range(2, 16);
  const std::int64_t x0 = rng.range(1, w / 4), x1 = rng.range(w / 2, w - 1), y0 = rng.range(1, h / 4),
                     y1 = rng.range(h / 2, h - 1);
  s.cells.push_back({s.add({0, 0}), s.add({w, 0}), s.add({w, h}), s.add({0, h})});
  const int a = s.add({x0, y0}), b = s.add({x1, y0}), c = s.add({x1, y1}), d = s.add({x0, y1});
  s.holes[0] = {{a, d, c, b}};
  s.cells.push_back({a, b, c, d});
  return s;
}

/// A subdivision whose cells the kind can be asked about.
Subdivision subdivision(Rng& rng, Kind kind) {
  if (is_rings_kind(kind) && rng.chance(1, 3)) return hole_and_island(rng);
  const std::int64_t r = std::int64_t(1) << (2 + rng.below(10));
  const bool triangles = is_triangle_kind(kind);
  const bool convex = is_convex_polygon_kind(kind);
  const std::uint64_t pick = rng.below(triangles ? 3 : convex ? 5 : 7);
  switch (pick) {
    case 0: return star(rng, r, StarCell::triangle);
    case 1: return grid(rng, triangles, !triangles);
    case 2: return chord_split(rng, Chords::triangulate);
    case 3: return star(rng, r, StarCell::parallelogram);
    case 4: return chord_split(rng, Chords::straight);
    case 5: return star(rng, r, StarCell::arrowhead);
    default: return chord_split(rng, Chords::bent);
  }
}

/// Directed edges (a, b) of every cell.
std::set<std::pair<int, int>> directed_edges(const Subdivision& s) {
  std::set<std::pair<int, int>> e;
  auto ring = [&](const std::vector<int>& r) {
    for (std::size_t i = 0; i < r.size(); ++i) e.insert({r[i], r[(i + 1) % r.size()]});
  };
  for (const auto& cell : s.cells) ring(cell);
  for (const auto& [k, rings] : s.holes)
    for (const auto& r : rings) ring(r);
  return e;
}

/// An exact point inside the union: an interior vertex (every edge at it
/// shared), or a dyadic point of a shared edge, scaled by 2^-4 for exactness.
struct SharedPoint {
  double x, y;  ///< in units of the grid
  bool at_vertex;
};

SharedPoint shared_point(Rng& rng, const Subdivision& s) {
  const auto edges = directed_edges(s);
  std::vector<std::pair<int, int>> shared;
  std::set<int> open_vertices;  // on an edge no other cell has
  for (auto [a, b] : edges) {
    if (edges.count({b, a}) && a < b) shared.push_back({a, b});
    if (!edges.count({b, a})) open_vertices.insert(a), open_vertices.insert(b);
  }
  std::vector<int> inner;
  for (int k = 0; k < int(s.v.size()); ++k)
    if (!open_vertices.count(k)) inner.push_back(k);
  if (!inner.empty() && rng.chance(1, 3)) {
    const IPoint p = s.v[inner[rng.below(inner.size())]];
    return {double(p.first), double(p.second), true};
  }
  const auto [a, b] = shared[rng.below(shared.size())];
  const int m = 1 + int(rng.below(4));
  const double j = double(rng.range(1, (std::int64_t(1) << m) - 1)) / double(1 << m);
  const IPoint pa = s.v[a], pb = s.v[b];
  return {double(pa.first) + double(pb.first - pa.first) * j, double(pa.second) + double(pb.second - pa.second) * j,
          false};
}

/// Rotates each cell's vertex list by a random offset (the same edges).
void rotate_starts(Rng& rng, Subdivision& s) {
  for (auto& cell : s.cells) std::rotate(cell.begin(), cell.begin() + rng.below(cell.size()), cell.end());
}

Point2 scaled(double x, double y, int e) { return {std::ldexp(x, e), std::ldexp(y, e)}; }
Point3 scaled(Point3 p, int e) { return {std::ldexp(p.x, e), std::ldexp(p.y, e), std::ldexp(p.z, e)}; }

GeneratedCells planar_cells(Kind kind, Rng& rng, bool float_inputs) {
  Subdivision s = subdivision(rng, kind);
  rotate_starts(rng, s);
  const SharedPoint p = shared_point(rng, s);
  const int e = int(rng.range(float_inputs ? -20 : -30, float_inputs ? 20 : 30));
  GeneratedCells g;
  g.value.kind = kind;
  for (std::size_t k = 0; k < s.cells.size(); ++k) {
    Case c;
    c.kind = kind;
    auto ring = [&](const std::vector<int>& r) {
      for (int i : r) c.polygon2.push_back(scaled(double(s.v[i].first), double(s.v[i].second), e));
      c.ring_start.push_back(c.polygon2.size());
    };
    c.ring_start = {0};
    ring(s.cells[k]);
    if (auto it = s.holes.find(k); it != s.holes.end())
      for (const auto& r : it->second) ring(r);
    if (!is_rings_kind(kind)) c.ring_start.clear();
    g.value.cells.push_back(c);
  }
  Point2 q = scaled(p.x, p.y, e);
  if (rng.chance(1, 4)) {  // a few ulps off the shared point: in one cell's interior
    const std::uint64_t which = rng.below(3);
    if (which != 1) q.x = gen::nudge(rng, q.x, float_inputs);
    if (which != 0) q.y = gen::nudge(rng, q.y, float_inputs);
    add(g.classes, CaseClass::near_hit);
  } else {
    add(g.classes, p.at_vertex ? CaseClass::exact_vertex : CaseClass::exact_edge);
  }
  g.value.query2 = q;
  return g;
}

/// A flat subdivision embedded in 3D, with a ray through its shared point.
GeneratedCells embedded_cells(Kind kind, Rng& rng, bool float_inputs) {
  Subdivision s = subdivision(rng, kind);
  rotate_starts(rng, s);
  const SharedPoint p = shared_point(rng, s);
  gen::Embedding emb = gen::make_embedding(rng);
  emb.c[0] = emb.c[1] = emb.c[2] = 0;  // keeps every coordinate a short multiple of 2^-4
  const int e = int(rng.range(float_inputs ? -20 : -30, float_inputs ? 20 : 30));
  GeneratedCells g;
  g.value.kind = kind;
  for (const auto& cell : s.cells) {
    Case c;
    c.kind = kind;
    for (int k : cell) c.polygon3.push_back(scaled(emb({double(s.v[k].first), double(s.v[k].second)}), e));
    g.value.cells.push_back(c);
  }
  const Point3 target = emb({p.x, p.y}), d = gen::random_direction(rng, emb.normal());
  g.value.ray = {scaled(target - double(rng.range(1, 4)) * d, e), scaled(d, e)};
  add(g.classes, p.at_vertex ? CaseClass::ray_vertex : CaseClass::ray_edge);
  return g;
}

// --- corners of closed meshes ------------------------------------------------------

using Face = std::vector<int>;

/// A closed mesh of small integer vertices with convex faces.
struct Mesh {
  std::vector<Point3> v;
  std::vector<Face> faces;
};

/// An octahedron of radius 16 with each face split in four, the new vertices
/// pushed out to the sphere and rounded to integers.
Mesh subdivided_sphere() {
  Mesh m;
  m.v = {{16, 0, 0}, {-16, 0, 0}, {0, 16, 0}, {0, -16, 0}, {0, 0, 16}, {0, 0, -16}};
  const std::vector<Face> octa = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                  {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  std::map<std::pair<int, int>, int> mid;
  auto midpoint = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    if (auto it = mid.find(key); it != mid.end()) return it->second;
    const Point3 c = 0.5 * (m.v[a] + m.v[b]);
    const double len = std::sqrt(dot(c, c));  // rounded to integers below: exact from here on
    m.v.push_back({std::round(16 * c.x / len), std::round(16 * c.y / len), std::round(16 * c.z / len)});
    return mid[key] = int(m.v.size()) - 1;
  };
  for (const Face& f : octa) {
    const int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
    m.faces.insert(m.faces.end(), {{f[0], ab, ca}, {ab, f[1], bc}, {ca, bc, f[2]}, {ab, bc, ca}});
  }
  return m;
}

/// A prism over a convex integer polygon: two n-gon caps and n quads.
Mesh prism(const std::vector<std::array<double, 2>>& base, double height) {
  Mesh m;
  const int n = int(base.size());
  for (double z : {0.0, height})
    for (const auto& p : base) m.v.push_back({p[0], p[1], z});
  Face bottom, top;
  for (int i = 0; i < n; ++i) {
    bottom.push_back(i), top.push_back(n + i);
    m.faces.push_back({i, (i + 1) % n, n + (i + 1) % n, n + i});
  }
  m.faces.push_back(bottom);
  m.faces.push_back(top);
  return m;  // map_exactly orients the faces
}

/// A tetrahedron, an octahedron, a triangulated cube or a subdivided sphere.
Mesh triangle_mesh(Rng& rng) {
  Mesh m;
  switch (rng.below(4)) {
    case 3: return subdivided_sphere();
    case 0:
      m.v = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {0, 0, 4}};
      m.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
      return m;
    case 1:
      m.v = {{2, 0, 0}, {-2, 0, 0}, {0, 2, 0}, {0, -2, 0}, {0, 0, 2}, {0, 0, -2}};
      m.faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
      return m;
    default:
      for (int i = 0; i < 8; ++i) m.v.push_back({double(i & 1) * 4, double(i >> 1 & 1) * 4, double(i >> 2 & 1) * 4});
      m.faces = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
      return m;
  }
}

/// A cube of quads, a pentagonal prism, a hexagonal prism, or a triangle mesh.
Mesh polygon_mesh(Rng& rng) {
  switch (rng.below(4)) {
    case 0: return prism({{0, 0}, {4, 0}, {4, 4}, {0, 4}}, 4);
    case 1: return prism({{0, 2}, {-2, 0}, {-1, -2}, {1, -2}, {2, 0}}, 3);
    case 2: return prism({{2, 0}, {1, 2}, {-1, 2}, {-2, 0}, {-1, -2}, {1, -2}}, 2);
    default: return triangle_mesh(rng);
  }
}

/// Maps the mesh by an exact integer matrix with det != 0 (everything stays
/// small integers and eighths) and orients every face outward; returns the
/// power-of-two scale exponent to apply last.
int map_exactly(Rng& rng, Mesh& m, bool float_inputs) {
  Vec3<double> cols[3];
  do {
    for (auto& c : cols) c = {double(rng.range(-2, 2)), double(rng.range(-2, 2)), double(rng.range(-2, 2))};
  } while (dot(cols[0], cross(cols[1], cols[2])) == 0);
  const int ex = int(rng.range(float_inputs ? -20 : -40, float_inputs ? 20 : 40));
  for (Point3& p : m.v) p = p.x * cols[0] + p.y * cols[1] + p.z * cols[2];
  // Outward normals: the solid's centroid is on the inner side of every face
  Point3 centre{0, 0, 0};
  for (Point3 p : m.v) centre = centre + p;  // exact: small integers
  for (Face& f : m.faces) {
    const Point3 n = cross(m.v[f[1]] - m.v[f[0]], m.v[f[2]] - m.v[f[0]]);
    if (dot(n, double(m.v.size()) * m.v[f[0]] - centre) < 0) std::reverse(f.begin() + 1, f.end());
  }
  return ex;
}

bool has_vertex(const Face& f, int k) { return std::find(f.begin(), f.end(), k) != f.end(); }

/// The target: a vertex, or a dyadic point of an edge; *around receives the
/// faces sharing it (faces of a convex solid sharing two vertices share that edge).
Point3 pick_target(Rng& rng, const Mesh& m, bool at_vertex, std::vector<Face>* around) {
  if (at_vertex) {
    const int k = int(rng.below(m.v.size()));
    for (const Face& f : m.faces)
      if (has_vertex(f, k)) around->push_back(f);
    return m.v[k];
  }
  const Face& f = m.faces[rng.below(m.faces.size())];
  const std::size_t j = rng.below(f.size());
  const int a = f[j], b = f[(j + 1) % f.size()];
  for (const Face& g : m.faces)
    if (has_vertex(g, a) && has_vertex(g, b)) around->push_back(g);
  const double s = double(rng.range(1, 7)) / 8;
  return m.v[a] + s * (m.v[b] - m.v[a]);
}

/// A small integer direction into the solid across every face around the target.
Point3 entering_direction(Rng& rng, const Mesh& m, const std::vector<Face>& around) {
  std::vector<Point3> normals;
  normals.reserve(around.size());
  for (const Face& f : around) normals.push_back(cross(m.v[f[1]] - m.v[f[0]], m.v[f[2]] - m.v[f[0]]));
  for (int tries = 0; tries < 256; ++tries) {
    const Point3 c{double(rng.range(-8, 8)), double(rng.range(-8, 8)), double(rng.range(-8, 8))};
    bool enters = true;
    for (Point3 n : normals) enters &= dot(c, n) < 0;
    if (enters) return c;
  }
  Point3 d{0, 0, 0};  // fall back to minus the sum of the normals
  for (Point3 n : normals) d = d - n;
  return d;
}

/// f(p) in double, each row rounded left to right: the transformed mesh is
/// the mesh of these rounded vertices.
Point3 apply_rounded(const Affine3& f, Point3 p) {
  double r[3];
  for (int i = 0; i < 3; ++i) r[i] = f.m[i][0] * p.x + f.m[i][1] * p.y + f.m[i][2] * p.z + f.m[i][3];
  return {r[0], r[1], r[2]};
}

template <class Map>
Case face_case(Kind kind, const std::vector<Point3>& v, const Face& face, Map map) {
  Case c;
  c.kind = kind;
  for (int k : face) c.polygon3.push_back(map(v[k]));
  return c;
}

/// The corner of triangles under a non-singular transform family: vertices
/// rounded in double (so only triangles stay planar), the target recomputed
/// exactly on the rounded mesh (the vertex, or the exact midpoint of the
/// rounded edge), and an origin on the ray through it found exactly. False
/// when no exact ray was found.
bool transform_corner(Rng& rng, const std::vector<Point3>& v, const std::vector<Face>& around, bool at_vertex,
                      Point3 target, Point3 d, GeneratedCells& g) {
  CaseClasses families = 0;
  Affine3 f;
  for (int tries = 0; tries < 8; ++tries) {
    families = 0;
    f = gen::make_transform(rng, false, families);
    if (!has(families, CaseClass::degenerate_transform)) break;
  }
  if (has(families, CaseClass::degenerate_transform)) return false;
  Point3 t2{};
  bool found = false;
  for (std::size_t k = 0; k < v.size() && !found; ++k)
    if (v[k] == target) t2 = apply_rounded(f, v[k]), found = true;
  if (!found && !at_vertex) {
    for (std::size_t a = 0; a < v.size() && !found; ++a)
      for (std::size_t b = 0; b < v.size() && !found; ++b)
        if (a != b && v[a] + v[b] == 2.0 * target) {
          const Point3 pa = apply_rounded(f, v[a]), pb = apply_rounded(f, v[b]);
          if (exact_sum(pa.x, pb.x) && exact_sum(pa.y, pb.y) && exact_sum(pa.z, pb.z))
            t2 = 0.5 * (pa + pb), found = true;
        }
  }
  if (!found) return false;
  Affine3 linear = f;
  for (auto& row : linear.m) row[3] = 0;
  const Point3 d2 = apply_rounded(linear, d);
  // An origin exactly on the ray: target - 2^-k d, exact in every coordinate
  for (int k = 0; k <= 80; ++k) {
    const Point3 step{std::ldexp(d2.x, -k), std::ldexp(d2.y, -k), std::ldexp(d2.z, -k)};
    if (exact_sum(t2.x, -step.x) && exact_sum(t2.y, -step.y) && exact_sum(t2.z, -step.z)) {
      for (const Face& face : around)
        g.value.cells.push_back(face_case(g.value.kind, v, face, [&](Point3 p) { return apply_rounded(f, p); }));
      g.value.ray = {t2 - step, d2};
      g.transformed = true;
      return true;
    }
  }
  return false;
}

/// The faces around a vertex or an edge of a closed mesh, with a ray that
/// enters the solid exactly there.
GeneratedCells mesh_corner(Kind kind, Rng& rng, bool float_inputs) {
  Mesh m = is_triangle_kind(kind) ? triangle_mesh(rng) : polygon_mesh(rng);
  const int ex = map_exactly(rng, m, float_inputs);
  GeneratedCells g;
  g.value.kind = kind;
  const bool at_vertex = rng.chance(1, 2);
  add(g.classes, at_vertex ? CaseClass::ray_vertex : CaseClass::ray_edge);
  std::vector<Face> around;
  const Point3 target = pick_target(rng, m, at_vertex, &around);
  const Point3 d = entering_direction(rng, m, around);
  bool triangles = true;
  for (const Face& f : around) triangles &= f.size() == 3;
  if (!float_inputs && triangles && rng.chance(1, 2) && transform_corner(rng, m.v, around, at_vertex, target, d, g))
    return g;
  for (const Face& f : around)
    g.value.cells.push_back(face_case(kind, m.v, f, [&](Point3 p) { return scaled(p, ex); }));
  g.value.ray = {scaled(target - double(rng.range(1, 4)) * d, ex), scaled(d, ex)};
  return g;
}

}  // namespace

GeneratedCells generate_cells(Kind kind, std::uint64_t seed, std::uint64_t index, bool float_inputs) {
  Rng rng(seed ^ 0xfa4f4f4full ^ (kind_stream(kind) << 48) ^ (float_inputs ? 0x5bd1e995ull << 16 : 0), index);
  const auto cells = kind_module(kind).generate_cells;
  assert(cells);  // only a kind with a cells check is asked
  GeneratedCells g = cells(kind, rng, float_inputs);
  if (float_inputs) add(g.classes, CaseClass::float_representable);
  return g;
}

GeneratedCells kind_generators::planar_cells(Kind kind, Rng& rng, bool float_inputs) {
  return polyaudit::planar_cells(kind, rng, float_inputs);
}

GeneratedCells kind_generators::ray_cells(Kind kind, Rng& rng, bool float_inputs) {
  return rng.chance(1, 2) ? embedded_cells(kind, rng, float_inputs) : mesh_corner(kind, rng, float_inputs);
}

}  // namespace polyaudit
