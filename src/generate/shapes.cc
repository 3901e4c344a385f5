#include "shapes.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <numeric>

namespace polyaudit::gen {

std::vector<IPoint> convex_hull(std::vector<IPoint> pts) {
  std::vector<IPoint> h;
  convex_hull_of(pts, h);
  return h;
}

void convex_hull_of(std::vector<IPoint>& pts, std::vector<IPoint>& h) {
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) {
    h.assign(pts.begin(), pts.end());
    return;
  }
  h.resize(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && icross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && icross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
}

namespace {

IPoint grid_point(Rng& rng, std::int64_t r) { return {rng.range(-r, r), rng.range(-r, r)}; }

/// Points in the ring r/4 <= |p| <= r around the origin, sorted by exact angle.
std::vector<IPoint> ring_points(Rng& rng, std::size_t n, std::int64_t r) {
  std::vector<IPoint> pts;
  while (pts.size() < n) {
    const IPoint p = grid_point(rng, r);
    const std::int64_t d2 = p.first * p.first + p.second * p.second;
    if (d2 * 16 >= r * r && d2 <= r * r && d2 > 0) pts.push_back(p);
  }
  auto upper = [](IPoint p) { return p.second > 0 || (p.second == 0 && p.first > 0); };
  std::sort(pts.begin(), pts.end(), [&](IPoint a, IPoint b) {
    if (upper(a) != upper(b)) return upper(a);
    const std::int64_t c = icross({0, 0}, a, b);
    if (c != 0) return c > 0;
    return a.first * a.first + a.second * a.second < b.first * b.first + b.second * b.second;
  });
  return pts;
}

Polygon2 to_polygon(const std::vector<IPoint>& pts, IPoint offset = {0, 0}) {
  Polygon2 p;
  for (auto [x, y] : pts) p.push_back({double(x + offset.first), double(y + offset.second)});
  return p;
}

Polygon2 convex_shape(Rng& rng, std::int64_t r) {
  switch (rng.below(4)) {
    case 0: {  // axis-aligned rectangle
      const std::int64_t x0 = rng.range(-r, r - 1), y0 = rng.range(-r, r - 1);
      const std::int64_t x1 = rng.range(x0 + 1, r), y1 = rng.range(y0 + 1, r);
      return to_polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
    }
    case 1: {  // 45-degree diamond
      const std::int64_t d = rng.range(1, std::max<std::int64_t>(1, r / 2));
      const IPoint c = grid_point(rng, r / 2);
      return to_polygon({{d, 0}, {0, d}, {-d, 0}, {0, -d}}, c);
    }
    default: {
      std::vector<IPoint> pts;
      const std::size_t n = 4 + rng.below(13);
      for (std::size_t i = 0; i < n; ++i) pts.push_back(grid_point(rng, r));
      auto h = convex_hull(pts);
      if (h.size() < 3) return to_polygon({{0, 0}, {r, 0}, {0, r}});
      return to_polygon(h);
    }
  }
}

Polygon2 triangle_shape(Rng& rng, std::int64_t r) {
  return to_polygon({grid_point(rng, r), grid_point(rng, r), grid_point(rng, r)});
}

/// Twice the signed area, on coordinates that are multiples of 1/4.
double twice_area(const Polygon2& p) {
  double a = 0;  // exact: terms below 2^38, at most 2^8 of them
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point2 u = p[i], v = p[(i + 1) % p.size()];
    a += (u.x * 4) * (v.y * 4) - (u.y * 4) * (v.x * 4);
  }
  return a;
}

void tag_shape(Shape& s) {
  const Polygon2& p = s.poly;
  const std::size_t n = p.size();
  if (n >= 64) add(s.classes, CaseClass::large_n);
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 a = p[i], b = p[(i + 1) % n], c = p[(i + 2) % n];
    if (a == b) add(s.classes, CaseClass::repeated_vertex);
    // exact: coordinates are multiples of 1/4 below 2^18, products below 2^42
    const double cr = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (!(a == b) && !(b == c) && !(a == c) && cr == 0) add(s.classes, CaseClass::collinear_run);
  }
  if (twice_area(p) < 0) add(s.classes, CaseClass::clockwise);
}

/// A star polygon {n/k}: nested regions of winding >= 2.
Polygon2 star_polygon_shape(Rng& rng, std::int64_t r) {
  const std::int64_t rr = std::max<std::int64_t>(r, 16);
  // vertices in convex position, so that every {n/k} with k >= 2 crosses itself
  std::vector<IPoint> ring;
  while (ring.size() < 5) ring = convex_hull(ring_points(rng, 12, rr));
  std::vector<std::size_t> steps;  // k with 2 <= k < n/2 and gcd(n, k) = 1
  for (;; ring.pop_back()) {
    for (std::size_t k = 2; 2 * k < ring.size(); ++k)
      if (std::gcd(ring.size(), k) == 1) steps.push_back(k);
    if (!steps.empty()) break;
  }
  const std::size_t n = ring.size(), k = steps[rng.below(steps.size())];
  std::vector<IPoint> star;
  for (std::size_t i = 0; i < n; ++i) star.push_back(ring[(i * k) % n]);
  return to_polygon(star);
}

/// Zero area: every vertex on one line.
Polygon2 collinear_shape(Rng& rng, std::int64_t r) {
  const IPoint a = grid_point(rng, r / 2);
  IPoint v{rng.range(-3, 3), rng.range(-3, 3)};
  if (v.first == 0 && v.second == 0) v.first = 1;
  const std::int64_t m = std::max<std::int64_t>(1, r / 8);
  std::vector<IPoint> pts;
  const std::size_t n = 3 + rng.below(4);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t t = rng.range(-m, m);
    pts.push_back({a.first + t * v.first, a.second + t * v.second});
  }
  return to_polygon(pts);
}

/// Modifiers: a repeated vertex; dyadic points inserted into an edge.
void add_modifiers(Rng& rng, Polygon2& poly) {
  if (rng.chance(1, 8)) {
    const std::size_t i = rng.below(poly.size());
    poly.insert(poly.begin() + i, poly[i]);
  }
  if (rng.chance(1, 8)) {
    const std::size_t i = rng.below(poly.size());
    const Point2 a = poly[i], b = poly[(i + 1) % poly.size()];
    const Point2 m1{a.x + (b.x - a.x) / 4, a.y + (b.y - a.y) / 4};
    const Point2 m2{a.x + (b.x - a.x) / 2, a.y + (b.y - a.y) / 2};
    poly.insert(poly.begin() + i + 1, {m1, m2});
  }
}

}  // namespace

Shape make_shape(Rng& rng, ShapeFamily family) {
  static constexpr int kGridBits[] = {2, 3, 4, 6, 8, 12, 16};
  const std::int64_t r = std::int64_t(1) << kGridBits[rng.below(7)];
  Shape s;
  if (family == ShapeFamily::triangle) {
    s.poly = triangle_shape(rng, r);
  } else {
    const std::uint64_t pick = rng.below(family == ShapeFamily::convex ? 4 : 10);
    if (pick < 3) {
      s.poly = convex_shape(rng, r);
      add(s.classes, CaseClass::convex);
    } else if (pick == 3) {
      s.poly = triangle_shape(rng, r);
    } else if (pick <= 5) {  // star-shaped around a grid centre, sometimes large
      const bool large = rng.chance(1, 3);
      const std::int64_t rr = large ? std::max<std::int64_t>(r, 256) : std::max<std::int64_t>(r, 4);
      const std::size_t n = large ? 64 + rng.below(65) : 5 + rng.below(4);
      s.poly = to_polygon(ring_points(rng, n, rr), grid_point(rng, rr / 2));
      add(s.classes, CaseClass::star_shaped);
    } else if (pick <= 7) {
      s.poly = star_polygon_shape(rng, r);
      add(s.classes, CaseClass::non_simple);
    } else {
      s.poly = collinear_shape(rng, r);
      add(s.classes, CaseClass::zero_area);
    }
    add_modifiers(rng, s.poly);
  }
  if (rng.chance(1, 2)) std::reverse(s.poly.begin(), s.poly.end());
  tag_shape(s);
  return s;
}

QueryPlan make_query(Rng& rng, const Polygon2& poly, CaseClasses& classes) {
  const std::size_t n = poly.size();
  double lo_x = poly[0].x, hi_x = lo_x, lo_y = poly[0].y, hi_y = lo_y;
  for (Point2 p : poly) {
    lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x);
    lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
  }
  // a dyadic abscissa/ordinate in the box grown by 1, with up to 8 fraction bits
  auto coord = [&](double lo, double hi) {
    const std::int64_t a = std::int64_t(std::floor(lo)) - 1, b = std::int64_t(std::ceil(hi)) + 1;
    return double(rng.range(a * 256, b * 256)) / 256;
  };
  QueryPlan plan;
  std::uint64_t mode = rng.below(16);
  if (mode >= 9 && mode <= 12) {
    plan.nudge = true;
    add(classes, CaseClass::near_hit);
    mode = rng.below(9);
  }
  const bool exact = !plan.nudge;
  if (mode <= 2) {
    plan.point = poly[rng.below(n)];
    if (exact) add(classes, CaseClass::exact_vertex);
  } else if (mode <= 6) {
    std::size_t i = rng.below(n);
    for (std::size_t tries = 0; tries < n && poly[i] == poly[(i + 1) % n]; ++tries) i = (i + 1) % n;
    const Point2 a = poly[i], b = poly[(i + 1) % n];
    const int m = 1 + int(rng.below(6));
    const double j = double(rng.range(1, (std::int64_t(1) << m) - 1)), s = std::ldexp(1.0, -m);
    plan.point = {a.x + (b.x - a.x) * j * s, a.y + (b.y - a.y) * j * s};
    if (exact) add(classes, a == b ? CaseClass::exact_vertex : CaseClass::exact_edge);
  } else if (mode <= 8) {
    // the horizontal line through a vertex, preferring local y-extrema (tangent)
    std::size_t i = rng.below(n);
    const bool want_tangent = rng.chance(1, 2);
    bool tangent = false;
    for (std::size_t k = 0; k < n && want_tangent; ++k) {
      const std::size_t j = (i + k) % n;
      const double y = poly[j].y, yp = poly[(j + n - 1) % n].y, yn = poly[(j + 1) % n].y;
      if ((yp < y && yn < y) || (yp > y && yn > y)) {
        i = j, tangent = true;
        break;
      }
    }
    plan.point = {coord(lo_x, hi_x), poly[i].y};
    if (exact) add(classes, CaseClass::through_vertex);
    if (exact && tangent) add(classes, CaseClass::tangent_vertex);
  } else {
    plan.point = {coord(lo_x, hi_x), coord(lo_y, hi_y)};
    if (exact) add(classes, CaseClass::generic);
  }
  return plan;
}

namespace {

bool map_is_exact(const Magnitude& m, const std::vector<double>& coords, int dims, bool float_inputs) {
  for (std::size_t i = 0; i < coords.size(); ++i) {
    const int axis = int(i % dims);
    const double scaled = std::ldexp(coords[i], m.exp[axis]);
    if (!std::isfinite(scaled) || std::ldexp(scaled, -m.exp[axis]) != coords[i]) return false;
    if (!exact_sum(scaled, m.shift[axis])) return false;
    const double v = scaled + m.shift[axis];
    if (float_inputs && double(float(v)) != v) return false;
  }
  return true;
}

}  // namespace

Magnitude make_magnitude(Rng& rng, const std::vector<double>* coords, int dims, bool float_inputs,
                         CaseClasses& classes) {
  Magnitude m;
  const std::uint64_t mode = rng.below(16);
  auto uniform = [&](int e) {
    for (int a = 0; a < 3; ++a) m.exp[a] = e;
  };
  if (mode == 6) {
    uniform(float_inputs ? int(rng.range(40, 100)) : int(rng.range(40, 900)));
  } else if (mode == 7) {
    uniform(float_inputs ? int(rng.range(-110, -90)) : int(rng.range(-1000, -500)));
  } else if (mode == 8) {
    uniform(float_inputs ? int(rng.range(-148, -130)) : int(rng.range(-1066, -1040)));
  } else if (mode == 9) {
    const int lim = float_inputs ? 30 : 200;
    for (int a = 0; a < 3; ++a) m.exp[a] = int(rng.range(-lim, lim));
    m.exp[1] = m.exp[0] + int(rng.range(20, 60)) * (rng.chance(1, 2) ? 1 : -1);
    add(classes, CaseClass::mixed_exponent);
  } else if (mode <= 11 && mode >= 10) {
    // Far from the origin, small extent: scale the shape below 1, then shift by T
    double max_abs = 0;
    for (double c : *coords) max_abs = std::max(max_abs, std::fabs(c));
    int e = 0;
    std::frexp(max_abs, &e);
    uniform(-e - 1);
    for (int a = 0; a < dims; ++a) {
      const int p = float_inputs ? 0 : int(rng.range(0, 29));
      m.shift[a] = std::ldexp(double(rng.range(1 << 20, (1 << 21) - 1)), p) * (rng.chance(1, 2) ? 1 : -1);
    }
    // Shrink T by powers of two until every sum is exact, down to 1e6
    while (!map_is_exact(m, *coords, dims, float_inputs) && std::fabs(m.shift[0]) > 2e6)
      for (int a = 0; a < dims; ++a) m.shift[a] = std::ldexp(m.shift[a], -1);
    if (map_is_exact(m, *coords, dims, float_inputs)) add(classes, CaseClass::far_small_extent);
  } else if (mode >= 12) {
    uniform(int(rng.range(-20, 20)));
  }
  if (!map_is_exact(m, *coords, dims, float_inputs)) {
    classes &= ~(std::uint64_t(CaseClass::far_small_extent) | std::uint64_t(CaseClass::mixed_exponent));
    return Magnitude{};
  }
  return m;
}

double apply(const Magnitude& m, int axis, double v) { return std::ldexp(v, m.exp[axis]) + m.shift[axis]; }

double nudge(Rng& rng, double v, bool float_inputs) {
  const std::uint64_t k = 1 + rng.below(std::uint64_t(1) << rng.below(9));
  const bool up = rng.chance(1, 2);
  for (std::uint64_t i = 0; i < k; ++i) {
    if (float_inputs)
      v = std::nextafter(float(v), up ? FLT_MAX : -FLT_MAX);
    else
      v = std::nextafter(v, up ? DBL_MAX : -DBL_MAX);
  }
  return v;
}

bool sign_zeros(Rng& rng, double& v) {
  if (v == 0 && !std::signbit(v) && rng.chance(1, 2)) {
    v = -0.0;
    return true;
  }
  return false;
}

}  // namespace polyaudit::gen
