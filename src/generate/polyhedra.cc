// Closed triangle meshes and queries for point-in-polyhedron: the solids on
// small integer grids, each under an exact integer map (where every
// degeneracy survives) or a rounded rotation (where the mesh stays closed,
// since faces index vertices), with the query on a vertex, an edge or a face,
// a few ulps off, level with a vertex or an edge along +x (where crossing
// tests break), or anywhere near the solid.
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <tuple>

#include <fmt/format.h>

#include "generate/kind_generators.h"
#include "generate/rng.h"
#include "shapes.h"

namespace polyaudit {
namespace {

/// A mesh on the integer grid, faces counterclockwise seen from outside.
struct Mesh {
  Polygon3 v;
  std::vector<Face> faces;
  bool convex = true;
};

/// The mesh's vertex at p (added once).
unsigned vertex_at(Polygon3& v, std::map<std::tuple<double, double, double>, unsigned>& index, Point3 p) {
  const auto [it, added] = index.try_emplace({p.x, p.y, p.z}, unsigned(v.size()));
  if (added) v.push_back(p);
  return it->second;
}

/// Turns every face of a convex mesh outward (its normal away from the centroid).
void orient_outward(Mesh& m) {
  Point3 c{};
  for (Point3 p : m.v) c = c + p;
  c = (1.0 / double(m.v.size())) * c;  // inexact, but strictly inside: only signs are read
  for (Face& f : m.faces)
    if (dot(cross(m.v[f[1]] - m.v[f[0]], m.v[f[2]] - m.v[f[0]]), m.v[f[0]] - c) < 0) std::swap(f[1], f[2]);
}

Mesh tetrahedron() {
  Mesh m{{{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {0, 0, 4}}, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}};
  return m;
}

Mesh octahedron(double r) {
  Mesh m{{{r, 0, 0}, {-r, 0, 0}, {0, r, 0}, {0, -r, 0}, {0, 0, r}, {0, 0, -r}}, {}};
  for (unsigned x : {0u, 1u})
    for (unsigned y : {2u, 3u})
      for (unsigned z : {4u, 5u}) m.faces.push_back({x, y, z});
  orient_outward(m);
  return m;
}

/// The octahedron subdivided twice, its vertices pushed out to radius 64 and
/// rounded to the grid (still convex enough: the rounding is < 1 of edges ~ 25).
Mesh sphere() {
  Mesh m = octahedron(64);
  for (int level = 0; level < 2; ++level) {
    std::map<std::pair<unsigned, unsigned>, unsigned> mid;
    auto midpoint = [&](unsigned a, unsigned b) {
      const auto key = std::minmax(a, b);
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      Point3 p = 0.5 * (m.v[a] + m.v[b]);
      p = (64 / std::sqrt(dot(p, p))) * p;
      m.v.push_back({std::round(p.x), std::round(p.y), std::round(p.z)});
      return mid[key] = unsigned(m.v.size() - 1);
    };
    std::vector<Face> next;
    for (const Face& f : m.faces) {
      const unsigned ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      next.insert(next.end(), {Face{f[0], ab, ca}, Face{ab, f[1], bc}, Face{ca, bc, f[2]}, Face{ab, bc, ca}});
    }
    m.faces = std::move(next);
  }
  return m;
}

/// A prism over a convex integer polygon, from z = 0 to z = 4.
Mesh prism(const std::vector<std::pair<double, double>>& base) {
  Mesh m;
  const unsigned n = unsigned(base.size());
  for (double z : {0.0, 4.0})
    for (auto [x, y] : base) m.v.push_back({x, y, z});
  for (unsigned i = 1; i + 1 < n; ++i) m.faces.push_back({0, i, i + 1}), m.faces.push_back({n, n + i, n + i + 1});
  for (unsigned i = 0; i < n; ++i) {
    const unsigned j = (i + 1) % n;
    m.faces.push_back({i, j, n + j}), m.faces.push_back({i, n + j, n + i});
  }
  orient_outward(m);
  return m;
}

/// The surface of a union of unit cubes (scaled by 2): its vertices and
/// its squares (faces between a cube and empty space), each square's
/// corners counterclockwise seen from outside.
struct VoxelSurface {
  Polygon3 v;
  std::vector<std::array<unsigned, 4>> squares;
  bool convex = true;
};

VoxelSurface voxel_surface(const std::vector<std::array<int, 3>>& cubes) {
  VoxelSurface out;
  std::map<std::tuple<double, double, double>, unsigned> index;
  auto filled = [&](std::array<int, 3> c) { return std::find(cubes.begin(), cubes.end(), c) != cubes.end(); };
  for (const auto& c : cubes)
    for (int a = 0; a < 3; ++a)
      for (int s : {-1, 1}) {
        std::array<int, 3> n = c;
        n[a] += s;
        if (filled(n)) continue;
        const int u = (a + 1) % 3, w = (a + 2) % 3;
        std::array<int, 3> base = c;
        if (s > 0) base[a] += 1;
        auto corner = [&](int du, int dw) {
          std::array<int, 3> p = base;
          p[u] += du, p[w] += dw;
          return vertex_at(out.v, index, {2.0 * p[0], 2.0 * p[1], 2.0 * p[2]});
        };
        // e_u x e_w = e_a: (0,0) (1,0) (1,1) (0,1) faces +a; reversed it faces -a
        std::array<unsigned, 4> q{corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)};
        if (s < 0) std::swap(q[1], q[3]);
        out.squares.push_back(q);
      }
  out.convex = cubes.size() == 1;
  return out;
}

/// The voxel solid with each square split along a diagonal the rng picks, in
/// the squares' order, into *m (its storage reused).
void split_squares(const VoxelSurface& surface, Rng& rng, Mesh& m) {
  m.v = surface.v, m.convex = surface.convex;
  m.faces.clear();
  for (const std::array<unsigned, 4>& q : surface.squares)
    if (rng.chance(1, 2))
      m.faces.push_back({q[0], q[1], q[2]}), m.faces.push_back({q[0], q[2], q[3]});
    else
      m.faces.push_back({q[0], q[1], q[3]}), m.faces.push_back({q[1], q[2], q[3]});
}

/// One of the generator's solids, drawn by rng. The fixed solids are built
/// once, the voxel solids' squares once and their diagonals anew. The
/// reference is to this thread's storage, valid until its next call.
const Mesh& make_mesh(Rng& rng) {
  static const Mesh kTetrahedron = tetrahedron(), kOctahedron = octahedron(4), kSphere = sphere();
  static const Mesh kTriangularPrism = prism({{0, 0}, {4, 0}, {0, 4}});
  static const Mesh kPentagonalPrism = prism({{4, 0}, {1, 4}, {-3, 2}, {-3, -2}, {1, -4}});
  static const Mesh kHexagonalPrism = prism({{4, 0}, {2, 3}, {-2, 3}, {-4, 0}, {-2, -3}, {2, -3}});
  static const VoxelSurface kCube = voxel_surface({{0, 0, 0}});
  static const VoxelSurface kL = voxel_surface({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});  // stepped in z too
  static const VoxelSurface kTunnel =  // a ring of eight cubes around a tunnel along z
      voxel_surface({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {2, 1, 0}, {0, 2, 0}, {1, 2, 0}, {2, 2, 0}});
  thread_local Mesh voxels;
  switch (rng.below(9)) {
    case 0: return kTetrahedron;
    case 1: return kOctahedron;
    case 2: return split_squares(kCube, rng, voxels), voxels;
    case 3: return kSphere;
    case 4: return kTriangularPrism;
    case 5: return kPentagonalPrism;
    case 6: return kHexagonalPrism;
    case 7: return split_squares(kL, rng, voxels), voxels;
    default: return split_squares(kTunnel, rng, voxels), voxels;
  }
}

/// An exact integer map p -> M p + t: a signed axis permutation times a shear.
struct IntegerMap {
  double m[3][3]{};
  double t[3]{};
  bool mirrored = false;
  Point3 operator()(Point3 p) const {
    return {m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + t[0], m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + t[1],
            m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + t[2]};
  }
};

IntegerMap make_integer_map(Rng& rng, CaseClasses& classes) {
  static constexpr int kPermutations[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
  const std::uint64_t p = rng.below(6);
  IntegerMap f;
  int sign = p < 3 ? 1 : -1;
  for (int i = 0; i < 3; ++i) {
    const int s = rng.chance(1, 2) ? 1 : -1;
    sign *= s;
    f.m[i][kPermutations[p][i]] = s;
  }
  if (rng.chance(1, 2)) {  // a shear: row i gains k times row j (determinant unchanged)
    const int i = int(rng.below(3)), j = (i + 1 + int(rng.below(2))) % 3, k = int(rng.range(1, 2));
    for (int c = 0; c < 3; ++c) f.m[i][c] += k * f.m[j][c];
    add(classes, CaseClass::shear);
  }
  for (double& t : f.t) t = double(rng.range(-8, 8));
  f.mirrored = sign < 0;
  return f;
}

/// A rotation about each axis by a random angle, cos and sin rounded once, applied rounded.
struct Rotation {
  double c[3], s[3];
  Point3 operator()(Point3 p) const {
    p = {p.x, c[0] * p.y - s[0] * p.z, s[0] * p.y + c[0] * p.z};
    p = {c[1] * p.x + s[1] * p.z, p.y, -s[1] * p.x + c[1] * p.z};
    return {c[2] * p.x - s[2] * p.y, s[2] * p.x + c[2] * p.y, p.z};
  }
};

Rotation make_rotation(Rng& rng) {
  Rotation r;
  for (int a = 0; a < 3; ++a) {
    const double angle = double(rng.below(1 << 20)) * (2 * std::numbers::pi / double(1 << 20));
    r.c[a] = std::cos(angle), r.s[a] = std::sin(angle);
  }
  return r;
}

/// Where the query goes, in the mesh's own (grid) coordinates.
Point3 plan_query(Rng& rng, const Mesh& m, CaseClasses& classes, bool* on_surface) {
  const Face& f = m.faces[rng.below(m.faces.size())];
  const Point3 a = m.v[f[0]], b = m.v[f[1]], c = m.v[f[2]];
  *on_surface = true;
  switch (rng.below(5)) {
    case 0: add(classes, CaseClass::exact_vertex); return a;
    case 4: {  // the mean of four vertices: inside a convex solid, or on its surface
      *on_surface = false;
      add(classes, CaseClass::generic);
      Point3 sum{};
      for (int k = 0; k < 4; ++k) sum = sum + m.v[rng.below(m.v.size())];
      return 0.25 * sum;
    }
    case 1: add(classes, CaseClass::exact_edge); return rng.chance(1, 2) ? 0.5 * (a + b) : 0.25 * (3.0 * a + b);
    case 2: add(classes, CaseClass::exact_face); return 0.25 * (2.0 * a + b + c);
    default: {  // a grid point of the bounding box, grown by 2
      *on_surface = false;
      add(classes, CaseClass::generic);
      Point3 lo = m.v[0], hi = m.v[0];
      for (Point3 p : m.v)
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)},
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
      auto grid = [&](double l, double h) {
        return 0.25 * double(rng.range(std::int64_t(4 * l - 8), std::int64_t(4 * h + 8)));
      };
      return {grid(lo.x, hi.x), grid(lo.y, hi.y), grid(lo.z, hi.z)};
    }
  }
}

/// The query level with a vertex, or with an edge's midpoint, along x: the
/// +x ray of every crossing test passes through it (in the mapped space).
Point3 aligned_query(Rng& rng, const Case& c, CaseClasses& classes) {
  const Face& f = c.faces[rng.below(c.faces.size())];
  Point3 p = c.polygon3[f[0]];
  if (rng.chance(1, 3)) {
    p = 0.5 * (p + c.polygon3[f[1]]);  // exact: a halved sum of doubles on a grid of 2^-2
    add(classes, CaseClass::ray_edge);
  } else {
    add(classes, CaseClass::ray_vertex);
    add(classes, CaseClass::through_vertex);
  }
  p.x -= 0.25 * double(rng.range(-64, 64));
  return p;
}

void polyhedron_case(Kind kind, Rng& rng, const GenOptions& opt, Generated& g) {
  Case& c = g.value;
  c.kind = kind;
  const Mesh& mesh = make_mesh(rng);
  add(g.classes, mesh.convex ? CaseClass::convex : CaseClass::non_convex);
  if (mesh.v.size() >= 64) add(g.classes, CaseClass::large_n);
  c.faces = mesh.faces;
  bool on_surface = false;
  const Point3 planned = plan_query(rng, mesh, g.classes, &on_surface);
  if (rng.chance(1, 4)) {
    // Rounded: the vertices and the query rounded alike (a vertex query stays one)
    const Rotation r = make_rotation(rng);
    const int e = int(rng.range(-4, 4));
    auto place = [&](Point3 p) {
      const Point3 q = r(p);
      Point3 out{std::ldexp(q.x, e), std::ldexp(q.y, e), std::ldexp(q.z, e)};
      if (opt.float_inputs) out = {gen::float_rounded(out.x), gen::float_rounded(out.y), gen::float_rounded(out.z)};
      return out;
    };
    for (Point3 p : mesh.v) c.polygon3.push_back(place(p));
    c.query3 = place(planned);
    add(g.classes, CaseClass::rotation_angle);
    if (on_surface && !has(g.classes, CaseClass::exact_vertex))
      g.classes = (g.classes & ~(std::uint64_t(CaseClass::exact_edge) | std::uint64_t(CaseClass::exact_face))) |
                  std::uint64_t(CaseClass::near_hit);
  } else {
    const IntegerMap f = make_integer_map(rng, g.classes);
    if (f.mirrored) add(g.classes, CaseClass::clockwise);
    add(g.classes, CaseClass::translation);
    for (Point3 p : mesh.v) c.polygon3.push_back(f(p));
    c.query3 = f(planned);
  }
  if (rng.chance(1, 4)) {
    g.classes &= ~(std::uint64_t(CaseClass::exact_vertex) | std::uint64_t(CaseClass::exact_edge) |
                   std::uint64_t(CaseClass::exact_face) | std::uint64_t(CaseClass::generic));
    c.query3 = aligned_query(rng, c, g.classes);
  }
  // Magnitudes: one exact power-of-two scale and shift per axis for everything
  thread_local std::vector<double> coords;
  coords.clear();
  for (Point3 p : c.polygon3) coords.insert(coords.end(), {p.x, p.y, p.z});
  coords.insert(coords.end(), {c.query3.x, c.query3.y, c.query3.z});
  const gen::Magnitude m = gen::make_magnitude(rng, &coords, 3, opt.float_inputs, g.classes);
  auto scaled = [&](Point3 p) { return Point3{gen::apply(m, 0, p.x), gen::apply(m, 1, p.y), gen::apply(m, 2, p.z)}; };
  for (Point3& p : c.polygon3) p = scaled(p);
  c.query3 = scaled(c.query3);
  if (rng.chance(1, 3)) {  // a few ulps off, in one axis
    double* axis[3] = {&c.query3.x, &c.query3.y, &c.query3.z};
    const std::uint64_t a = rng.below(3);
    *axis[a] = gen::nudge(rng, *axis[a], opt.float_inputs);
    g.classes &= ~(std::uint64_t(CaseClass::exact_vertex) | std::uint64_t(CaseClass::exact_edge) |
                   std::uint64_t(CaseClass::exact_face));
    if (a != 0)  // off the +x line it was level with
      g.classes &= ~(std::uint64_t(CaseClass::through_vertex) | std::uint64_t(CaseClass::ray_vertex) |
                     std::uint64_t(CaseClass::ray_edge));
    add(g.classes, CaseClass::near_hit);
  }
  gen::finish(rng, g, opt.float_inputs);
}

// --- solids sharing faces (the partition check) ---------------------------------

/// A convex cell from its triangles and quads: each quad split along the
/// diagonal through its lexicographically lowest corner, so that two cells
/// sharing a quad split it alike; then every face turned outward.
struct CellBuilder {
  Mesh m;
  std::map<std::tuple<double, double, double>, unsigned> index;
  unsigned at(Point3 p) { return vertex_at(m.v, index, p); }
  void triangle(Point3 a, Point3 b, Point3 c) { m.faces.push_back({at(a), at(b), at(c)}); }
  void quad(Point3 a, Point3 b, Point3 c, Point3 d) {  // a, b, c, d around it
    const Point3 q[4] = {a, b, c, d};
    int low = 0;
    for (int k = 1; k < 4; ++k)
      if (std::tie(q[k].x, q[k].y, q[k].z) < std::tie(q[low].x, q[low].y, q[low].z)) low = k;
    const int i = low % 2;  // the diagonal 0-2 or 1-3
    triangle(q[i], q[i + 1], q[(i + 2) % 4]), triangle(q[i], q[(i + 2) % 4], q[(i + 3) % 4]);
  }
  Mesh done() {
    orient_outward(m);
    return std::move(m);
  }
};

Mesh box(Point3 lo, Point3 hi) {
  CellBuilder b;
  auto p = [&](int x, int y, int z) { return Point3{x ? hi.x : lo.x, y ? hi.y : lo.y, z ? hi.z : lo.z}; };
  for (int a = 0; a < 3; ++a)
    for (int side = 0; side < 2; ++side) {
      int c[4][3];
      for (int k = 0; k < 4; ++k) {  // the square around axis a at `side`
        c[k][a] = side;
        c[k][(a + 1) % 3] = k == 1 || k == 2;
        c[k][(a + 2) % 3] = k >= 2;
      }
      b.quad(p(c[0][0], c[0][1], c[0][2]), p(c[1][0], c[1][1], c[1][2]), p(c[2][0], c[2][1], c[2][2]),
             p(c[3][0], c[3][1], c[3][2]));
    }
  return b.done();
}

Mesh simplex(Point3 a, Point3 b, Point3 c, Point3 d) {
  CellBuilder s;
  s.triangle(a, b, c), s.triangle(a, b, d), s.triangle(a, c, d), s.triangle(b, c, d);
  return s.done();
}

/// The prism over triangle (a, b, c) of the plane z = 0, up to z = 4.
Mesh tall_prism(Point3 a, Point3 b, Point3 c) {
  const Point3 up{0, 0, 4};
  CellBuilder s;
  s.triangle(a, b, c), s.triangle(a + up, b + up, c + up);
  s.quad(a, b, b + up, a + up), s.quad(b, c, c + up, b + up), s.quad(c, a, a + up, c + up);
  return s.done();
}

/// Cells of one of six splits (of tetrahedra only: `simplices`, whose
/// rounded images stay convex), and the split solid's interior test.
struct Split {
  std::vector<Mesh> cells;
  bool (*interior)(Point3 p);
};

Split make_cells(Rng& rng, bool simplices) {
  Split split{{}, [](Point3 p) { return p.x > 0 && p.y > 0 && p.z > 0 && p.x < 4 && p.y < 4 && p.z < 4; }};
  std::vector<Mesh>& out = split.cells;
  switch (simplices ? 4 + rng.below(2) : rng.below(6)) {
    case 0: {  // a box split in two across one axis
      const int a = int(rng.below(3));
      Point3 mid_lo{0, 0, 0}, mid_hi{4, 4, 4};
      double* lo_axis[3] = {&mid_lo.x, &mid_lo.y, &mid_lo.z};
      double* hi_axis[3] = {&mid_hi.x, &mid_hi.y, &mid_hi.z};
      *hi_axis[a] = 2;
      out.push_back(box({0, 0, 0}, mid_hi));
      *lo_axis[a] = 2;
      out.push_back(box(mid_lo, {4, 4, 4}));
      break;
    }
    case 1:  // four boxes around the line x = y = 2
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) out.push_back(box({2.0 * i, 2.0 * j, 0}, {2.0 * i + 2, 2.0 * j + 2, 4}));
      break;
    case 2:  // eight boxes around the point (2, 2, 2)
      for (int i = 0; i < 8; ++i)
        out.push_back(box({2.0 * (i & 1), 2.0 * (i >> 1 & 1), 2.0 * (i >> 2)},
                          {2.0 * (i & 1) + 2, 2.0 * (i >> 1 & 1) + 2, 2.0 * (i >> 2) + 2}));
      break;
    case 3:  // a cube split into two prisms by the plane x = y
      out.push_back(tall_prism({0, 0, 0}, {4, 0, 0}, {4, 4, 0}));
      out.push_back(tall_prism({0, 0, 0}, {4, 4, 0}, {0, 4, 0}));
      break;
    case 4:  // a tetrahedron split by the plane through an edge and the opposite edge's midpoint
      out.push_back(simplex({0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {0, 2, 2}));
      out.push_back(simplex({0, 0, 0}, {4, 0, 0}, {0, 2, 2}, {0, 0, 4}));
      split.interior = [](Point3 p) { return p.x > 0 && p.y > 0 && p.z > 0 && p.x + p.y + p.z < 4; };
      break;
    default:  // an octahedron in its eight octants
      for (int i = 0; i < 8; ++i) {
        const double sx = i & 1 ? -4 : 4, sy = i & 2 ? -4 : 4, sz = i & 4 ? -4 : 4;
        out.push_back(simplex({0, 0, 0}, {sx, 0, 0}, {0, sy, 0}, {0, 0, sz}));
      }
      split.interior = [](Point3 p) { return std::fabs(p.x) + std::fabs(p.y) + std::fabs(p.z) < 4; };
  }
  return split;
}

/// A point on a face two cells share (on the face, an edge or a vertex of
/// it) inside the split solid, or inside cell 0. Grid coordinates: the sums
/// and the tests are exact.
Point3 shared_point(Rng& rng, const Split& split, CaseClasses& classes) {
  const std::vector<Mesh>& cells = split.cells;
  std::vector<std::array<Point3, 3>> shared;
  for (std::size_t k = 0; k < cells.size(); ++k)
    for (const Face& f : cells[k].faces)
      for (std::size_t j = k + 1; j < cells.size(); ++j)
        for (const Face& g : cells[j].faces) {
          const Point3 a = cells[k].v[f[0]], b = cells[k].v[f[1]], c = cells[k].v[f[2]];
          const Point3 x = cells[j].v[g[0]], y = cells[j].v[g[1]], z = cells[j].v[g[2]];
          if ((a == x && b == z && c == y) || (a == y && b == x && c == z) || (a == z && b == y && c == x))
            shared.push_back({a, b, c});
        }
  const std::uint64_t pick = rng.below(5);
  for (int tries = 0; tries < 16 && !shared.empty() && pick < 4; ++tries) {
    const auto& [a, b, c] = shared[rng.below(shared.size())];
    const int k = int(rng.below(3));  // which corner, edge or point of the face
    const Point3 corner[3] = {a, b, c}, p = corner[k], q = corner[(k + 1) % 3], r = corner[(k + 2) % 3];
    const Point3 at = pick == 0 ? p : pick == 1 ? 0.5 * (p + q) : 0.25 * (2.0 * p + q + r);
    if (!split.interior(at)) continue;  // on the solid's own surface: one cell alone has it
    add(classes, pick == 0 ? CaseClass::exact_vertex : pick == 1 ? CaseClass::exact_edge : CaseClass::exact_face);
    return at;
  }
  add(classes, CaseClass::generic);
  Point3 sum{};
  for (Point3 p : cells[0].v) sum = sum + p;
  const double n = double(cells[0].v.size());  // rounded or not, well inside the convex cell
  return (1 / n) * sum;
}

}  // namespace

GeneratedCells kind_generators::mesh_cells(Kind kind, Rng& rng, bool float_inputs) {
  GeneratedCells g;
  g.value.kind = kind;
  const bool rotated = rng.chance(1, 4);
  const Split split = make_cells(rng, rotated);
  const std::vector<Mesh>& cells = split.cells;
  Point3 q = shared_point(rng, split, g.classes);
  std::vector<Polygon3> placed(cells.size());
  if (rotated) {  // rounded: every copy of a vertex rounds alike (not a ray's transformed mesh)
    const Rotation r = make_rotation(rng);
    auto place = [&](Point3 p) {
      Point3 out = r(p);
      if (float_inputs) out = {gen::float_rounded(out.x), gen::float_rounded(out.y), gen::float_rounded(out.z)};
      return out;
    };
    for (std::size_t k = 0; k < cells.size(); ++k)
      for (Point3 p : cells[k].v) placed[k].push_back(place(p));
    q = place(q);
    add(g.classes, CaseClass::rotation_angle);
    if (has(g.classes, CaseClass::exact_edge) || has(g.classes, CaseClass::exact_face))  // rounded off it
      g.classes = (g.classes & ~(std::uint64_t(CaseClass::exact_edge) | std::uint64_t(CaseClass::exact_face))) |
                  std::uint64_t(CaseClass::near_hit);
  } else {
    CaseClasses ignored = 0;
    IntegerMap f = make_integer_map(rng, ignored);
    while (f.mirrored) f = make_integer_map(rng, ignored);  // mirrored cells face inward: keep them outward
    for (std::size_t k = 0; k < cells.size(); ++k)
      for (Point3 p : cells[k].v) placed[k].push_back(f(p));
    q = f(q);
  }
  if (rng.chance(1, 3)) {
    double* axis[3] = {&q.x, &q.y, &q.z};
    const std::uint64_t a = rng.below(3);
    *axis[a] = gen::nudge(rng, *axis[a], float_inputs);
    g.classes &= ~(std::uint64_t(CaseClass::exact_vertex) | std::uint64_t(CaseClass::exact_edge) |
                   std::uint64_t(CaseClass::exact_face));
    add(g.classes, CaseClass::near_hit);
  }
  for (std::size_t k = 0; k < cells.size(); ++k) {
    Case& cell = g.value.cells.emplace_back();
    cell.kind = kind;
    cell.polygon3 = std::move(placed[k]);
    cell.faces = cells[k].faces;
  }
  g.value.query3 = q;
  return g;
}

void kind_generators::polyhedron(Kind kind, Rng& rng, const GenOptions& opt, Generated& g) {
  polyhedron_case(kind, rng, opt, g);
}

void kind_generators::uniform_polyhedron(Rng& rng, bool float_inputs, Case& c) {
  const Mesh& mesh = make_mesh(rng);
  const Rotation r = make_rotation(rng);
  auto on_grid = [&](double v) {                        // 2^-16: every coordinate a float too
    const double g = std::round(v * 0x1p16) * 0x1p-16;  // exact scalings: |v| is far from both ends
    return float_inputs ? gen::float_rounded(g) : g;
  };
  Point3 lo{1e300, 1e300, 1e300}, hi = -1.0 * lo;
  for (Point3 p : mesh.v) {
    const Point3 q = r(p);
    c.polygon3.push_back({on_grid(q.x), on_grid(q.y), on_grid(q.z)});
    const Point3& v = c.polygon3.back();
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  }
  c.faces = mesh.faces;
  auto uniform = [&](double l, double h) { return on_grid(l + (h - l) * double(rng.below(1 << 20)) * 0x1p-20); };
  c.query3 = {uniform(lo.x, hi.x), uniform(lo.y, hi.y), uniform(lo.z, hi.z)};
}

void kind_bytes::decode_mesh(ByteReader& in, Case& c) {
  const std::uint8_t mode = in.next();
  if (mode < 128) {  // a solid of the generator's, its coordinates replaced while bytes last
    Rng shape(mode, 0);
    const Mesh& m = make_mesh(shape);
    c.faces = m.faces;
    for (Point3 p : m.v) c.polygon3.push_back(in.more() ? Point3{in.value(), in.value(), in.value()} : p);
  } else {
    // Every vertex and face given: a mesh that is not closed becomes the tetrahedron of its first 4
    auto two = [&in] {  // low byte first, as encode_mesh writes them
      const std::size_t low = in.next();
      return low | std::size_t(in.next()) << 8;
    };
    const std::size_t n = 3 + two() % 4096;
    const std::size_t faces = 1 + two() % 8192;
    for (std::size_t i = 0; i < faces; ++i) {
      Face& f = c.faces.emplace_back();
      for (unsigned& v : f) v = unsigned(two() % n);
    }
    for (std::size_t i = 0; i < n; ++i) c.polygon3.push_back({in.value(), in.value(), in.value()});
    if (!mesh_defect(c.faces, n).empty()) c.faces = tetrahedron().faces, c.polygon3.resize(4);
  }
  c.query3 = {in.value(), in.value(), in.value()};
}

void kind_bytes::encode_mesh(const Case& c, ByteWriter& out) {
  auto two = [&](std::size_t v) { out.byte(std::uint8_t(v & 0xff)), out.byte(std::uint8_t(v >> 8)); };
  out.byte(128);
  two(c.polygon3.size() - 3), two(c.faces.size() - 1);
  for (const Face& f : c.faces)
    for (unsigned v : f) two(v);
  for (Point3 p : c.polygon3) out.value(p.x), out.value(p.y), out.value(p.z);
  out.value(c.query3.x), out.value(c.query3.y), out.value(c.query3.z);
}

void trivial::polyhedron(bool inside, const RayRange&, Case& c) {
  c.polygon3 = {{0, 0, 0}, {8, 0, 0}, {0, 8, 0}, {0, 0, 8}};
  c.faces = tetrahedron().faces;
  c.query3 = {inside ? 1.0 : 9.0, 1, 1};
}

std::string trivial::describe_polyhedron(const Case& c) {
  return fmt::format("the point ({}, {}, {}) and the tetrahedron (0,0,0), (8,0,0), (0,8,0), (0,0,8)", c.query3.x,
                     c.query3.y, c.query3.z);
}

}  // namespace polyaudit
