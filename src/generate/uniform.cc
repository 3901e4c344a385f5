// The baseline generator: uniform random inputs on a fine dyadic grid, with
// no targeted degeneracy. It exists to be compared with: the time a
// campaign on it takes to find each class shows what the degeneracy-targeted
// generators buy.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "generate/generators.h"
#include "generate/kind_generators.h"
#include "generate/rng.h"
#include "kinds/kind_module.h"
#include "shapes.h"

namespace polyaudit {
namespace {

/// Grid steps: coordinates are k * 2^-bits with |k| <= 2^bits, so they are
/// exact in the lane's inputs (21 bits fit a float) and z = a x + b y with
/// small integers a, b stays exact, which keeps 3D polygons planar. At 29
/// bits the hull's integer cross products stay below 2^62.
struct Grid {
  explicit Grid(int b) : bits(b), unit(std::bit_cast<double>(std::uint64_t(1023 - b) << 52)) {}  // 2^-b
  int bits;
  double unit;
  std::int64_t k(Rng& rng) const { return rng.range(-(std::int64_t(1) << bits), std::int64_t(1) << bits); }
  double of(std::int64_t k) const { return double(k) * unit; }  // exact: unit is a power of two
};

using gen::IPoint;

/// The point of pseudo-angle u in [0, 8r) on the boundary of the square
/// [-r, r]^2, counter-clockwise from its corner (r, -r): monotone in the
/// true angle around the origin, in integers.
IPoint on_square(std::int64_t u, std::int64_t r, int bits) {
  // Side s = floor(u / 2r) (r = 2^bits): x = a u + b r, y = c u + d r, without a branch
  static constexpr std::int64_t kA[4] = {0, -1, 0, 1}, kB[4] = {1, 3, -1, -7};
  static constexpr std::int64_t kC[4] = {1, 0, -1, 0}, kD[4] = {-1, 1, 5, -1};
  const auto s = std::size_t(u >> (bits + 1)) & 3;
  return {kA[s] * u + kB[s] * r, kC[s] * u + kD[s] * r};
}

/// n random points in counter-clockwise order around the origin (a polygon
/// that may self-intersect when the origin is outside their hull), drawn in
/// that order instead of sorted: pseudo-angles (on_square) at the
/// normalized sums of n + 1 random gaps from a random start, each at a
/// radius whose fraction is the larger of two uniform draws (so uniform by
/// area). Or, for a convex kind, the convex hull of n uniform points.
void random_polygon(Rng& rng, const Grid& g, std::size_t n, bool convex, std::vector<IPoint>& p) {
  p.resize(n);
  if (convex) {
    for (IPoint& v : p) v = {g.k(rng), g.k(rng)};
    thread_local std::vector<IPoint> hull;  // reused: it and p trade their storage
    gen::convex_hull_of(p, hull);           // retried by the caller when fewer than 3 remain
    p.swap(hull);
    return;
  }
  const std::int64_t r = std::int64_t(1) << g.bits, turn = 8 * r;
  constexpr std::int64_t kGap = std::int64_t(1) << 20;  // sums below 2^25: exact doubles
  // The gaps' partial sums, the k-th (from 0) held in p[k].first until vertex k replaces it
  std::int64_t sum = 0;
  for (IPoint& v : p) v.first = sum, sum += 1 + std::int64_t(rng.below(kGap));
  const std::int64_t total = sum + 1 + std::int64_t(rng.below(kGap));
  const std::int64_t start = std::int64_t(rng.below(std::uint64_t(turn)));
  const double per_sum = double(turn) / double(total);  // IEEE arithmetic: the same on every machine
  for (std::size_t k = 0; k < n; ++k) {
    const auto u = (start + std::int64_t(double(p[k].first) * per_sum)) & (turn - 1);  // turn: a power of two
    const IPoint s = on_square(u, r, g.bits);
    const std::int64_t radius = std::max(rng.range(0, r), rng.range(0, r));
    p[k] = {(s.first * radius) >> g.bits, (s.second * radius) >> g.bits};  // below 2^58 before the shift
  }
}

/// Appends p's points to out, on the grid.
void append_polygon(const std::vector<IPoint>& p, const Grid& g, Polygon2& out) {
  for (IPoint v : p) out.push_back({g.of(v.first), g.of(v.second)});
}

}  // namespace

void generate_uniform(Kind kind, Rng& rng, bool float_inputs, Generated& out) {
  out.classes = std::uint64_t(CaseClass::generic);
  out.value.kind = kind;
  kind_module(kind).generate_uniform(rng, float_inputs, out.value);
}

namespace {

/// The start every layout's uniform case shares: a random polygon (convex
/// for a convex kind; 3 vertices for a triangle kind) and a query point.
struct UniformStart {
  Grid g;
  std::vector<IPoint>& poly;
  Point2 q;
};

UniformStart uniform_start(Rng& rng, bool float_inputs, Kind kind) {
  const Grid g(float_inputs ? 20 : 29);
  const KindRow& row = kind_row(kind);
  const bool convex = row.convex && row.layout == Layout::polygon;
  const std::size_t n = row.layout == Layout::triangle ? 3 : 3 + rng.below(10);
  thread_local std::vector<IPoint> poly;  // reused from case to case
  do random_polygon(rng, g, convex ? n + 3 : n, convex, poly);
  while (poly.size() < 3);
  const Point2 q{g.of(g.k(rng)), g.of(g.k(rng))};
  return {g, poly, q};
}

/// The start as a 2D case: its polygon and query.
UniformStart planar_start(Rng& rng, bool float_inputs, Case& c) {
  UniformStart u = uniform_start(rng, float_inputs, c.kind);
  append_polygon(u.poly, u.g, c.polygon2);
  c.query2 = u.q;
  return u;
}

/// In 3D: the plane z = a x + b y, exact on the grid, and the polygon on it.
struct Lift {
  double a, b;
  Point3 operator()(Point2 p) const { return Point3{p.x, p.y, a * p.x + b * p.y}; }
};

Lift lift_polygon(Rng& rng, const UniformStart& u, Case& c) {
  const Lift lift{double(rng.range(-3, 3)), double(rng.range(-3, 3))};
  for (IPoint v : u.poly) c.polygon3.push_back(lift({u.g.of(v.first), u.g.of(v.second)}));
  return lift;
}

}  // namespace

void kind_generators::uniform_planar(Rng& rng, bool float_inputs, Case& c) { planar_start(rng, float_inputs, c); }

void kind_generators::uniform_rings(Rng& rng, bool float_inputs, Case& c) {
  const UniformStart u = planar_start(rng, float_inputs, c);
  // More random rings, in either orientation
  thread_local std::vector<IPoint> ring;
  c.ring_start.assign({0, c.polygon2.size()});
  for (std::uint64_t k = rng.below(3); k-- > 0;) {
    do random_polygon(rng, u.g, 3 + rng.below(6), false, ring);
    while (ring.size() < 3);
    if (rng.chance(1, 2)) std::reverse(ring.begin(), ring.end());
    append_polygon(ring, u.g, c.polygon2);
    c.ring_start.push_back(c.polygon2.size());
  }
}

void kind_generators::uniform_affine(Rng& rng, bool float_inputs, Case& c) {
  const UniformStart u = uniform_start(rng, float_inputs, c.kind);
  const Lift lift = lift_polygon(rng, u, c);
  c.query3 = lift(u.q);
  for (auto& row : c.transform.m)
    for (double& v : row) v = u.g.of(u.g.k(rng));
}

void kind_generators::uniform_ray(Rng& rng, bool float_inputs, Case& c) {
  const UniformStart u = uniform_start(rng, float_inputs, c.kind);
  const Lift lift = lift_polygon(rng, u, c);
  // A ray from a random origin towards a random point of the polygon's box
  const Point3 o{2 * u.g.of(u.g.k(rng)), 2 * u.g.of(u.g.k(rng)), 2 * u.g.of(u.g.k(rng))};
  const Point3 target = lift(u.q);
  Point3 d = target - o;
  if (float_inputs) d = {double(float(d.x)), double(float(d.y)), double(float(d.z))};
  c.ray = {o, d};
}

}  // namespace polyaudit
