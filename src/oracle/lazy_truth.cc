// The lazy truth (lazy_truth.h): CGAL's filtered exact predicates on the
// input doubles for every sign, and CGAL's interval arithmetic for the
// bounds on constructed values (the ray's t and hit point, lambda). Its tie
// rules are those of cgal_oracle.cc, so that where it decides it is that
// oracle's answer. Epick's predicates assume round-to-nearest: they run
// outside the Protect_FPU_rounding blocks, in which only intervals are used.
#include "oracle/lazy_truth.h"
#include "kinds/kind_module.h"
#include "oracle/kind_truths.h"

#include <CGAL/Interval_nt.h>

#include <bit>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "exact_kernel.h"
#include "oracle/oracle.h"

namespace polyaudit {
namespace {

using oracle::Epick;
using oracle::epick;
using I = CGAL::Interval_nt<false>;  // needs the rounding mode set upward (Protect_FPU_rounding)
using Rounding = CGAL::Protect_FPU_rounding<true>;

struct I3 {
  I x, y, z;
};
I3 minus(const I3& a, const I3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
I3 cross(const I3& a, const I3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
I dot(const I3& a, const I3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
I3 interval(Point3 p) { return {I(p.x), I(p.y), I(p.z)}; }
/// An interval's ends; a NaN end (of inf - inf) widens it to everything.
Bound bound(const I& i) {
  const double inf = std::numeric_limits<double>::infinity();
  return {std::isnan(i.inf()) ? -inf : i.inf(), std::isnan(i.sup()) ? inf : i.sup()};
}
/// The sign of an interval's value, or 0 when it holds 0 (zero or uncertain).
int certain_sign(const I& i) { return i.inf() > 0 ? 1 : (i.sup() < 0 ? -1 : 0); }

void mark_boundary(Truth& t) {
  if (t.boundary == Boundary::vertex) add(t.degeneracy, Degeneracy::on_vertex);
  if (t.boundary == Boundary::edge) add(t.degeneracy, Degeneracy::on_edge);
}

// --- exact integers: a case's doubles on one power-of-two grid ---------------

using i128 = __int128;

int sign(i128 v) { return (v > 0) - (v < 0); }

/// The exponent of x's lowest set bit (x finite and nonzero), from its bits.
int lowest_bit(double x) {
  const auto bits = std::bit_cast<std::uint64_t>(x);
  const int field = int((bits >> 52) & 0x7ff);
  const std::uint64_t fraction = bits & ((std::uint64_t(1) << 52) - 1);
  if (field == 0) return -1074 + __builtin_ctzll(fraction);  // subnormal: fraction * 2^-1074
  return field - 1075 + __builtin_ctzll(fraction | std::uint64_t(1) << 52);
}

/// x * 2^-shift, exactly for a result of 1 or more in magnitude (no
/// underflow): by a product with the power of two where it is a double.
double unscaled(double x, int shift) {
  if (shift < -1023 || shift > 1022) return std::ldexp(x, -shift);
  return x * std::bit_cast<double>(std::uint64_t(1023 - shift) << 52);
}

/// The finest grid of some doubles: the lowest set bit over all of them (0 if all are 0).
struct GridShift {
  int shift = INT_MAX;
  void add(double v) {
    if (v != 0 && std::isfinite(v)) shift = std::min(shift, lowest_bit(v));
  }
  void add(Point3 p) { add(p.x), add(p.y), add(p.z); }
  int value() const { return shift == INT_MAX ? 0 : shift; }
};

struct V3 {
  i128 x = 0, y = 0, z = 0;
  bool operator==(const V3& o) const { return x == o.x && y == o.y && z == o.z; }
};

/// Exact integer arithmetic. Checked, it notes an overflow instead of
/// wrapping: the caller asks ok() at the end and falls back when any step
/// overflowed. Unchecked, for integers the caller has bounded so that no
/// step can overflow (ray_exact's inputs below 2^40), and always ok.
template <bool Checked>
class IntArith {
 public:
  bool ok() const { return ok_; }
  /// x / 2^shift: an integer when shift is at most x's lowest bit; below 2^100 or not ok.
  i128 of(double x, int shift) {
    if (x == 0) return 0;
    const double s = unscaled(x, shift);
    if (!(std::fabs(s) < 0x1p100)) return fail();
    return std::fabs(s) < 0x1p62 ? i128(std::int64_t(s)) : i128(s);  // a 64-bit conversion is inline
  }
  V3 of(Point3 p, int shift) { return {of(p.x, shift), of(p.y, shift), of(p.z, shift)}; }
  i128 mul(i128 a, i128 b) {
    if constexpr (!Checked) return a * b;
    i128 r = 0;
    if (__builtin_mul_overflow(a, b, &r)) return fail();
    return r;
  }
  i128 add(i128 a, i128 b) {
    if constexpr (!Checked) return a + b;
    i128 r = 0;
    if (__builtin_add_overflow(a, b, &r)) return fail();
    return r;
  }
  i128 sub(i128 a, i128 b) {
    if constexpr (!Checked) return a - b;
    i128 r = 0;
    if (__builtin_sub_overflow(a, b, &r)) return fail();
    return r;
  }
  V3 sub(const V3& a, const V3& b) { return {sub(a.x, b.x), sub(a.y, b.y), sub(a.z, b.z)}; }
  /// a x b, component k alone (0, 1, 2)
  i128 cross(const V3& a, const V3& b, int k) {
    if (k == 0) return sub(mul(a.y, b.z), mul(a.z, b.y));
    if (k == 1) return sub(mul(a.z, b.x), mul(a.x, b.z));
    return sub(mul(a.x, b.y), mul(a.y, b.x));
  }
  V3 cross(const V3& a, const V3& b) { return {cross(a, b, 0), cross(a, b, 1), cross(a, b, 2)}; }
  i128 dot(const V3& a, const V3& b) { return add(add(mul(a.x, b.x), mul(a.y, b.y)), mul(a.z, b.z)); }

 private:
  i128 fail() {
    ok_ = false;
    return 0;
  }
  bool ok_ = true;
};
using Exact = IntArith<true>;
using Bounded = IntArith<false>;

/// The sign of a / b - 2^e for a, b > 0, exactly (a shift that would
/// overflow puts its side beyond the other: both are below 2^127).
int compare_with_power(i128 a, i128 b, int e) {
  i128 scaled = 0;
  if (e >= 0) {  // a against b 2^e
    if (e > 126 || __builtin_mul_overflow(b, i128(1) << e, &scaled)) return -1;
    return sign(a - scaled);
  }
  if (-e > 126 || __builtin_mul_overflow(a, i128(1) << -e, &scaled)) return 1;  // a 2^-e against b
  return sign(scaled - b);
}

/// |v| (below 2^127) in long double, rounded once: inline for 64 bits.
long double magnitude(i128 v) {
  const i128 a = v < 0 ? -v : v;
  return a < (i128(1) << 63) ? static_cast<long double>(std::int64_t(a)) : static_cast<long double>(a);
}

/// x87's extended format: the 64-bit significand whole (its leading bit
/// explicit) in the low 8 bytes, the sign and 15-bit biased exponent above.
struct Extended {
  std::uint64_t significand = 0;
  std::uint16_t sign_exponent = 0;
};
static_assert(std::numeric_limits<long double>::digits == 64, "x87 extended precision");
Extended bits_of(long double x) {
  Extended e;
  std::memcpy(&e.significand, &x, sizeof e.significand);
  std::memcpy(&e.sign_exponent, reinterpret_cast<const char*>(&x) + sizeof e.significand, sizeof e.sign_exponent);
  return e;
}
/// 2^e for a normal e (|e| below 16382).
long double power_of_two(int e) {
  long double x = 0;
  const Extended b{std::uint64_t(1) << 63, std::uint16_t(e + 16383)};
  std::memcpy(&x, &b.significand, sizeof b.significand);
  std::memcpy(reinterpret_cast<char*>(&x) + sizeof b.significand, &b.sign_exponent, sizeof b.sign_exponent);
  return x;
}

/// Whether a power of two may lie within 2^-60 relative of q > 0 (finite,
/// normal): q's significand is then within 2^5 of 2^63 or of 2^64.
bool near_power_of_two(long double q) {
  constexpr std::uint64_t kTop = std::uint64_t(1) << 63, kNear = 64;
  const std::uint64_t significand = bits_of(q).significand;
  return significand < kTop + kNear || significand > ~std::uint64_t(0) - kNear;
}

/// num / den (den != 0) to 2^-60 relative: each conversion to long double
/// and the division round once, to 2^-64 each. A power of two inside the
/// bounds is placed exactly, so that the bounds share the quotient's binade
/// (an exact 1 or 1/2, frequent in generated cases, is then exact).
Bound quotient(i128 num, i128 den) {
  constexpr i128 kMin = i128(1) << 126;
  if (num == 0) return {0, 0};
  if (num <= -kMin || den <= -kMin) return {-HUGE_VALL, HUGE_VALL};  // |x| below 2^126 for the negations
  const bool negative = (num < 0) != (den < 0);
  const long double q = magnitude(num) / magnitude(den);
  long double lo = q * (1 - 0x1p-60L), hi = q * (1 + 0x1p-60L);
  bool open = false;
  if (near_power_of_two(q)) {
    const i128 an = num < 0 ? -num : num, ad = den < 0 ? -den : den;
    const int k = int(bits_of(q).sign_exponent & 0x7fff) - 16383 + 1;  // q in [2^(k-1), 2^k): normal, positive
    for (int e : {k - 1, k}) {
      const long double power = power_of_two(e);
      if (power < lo || power > hi) continue;
      const int side = compare_with_power(an, ad, e);
      if (side == 0) lo = hi = power;
      if (side > 0) lo = power;
      if (side < 0) hi = power, open = true;
    }
  }
  return negative ? Bound{-hi, -lo, open} : Bound{lo, hi, open};
}

// --- point kinds: exact location by Epick, ring by ring ------------------------

/// One ring's location of q, as cgal_oracle.cc's locate_2d (vertex before
/// edge, lowest index first; PNPOLY's half-open crossing rule for winding).
struct RingLocation {
  Boundary boundary = Boundary::none;
  int index = -1;
  long half_open = 0;
};

/// In one pass over the edges: an orientation only for an edge whose
/// closed bounding box holds q (collinear and inside the box is on the
/// segment) or that crosses q's horizontal line (the half-open rule).
template <class At>
RingLocation locate_ring(std::size_t n, At at, const Epick::Point_2& q) {
  RingLocation r;
  int vertex = -1, edge = -1;
  Epick::Point_2 a = at(0);
  bool a_above = a.y() > q.y();
  for (std::size_t i = 0; i < n; ++i) {
    const Epick::Point_2 b = at(i + 1 == n ? 0 : i + 1);
    const bool b_above = b.y() > q.y();
    if (vertex < 0 && a == q) vertex = int(i);
    const bool in_box = std::min(a.x(), b.x()) <= q.x() && q.x() <= std::max(a.x(), b.x()) &&
                        std::min(a.y(), b.y()) <= q.y() && q.y() <= std::max(a.y(), b.y());
    CGAL::Orientation o = CGAL::COLLINEAR;
    const bool crosses = a_above != b_above;
    if (in_box || crosses) o = CGAL::orientation(a, b, q);
    if (edge < 0 && in_box && a != b && o == CGAL::COLLINEAR) edge = int(i);
    if (crosses && !a_above && o == CGAL::LEFT_TURN) ++r.half_open;
    if (crosses && a_above && o == CGAL::RIGHT_TURN) --r.half_open;
    a = b, a_above = b_above;
  }
  if (vertex >= 0) r.boundary = Boundary::vertex, r.index = vertex;
  if (vertex < 0 && edge >= 0) r.boundary = Boundary::edge, r.index = edge;
  return r;
}

/// Every ring, combined as combine_rings does: the first ring's vertex that
/// holds q, else the first edge; windings summed.
void point_quick(const Case& c, Truth& t) {
  const Epick::Point_2 q = epick(c.query2);
  long winding = 0;
  Boundary found = Boundary::none;
  for (std::size_t k = 0; k < ring_count(c); ++k) {
    const auto span = ring_span(c, k);
    const std::size_t first = span.first, last = span.second;  // plain variables: a lambda captures them (clang 14)
    const RingLocation r = locate_ring(
        last - first, [&](std::size_t i) { return epick(c.polygon2[first + i]); }, q);
    t.half_open_winding += r.half_open;
    if (r.boundary == Boundary::none) winding += r.half_open;
    const bool better = r.boundary == Boundary::vertex ? found != Boundary::vertex : found == Boundary::none;
    if (r.boundary != Boundary::none && better) found = r.boundary, t.index = int(first) + r.index;
  }
  t.boundary = found;
  t.winding = found == Boundary::none ? winding : 0;
  mark_boundary(t);
}

// --- ray kinds -------------------------------------------------------------------

/// Coordinates of p with `axis` dropped, as cgal_oracle.cc's drop_axis.
template <class T>
std::array<T, 2> drop(T x, T y, T z, int axis) {
  if (axis == 0) return {y, z};
  if (axis == 1) return {z, x};
  return {x, y};
}

/// Point x with `axis` dropped.
Point2 dropped(Point3 x, int axis) {
  const auto d = drop(x.x, x.y, x.z, axis);
  return {d[0], d[1]};
}

/// The axis whose normal component is certainly largest in magnitude by
/// its lower bound (any axis with a nonzero component projects the plane
/// one to one); -1 when no component is certainly nonzero.
int projection_axis(const I3& n) {
  int axis = -1;
  double best = 0;
  const I comps[3] = {n.x, n.y, n.z};
  for (int k = 0; k < 3; ++k) {
    const double low = certain_sign(comps[k]) == 0 ? 0 : std::min(std::fabs(comps[k].inf()), std::fabs(comps[k].sup()));
    if (low > best) best = low, axis = k;
  }
  return axis;
}

/// The hit point's location in the projected polygon from intervals: false
/// when it is not certainly off every vertex, edge line and vertex height.
bool locate_interval_hit(const Polygon3& poly, int axis, const std::array<I, 2>& h, Truth& t) {
  const std::size_t n = poly.size();
  long w = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Point3 pa = poly[i], pb = poly[(i + 1) % n];
    const auto a = drop(pa.x, pa.y, pa.z, axis), b = drop(pb.x, pb.y, pb.z, axis);
    const int ay = certain_sign(I(a[1]) - h[1]), by = certain_sign(I(b[1]) - h[1]);
    const int o = certain_sign((I(b[0]) - I(a[0])) * (h[1] - I(a[1])) - (I(b[1]) - I(a[1])) * (h[0] - I(a[0])));
    if (ay == 0 || by == 0 || o == 0) return false;  // near a vertex's height or an edge's line
    const bool a_above = ay > 0, b_above = by > 0;
    if (a_above == b_above) continue;
    if (!a_above && o > 0) ++w;
    if (a_above && o < 0) --w;
  }
  t.boundary = Boundary::none, t.index = -1, t.winding = w;
  return true;
}

/// The largest polygon the integer path takes (its points live in fixed arrays).
constexpr std::size_t kExactVertices = 64;

/// The points relative to the origin and the direction as integers.
struct RayIntegers {
  std::array<V3, kExactVertices> p;
  std::size_t n = 0;
  V3 d;
  int shift_p = 0, shift_d = 0;  ///< the grids: p's unit is 2^shift_p, d's 2^shift_d
};

/// Every component below 2^40 in magnitude: then no step of ray_locate
/// overflows (its largest value, a 3-term dot of a 41-bit difference and
/// an 83-bit cross product, stays below 2^126).
bool fits_bounded(const RayIntegers& r) {
  constexpr i128 kBound = i128(1) << 40;
  const auto small = [&](const V3& v) {
    return v.x > -kBound && v.x < kBound && v.y > -kBound && v.y < kBound && v.z > -kBound && v.z < kBound;
  };
  for (std::size_t i = 0; i < r.n; ++i)
    if (!small(r.p[i])) return false;
  return small(r.d);
}

/// ray_exact's location on the integers, in arithmetic A (Exact or
/// Bounded): false when a step overflowed. C_i = D x P_i is computed once
/// per vertex: det[P_i, P_j, D] = -P_i . C_j, D x (P_j - P_i) = C_j - C_i.
template <class A>
bool ray_locate(const RayIntegers& r, std::size_t a, std::size_t b, QuickTruth& q) {
  A e;
  const std::size_t n = r.n;
  const std::array<V3, kExactVertices>& p = r.p;
  const V3& d = r.d;
  std::array<V3, kExactVertices> cd;  // D x P_i
  for (std::size_t i = 0; i < n; ++i) cd[i] = e.cross(d, p[i]);
  const V3 nrm = e.cross(e.sub(p[a], p[0]), e.sub(p[b], p[0]));
  bool planar = true;
  for (std::size_t i = 1; i < n; ++i) planar = planar && (i == a || i == b || e.dot(nrm, e.sub(p[i], p[0])) == 0);
  const i128 nd = e.dot(nrm, d), num = e.dot(nrm, p[0]);
  // the line {(D x P)_k = 0} for an axis k the direction is not along
  const int k = (d.y != 0 || d.z != 0) ? 0 : 1;
  const auto component = [](const V3& v, int m) { return m == 0 ? v.x : (m == 1 ? v.y : v.z); };
  int vertex = -1, edge = -1;
  long w = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = i + 1 == n ? 0 : i + 1;
    const V3 &ci = cd[i], &cj = cd[j];
    if (vertex < 0 && ci == V3{}) vertex = int(i);
    const int s = -sign(e.dot(p[i], cj));  // det[P_i, P_j, D]
    if (edge < 0 && s == 0 && !(p[i] == p[j])) {
      const V3 along = e.sub(cj, ci);
      const int m = along.x != 0 ? 0 : (along.y != 0 ? 1 : 2);
      if (sign(component(ci, m)) * sign(component(cj, m)) <= 0) edge = int(i);
    }
    const bool i_above = component(ci, k) > 0, j_above = component(cj, k) > 0;
    if (i_above == j_above) continue;
    const int o_side = s * sign(nd);
    if (!i_above && o_side > 0) ++w;
    if (i_above && o_side < 0) --w;
  }
  if (!e.ok()) return false;
  Truth& t = q.location;
  if (!planar) {
    add(t.degeneracy, Degeneracy::non_planar);
    t.meet = PlaneMeet::undefined;
    return true;
  }
  if (nd == 0) {
    t.meet = num == 0 ? PlaneMeet::in_plane : PlaneMeet::parallel;
    return true;
  }
  const int t_sign = sign(num) * sign(nd);
  if (t_sign == 0) {
    t.meet = PlaneMeet::origin_on_plane;
    q.t = {0, 0};
    return true;
  }
  // num is on the points' grid cubed, nd on its square times the direction's
  q.t = quotient(num, nd);
  if (r.shift_p != r.shift_d)  // on one grid (the generators' cases) t is the quotient itself
    q.t = {std::ldexp(q.t.lo, r.shift_p - r.shift_d), std::ldexp(q.t.hi, r.shift_p - r.shift_d), q.t.open};
  t.meet = t_sign < 0 ? PlaneMeet::behind : PlaneMeet::crosses;
  if (t_sign < 0) return true;
  if (vertex >= 0) t.boundary = Boundary::vertex, t.index = vertex;
  if (vertex < 0 && edge >= 0) t.boundary = Boundary::edge, t.index = edge;
  t.winding = t.boundary == Boundary::none ? w : 0;
  mark_boundary(t);
  return true;
}

/// Where the ray meets the polygon, in exact integers: points relative to
/// the origin on the grid of their finest coordinate, the direction on its
/// own. With P_i = v_i - o and D the direction:
///  - the plane's normal N = (P_a - P_0) x (P_b - P_0), N . D = 0 for a ray
///    parallel to it, sign(t) = sign(N . P_0) sign(N . D);
///  - the hit point is v_i when P_i x D = 0, and on the line of edge (i, j)
///    when det[P_i, P_j, D] = 0; between its ends when (D x P)_m changes
///    sign from P_i to P_j, for an axis m along which it varies;
///  - det[P_i, P_j, D] is sign(N . D) times the orientation of (v_i, v_j,
///    hit) in the plane, so PNPOLY's rule counts crossings of the line
///    {(D x P)_k = 0} through the hit point, which gives +-winding.
/// False when a product would overflow 127 bits: the intervals decide then.
bool ray_exact(const Case& c, std::size_t a, std::size_t b, QuickTruth& q) {
  const Polygon3& poly = c.polygon3;
  if (poly.size() > kExactVertices) return false;
  GridShift gp, gd;
  for (Point3 p : poly) gp.add(p);
  gp.add(c.ray.origin), gd.add(c.ray.direction);
  thread_local RayIntegers r;  // a few kB: not on the stack of every case
  r.n = poly.size(), r.shift_p = gp.value(), r.shift_d = gd.value();
  Exact e;
  const V3 o = e.of(c.ray.origin, r.shift_p);
  r.d = e.of(c.ray.direction, r.shift_d);
  for (std::size_t i = 0; i < r.n; ++i) r.p[i] = e.sub(e.of(poly[i], r.shift_p), o);
  if (!e.ok()) return false;
  return fits_bounded(r) ? ray_locate<Bounded>(r, a, b, q) : ray_locate<Exact>(r, a, b, q);
}

bool ray_quick(const Case& c, QuickTruth& q) {
  Truth& t = q.location;
  const Polygon3& poly = c.polygon3;
  const std::size_t n = poly.size();
  std::size_t a = 0, b = 0;
  for (std::size_t i = 1; i < n && a == 0; ++i)
    if (poly[i] != poly[0]) a = i;
  for (std::size_t i = a + 1; a != 0 && i < n && b == 0; ++i)
    if (!CGAL::collinear(epick(poly[0]), epick(poly[a]), epick(poly[i]))) b = i;
  if (b == 0) {
    add(t.degeneracy, Degeneracy::degenerate_polygon);
    t.meet = PlaneMeet::undefined;
    return true;
  }
  if (ray_exact(c, a, b, q)) return q.location.meet != PlaneMeet::origin_on_plane;
  // The plane's own three vertices are in it: an exact zero costs Epick its exact fallback
  for (std::size_t i = 1; i < n; ++i)
    if (i != a && i != b && poly[i] != poly[0] &&
        CGAL::orientation(epick(poly[0]), epick(poly[a]), epick(poly[b]), epick(poly[i])) != CGAL::COPLANAR) {
      add(t.degeneracy, Degeneracy::non_planar);
      t.meet = PlaneMeet::undefined;
      return true;
    }
  // sign(n . (o - v0)) with n = (a - v0) x (b - v0): the sign of -num, exactly
  const int origin_side = int(CGAL::orientation(epick(poly[0]), epick(poly[a]), epick(poly[b]), epick(c.ray.origin)));
  Rounding rounding;
  const I3 v0 = interval(poly[0]), o = interval(c.ray.origin), d = interval(c.ray.direction);
  const I3 nrm = cross(minus(interval(poly[a]), v0), minus(interval(poly[b]), v0));
  const I nd = dot(nrm, d);
  const int nd_sign = certain_sign(nd);
  const int axis = projection_axis(nrm);
  if (nd_sign == 0 || axis < 0) return false;  // parallel or nearly: the full truth decides
  const int t_sign = -origin_side * nd_sign;
  if (t_sign == 0) {  // the origin is in the plane: t = 0 and the hit point is the origin itself
    t.meet = PlaneMeet::origin_on_plane;
    q.t = {0, 0};
    return false;  // located exactly below, outside the rounding block
  }
  const I tt = dot(nrm, minus(v0, o)) / nd;
  q.t = bound(tt);
  if (t_sign < 0) {
    t.meet = PlaneMeet::behind;
    return true;
  }
  t.meet = PlaneMeet::crosses;
  const I3 hit{o.x + tt * d.x, o.y + tt * d.y, o.z + tt * d.z};
  return locate_interval_hit(poly, axis, drop(hit.x, hit.y, hit.z, axis), t);
}

/// A ray whose origin is in the plane: its hit point is the origin, located
/// exactly in the projection along any axis the plane is not parallel to.
bool origin_on_plane_quick(const Case& c, QuickTruth& q) {
  const Polygon3& poly = c.polygon3;
  int axis = -1;
  for (int k = 2; k >= 0 && axis < 0; --k)  // an axis whose projection keeps the polygon's area
    for (std::size_t i = 1; i + 1 < poly.size() && axis < 0; ++i)
      if (CGAL::orientation(epick(dropped(poly[0], k)), epick(dropped(poly[i], k)), epick(dropped(poly[i + 1], k))) !=
          CGAL::COLLINEAR)
        axis = k;
  if (axis < 0) return false;
  const RingLocation r = locate_ring(
      poly.size(), [&](std::size_t i) { return epick(dropped(poly[i], axis)); }, epick(dropped(c.ray.origin, axis)));
  Truth& t = q.location;
  t.boundary = r.boundary, t.index = r.index;
  t.winding = r.boundary == Boundary::none ? r.half_open : 0;
  add(t.degeneracy, Degeneracy::origin_on_plane);
  mark_boundary(t);
  return true;
}

// --- barycentric kinds ------------------------------------------------------------

/// Boundary, index and winding from the exact signs of lambda (as locate_by_lambda).
void locate_by_signs(const std::array<int, 3>& s, Truth& t) {
  int zeros = 0, negative = 0, zero_at = -1, nonzero_at = -1;
  for (int k = 0; k < 3; ++k) {
    if (s[k] == 0 && zero_at < 0) zero_at = k;
    if (s[k] != 0) nonzero_at = k;
    zeros += s[k] == 0, negative += s[k] < 0;
  }
  if (negative > 0) return;
  if (zeros == 0) t.winding = 1;
  if (zeros == 1) t.boundary = Boundary::edge, t.index = (zero_at + 1) % 3;
  if (zeros == 2) t.boundary = Boundary::vertex, t.index = nonzero_at;
  mark_boundary(t);
}

int sign(CGAL::Orientation o) { return int(o); }

/// lambda_k = N_k / D of p in triangle (a, b, c), in exact integers (the
/// four points on the grid of their finest coordinate), each bounded to
/// 2^-60; false when a product would overflow or the area is zero.
bool exact_lambda(Point2 a, Point2 b, Point2 c, Point2 p, std::array<Bound, 3>& out) {
  GridShift g;
  for (Point2 v : {a, b, c, p}) g.add(Point3{v.x, v.y, 0});
  Exact e;
  auto at = [&](Point2 v) { return V3{e.of(v.x, g.value()), e.of(v.y, g.value()), 0}; };
  const V3 ia = at(a), ib = at(b), ic = at(c), ip = at(p);
  auto det = [&](const V3& x, const V3& y, const V3& z) { return e.cross(e.sub(y, x), e.sub(z, x), 2); };
  const i128 whole = det(ia, ib, ic), n0 = det(ip, ib, ic), n1 = det(ia, ip, ic), n2 = det(ia, ib, ip);
  if (!e.ok() || whole == 0) return false;
  out = {quotient(n0, whole), quotient(n1, whole), quotient(n2, whole)};
  return true;
}

void barycentric_quick(const Case& c, QuickTruth& q) {
  Truth& t = q.location;
  const auto& v = c.polygon2;
  const Epick::Point_2 a = epick(v[0]), b = epick(v[1]), cc = epick(v[2]), p = epick(c.query2);
  const int area = sign(CGAL::orientation(a, b, cc));
  if (area == 0) {
    t.triangle_degenerate = true;
    add(t.degeneracy, Degeneracy::degenerate_polygon);
    return;
  }
  locate_by_signs({sign(CGAL::orientation(p, b, cc)) * area, sign(CGAL::orientation(a, p, cc)) * area,
                   sign(CGAL::orientation(a, b, p)) * area},
                  t);
  if (exact_lambda(v[0], v[1], v[2], c.query2, q.lambda)) return;
  Rounding rounding;
  auto det = [](Point2 x, Point2 y, Point2 z) {
    return (I(y.x) - I(x.x)) * (I(z.y) - I(x.y)) - (I(y.y) - I(x.y)) * (I(z.x) - I(x.x));
  };
  const I whole = det(v[0], v[1], v[2]);
  q.lambda = {bound(det(c.query2, v[1], v[2]) / whole), bound(det(v[0], c.query2, v[2]) / whole),
              bound(det(v[0], v[1], c.query2) / whole)};
}

/// lambda of the 3D triangle's projection as cgal_oracle.cc's lambda_3d, in intervals.
std::array<I, 3> lambda_3d(const I3& a, const I3& b, const I3& c, const I3& p) {
  const I3 n = cross(minus(b, a), minus(c, a));
  const I nn = dot(n, n);
  return {dot(n, cross(minus(b, p), minus(c, p))) / nn, dot(n, cross(minus(p, a), minus(c, a))) / nn,
          dot(n, cross(minus(b, a), minus(p, a))) / nn};
}

/// An axis whose projection keeps the triangle's area, and the signs of a
/// coplanar point's lambda there (the projection is affine on the plane:
/// lambda is the same); -1 when there is none (a zero-area triangle).
int coplanar_signs(const Polygon3& tri, Point3 p, std::array<int, 3>& s) {
  for (int k = 2; k >= 0; --k) {
    const Epick::Point_2 a = epick(dropped(tri[0], k)), b = epick(dropped(tri[1], k)), c = epick(dropped(tri[2], k)),
                         q = epick(dropped(p, k));
    const int area = sign(CGAL::orientation(a, b, c));
    if (area == 0) continue;
    s = {sign(CGAL::orientation(q, b, c)) * area, sign(CGAL::orientation(a, q, c)) * area,
         sign(CGAL::orientation(a, b, q)) * area};
    return k;
  }
  return -1;
}

bool affine_quick(const Case& c, QuickTruth& q) {
  Truth& t = q.location;
  const Polygon3& tri = c.polygon3;
  if (CGAL::collinear(epick(tri[0]), epick(tri[1]), epick(tri[2]))) {
    t.triangle_degenerate = true;
    add(t.degeneracy, Degeneracy::degenerate_polygon);
    return true;
  }
  const bool planar = CGAL::orientation(epick(tri[0]), epick(tri[1]), epick(tri[2]), epick(c.query3)) == CGAL::COPLANAR;
  if (!planar) add(t.degeneracy, Degeneracy::non_planar);
  // det of the linear part, as the orientation of its rows seen from the origin
  const auto& m = c.transform.m;
  t.image_degenerate = CGAL::orientation(Epick::Point_3(0, 0, 0), Epick::Point_3(m[0][0], m[0][1], m[0][2]),
                                         Epick::Point_3(m[1][0], m[1][1], m[1][2]),
                                         Epick::Point_3(m[2][0], m[2][1], m[2][2])) == CGAL::COPLANAR;
  std::array<int, 3> s{};
  if (planar) {
    const int axis = coplanar_signs(tri, c.query3, s);
    if (axis < 0) return false;
    // lambda exactly, from the projection: integers of degree 2 where the 3D formula has degree 4
    if (exact_lambda(dropped(tri[0], axis), dropped(tri[1], axis), dropped(tri[2], axis), dropped(c.query3, axis),
                     q.lambda)) {
      locate_by_signs(s, t);
      return true;
    }
  }
  Rounding rounding;
  const std::array<I, 3> l = lambda_3d(interval(tri[0]), interval(tri[1]), interval(tri[2]), interval(c.query3));
  q.lambda = {bound(l[0]), bound(l[1]), bound(l[2])};
  if (!planar) {  // lambda of the projection: its signs only as far as the intervals tell
    for (int k = 0; k < 3; ++k) s[k] = certain_sign(l[k]);
    if (s[0] == 0 || s[1] == 0 || s[2] == 0) return false;
  }
  locate_by_signs(s, t);
  return true;
}

void reset(QuickTruth& q, Kind kind) {
  Truth& t = q.location;
  t.kind = kind, t.degeneracy = 0, t.boundary = Boundary::none, t.index = -1, t.winding = 0;
  t.half_open_winding = 0, t.meet = PlaneMeet::undefined, t.triangle_degenerate = false, t.image_degenerate = false;
  q.t = {}, q.lambda = {};
  q.decided = false;
}

}  // namespace

namespace lazy_oracle {
bool polygon(const Case& c, QuickTruth& q) {
  point_quick(c, q.location);
  return true;
}
bool ray(const Case& c, QuickTruth& q) {
  const bool decided = ray_quick(c, q);
  return q.location.meet == PlaneMeet::origin_on_plane ? origin_on_plane_quick(c, q) : decided;
}
bool barycentric(const Case& c, QuickTruth& q) {
  barycentric_quick(c, q);
  return true;
}
bool affine(const Case& c, QuickTruth& q) { return affine_quick(c, q); }
}  // namespace lazy_oracle

void quick_truth(const Case& c, QuickTruth* out) {
  QuickTruth& q = *out;
  reset(q, c.kind);
  if (is_cells_case(c)) return;
  q.decided = kind_module(c.kind).quick_truth(c, q);
}

void LazyTruth::reset(const Case& c, const Truth* known) {
  case_ = &c;
  known_ = known;
  quick_ready_ = false;
  full_ready_ = false;
}

const QuickTruth* LazyTruth::quick() {
  if (!quick_ready_) quick_truth(*case_, &quick_), quick_ready_ = true;
  return quick_.decided ? &quick_ : nullptr;
}

const Truth& LazyTruth::full() {
  if (known_) return *known_;
  if (!full_ready_) full_ = cgal_truth(*case_), full_ready_ = true;
  return full_;
}

}  // namespace polyaudit
