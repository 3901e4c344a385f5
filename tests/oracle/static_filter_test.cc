// The guard of the static filter in front of CGAL: on more than 10^6
// orientation queries, random and degenerate, the filtered predicate gives
// exactly CGAL's answer. The filter must also decide most generic queries
// and leave every exact degeneracy to CGAL, or it would be useless or wrong.
#include <cmath>

#include <boost/test/unit_test.hpp>

#include "generate/generators.h"
#include "generate/rng.h"
#include "oracle/predicates.h"

using namespace polyaudit;

namespace {

struct Tally {
  std::uint64_t queries = 0, wrong = 0, decided = 0, zero = 0, zero_decided = 0;
  void check(Orientation filtered, Orientation cgal, Orientation filter_alone) {
    ++queries;
    wrong += filtered != cgal;
    decided += filter_alone != Orientation::zero;
    zero += cgal == Orientation::zero;
    zero_decided += cgal == Orientation::zero && filter_alone != Orientation::zero;
  }
};

// Only finite points are asked: a rounded construction below may overflow,
// and an exact predicate has no answer for an infinity (CGAL asserts so).
bool finite(Point2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }
bool finite(Point3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

void check2(Tally& t, Point2 a, Point2 b, Point2 c) {
  if (!finite(a) || !finite(b) || !finite(c)) return;
  t.check(orientation(PredicateEngine::filtered, a, b, c), orientation(PredicateEngine::epick, a, b, c),
          filter_only(a, b, c));
}
void check3(Tally& t, Point3 a, Point3 b, Point3 c, Point3 d) {
  if (!finite(a) || !finite(b) || !finite(c) || !finite(d)) return;
  t.check(orientation(PredicateEngine::filtered, a, b, c, d), orientation(PredicateEngine::epick, a, b, c, d),
          filter_only(a, b, c, d));
}

/// A double of any sign and exponent in [-e, e], or a special value.
double wide(Rng& rng, int e) {
  if (rng.chance(1, 32)) return rng.chance(1, 2) ? 0.0 : -0.0;
  if (rng.chance(1, 64)) return std::ldexp(double(rng.range(1, 1 << 20)), -1074);  // subnormal
  const double m = double(rng.range(-(std::int64_t(1) << 52), std::int64_t(1) << 52));
  return std::ldexp(m, int(rng.range(-e, e)) - 52);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(oracle)

BOOST_AUTO_TEST_CASE(static_filter_never_changes_an_answer_2d) {
  Tally t;
  // the campaign's own degenerate-heavy cases: every vertex triple and every (edge, query)
  for (Kind kind : {Kind::point_in_polygon, Kind::point_in_convex_polygon, Kind::point_in_triangle, Kind::barycentric})
    for (std::uint64_t i = 0; i < 12000; ++i) {
      const Case c = generate(kind, 7, i, GenOptions{i % 2 == 1}).value;
      const std::size_t n = c.polygon2.size();
      for (std::size_t k = 0; k < n; ++k) {
        check2(t, c.polygon2[k], c.polygon2[(k + 1) % n], c.query2);
        check2(t, c.polygon2[k], c.polygon2[(k + 1) % n], c.polygon2[(k + 2) % n]);
      }
    }
  // random doubles of every exponent, and nearly collinear triples
  Rng rng(11, 0);
  Tally generic;  // random points of moderate exponents: the filter's to decide
  for (int i = 0; i < 300000; ++i) {
    const int e = i % 3 == 0 ? 1074 : i % 3 == 1 ? 300 : 30;
    const Point2 a{wide(rng, e), wide(rng, e)}, b{wide(rng, e), wide(rng, e)};
    check2(e == 30 ? generic : t, a, b, {wide(rng, e), wide(rng, e)});
    const double s = double(rng.range(-64, 64)) / 16;
    const Point2 on{a.x + s * (b.x - a.x), a.y + s * (b.y - a.y)};  // rounded: on or ulps off the line
    check2(t, a, b, on);
    check2(t, a, b, {std::nextafter(on.x, INFINITY), on.y});
  }
  t.queries += generic.queries;
  BOOST_TEST(t.queries >= 1000000u);
  BOOST_TEST(t.wrong == 0u);
  BOOST_TEST(t.zero_decided == 0u);  // an exact zero is never the filter's to call
  BOOST_TEST(t.zero > 10000u);
  BOOST_TEST(generic.wrong == 0u);
  BOOST_TEST(double(generic.decided) / double(generic.queries) > 0.95,
             "the filter decided " << generic.decided << " of " << generic.queries << " generic queries");
}

BOOST_AUTO_TEST_CASE(static_filter_never_changes_an_answer_3d) {
  Tally t;
  // ray cases: the triangle with the ray's origin and far point; planar polygons' vertex quadruples
  for (Kind kind : {Kind::ray_triangle, Kind::ray_polygon, Kind::affine_barycentric})
    for (std::uint64_t i = 0; i < 20000; ++i) {
      const Case c = generate(kind, 7, i, GenOptions{i % 2 == 1}).value;
      const auto& p = c.polygon3;
      const Point3 far = c.ray.origin + c.ray.direction;
      check3(t, p[0], p[1], p[2], c.ray.origin);
      check3(t, p[0], p[1], p[2], far);
      check3(t, p[0], p[1], c.ray.origin, far);
      check3(t, p[0], p[1], p[2], c.query3);
      for (std::size_t k = 3; k < p.size(); ++k) check3(t, p[0], p[1], p[2], p[k]);
    }
  Rng rng(13, 0);
  Tally generic;
  auto point = [&](int e) { return Point3{wide(rng, e), wide(rng, e), wide(rng, e)}; };
  for (int i = 0; i < 330000; ++i) {
    const int e = i % 3 == 0 ? 1074 : i % 3 == 1 ? 300 : 30;
    const Point3 a = point(e), b = point(e), c = point(e);
    check3(e == 30 ? generic : t, a, b, c, point(e));
    const double u = double(rng.range(-32, 32)) / 8, v = double(rng.range(-32, 32)) / 8;
    const Point3 on = a + u * (b - a) + v * (c - a);  // rounded: in or ulps off the plane
    check3(t, a, b, c, on);
  }
  t.queries += generic.queries;
  BOOST_TEST(t.queries >= 1000000u);
  BOOST_TEST(t.wrong == 0u);
  BOOST_TEST(t.zero_decided == 0u);
  BOOST_TEST(t.zero > 10000u);
  BOOST_TEST(generic.wrong == 0u);
  BOOST_TEST(double(generic.decided) / double(generic.queries) > 0.95,
             "the filter decided " << generic.decided << " of " << generic.queries << " generic queries");
}

BOOST_AUTO_TEST_SUITE_END()
