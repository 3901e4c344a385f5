#include "polyaudit/generate/generators.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <map>

#include "polyaudit/generate/rng.h"
#include "shapes.h"

namespace polyaudit {
namespace {

using gen::Magnitude;

/// Tags magnitudes from the final values themselves.
void tag_magnitudes(const std::vector<double>& coords, bool float_inputs, CaseClasses& classes) {
  double max_abs = 0;
  bool sub = false;
  for (double c : coords) {
    max_abs = std::max(max_abs, std::fabs(c));
    if (c != 0 && std::fabs(c) < (float_inputs ? double(FLT_MIN) : DBL_MIN)) sub = true;
  }
  if (max_abs >= 0x1p40) add(classes, CaseClass::huge);
  if (max_abs != 0 && max_abs <= 0x1p-500) add(classes, CaseClass::tiny);
  if (sub) add(classes, CaseClass::subnormal);
  if (float_inputs) add(classes, CaseClass::float_representable);
}

template <class F>
void for_each_coord(Case& c, F f) {
  for (Point2& p : c.polygon2) f(p.x), f(p.y);
  f(c.query2.x), f(c.query2.y);
  for (Point3& p : c.polygon3) f(p.x), f(p.y), f(p.z);
  for (double* v : {&c.ray.origin.x, &c.ray.origin.y, &c.ray.origin.z, &c.ray.direction.x, &c.ray.direction.y,
                    &c.ray.direction.z, &c.query3.x, &c.query3.y, &c.query3.z})
    f(*v);
}

void finish(Rng& rng, Generated& g, bool float_inputs) {
  bool zeros = false;
  if (rng.chance(1, 4)) for_each_coord(g.value, [&](double& v) { zeros |= gen::sign_zeros(rng, v); });
  if (zeros) add(g.classes, CaseClass::signed_zero);
  std::vector<double> all;
  for_each_coord(g.value, [&](double& v) { all.push_back(v); });
  tag_magnitudes(all, float_inputs, g.classes);
}

// --- 2D kinds -----------------------------------------------------------------

Generated planar_case(Kind kind, Rng& rng, const GenOptions& opt) {
  Generated g;
  g.value.kind = kind;
  const auto family = kind == Kind::point_in_polygon          ? gen::ShapeFamily::any
                      : kind == Kind::point_in_convex_polygon ? gen::ShapeFamily::convex
                                                              : gen::ShapeFamily::triangle;
  gen::Shape shape = gen::make_shape(rng, family);
  g.classes = shape.classes;
  const gen::QueryPlan plan = gen::make_query(rng, shape.poly, g.classes);
  std::vector<double> coords;
  for (Point2 p : shape.poly) coords.push_back(p.x), coords.push_back(p.y);
  coords.push_back(plan.point.x), coords.push_back(plan.point.y);
  const Magnitude m = gen::make_magnitude(rng, &coords, 2, opt.float_inputs, g.classes);
  for (Point2 p : shape.poly) g.value.polygon2.push_back({gen::apply(m, 0, p.x), gen::apply(m, 1, p.y)});
  Point2 q{gen::apply(m, 0, plan.point.x), gen::apply(m, 1, plan.point.y)};
  if (plan.nudge) {
    // one coordinate, or both as on the ulp grid of Kettner et al.
    const std::uint64_t which = rng.below(3);
    if (which != 1) q.x = gen::nudge(rng, q.x, opt.float_inputs);
    if (which != 0) q.y = gen::nudge(rng, q.y, opt.float_inputs);
  }
  g.value.query2 = q;
  finish(rng, g, opt.float_inputs);
  return g;
}

// --- 3D embedding of a 2D shape ------------------------------------------------

/// An exact integer map (x, y) -> M (x, y) + c of rank 2.
struct Embedding {
  double m[3][2];
  double c[3];
  Point3 operator()(Point2 p) const {
    return {m[0][0] * p.x + m[0][1] * p.y + c[0], m[1][0] * p.x + m[1][1] * p.y + c[1],
            m[2][0] * p.x + m[2][1] * p.y + c[2]};
  }
  Point3 direction(double u, double v) const {
    return {m[0][0] * u + m[0][1] * v, m[1][0] * u + m[1][1] * v, m[2][0] * u + m[2][1] * v};
  }
  Point3 normal() const {
    const Vec3<double> a{m[0][0], m[1][0], m[2][0]}, b{m[0][1], m[1][1], m[2][1]};
    return cross(a, b);
  }
};

Embedding make_embedding(Rng& rng) {
  Embedding e{};
  for (double& c : e.c) c = double(rng.range(-8, 8));
  const std::uint64_t mode = rng.below(4);
  if (mode <= 1) {  // an axis-aligned plane
    const int drop = int(rng.below(3));
    for (int r = 0, k = 0; r < 3; ++r)
      if (r != drop) e.m[r][k++] = 1;
  } else if (mode == 2) {  // z = a x + b y + c
    e.m[0][0] = 1, e.m[1][1] = 1;
    e.m[2][0] = double(rng.range(-2, 2)), e.m[2][1] = double(rng.range(-2, 2));
  } else {
    do {
      for (auto& row : e.m) row[0] = double(rng.range(-2, 2)), row[1] = double(rng.range(-2, 2));
    } while (e.normal() == Point3{0, 0, 0});
  }
  return e;
}

Point3 random_direction(Rng& rng, Point3 n) {
  Point3 d;
  do d = {double(rng.range(-8, 8)), double(rng.range(-8, 8)), double(rng.range(-8, 8))};
  while (dot(d, n) == 0);
  return d;
}

// --- ray kinds --------------------------------------------------------------------

/// A ray toward a target on the embedded plane, before the magnitude map.
struct RayPlacement {
  Point3 origin, direction;
  bool nudge_dir = false, nudge_origin = false;
  bool exact_hit = false;  ///< the ray meets the target exactly
};

/// Places the ray: through the target from in front (the common mode), from
/// behind, from the plane itself, or in or nearly in the plane.
RayPlacement place_ray(Rng& rng, const Embedding& e, const gen::QueryPlan& plan, CaseClasses where,
                       CaseClasses& classes) {
  const Point3 n = e.normal(), target = e(plan.point);
  const double t0 = double(rng.range(1, 8)) / double(1 << rng.below(4));
  Point3 d = random_direction(rng, n), o;
  bool nudge_dir = false, nudge_origin = false;
  const std::uint64_t mode = rng.below(16);
  if (mode == 9) {
    o = target + t0 * d;
    add(classes, CaseClass::behind);
  } else if (mode == 10 || mode == 11) {
    o = target;
    nudge_origin = mode == 11;
    add(classes, mode == 10 ? CaseClass::origin_on_plane : CaseClass::origin_near_plane);
  } else if (mode == 12 || mode == 13) {
    d = e.direction(double(rng.range(-4, 4)), double(rng.range(1, 4)));
    o = target - t0 * d;
    if (mode == 13) {
      o = o + double(rng.range(1, 3)) * n;
      nudge_dir = true;
    }
    add(classes, mode == 12 ? CaseClass::in_plane : CaseClass::nearly_parallel);
  } else {
    o = target - t0 * d;
    nudge_dir = plan.nudge || mode >= 14;
    if (nudge_dir) add(classes, CaseClass::near_hit);
  }
  // The ray meets the target exactly only when nothing was nudged and t >= 0
  const bool exact_hit = !nudge_dir && !nudge_origin && !plan.nudge && mode != 9 && mode < 12;
  if (exact_hit && has(where, CaseClass::exact_vertex)) add(classes, CaseClass::ray_vertex);
  if (exact_hit && has(where, CaseClass::exact_edge)) add(classes, CaseClass::ray_edge);
  if (mode != 12 && mode != 13) add(classes, dot(d, n) < 0 ? CaseClass::front_facing : CaseClass::back_facing);
  return RayPlacement{o, d, nudge_dir, nudge_origin, exact_hit};
}

Generated ray_case(Kind kind, Rng& rng, const GenOptions& opt) {
  Generated g;
  g.value.kind = kind;
  gen::Shape shape =
      gen::make_shape(rng, kind == Kind::ray_triangle ? gen::ShapeFamily::triangle : gen::ShapeFamily::any);
  g.classes = shape.classes & ~(std::uint64_t(CaseClass::clockwise));
  CaseClasses where = 0;
  const gen::QueryPlan plan = gen::make_query(rng, shape.poly, where);
  const Embedding e = make_embedding(rng);
  const RayPlacement ray = place_ray(rng, e, plan, where, g.classes);
  const Point3 o = ray.origin, d = ray.direction;
  const bool nudge_dir = ray.nudge_dir, nudge_origin = ray.nudge_origin;

  // The magnitude map x -> 2^e x + T, applied to points; directions only scale
  std::vector<Point3> pts;
  for (Point2 p : shape.poly) pts.push_back(e(p));
  std::vector<double> coords;
  for (Point3 p : pts) coords.insert(coords.end(), {p.x, p.y, p.z});
  coords.insert(coords.end(), {o.x, o.y, o.z});
  Magnitude m = gen::make_magnitude(rng, &coords, 3, opt.float_inputs, g.classes);
  for (int a = 0; a < 3; ++a) {
    const double dv = a == 0 ? d.x : (a == 1 ? d.y : d.z);
    if (std::ldexp(std::ldexp(dv, m.exp[a]), -m.exp[a]) != dv) m = Magnitude{};
  }
  auto map = [&](Point3 p) { return Point3{gen::apply(m, 0, p.x), gen::apply(m, 1, p.y), gen::apply(m, 2, p.z)}; };
  for (Point3 p : pts) g.value.polygon3.push_back(map(p));
  g.value.ray.origin = map(o);
  g.value.ray.direction = {std::ldexp(d.x, m.exp[0]), std::ldexp(d.y, m.exp[1]), std::ldexp(d.z, m.exp[2])};
  auto nudge_some = [&](Point3& p) {
    double* c[3] = {&p.x, &p.y, &p.z};
    double* v = c[rng.below(3)];
    *v = gen::nudge(rng, *v, opt.float_inputs);
  };
  if (nudge_dir) nudge_some(g.value.ray.direction);
  if (nudge_origin) nudge_some(g.value.ray.origin);
  finish(rng, g, opt.float_inputs);
  return g;
}

// --- affine-barycentric ---------------------------------------------------------------

Affine3 make_transform(Rng& rng, bool float_inputs, CaseClasses& classes) {
  // cos and sin of 1, 10, 30, 45, 60, 89 and 137.5 degrees, rounded once (Python's math)
  static constexpr double kAngles[][2] = {
      {0x1.ffec097f5af8ap-1, 0x1.1df0b2b89dd1ep-6}, {0x1.f838b8c811c17p-1, 0x1.63a1a7e0b7389p-3},
      {0x1.bb67ae8584cabp-1, 0x1.fffffffffffffp-2}, {0x1.6a09e667f3bcdp-1, 0x1.6a09e667f3bccp-1},
      {0x1.0000000000001p-1, 0x1.bb67ae8584caap-1}, {0x1.1df0b2b89dd37p-6, 0x1.ffec097f5af8ap-1},
      {-0x1.797c6a435ce84p-1, 0x1.59e6f5ae6a0a8p-1}};
  static constexpr int kTriples[][3] = {{3, 4, 5}, {5, 12, 13}, {8, 15, 17}, {7, 24, 25}, {20, 21, 29}};
  Affine3 f;
  auto compose = [&](const Affine3& g) {  // f <- g o f, rounded in double
    Affine3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j) {
        double s = j == 3 ? g.m[i][3] : 0;
        for (int k = 0; k < 3; ++k) s += g.m[i][k] * f.m[k][j];
        r.m[i][j] = s;
      }
    f = r;
  };
  const int steps = 1 + int(rng.below(3));
  if (steps > 1) add(classes, CaseClass::composition);
  for (int s = 0; s < steps; ++s) {
    Affine3 g;
    const std::uint64_t family = rng.below(7);
    if (family <= 1) {  // rotation about an axis: a Pythagorean triple or an angle
      double c, sn;
      add(classes, family == 0 ? CaseClass::rotation_rational : CaseClass::rotation_angle);
      if (family == 0) {
        const auto& t = kTriples[rng.below(5)];
        c = double(t[0]) / t[2], sn = double(t[1]) / t[2];
      } else {
        const auto& a = kAngles[rng.below(7)];
        c = a[0], sn = a[1];
      }
      const int ax = int(rng.below(3)), i = (ax + 1) % 3, j = (ax + 2) % 3;
      g.m[i][i] = c, g.m[i][j] = -sn, g.m[j][i] = sn, g.m[j][j] = c;
    } else if (family == 2) {  // scales: powers of two, mirrors, tiny and huge
      add(classes, CaseClass::scale);
      for (int i = 0; i < 3; ++i)
        g.m[i][i] = std::ldexp(rng.chance(1, 4) ? -1.0 : 1.0, int(rng.range(-60, 60) / (float_inputs ? 3 : 1)));
    } else if (family == 3) {  // non-uniform integer scale
      add(classes, CaseClass::scale);
      for (int i = 0; i < 3; ++i) g.m[i][i] = double(rng.range(1, 7));
    } else if (family == 4) {  // shear
      add(classes, CaseClass::shear);
      g.m[rng.below(3)][rng.below(3)] += double(rng.range(-3, 3)) / double(1 << rng.below(3));
    } else if (family == 5) {  // translation, small or huge
      add(classes, CaseClass::translation);
      for (int i = 0; i < 3; ++i) g.m[i][3] = std::ldexp(double(rng.range(-8, 8)), rng.chance(1, 3) ? 40 : 0);
    } else {  // singular (a zero row), sometimes nudged to near-singular
      const int i = int(rng.below(3));
      for (int j = 0; j < 3; ++j) g.m[i][j] = 0;
      if (rng.chance(1, 2)) g.m[i][i] = std::ldexp(1.0, -int(rng.range(30, 60)));
      add(classes, CaseClass::degenerate_transform);
    }
    compose(g);
  }
  return f;
}

Generated affine_case(Rng& rng, const GenOptions& opt) {
  Generated g;
  g.value.kind = Kind::affine_barycentric;
  gen::Shape shape = gen::make_shape(rng, gen::ShapeFamily::triangle);
  g.classes = shape.classes & ~(std::uint64_t(CaseClass::clockwise));
  const gen::QueryPlan plan = gen::make_query(rng, shape.poly, g.classes);
  g.classes &= ~(std::uint64_t(CaseClass::through_vertex) | std::uint64_t(CaseClass::tangent_vertex));
  // The query must lie exactly in the triangle's plane: a nudged query gets
  // an axis-aligned plane, where embedding a double loses nothing
  Embedding e = make_embedding(rng);
  Point2 q = plan.point;
  if (plan.nudge) {
    e = Embedding{};
    e.m[0][0] = e.m[1][1] = 1;
    e.c[2] = double(rng.range(-8, 8));
    q.x = gen::nudge(rng, q.x, opt.float_inputs);
  }
  for (Point2 p : shape.poly) g.value.polygon3.push_back(e(p));
  g.value.query3 = e(q);
  g.value.transform = make_transform(rng, opt.float_inputs, g.classes);
  if (opt.float_inputs)
    for (auto& row : g.value.transform.m)
      for (double& v : row) v = double(float(v));
  for (auto& row : g.value.transform.m)
    for (double v : row)
      if (!std::isfinite(v)) g.value.transform = Affine3{};  // a composition overflowed: identity
  finish(rng, g, opt.float_inputs);
  return g;
}

}  // namespace

Fan generate_fan(std::uint64_t seed, std::uint64_t index, bool float_inputs) {
  Rng rng(seed ^ 0xfa4f4f4full, index);
  // Spokes around the origin, sorted by exact angle, each gap below a half turn
  const std::int64_t r = std::int64_t(1) << (2 + rng.below(float_inputs ? 8 : 12));
  std::vector<Point2> spokes;
  for (bool ok = false; !ok;) {
    spokes.clear();
    const std::size_t k = 3 + rng.below(6);
    while (spokes.size() < k) {
      const Point2 p{double(rng.range(-r, r)), double(rng.range(-r, r))};
      if (!(p == Point2{0, 0})) spokes.push_back(p);
    }
    auto upper = [](Point2 p) { return p.y > 0 || (p.y == 0 && p.x > 0); };
    std::sort(spokes.begin(), spokes.end(), [&](Point2 a, Point2 b) {
      if (upper(a) != upper(b)) return upper(a);
      return cross(a, b) > 0;  // exact: integers below 2^13
    });
    ok = true;
    for (std::size_t i = 0; i < k; ++i) ok &= cross(spokes[i], spokes[(i + 1) % k]) > 0;
  }
  const Point2 centre{double(rng.range(-r, r)), double(rng.range(-r, r))};
  const int e = int(rng.range(float_inputs ? -20 : -30, float_inputs ? 20 : 30));
  auto place = [&](Point2 p) { return Point2{std::ldexp(p.x, e), std::ldexp(p.y, e)}; };
  Fan fan;
  const std::size_t k = spokes.size();
  for (std::size_t i = 0; i < k; ++i) {
    Polygon2 cell{centre,
                  {centre.x + spokes[i].x, centre.y + spokes[i].y},
                  {centre.x + spokes[(i + 1) % k].x, centre.y + spokes[(i + 1) % k].y}};
    for (Point2& p : cell) p = place(p);
    if (rng.chance(1, 2)) std::rotate(cell.begin(), cell.begin() + 1, cell.end());
    fan.cells2.push_back(cell);
  }
  fan.at_vertex = rng.chance(1, 3);
  Point2 q = centre;
  if (!fan.at_vertex) {  // a dyadic point of spoke i
    const Point2 s = spokes[rng.below(k)];
    const int m = 1 + int(rng.below(4));
    const double j = double(rng.range(1, (1 << m) - 1)) / double(1 << m);
    q = {centre.x + s.x * j, centre.y + s.y * j};
  }
  fan.query = place(q);
  // The same fan in 3D, with a ray through the query
  Embedding emb = make_embedding(rng);
  emb.c[0] = emb.c[1] = emb.c[2] = 0;  // keeps every coordinate a short integer multiple of 2^e
  for (const Polygon2& c : fan.cells2) {
    Polygon3 c3;
    for (Point2 p : c) c3.push_back(emb(p));
    fan.cells3.push_back(c3);
  }
  const Point3 target = emb(fan.query), d = random_direction(rng, emb.normal());
  const Point3 scaled_d{std::ldexp(d.x, e), std::ldexp(d.y, e), std::ldexp(d.z, e)};
  fan.ray = {target - double(rng.range(1, 4)) * scaled_d, scaled_d};
  return fan;
}

namespace {

/// f(p) in double, each row rounded left to right: the transformed mesh is
/// the mesh of these rounded vertices.
Point3 apply_rounded(const Affine3& f, Point3 p) {
  double r[3];
  for (int i = 0; i < 3; ++i) r[i] = f.m[i][0] * p.x + f.m[i][1] * p.y + f.m[i][2] * p.z + f.m[i][3];
  return {r[0], r[1], r[2]};
}

/// The corner under a non-singular transform family: vertices rounded in
/// double, the target recomputed exactly on the rounded mesh (the vertex, or
/// the exact midpoint of the rounded edge), and an origin on the ray through
/// it found exactly. False when no exact ray was found.
bool transform_corner(Rng& rng, const std::vector<Point3>& v, const std::vector<std::array<int, 3>>& around,
                      bool at_vertex, Point3 target, Point3 d, Fan& fan) {
  CaseClasses families = 0;
  Affine3 f;
  for (int tries = 0; tries < 8; ++tries) {
    families = 0;
    f = make_transform(rng, false, families);
    if (!has(families, CaseClass::degenerate_transform)) break;
  }
  if (has(families, CaseClass::degenerate_transform)) return false;
  // The target on the rounded mesh: a vertex maps to a vertex; an edge point
  // becomes the midpoint of the rounded edge when that is exact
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
      for (const auto& face : around)
        fan.cells3.push_back(
            {apply_rounded(f, v[face[0]]), apply_rounded(f, v[face[1]]), apply_rounded(f, v[face[2]])});
      fan.ray = {t2 - step, d2};
      fan.transformed = true;
      return true;
    }
  }
  return false;
}

}  // namespace

namespace {

using Tri = std::array<int, 3>;

/// A closed triangle mesh of small integer vertices.
struct Mesh {
  std::vector<Point3> v;
  std::vector<Tri> faces;
};

/// An octahedron of radius 16 with each face split in four, the new vertices
/// pushed out to the sphere and rounded to integers.
Mesh subdivided_sphere() {
  Mesh m;
  m.v = {{16, 0, 0}, {-16, 0, 0}, {0, 16, 0}, {0, -16, 0}, {0, 0, 16}, {0, 0, -16}};
  const std::vector<Tri> octa = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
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
  for (const Tri& f : octa) {
    const int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
    m.faces.insert(m.faces.end(), {{f[0], ab, ca}, {ab, f[1], bc}, {ca, bc, f[2]}, {ab, bc, ca}});
  }
  return m;
}

/// A tetrahedron, an octahedron, a cube or a subdivided sphere.
Mesh closed_mesh(Rng& rng) {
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
  for (Point3 p : m.v) centre = centre + p;  // exact: small integers times 2^ex
  for (Tri& f : m.faces) {
    const Point3 n = cross(m.v[f[1]] - m.v[f[0]], m.v[f[2]] - m.v[f[0]]);
    if (dot(n, double(m.v.size()) * m.v[f[0]] - centre) < 0) std::swap(f[1], f[2]);
  }
  return ex;
}

/// The target: a vertex, or a dyadic point of an edge; *around receives the faces sharing it.
Point3 pick_target(Rng& rng, const Mesh& m, bool at_vertex, std::vector<Tri>* around) {
  if (at_vertex) {
    const int k = int(rng.below(m.v.size()));
    for (const Tri& f : m.faces)
      if (f[0] == k || f[1] == k || f[2] == k) around->push_back(f);
    return m.v[k];
  }
  const Tri& f = m.faces[rng.below(m.faces.size())];
  const int j = int(rng.below(3)), a = f[j], b = f[(j + 1) % 3];
  for (const Tri& g : m.faces) {
    const int shared = (g[0] == a || g[1] == a || g[2] == a) + (g[0] == b || g[1] == b || g[2] == b);
    if (shared == 2) around->push_back(g);
  }
  const double s = double(rng.range(1, 7)) / 8;
  return m.v[a] + s * (m.v[b] - m.v[a]);
}

/// A small integer direction into the solid across every face around the target.
Point3 entering_direction(Rng& rng, const Mesh& m, const std::vector<Tri>& around) {
  std::vector<Point3> normals;
  normals.reserve(around.size());
  for (const Tri& f : around) normals.push_back(cross(m.v[f[1]] - m.v[f[0]], m.v[f[2]] - m.v[f[0]]));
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

}  // namespace

Fan generate_mesh_corner(std::uint64_t seed, std::uint64_t index, bool float_inputs) {
  Rng rng(seed ^ 0x3e5c0de1ull, index);
  Mesh m = closed_mesh(rng);
  const int ex = map_exactly(rng, m, float_inputs);
  Fan fan;
  fan.at_vertex = rng.chance(1, 2);
  std::vector<Tri> around;
  const Point3 target = pick_target(rng, m, fan.at_vertex, &around);
  const Point3 d = entering_direction(rng, m, around);
  auto scale = [&](Point3 p) { return Point3{std::ldexp(p.x, ex), std::ldexp(p.y, ex), std::ldexp(p.z, ex)}; };
  if (!float_inputs && rng.chance(1, 2) && transform_corner(rng, m.v, around, fan.at_vertex, target, d, fan))
    return fan;
  for (const Tri& f : around) fan.cells3.push_back({scale(m.v[f[0]]), scale(m.v[f[1]]), scale(m.v[f[2]])});
  fan.ray = {scale(target - double(rng.range(1, 4)) * d), scale(d)};
  return fan;
}

Generated generate(Kind kind, std::uint64_t seed, std::uint64_t index, const GenOptions& opt) {
  Rng rng(seed ^ (std::uint64_t(kind) << 56) ^ (opt.float_inputs ? 0x5bd1e995ull << 32 : 0), index);
  auto build = [&] {
    if (opt.uniform) return generate_uniform(kind, rng, opt.float_inputs);
    if (is_ray_kind(kind)) return ray_case(kind, rng, opt);
    if (kind == Kind::affine_barycentric) return affine_case(rng, opt);
    return planar_case(kind, rng, opt);
  };
  Generated g = build();
  // Float lanes: redraw (deterministically) until every input is a float
  for (int tries = 0; opt.float_inputs && tries < 64; ++tries) {
    bool floats = true;
    for_each_coord(g.value, [&](double& v) { floats &= double(float(v)) == v; });
    if (floats) break;
    g = build();
  }
  return g;
}

}  // namespace polyaudit
