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
unsigned vertex_at(Mesh& m, std::map<std::tuple<double, double, double>, unsigned>& index, Point3 p) {
  const auto [it, added] = index.try_emplace({p.x, p.y, p.z}, unsigned(m.v.size()));
  if (added) m.v.push_back(p);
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

/// The surface of a union of unit cubes (scaled by 2), each square split
/// along a diagonal the rng picks: faces between a cube and empty space.
Mesh voxels(const std::vector<std::array<int, 3>>& cubes, Rng& rng) {
  Mesh m;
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
          return vertex_at(m, index, {2.0 * p[0], 2.0 * p[1], 2.0 * p[2]});
        };
        // e_u x e_w = e_a: (0,0) (1,0) (1,1) (0,1) faces +a; reversed it faces -a
        std::array<unsigned, 4> q{corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)};
        if (s < 0) std::swap(q[1], q[3]);
        if (rng.chance(1, 2))
          m.faces.push_back({q[0], q[1], q[2]}), m.faces.push_back({q[0], q[2], q[3]});
        else
          m.faces.push_back({q[0], q[1], q[3]}), m.faces.push_back({q[1], q[2], q[3]});
      }
  m.convex = cubes.size() == 1;
  return m;
}

Mesh make_mesh(Rng& rng) {
  switch (rng.below(9)) {
    case 0: return tetrahedron();
    case 1: return octahedron(4);
    case 2: return voxels({{0, 0, 0}}, rng);
    case 3: return sphere();
    case 4: return prism({{0, 0}, {4, 0}, {0, 4}});
    case 5: return prism({{4, 0}, {1, 4}, {-3, 2}, {-3, -2}, {1, -4}});
    case 6: return prism({{4, 0}, {2, 3}, {-2, 3}, {-4, 0}, {-2, -3}, {2, -3}});
    case 7: return voxels({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, rng);  // an L-solid, stepped in z too
    default:  // a ring of eight cubes around a tunnel along z
      return voxels({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {2, 1, 0}, {0, 2, 0}, {1, 2, 0}, {2, 2, 0}}, rng);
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
  const Mesh mesh = make_mesh(rng);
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
      if (opt.float_inputs) out = {double(float(out.x)), double(float(out.y)), double(float(out.z))};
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

}  // namespace

void kind_generators::polyhedron(Kind kind, Rng& rng, const GenOptions& opt, Generated& g) {
  polyhedron_case(kind, rng, opt, g);
}

void kind_generators::uniform_polyhedron(Rng& rng, bool float_inputs, Case& c) {
  const Mesh mesh = make_mesh(rng);
  const Rotation r = make_rotation(rng);
  auto on_grid = [&](double v) {  // 2^-16: every coordinate a float too
    const double g = std::ldexp(std::round(std::ldexp(v, 16)), -16);
    return float_inputs ? double(float(g)) : g;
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
    const Mesh m = make_mesh(shape);
    c.faces = m.faces;
    for (Point3 p : m.v) c.polygon3.push_back(in.more() ? Point3{in.value(), in.value(), in.value()} : p);
  } else {  // every vertex and face given: a mesh that is not closed becomes the tetrahedron of its first 4
    const std::size_t n = 4 + (in.next() | std::size_t(in.next()) << 8) % 4096;
    const std::size_t faces = 1 + (in.next() | std::size_t(in.next()) << 8) % 8192;
    for (std::size_t i = 0; i < faces; ++i) {
      Face& f = c.faces.emplace_back();
      for (unsigned& v : f) v = unsigned((in.next() | std::size_t(in.next()) << 8) % n);
    }
    for (std::size_t i = 0; i < n; ++i) c.polygon3.push_back({in.value(), in.value(), in.value()});
    if (!mesh_defect(c.faces, n).empty()) c.faces = tetrahedron().faces, c.polygon3.resize(4);
  }
  c.query3 = {in.value(), in.value(), in.value()};
}

void kind_bytes::encode_mesh(const Case& c, ByteWriter& out) {
  auto two = [&](std::size_t v) { out.byte(std::uint8_t(v & 0xff)), out.byte(std::uint8_t(v >> 8)); };
  out.byte(128);
  two(c.polygon3.size() - 4), two(c.faces.size() - 1);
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
