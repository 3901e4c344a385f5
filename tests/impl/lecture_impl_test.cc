// The lecture's tests in code: right on textbook cases, and each with a
// documented failure beside its exact truth.
#include <fmt/format.h>
#include <boost/test/unit_test.hpp>

#include "cases/case_json.h"
#include "check/compare.h"
#include "oracle/oracle.h"
#include "test_print.h"

using namespace polyaudit;

namespace {

Case parse(const std::string& json) {
  std::vector<LocatedCase> out;
  std::string err;
  BOOST_REQUIRE_MESSAGE(parse_case_text(json, "inline", &out, &err), err);
  return out.at(0).value;
}

std::string answer(const Impl& impl, const Case& c) {
  Scratch s;
  const ImplAnswer a = run_impl(impl, c, s);
  if (is_point_kind(c.kind)) return std::string(name(a.side));
  if (is_ray_kind(c.kind)) return std::string(name(a.ray.hit));
  return a.bary.degenerate ? "degenerate" : "lambda";
}

const Impl& named_impl(const std::string& n) {
  const Impl* i = find_impl(n);
  BOOST_REQUIRE_MESSAGE(i, "no implementation " << n);
  return *i;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(impl)

BOOST_AUTO_TEST_CASE(every_lecture_test_in_every_lane) {
  const char* algorithms[] = {"winding-angles-nonzero",    "winding-angles-evenodd",
                              "crossing-signed",           "crossing-parity",
                              "halfspace-convex",          "barycentric-inside",
                              "ray-plane+crossing-parity", "ray-plane+crossing-signed",
                              "ray-plane+winding-angles",  "ray-plane+winding-angles-3d",
                              "ray-plane+halfspace",       "ray-plane+barycentric-3d",
                              "moller-trumbore",           "woop-watertight",
                              "barycentric-cramer",        "affine+barycentric-3d"};
  for (const char* a : algorithms)
    for (const char* lane : {"float", "double", "double/fma"})
      BOOST_TEST(find_impl(std::string(a) + "/" + lane) != nullptr, a << "/" << lane);
}

BOOST_AUTO_TEST_CASE(textbook_cases) {
  const Case inside = parse(R"({"kind":"point-in-convex-polygon","polygon":[[0,0],[4,0],[4,4],[0,4]],"query":[1,3]})");
  Case outside = inside;
  outside.query2 = {5, 1};
  Case tri_in = parse(R"({"kind":"point-in-triangle","triangle":[[0,0],[4,0],[0,4]],"query":[1,1]})");
  Case tri_out = tri_in;
  tri_out.query2 = {3, 3};
  const Case ray_hit = parse(
      R"({"kind":"ray-triangle","triangle":[[0,0,0],[4,0,0],[0,4,1]],"ray":{"origin":[1,1,5],"direction":[0,0,-1]}})");
  Case ray_miss = ray_hit;
  ray_miss.ray.origin = {3, 3, 5};
  Case ray_away = ray_hit;
  ray_away.ray.direction = {0, 0, 1};
  for (const Impl& i : registered_impls()) {
    if (!i.available) continue;
    if (i.point && applies(i, Kind::point_in_convex_polygon)) {
      BOOST_TEST(answer(i, inside) == "inside", i.name);
      BOOST_TEST(answer(i, outside) == "outside", i.name);
    }
    if (i.point && applies(i, Kind::point_in_triangle)) {
      BOOST_TEST(answer(i, tri_in) == "inside", i.name);
      BOOST_TEST(answer(i, tri_out) == "outside", i.name);
    }
    if (i.ray) {
      Scratch s;
      const RayAnswer a = run_impl(i, ray_hit, s).ray;
      BOOST_TEST(a.hit == Hit::hit, i.name);
      BOOST_TEST(a.t == 4.75, i.name << " t=" << a.t);  // the plane z = y/4 meets x = y = 1 at z = 1/4
      BOOST_TEST(answer(i, ray_miss) == "miss", i.name);
      BOOST_TEST(answer(i, ray_away) == "miss", i.name);
    }
  }
  const Case bary = parse(R"({"kind":"barycentric","triangle":[[0,0],[4,0],[0,4]],"query":[1,2]})");
  for (const char* lane : {"float", "double", "double/fma"}) {
    Scratch s;
    const BarycentricAnswer b = run_impl(named_impl(std::string("barycentric-cramer/") + lane), bary, s).bary;
    BOOST_TEST(!b.degenerate);
    BOOST_TEST((b.lambda == std::array<double, 3>{0.25, 0.25, 0.5}));
  }
}

BOOST_AUTO_TEST_CASE(lecture_slide_formula_has_a_sign_typo) {
  // As printed, lambda_1 = D(BPC)/D(ABC): at P = A it gives -1, not 1.
  const Vec2<double> a{0, 0}, b{1, 0}, c{0, 1}, p = a;
  const double abc = cross(b - a, c - a);
  const double as_printed = cross(p - b, c - b) / abc;  // D(BPC)
  BOOST_TEST(as_printed == -1.0);
  Scratch s;
  Case k = parse(R"({"kind":"barycentric","triangle":[[0,0],[1,0],[0,1]],"query":[0,0]})");
  BOOST_TEST(run_impl(named_impl("barycentric-cramer/double"), k, s).bary.lambda[0] == 1.0);
}

// Each implementation's documented failure: the case, the exact truth and the wrong answer.
struct Documented {
  const char* impl;
  const char* case_json;
  const char* exact;  ///< the oracle's location name under the impl's fill rule
  const char* got;
  Mismatch expected_class;
};

const Documented kDocumented[] = {
    // one ulp right of the edge (-3,-4)-(1,0): the atan2 sum rounds the wrong way
    {"winding-angles-nonzero/double",
     R"({"kind":"point-in-triangle","query":["-0x1.fffffffffffffp-1","-0x1p+1"],"triangle":[["-0x1.8p+1","-0x1p+2"],["0x1p+0","0x0p+0"],["0x1p+0","-0x1.8p+1"]]})",
     "inside", "outside", Mismatch::misclassified},
    {"winding-angles-evenodd/double",
     R"({"kind":"point-in-triangle","query":["-0x1.fffffffffffffp-1","-0x1p+1"],"triangle":[["-0x1.8p+1","-0x1p+2"],["0x1p+0","0x0p+0"],["0x1p+0","-0x1.8p+1"]]})",
     "inside", "outside", Mismatch::misclassified},
    // one ulp above vertex (1, -0.75): PNPOLY's crossing abscissa rounds onto q.x
    {"crossing-parity/double",
     R"({"kind":"point-in-triangle","query":["0x1p+0","-0x1.7ffffffffffffp-1"],"triangle":[["0x1p+0","-0x1.8p-1"],["-0x1.8p+0","-0x1p+0"],["0x1.cp+0","0x1p-1"]]})",
     "inside", "outside", Mismatch::misclassified},
    {"crossing-signed/double",
     R"({"kind":"point-in-triangle","query":["0x1p+0","-0x1.7ffffffffffffp-1"],"triangle":[["0x1p+0","-0x1.8p-1"],["-0x1.8p+0","-0x1p+0"],["0x1.cp+0","0x1p-1"]]})",
     "inside", "outside", Mismatch::misclassified},
    {"halfspace-convex/double",
     R"({"kind":"point-in-triangle","query":["-0x1.bffffffffffffp-1","-0x1.3p+0"],"triangle":[["0x0p+0","0x1p+0"],["-0x1p+2","0x1p+0"],["-0x1p+1","-0x1p+2"]]})",
     "outside", "inside", Mismatch::misclassified},
    // coordinates near 2^723: the signed areas overflow to infinity
    {"barycentric-inside/double",
     R"({"kind":"point-in-triangle","query":["0x1.a7p+722","0x1p+716"],"triangle":[["-0x1p+723","0x1p+723"],["0x0p+0","-0x1p+722"],["0x1p+724","0x1p+722"]]})",
     "inside", "outside", Mismatch::misclassified},
    // a zero-area triangle: the closed convention still owes its vertices
    {"barycentric-inside/float",
     R"({"kind":"point-in-triangle","query":["0x1p+0","-0x1p+0"],"triangle":[["-0x1p+1","-0x1p+0"],["0x1p+0","-0x1p+0"],["0x1p+0","-0x1p+0"]]})",
     "on-vertex(1)", "outside", Mismatch::boundary_policy},
    {"ray-plane+crossing-parity/double",
     R"({"kind":"ray-polygon","polygon":[["0x1p+0","0x1.cp+3","-0x1p+0"],["0x1p+0","0x1p+2","0x1p+1"],["0x1p+0","0x1.cp+3","-0x1p+2"]],"ray":{"direction":["-0x1p+2","0x1p+3","-0x1.8p+1"],"origin":["0x1.0000000000003p+0","0x1p+2","0x1p+1"]}})",
     "hit-interior", "miss", Mismatch::misclassified},
    {"ray-plane+crossing-signed/double",
     R"({"kind":"ray-polygon","polygon":[["0x1p+0","0x1.cp+3","-0x1p+0"],["0x1p+0","0x1p+2","0x1p+1"],["0x1p+0","0x1.cp+3","-0x1p+2"]],"ray":{"direction":["-0x1p+2","0x1p+3","-0x1.8p+1"],"origin":["0x1.0000000000003p+0","0x1p+2","0x1p+1"]}})",
     "hit-interior", "miss", Mismatch::misclassified},
    {"ray-plane+winding-angles/double",
     R"({"kind":"ray-polygon","polygon":[["0x1p+0","0x1.cp+3","-0x1p+0"],["0x1p+0","0x1p+2","0x1p+1"],["0x1p+0","0x1.cp+3","-0x1p+2"]],"ray":{"direction":["-0x1p+2","0x1p+3","-0x1.8p+1"],"origin":["0x1.0000000000003p+0","0x1p+2","0x1p+1"]}})",
     "hit-interior", "miss", Mismatch::misclassified},
    {"ray-plane+winding-angles-3d/double",
     R"({"kind":"ray-polygon","polygon":[["0x1p+0","0x1.cp+3","-0x1p+0"],["0x1p+0","0x1p+2","0x1p+1"],["0x1p+0","0x1.cp+3","-0x1p+2"]],"ray":{"direction":["-0x1p+2","0x1p+3","-0x1.8p+1"],"origin":["0x1.0000000000003p+0","0x1p+2","0x1p+1"]}})",
     "hit-interior", "miss", Mismatch::misclassified},
    {"ray-plane+halfspace/double",
     R"({"kind":"ray-triangle","ray":{"direction":["-0x1.8p+1","0x1p+2","0x1.fffffffffffffp+1"],"origin":["0x1p+2","-0x0p+0","0x1p+0"]},"triangle":[["0x1p+0","-0x1p+2","-0x1p+0"],["0x1p+0","0x1.8p+2","0x1.cp+2"],["0x1p+0","0x1p+2","0x1.4p+2"]]})",
     "miss", "hit", Mismatch::misclassified},
    {"ray-plane+barycentric-3d/double",
     R"({"kind":"ray-triangle","ray":{"direction":["-0x1.8p+1","0x1p+2","0x1.fffffffffffffp+1"],"origin":["0x1p+2","-0x0p+0","0x1p+0"]},"triangle":[["0x1p+0","-0x1p+2","-0x1p+0"],["0x1p+0","0x1.8p+2","0x1.cp+2"],["0x1p+0","0x1p+2","0x1.4p+2"]]})",
     "miss", "hit", Mismatch::misclassified},
    // the origin is 6 ulps off the plane, outside the triangle; t rounds to -0
    {"moller-trumbore/double",
     R"({"kind":"ray-triangle","ray":{"direction":["-0x1p+2","-0x1p+1","0x1p+1"],"origin":["-0x1.ffffffffffffap-4","0x1p+2","0x1.38p+2"]},"triangle":[["-0x1.8p+3","0x1p+2","0x0p+0"],["-0x1p+0","0x1p+2","0x1p+2"],["0x0p+0","0x1p+2","0x1.4p+2"]]})",
     "origin-on-plane:outside", "hit", Mismatch::misclassified},
    {"woop-watertight/double",
     R"({"kind":"ray-triangle","ray":{"direction":["0x1p+0","0x1.c000000000001p+2","0x0p+0"],"origin":["0x1p+1","-0x1.2p+5","0x1p+0"]},"triangle":[["0x1.6p+3","0x0p+0","0x1.cp+2"],["0x1.cp+2","-0x1p+1","-0x1p+0"],["0x1p+3","0x1.8p+2","0x1p+0"]]})",
     "miss", "hit", Mismatch::misclassified},
    // the origin is exactly on edge 0 and in the plane (t = 0): the shear rounds it off
    {"woop-watertight/double",
     R"({"kind":"ray-triangle","ray":{"direction":["0x1.8p+2","0x0p+0","-0x1.4p+2"],"origin":["-0x1.dp+2","-0x1.44p+2","0x0p+0"]},"triangle":[["-0x1p+3","-0x1.8p+2","0x0p+0"],["-0x1p+2","-0x1p+0","0x0p+0"],["-0x1p+2","-0x1p+1","0x0p+0"]]})",
     "origin-on-plane:edge(0)", "miss", Mismatch::boundary_policy},
    // lambda_3 is exactly -1027/2^...: outside by a hair, answered exactly 0
    {"barycentric-cramer/double",
     R"({"kind":"barycentric","query":["-0x1p-2","-0x1.0000000000001p-2"],"triangle":[["0x1p+0","0x1p+0"],["-0x1p+2","-0x1p+2"],["0x1p+0","0x1p+1"]]})",
     "outside", "lambda", Mismatch::false_boundary},
    // a shear moves a point 1 ulp outside onto the edge
    {"affine+barycentric-3d/double",
     R"({"kind":"affine-barycentric","query":["-0x1.0000000000001p+0","0x1.7p+2","-0x1p+1"],"transform":[["0x1p+0","0x1.8p+0","0x0p+0","0x0p+0"],["0x0p+0","0x1p+0","0x0p+0","0x0p+0"],["0x0p+0","0x0p+0","0x1p+0","0x0p+0"]],"triangle":[["-0x1p+1","0x1p+2","-0x1p+1"],["0x1p+1","0x1.6p+3","-0x1p+1"],["0x1p+0","0x1p+1","-0x1p+1"]]})",
     "outside", "lambda", Mismatch::affine_flip},
};

BOOST_AUTO_TEST_CASE(documented_failures) {
  for (const Documented& d : kDocumented) {
    const Impl& i = named_impl(d.impl);
    const Case c = parse(d.case_json);
    const Truth t = cgal_truth(c);
    BOOST_TEST(truth_difference(t, gmp_truth(c)) == "", d.impl);
    BOOST_TEST(location_name(t, i.fill_rule) == d.exact, d.impl);
    BOOST_TEST(answer(i, c) == d.got, d.impl);
    Scratch s;
    const Mismatches m = compare(i, c, t, run_impl(i, c, s), CompareOptions{1e300});
    BOOST_TEST(has(m, d.expected_class), d.impl << ": " << fmt::format("{}", fmt::join(mismatch_names(m), ",")));
  }
}

BOOST_AUTO_TEST_CASE(ulp_grid_near_an_edge) {
  // After Kettner et al., "Classroom examples of robustness problems": the
  // points p = (0.5, 0.5) + (i, j) * 2^-53 around the line y = x, here an
  // edge of the triangle (-24,-24), (24,24), (24,-24). Above the line is
  // outside, below inside; the half-space test's rounded orientation errs.
  Case c;
  c.kind = Kind::point_in_triangle;
  c.polygon2 = {{-24, -24}, {24, 24}, {24, -24}};
  int wrong = 0, points = 0;
  std::string first;
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      c.query2 = {0.5 + i * 0x1p-53, 0.5 + j * 0x1p-53};
      const Truth t = cgal_truth(c);
      if (exact_side(t, FillRule::evenodd) == Side::boundary) continue;
      ++points;
      Scratch s;
      if (run_impl(named_impl("halfspace-convex/double"), c, s).side != exact_side(t, FillRule::evenodd) && !wrong++)
        first = case_to_json(c).dump() + " exact " + location_name(t, FillRule::evenodd);
    }
  BOOST_TEST(points == 64 * 64 - 64);  // the diagonal i == j is on the edge
  BOOST_TEST(wrong > 0, "the grid shows no failure");
  BOOST_TEST_MESSAGE("ulp grid: " << wrong << " of " << points << " strict points misclassified, e.g. " << first);
}

// Two rings beyond float range: in the float lane every angle is NaN and each
// ring's winding rounds to LONG_MIN; their sum must not overflow (UBSan in CI)
BOOST_AUTO_TEST_CASE(multipolygon_winding_of_nan_rings_is_an_answer) {
  Case c;
  c.kind = Kind::point_in_multipolygon;
  c.polygon2 = {{0, 0}, {1e300, 0}, {0, 1e300}, {0, 0}, {-1e300, 0}, {0, -1e300}};
  c.ring_start = {0, 3, 6};
  c.query2 = {1, 1};
  Scratch s;
  int asked = 0;
  for (const Impl& impl : registered_impls())
    if (impl.available && applies(impl, c.kind)) {
      const Side side = run_impl(impl, c, s).side;
      BOOST_TEST((side == Side::inside || side == Side::outside || side == Side::boundary), impl.name);
      ++asked;
    }
  BOOST_TEST(asked >= 8);
}

BOOST_AUTO_TEST_SUITE_END()
