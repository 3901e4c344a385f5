// The contract of plugin ABI v2 in the comparator: the t range, t-error,
// degenerate triangles, and the declared domain.
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "check/compare.h"
#include "check/domain.h"
#include "check/test_impls.h"
#include "test_print.h"

namespace polyaudit::testing {
namespace {

// A ray straight down onto the triangle (0,0,0), (4,0,0), (0,4,0): exact t = 2
const Polygon3 kTriangle{{0, 0, 0}, {4, 0, 0}, {0, 4, 0}};

Mismatches judge(const Impl& impl, const Ray3& ray, Hit hit, double t) {
  const Case c = ray_case(kTriangle, ray);
  ImplAnswer a;
  a.ray = RayAnswer{hit, t};
  return compare(impl, c, cgal_truth(c), a, CompareOptions{});
}

}  // namespace

BOOST_AUTO_TEST_SUITE(check)

BOOST_AUTO_TEST_CASE(a_hit_is_judged_by_its_range_and_its_t) {
  Impl impl = make_impl("ray", {Kind::ray_triangle}, Policy::closed);
  const Ray3 down{{1, 1, 2}, {0, 0, -1}};
  BOOST_TEST(judge(impl, down, Hit::hit, 2) == 0u);
  // 8 ulps is the default bound: 2 + 8 ulp passes, 2 * (1 + 2^-12) does not
  BOOST_TEST(judge(impl, down, Hit::hit, 2 + 8 * std::ldexp(1.0, -51)) == 0u);
  BOOST_TEST(judge(impl, down, Hit::hit, 2 * (1 + std::ldexp(1.0, -12))) == Mismatches(Mismatch::t_error));
  BOOST_TEST(judge(impl, down, Hit::hit, NAN) == Mismatches(Mismatch::invalid_answer));
  BOOST_TEST(judge(impl, down, Hit::hit, INFINITY) == Mismatches(Mismatch::invalid_answer));
  // Beyond t_max the hit must be a miss, and is a strict mistake
  impl.t_range = RayRange{0, false, 1.5};
  BOOST_TEST(judge(impl, down, Hit::miss, 0) == 0u);
  BOOST_TEST(judge(impl, down, Hit::hit, 2) == Mismatches(Mismatch::misclassified));
  // t = t_min follows min_inclusive, separately from the (closed) edge policy
  const Ray3 from_plane{{1, 1, 0}, {0, 0, -1}};
  impl.t_range = RayRange{0, false};
  BOOST_TEST(judge(impl, from_plane, Hit::hit, 0) == Mismatches(Mismatch::boundary_policy));
  BOOST_TEST(judge(impl, from_plane, Hit::miss, 0) == 0u);
  impl.t_range = RayRange{0, true};
  BOOST_TEST(judge(impl, from_plane, Hit::hit, 0) == 0u);
  BOOST_TEST(judge(impl, from_plane, Hit::miss, 0) == Mismatches(Mismatch::misclassified));
}

BOOST_AUTO_TEST_CASE(any_lambda_for_a_zero_area_triangle_is_invalid) {
  const Impl impl = make_impl("bary", {Kind::barycentric}, Policy::closed);
  const Case c = point_case(Kind::barycentric, {{0, 0}, {1, 1}, {2, 2}}, {5, 0});
  const Truth t = cgal_truth(c);
  ImplAnswer a;
  a.bary = BarycentricAnswer{false, {1.0 / 3, 1.0 / 3, 1.0 / 3}};
  BOOST_TEST(compare(impl, c, t, a, CompareOptions{}) == Mismatches(Mismatch::invalid_answer));
  a.bary.degenerate = true;
  BOOST_TEST(compare(impl, c, t, a, CompareOptions{}) == 0u);
}

BOOST_AUTO_TEST_CASE(the_declared_domain_keeps_cases_out) {
  std::string err;
  const auto d = parse_domain("simple,finite,magnitude=2^-4..1e3", &err);
  BOOST_TEST_REQUIRE(d.has_value(), err);
  BOOST_TEST(d->text == "simple,finite,magnitude=2^-4..1e3");
  const Case square = point_case(Kind::point_in_polygon, {{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {1, 1});
  const Case bowtie = point_case(Kind::point_in_polygon, {{0, 0}, {4, 4}, {4, 0}, {0, 4}}, {1, 1});
  const Case repeated = point_case(Kind::point_in_polygon, {{0, 0}, {4, 0}, {0, 0}, {0, 4}}, {1, 1});
  const Case tiny = point_case(Kind::point_in_polygon, {{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {0.01, 1});
  BOOST_TEST(in_domain(*d, square));
  BOOST_TEST(!in_domain(*d, bowtie));
  BOOST_TEST(!in_domain(*d, repeated));
  BOOST_TEST(!in_domain(*d, tiny));
  const auto convex = parse_domain("convex", &err);
  BOOST_TEST(!in_domain(*convex, point_case(Kind::point_in_polygon, {{0, 0}, {4, 0}, {1, 1}, {0, 4}}, {0.5, 0.5})));
  BOOST_TEST(!parse_domain("round", &err).has_value());
  BOOST_TEST(err.find("'round'") != std::string::npos);
  BOOST_TEST(!parse_domain("magnitude=5..1", &err).has_value());
}

/// A multipolygon of an 8 x 8 square and the given inner rings, asked at (1, 1).
Case with_rings(const std::vector<Polygon2>& inner) {
  Case c = point_case(Kind::point_in_multipolygon, {{0, 0}, {8, 0}, {8, 8}, {0, 8}}, {1, 1});
  c.ring_start = {0, 4};
  for (const Polygon2& r : inner) {
    c.polygon2.insert(c.polygon2.end(), r.begin(), r.end());
    c.ring_start.push_back(c.polygon2.size());
  }
  return c;
}

BOOST_AUTO_TEST_CASE(the_valid_domain_is_the_ogc_rule_decided_exactly) {
  std::string err;
  const auto valid = parse_domain("valid", &err);
  BOOST_TEST_REQUIRE(valid.has_value(), err);
  const Polygon2 hole{{2, 2}, {2, 6}, {6, 6}, {6, 2}};
  BOOST_TEST(in_domain(*valid, with_rings({hole})));
  // a hole touching the shell at one point, an island in the hole: valid
  BOOST_TEST(in_domain(*valid, with_rings({{{0, 0}, {2, 6}, {6, 2}}})));
  BOOST_TEST(in_domain(*valid, with_rings({hole, {{3, 3}, {5, 3}, {5, 5}, {3, 5}}})));
  // the same hole twice, a hole sharing an edge with the shell, two holes crossing: invalid
  BOOST_TEST(!in_domain(*valid, with_rings({hole, hole})));
  BOOST_TEST(!in_domain(*valid, with_rings({{{2, 0}, {2, 4}, {6, 4}, {6, 0}}})));
  BOOST_TEST(!in_domain(*valid, with_rings({hole, {{4, 4}, {4, 7}, {7, 7}, {7, 4}}})));
  // a hole touching the shell at two points cuts the interior apart: invalid
  BOOST_TEST(!in_domain(*valid, with_rings({{{0, 0}, {4, 2}, {8, 8}, {2, 4}}})));
  // a ring of zero area, a GeoJSON-closed ring (a repeated vertex): outside the domain
  BOOST_TEST(!in_domain(*valid, with_rings({{{2, 2}, {4, 4}, {6, 6}}})));
  BOOST_TEST(!in_domain(*valid, with_rings({{{2, 2}, {2, 6}, {6, 6}, {6, 2}, {2, 2}}})));
  // a bent hole whose vertex lies exactly on the shell's edge (1 ulp off it is inside)
  BOOST_TEST(in_domain(*valid, with_rings({{{4, 0}, {2, 3}, {6, 3}}})));
  BOOST_TEST(in_domain(*valid, with_rings({{{4, std::nextafter(0.0, 1.0)}, {2, 3}, {6, 3}}})));
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace polyaudit::testing
