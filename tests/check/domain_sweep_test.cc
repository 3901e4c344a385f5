// The sweep behind the simple and valid domains and the oracles' self-
// intersection class: the same answers as the pairwise definition on every
// degenerate configuration of a small grid, and O(n log n) predicates at scale.
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "check/domain.h"
#include "geom/ring_sweep.h"
#include "oracle/predicates.h"

namespace polyaudit::testing {
namespace {

int sign(Point2 a, Point2 b, Point2 c) { return int(exact_orientation(a, b, c)); }

/// The sweep's geometry on doubles, counting its orientation calls.
struct CountingGeometry {
  mutable std::uint64_t orientations = 0;
  int orient(Point2 a, Point2 b, Point2 c) const { return ++orientations, sign(a, b, c); }
  bool less(Point2 a, Point2 b) const { return a.x < b.x || (a.x == b.x && a.y < b.y); }
  bool equal(Point2 a, Point2 b) const { return a.x == b.x && a.y == b.y; }
};

// --- the definitions, pair by pair (the reference) -----------------------------

bool in_box(Point2 p, Point2 q, Point2 r) {
  return std::fmin(p.x, q.x) <= r.x && r.x <= std::fmax(p.x, q.x) && std::fmin(p.y, q.y) <= r.y &&
         r.y <= std::fmax(p.y, q.y);
}
bool on_segment(Point2 p, Point2 q, Point2 r) { return sign(p, q, r) == 0 && in_box(p, q, r); }
bool meet(Point2 a, Point2 b, Point2 c, Point2 d) {
  const int o1 = sign(a, b, c), o2 = sign(a, b, d), o3 = sign(c, d, a), o4 = sign(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return on_segment(a, b, c) || on_segment(a, b, d) || on_segment(c, d, a) || on_segment(c, d, b);
}

/// For p, q, r on one line: q and r on the same side of p.
bool same_way(Point2 p, Point2 q, Point2 r) {
  auto sgn = [](double a, double b) { return (a > b) - (a < b); };
  const int qx = sgn(q.x, p.x), rx = sgn(r.x, p.x);
  if (qx != 0 || rx != 0) return qx == rx;
  return sgn(q.y, p.y) == sgn(r.y, p.y);
}

bool simple_by_pairs(const Polygon2& p) {
  const std::size_t n = p.size();
  if (n < 3) return n < 2;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (p[i] == p[j]) return false;
      const Point2 a = p[i], b = p[(i + 1) % n], c = p[j], d = p[(j + 1) % n];
      if (j == i + 1 || (i == 0 && j == n - 1)) {  // adjacent: they may not fold back
        const Point2 shared = j == i + 1 ? b : a, before = j == i + 1 ? a : b, after = j == i + 1 ? d : c;
        if (sign(before, shared, after) == 0 && same_way(shared, before, after)) return false;
      } else if (meet(a, b, c, d)) {
        return false;
      }
    }
  return true;
}

/// Rings a and b meet at most at one point, and never cross or overlap.
bool touch_by_pairs(const Polygon2& a, const Polygon2& b) {
  std::vector<Point2> contacts;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) {
      const Point2 p = a[i], q = a[(i + 1) % a.size()], r = b[j], s = b[(j + 1) % b.size()];
      if (!meet(p, q, r, s)) continue;
      const int ends = on_segment(p, q, r) + on_segment(p, q, s) + on_segment(r, s, p) + on_segment(r, s, q);
      if (ends == 0) return false;  // a crossing inside both
      const bool shared_end = p == r || p == s || q == r || q == s;
      if (ends > (shared_end ? 2 : 1)) return false;  // a common piece
      for (Point2 v : {p, q, r, s})
        if (on_segment(p, q, v) && on_segment(r, s, v)) {
          bool known = false;
          for (Point2 w : contacts) known = known || w == v;
          if (!known) contacts.push_back(v);
        }
      if (contacts.size() > 1) return false;
    }
  return true;
}

/// A ring of n vertices on the grid {0..side-1}^2: every degeneracy is common.
Polygon2 grid_ring(std::mt19937_64& rng, std::size_t n, std::uint64_t side) {
  Polygon2 p;
  for (std::size_t i = 0; i < n; ++i) p.push_back({double(rng() % side), double(rng() % side)});
  return p;
}

/// A comb of long teeth pointing right (their tips at x = 1000, y odd),
/// closed along the left: every vertical line meets two edges per tooth. Simple.
Polygon2 comb(std::size_t teeth) {
  Polygon2 p;
  for (std::size_t i = 0; i < teeth; ++i) {
    p.push_back({0, double(2 * i)});
    p.push_back({1000, double(2 * i) + 1});
  }
  p.push_back({-1, double(2 * teeth)});
  p.push_back({-1, 0});
  return p;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(check)

BOOST_AUTO_TEST_CASE(the_sweep_decides_simplicity_as_the_pairwise_definition_does) {
  std::mt19937_64 rng(20261217);
  int simple = 0, not_simple = 0;
  for (int k = 0; k < 40000; ++k) {
    const Polygon2 p = grid_ring(rng, 3 + rng() % 7, 3 + rng() % 4);
    const bool expected = simple_by_pairs(p);
    BOOST_TEST_REQUIRE(simple_polygon(p) == expected, "polygon " << k);
    BOOST_TEST_REQUIRE(simple_ring(p, CountingGeometry{}) == expected, "polygon " << k);
    (expected ? simple : not_simple) += 1;
  }
  BOOST_TEST_MESSAGE("simple " << simple << ", not simple " << not_simple);
  BOOST_TEST(simple > 2000);  // both answers well represented
  BOOST_TEST(not_simple > 2000);
  // Small cases and non-finite vertices
  BOOST_TEST(simple_polygon(Polygon2{}));
  BOOST_TEST(!simple_polygon(Polygon2{{0, 0}, {1, 0}}));
  BOOST_TEST(!simple_polygon(Polygon2{{0, 0}, {1, 0}, {NAN, 1}}));
  BOOST_TEST(!simple_polygon(Polygon2{{0, 0}, {INFINITY, 0}, {0, 1}}));
}

BOOST_AUTO_TEST_CASE(the_sweep_decides_ring_contacts_as_the_pairwise_definition_does) {
  std::mt19937_64 rng(17);
  int valid = 0, invalid = 0;
  for (int k = 0; k < 20000; ++k) {
    std::vector<Polygon2> rings;
    const std::size_t count = 2 + rng() % 3;
    while (rings.size() < count) {
      Polygon2 r = grid_ring(rng, 3 + rng() % 3, 6);
      if (simple_by_pairs(r)) rings.push_back(r);
    }
    bool expected = true;
    for (std::size_t i = 0; i < rings.size(); ++i)
      for (std::size_t j = i + 1; j < rings.size(); ++j) expected = expected && touch_by_pairs(rings[i], rings[j]);
    std::vector<const Polygon2*> views;
    views.reserve(rings.size());
    for (const Polygon2& r : rings) views.push_back(&r);
    BOOST_TEST_REQUIRE(rings_touch_at_most_once(views, CountingGeometry{}) == expected, "rings " << k);
    (expected ? valid : invalid) += 1;
  }
  BOOST_TEST_MESSAGE("valid " << valid << ", invalid " << invalid);
  BOOST_TEST(valid > 1000);
  BOOST_TEST(invalid > 1000);
}

BOOST_AUTO_TEST_CASE(the_sweep_needs_n_log_n_predicates) {
  // 2^16 + 2 vertices: the pairwise scan would need about 2^33 orientations
  const Polygon2 p = comb(std::size_t(1) << 15);
  const double n = double(p.size()), bound = 64 * n * std::log2(n);
  CountingGeometry g;
  BOOST_TEST(simple_ring(p, g));
  BOOST_TEST(double(g.orientations) < bound, g.orientations << " orientations, bound " << bound);
  // One tooth's tip bent across its neighbour: found, within the same bound
  Polygon2 bent = p;
  bent[2 * 20000 + 1] = {500, 2 * 20001 + 1.5};
  CountingGeometry h;
  BOOST_TEST(!simple_ring(bent, h));
  BOOST_TEST(double(h.orientations) < bound);
  BOOST_TEST(!simple_polygon(bent));
  BOOST_TEST(simple_polygon(p));
  // The comb mirrored on the right, its tips between ours: no contact; one
  // tip moved onto ours: one contact (valid); two: not valid
  Polygon2 right = p;
  for (Point2& v : right) v = {2000 - v.x, v.y + 0.5};
  const auto valid = [&](const Polygon2& other) {
    CountingGeometry g2;
    const std::vector<const Polygon2*> rings{&p, &other};
    const bool ok = rings_touch_at_most_once(rings, g2);
    BOOST_TEST(double(g2.orientations) < 2 * bound);
    return ok;
  };
  BOOST_TEST(valid(right));
  right[2 * 100 + 1].y = p[2 * 100 + 1].y;
  BOOST_TEST(valid(right));
  right[2 * 9000 + 1].y = p[2 * 9000 + 1].y;
  BOOST_TEST(!valid(right));
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace polyaudit::testing
