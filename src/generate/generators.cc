#include "generate/generators.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <map>
#include <string_view>
#include <utility>

#include "generate/kind_generators.h"
#include "generate/rng.h"
#include "kinds/kind_module.h"
#include "shapes.h"

namespace polyaudit {
namespace gen {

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
  if (rng.chance(1, 4)) for_each_coord(g.value, [&](double& v) { zeros |= sign_zeros(rng, v); });
  if (zeros) add(g.classes, CaseClass::signed_zero);
  thread_local std::vector<double> all;  // reused from case to case
  all.clear();
  for_each_coord(g.value, [&](double& v) { all.push_back(v); });
  tag_magnitudes(all, float_inputs, g.classes);
}

}  // namespace gen

namespace {

using gen::finish;
using gen::for_each_coord;

using gen::Embedding;
using gen::Magnitude;
using gen::make_embedding;
using gen::make_transform;
using gen::random_direction;

/// The polygons a kind's generator draws.
gen::ShapeFamily shape_family(Kind kind) {
  return is_triangle_kind(kind)         ? gen::ShapeFamily::triangle
         : is_convex_polygon_kind(kind) ? gen::ShapeFamily::convex
                                        : gen::ShapeFamily::any;
}

// --- 2D kinds -----------------------------------------------------------------

/// A 2D case of a shape, with its query placed on or near query_ring (the
/// shape's, or one of a multipolygon's rings), then scaled and nudged.
void place_planar(const gen::Shape& shape, const Polygon2& query_ring, Rng& rng, const GenOptions& opt, Generated& g) {
  g.classes = shape.classes;
  const gen::QueryPlan plan = gen::make_query(rng, query_ring, g.classes);
  thread_local std::vector<double> coords;  // reused from case to case
  coords.clear();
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
}

void planar_case(Kind kind, Rng& rng, const GenOptions& opt, Generated& g) {
  g.value.kind = kind;
  const gen::Shape shape = gen::make_shape(rng, shape_family(kind));
  place_planar(shape, shape.poly, rng, opt, g);
}

void multipolygon_case(Kind kind, Rng& rng, const GenOptions& opt, Generated& g) {
  g.value.kind = kind;
  gen::MultipolygonShape m = gen::make_multipolygon(rng);
  gen::Shape shape;
  shape.poly = std::move(m.xy), shape.classes = m.classes, g.value.ring_start = std::move(m.ring_start);
  const std::size_t k = rng.below(g.value.ring_start.size() - 1);
  thread_local Polygon2 query_ring;  // the ring the query is placed on or near (reused)
  query_ring.assign(shape.poly.begin() + std::ptrdiff_t(g.value.ring_start[k]),
                    shape.poly.begin() + std::ptrdiff_t(g.value.ring_start[k + 1]));
  place_planar(shape, query_ring, rng, opt, g);
}

// --- 3D embedding of a 2D shape ------------------------------------------------

}  // namespace

gen::Embedding gen::make_embedding(Rng& rng) {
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

Point3 gen::random_direction(Rng& rng, Point3 n) {
  Point3 d;
  do d = {double(rng.range(-8, 8)), double(rng.range(-8, 8)), double(rng.range(-8, 8))};
  while (dot(d, n) == 0);
  return d;
}

namespace {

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

void ray_case(Kind kind, Rng& rng, const GenOptions& opt, Generated& g) {
  g.value.kind = kind;
  gen::Shape shape = gen::make_shape(rng, shape_family(kind));
  g.classes = shape.classes & ~(std::uint64_t(CaseClass::clockwise));
  CaseClasses where = 0;
  const gen::QueryPlan plan = gen::make_query(rng, shape.poly, where);
  const Embedding e = make_embedding(rng);
  const RayPlacement ray = place_ray(rng, e, plan, where, g.classes);
  const Point3 o = ray.origin, d = ray.direction;
  const bool nudge_dir = ray.nudge_dir, nudge_origin = ray.nudge_origin;

  // The magnitude map x -> 2^e x + T, applied to points; directions only scale
  thread_local std::vector<Point3> pts;  // reused from case to case
  thread_local std::vector<double> coords;
  pts.clear(), coords.clear();
  for (Point2 p : shape.poly) pts.push_back(e(p));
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
}

// --- affine-barycentric ---------------------------------------------------------------

}  // namespace

Affine3 gen::make_transform(Rng& rng, bool float_inputs, CaseClasses& classes) {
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

namespace {

void affine_case(Kind kind, Rng& rng, const GenOptions& opt, Generated& g) {
  g.value.kind = kind;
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
}

}  // namespace

void kind_generators::planar(Kind kind, Rng& rng, const GenOptions& opt, Generated& g) {
  planar_case(kind, rng, opt, g);
}
void kind_generators::multipolygon(Kind kind, Rng& rng, const GenOptions& opt, Generated& g) {
  multipolygon_case(kind, rng, opt, g);
}
void kind_generators::ray(Kind kind, Rng& rng, const GenOptions& opt, Generated& g) { ray_case(kind, rng, opt, g); }
void kind_generators::affine(Kind kind, Rng& rng, const GenOptions& opt, Generated& g) {
  affine_case(kind, rng, opt, g);
}

std::uint64_t kind_stream(Kind kind) { return kind_row(kind).stream; }

void generate(Kind kind, std::uint64_t seed, std::uint64_t index, const GenOptions& opt, Generated* out) {
  Rng rng(seed ^ (kind_stream(kind) << 56) ^ (opt.float_inputs ? 0x5bd1e995ull << 32 : 0), index);
  Generated& g = *out;
  auto build = [&] {
    // Every field starts afresh; the vectors keep their storage
    Case& c = g.value;
    c.polygon2.clear(), c.polygon3.clear(), c.ring_start.clear(), c.faces.clear(), c.cells.clear();
    c.query2 = {}, c.ray = {}, c.query3 = {}, c.transform = {}, c.spawn_face = -1;
    g.classes = 0;
    if (opt.uniform) return generate_uniform(kind, rng, opt.float_inputs, g);
    return kind_module(kind).generate(kind, rng, opt, g);
  };
  build();
  // Float lanes: redraw (deterministically) until every input is a float
  for (int tries = 0; opt.float_inputs && tries < 64; ++tries) {
    bool floats = true;
    for_each_coord(g.value, [&](double& v) { floats &= double(float(v)) == v; });
    if (floats) break;
    build();
  }
}

Generated generate(Kind kind, std::uint64_t seed, std::uint64_t index, const GenOptions& opt) {
  Generated g;
  generate(kind, seed, index, opt, &g);
  return g;
}

}  // namespace polyaudit
