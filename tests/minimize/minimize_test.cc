// The minimizer: planted bugs shrink to their known minimum, and no pass ever
// changes the mismatch class.
#include <boost/test/unit_test.hpp>

#include "cases/case_json.h"
#include "check/test_impls.h"
#include "generate/generators.h"
#include "minimize/minimize.h"
#include "test_print.h"

using namespace polyaudit;
using namespace polyaudit::testing;

namespace {

/// Exact, except a query exactly on a vertex is answered outside (under closed).
Side misses_vertices(const Polygon2& p, Point2 q, Scratch& s) {
  for (Point2 v : p)
    if (v == q) return Side::outside;
  return exact_point(p, q, s);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(minimizer)

BOOST_AUTO_TEST_CASE(planted_vertex_bug_shrinks_to_its_minimum) {
  Impl planted = make_impl("misses-vertices", {Kind::point_in_polygon}, Policy::closed);
  planted.point = misses_vertices;
  // a 9-vertex star with 17-digit coordinates, queried on vertex 4
  Case c;
  c.kind = Kind::point_in_polygon;
  c.polygon2 = {{0.1, 0.2},  {3.3, 0.7},  {5.125, 2.2}, {4.7, 5.9}, {2.3, 7.1},
                {0.75, 5.3}, {-1.9, 6.6}, {-2.4, 3.1},  {-1.1, 1.7}};
  c.query2 = c.polygon2[4];
  std::vector<MinimizeStep> steps;
  const Minimized m = minimize(planted, c, Mismatches(Mismatch::boundary_policy), MinimizeOptions{},
                               [&](const MinimizeStep& s) { steps.push_back(s); });
  BOOST_TEST(m.verified);
  BOOST_TEST(has(m.classes, Mismatch::boundary_policy));
  BOOST_TEST(m.value.polygon2.size() == 3u);
  const CaseSize size = case_size(m.value, m.truth.degeneracy);
  BOOST_TEST(size.max_bits <= 1, case_to_json(m.value).dump());  // every coordinate 0 or a power of two
  BOOST_TEST(m.truth.boundary == Boundary::vertex);
  BOOST_TEST(!steps.empty());
  BOOST_TEST(steps.back().vertices == 3u);
  // deterministic: the same input gives the same witness
  const Minimized again = minimize(planted, c, Mismatches(Mismatch::boundary_policy), MinimizeOptions{});
  BOOST_TEST(bitwise_equal(again.value, m.value));
}

BOOST_AUTO_TEST_CASE(minimization_never_changes_the_class) {
  // Property: over real findings of the built-ins, the minimized case still
  // shows every class of the original, by the exact oracle, and is no larger.
  int checked = 0;
  Scratch s;
  MinimizeOptions opt;
  opt.max_evaluations = 3000;
  for (const char* name : {"crossing-parity/double", "halfspace-convex/float", "moller-trumbore/double",
                           "barycentric-cramer/double", "affine+barycentric-3d/double"}) {
    const Impl& impl = *find_impl(name);
    const Kind kind = impl.kinds.back();
    for (std::uint64_t i = 0, found = 0; i < 4000 && found < 8; ++i) {
      const Case c = generate(kind, 5, i, GenOptions{impl.lane == Lane::float32}).value;
      Truth t;
      const Mismatches m = judge_case(impl, c, opt.compare, s, &t);
      if (!m) continue;
      ++found, ++checked;
      const Minimized out = minimize(impl, c, m, opt);
      Truth again;
      BOOST_TEST((judge_case(impl, out.value, opt.compare, s, &again) & m) == m, name << " index " << i);
      BOOST_TEST(out.verified);
      BOOST_TEST(!simpler(case_size(c, t.degeneracy), case_size(out.value, again.degeneracy)));
    }
  }
  BOOST_TEST(checked >= 30);
}

BOOST_AUTO_TEST_CASE(significant_bits_counts_the_mantissa) {
  BOOST_TEST(significant_bits(0.0) == 0);
  BOOST_TEST(significant_bits(1.0) == 1);
  BOOST_TEST(significant_bits(0.75) == 2);
  BOOST_TEST(significant_bits(0x1.0000000000001p+0) == 53);
  BOOST_TEST(significant_bits(0x1p-1074) == 1);
  BOOST_TEST(significant_bits(-24.0) == 2);
}

BOOST_AUTO_TEST_SUITE_END()
