// Each mismatch class is produced by a deliberately broken implementation,
// and absent for an exact implementation built on the oracle.
#include <boost/test/unit_test.hpp>

#include <bit>
#include <cfloat>
#include <cmath>

#include "campaign/campaign.h"
#include "check/test_impls.h"
#include "generate/generators.h"
#include "geom/numerics.h"
#include "kinds/kind_module.h"
#include "oracle/lazy_truth.h"
#include "test_print.h"

using namespace polyaudit;
using namespace polyaudit::testing;

namespace {

const std::vector<Kind> kPointKinds{Kind::point_in_polygon, Kind::point_in_convex_polygon, Kind::point_in_triangle};

/// Mismatches per class after `cases` cases per kind of `impl`.
CampaignResult audit(const Impl& impl, std::uint64_t cases = 1024) {
  std::vector<Target> targets;
  for (Kind k : impl.kinds) targets.push_back({&impl, k});
  CampaignOptions opt;
  opt.seed = 3;
  opt.cases = cases;
  opt.jobs = 2;
  return run_campaign(targets, opt, nullptr, nullptr);
}

std::uint64_t count(const CampaignResult& r, Mismatch m) {
  std::uint64_t n = 0;
  for (const TargetStats& s : r.stats)
    for (std::size_t c = 0; c < std::size(kAllMismatches); ++c)
      if (kAllMismatches[c] == m) n += s.by_class[c];
  return n;
}

std::uint64_t total(const CampaignResult& r) {
  std::uint64_t n = 0;
  for (const TargetStats& s : r.stats) n += s.mismatches;
  return n;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(check)

BOOST_AUTO_TEST_CASE(exact_implementations_have_no_mismatch) {
  Impl point = make_impl("exact-point", kPointKinds, Policy::reports_boundary);
  point.point = exact_point;
  Impl ray = make_impl("exact-ray", {Kind::ray_triangle, Kind::ray_polygon}, Policy::reports_boundary);
  ray.ray = exact_ray;
  ray.t_range = RayRange{0, true};  // exact_hit's default range: t = 0 is a hit
  Impl bary = make_impl("exact-lambda", {Kind::barycentric}, Policy::closed);
  bary.barycentric = exact_lambda;
  Impl affine = make_impl("exact-affine", {Kind::affine_barycentric}, Policy::closed);
  affine.affine_barycentric = exact_affine_lambda;
  for (const Impl* i : {&point, &ray, &bary, &affine}) {
    const CampaignResult r = audit(*i);
    BOOST_TEST(total(r) == 0u, i->name);
    BOOST_TEST(r.oracle_disagreements == 0u);
    BOOST_TEST(r.stats[0].cases == 1024u);
  }
}

BOOST_AUTO_TEST_CASE(each_class_comes_from_its_broken_implementation) {
  struct Broken {
    Impl impl;
    Mismatch expected;
  };
  std::vector<Broken> broken;
  auto add_point = [&](const char* n, PointTestFn f, Policy p, Mismatch m) {
    Impl i = make_impl(n, kPointKinds, p);
    i.point = f;
    broken.push_back({i, m});
  };
  add_point("crossing-both-ends", crossing_both_ends, Policy::any, Mismatch::misclassified);
  add_point("boundary-on-vertex-rows", boundary_on_vertex_rows, Policy::reports_boundary, Mismatch::false_boundary);
  add_point("open-labelled-closed", open_point, Policy::closed, Mismatch::boundary_policy);
  add_point("closed-labelled-half-open", closed_point, Policy::half_open, Mismatch::partition);
  add_point("order-dependent", order_dependent, Policy::reports_boundary, Mismatch::inconsistent);
  add_point("out-of-range", out_of_range, Policy::any, Mismatch::invalid_answer);
  Impl ray = make_impl("open-ray-labelled-closed", {Kind::ray_triangle}, Policy::closed);
  ray.ray = open_ray;
  broken.push_back({ray, Mismatch::watertight});
  Impl off = make_impl("lambda-off", {Kind::barycentric}, Policy::closed);
  off.barycentric = lambda_off;
  broken.push_back({off, Mismatch::barycentric_error});
  Impl nan = make_impl("lambda-nan", {Kind::barycentric}, Policy::closed);
  nan.barycentric = lambda_nan;
  broken.push_back({nan, Mismatch::invalid_answer});
  Impl flip = make_impl("affine-sign-lost", {Kind::affine_barycentric}, Policy::closed);
  flip.affine_barycentric = affine_sign_lost;
  broken.push_back({flip, Mismatch::affine_flip});
  for (const Broken& b : broken) {
    const CampaignResult r = audit(b.impl);
    BOOST_TEST(count(r, b.expected) > 0u, b.impl.name << " should show " << name(b.expected));
    BOOST_TEST(r.oracle_disagreements == 0u);
  }
}

BOOST_AUTO_TEST_CASE(policies_judge_boundary_answers) {
  BOOST_TEST(boundary_answer_allowed(Policy::closed, Side::inside));
  BOOST_TEST(!boundary_answer_allowed(Policy::closed, Side::outside));
  BOOST_TEST(boundary_answer_allowed(Policy::open, Side::outside));
  BOOST_TEST(!boundary_answer_allowed(Policy::open, Side::inside));
  BOOST_TEST(boundary_answer_allowed(Policy::reports_boundary, Side::boundary));
  BOOST_TEST(!boundary_answer_allowed(Policy::reports_boundary, Side::inside));
  BOOST_TEST(boundary_answer_allowed(Policy::any, Side::outside));
}

BOOST_AUTO_TEST_CASE(barycentric_ulps_are_normwise) {
  Truth exact;
  exact.lambda = {mpq_class(1, 2), mpq_class(1, 4), mpq_class(1, 4)};
  BarycentricAnswer got{false, {0.5, 0.25, 0.25}};
  BOOST_TEST(barycentric_error_ulps(exact, got, Lane::float64) == 0.0);
  got.lambda[2] = std::nextafter(0.25, 1.0);  // 2^-54 off; the unit is ulp(1/2) = 2^-53
  BOOST_TEST(barycentric_error_ulps(exact, got, Lane::float64) == 0.5);
  BOOST_TEST(barycentric_error_ulps(exact, got, Lane::float32) < 1e-8);
}

/// The definition ulp() computes from the bits: 2^(e - p) for |x| in
/// [2^(e-1), 2^e), and the subnormal spacing at and below the least normal.
double ulp_by_definition(double x, bool in_float) {
  const int digits = in_float ? 24 : 53, min_exp = in_float ? -126 : -1022;
  int e = min_exp + 1;
  if (x != 0) std::frexp(std::fabs(x), &e);
  return std::ldexp(1.0, std::max(e - 1, min_exp) - digits + 1);
}

BOOST_AUTO_TEST_CASE(ulp_from_the_bits_is_the_definition) {
  std::vector<double> xs{0.0,
                         -0.0,
                         1.0,
                         -1.0,
                         0x1p-1022,
                         0x1p-1074,
                         0x1.fffffffffffffp-1023,
                         DBL_MAX,
                         FLT_MAX,
                         0x1p-126,
                         0x1.fffffep-127,
                         0x1p-149,
                         0x1p-150,
                         3.0,
                         0.1};
  std::uint64_t state = 0x9e3779b97f4a7c15;
  for (int i = 0; i < 100000; ++i) {  // random bit patterns: every binade, both signs
    state = state * 6364136223846793005 + 1442695040888963407;
    const double x = std::bit_cast<double>(state);
    if (std::isfinite(x)) xs.push_back(x);
  }
  for (double x : xs)
    for (bool in_float : {false, true})
      BOOST_TEST_REQUIRE(ulp(x, in_float) == ulp_by_definition(x, in_float), std::hexfloat << x << " " << in_float);
}

BOOST_AUTO_TEST_SUITE_END()

namespace {

/// The pipeline's transform stage, rounded in double.
Point3 rounded_transform(const Affine3& f, Point3 p) {
  double r[3];
  for (int i = 0; i < 3; ++i) r[i] = f.m[i][0] * p.x + f.m[i][1] * p.y + f.m[i][2] * p.z + f.m[i][3];
  return {r[0], r[1], r[2]};
}

/// Transform rounded in double, then the exact lambda of what it produced.
BarycentricAnswer exact_after_rounding(const Polygon3& tri, Point3 q, const Affine3& f, Scratch&) {
  Case image;
  image.kind = Kind::affine_barycentric;
  for (Point3 v : tri) image.polygon3.push_back(rounded_transform(f, v));
  image.query3 = rounded_transform(f, q);
  const Truth t = cgal_truth(image);
  if (t.triangle_degenerate) return {true, {}};
  return {false, {t.lambda[0].get_d(), t.lambda[1].get_d(), t.lambda[2].get_d()}};
}

}  // namespace

BOOST_AUTO_TEST_SUITE(check)

BOOST_AUTO_TEST_CASE(flips_are_attributed_to_their_cause) {
  // An exact inside test after a rounded transform: every flip is the transform's
  Impl exact_test = make_impl("exact-test-after-rounding", {Kind::affine_barycentric}, Policy::closed);
  exact_test.affine_barycentric = exact_after_rounding;
  exact_test.affine_transform = rounded_transform;
  const CampaignResult r = [&] {
    CampaignOptions opt;
    opt.seed = 4;
    opt.cases = 4096;
    return run_campaign({{&exact_test, Kind::affine_barycentric}}, opt, nullptr, nullptr);
  }();
  const FamilyStats& all = r.stats[0].families[kFamilySlots - 1];
  BOOST_TEST(all.flips_transform > 0u);
  BOOST_TEST(all.flips_inside_test == 0u);
  // An exact transform (powers of two) before the lecture's test: every flip is the test's
  const Impl& lecture = *find_impl("affine+barycentric-3d/double");
  int flips = 0;
  Scratch s;
  for (std::uint64_t i = 0; i < 4000; ++i) {
    Case c = generate(Kind::affine_barycentric, 4, i).value;
    c.transform = Affine3{};
    c.transform.m[0][0] = 2, c.transform.m[1][1] = 0.25, c.transform.m[2][2] = -8;
    const Truth t = cgal_truth(c);
    if (!has(compare(lecture, c, t, run_impl(lecture, c, s), CompareOptions{1e300}), Mismatch::affine_flip)) continue;
    ++flips;
    BOOST_TEST((flip_cause(lecture, c, t) == FlipCause::inside_test), "index " << i);
  }
  BOOST_TEST_MESSAGE("flips under an exact transform: " << flips);
  BOOST_TEST(flips > 0);
}

// The spawn check on hand-made spawn cases: face 0 (z = 0) is left from just
// behind it, a thin layer (face 1, z = 2^-20) lies beyond, and a far face
// (face 2, z = 3) behind that. Whatever the implementation's t range, the
// nearest hit is the layer: face 0 again is self-hit, a miss or the far face
// skipped-surface. The same case as a primary ray has face 0 as its nearest.
BOOST_AUTO_TEST_CASE(spawn_cases_judge_self_hits_and_skipped_surfaces) {
  Case c;
  c.kind = Kind::ray_mesh;
  c.polygon3 = {{0, 0, 0},       {4, 0, 0}, {0, 4, 0}, {0, 0, 0x1p-20}, {4, 0, 0x1p-20},
                {0, 4, 0x1p-20}, {0, 0, 3}, {4, 0, 3}, {0, 4, 3}};
  c.faces = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}};
  c.ray = {{1, 1, -0x1p-60}, {0, 0, 1}};
  c.spawn_face = 0;
  Impl impl = make_impl("mesh", {Kind::ray_mesh}, Policy::closed);
  impl.t_range = RayRange{0.001, false};  // an epsilon past the layer: not the spawn check's range
  const KindModule& m = kind_module(Kind::ray_mesh);
  const auto judge = [&](const Case& k, Hit hit, double t, std::int64_t face) {
    ImplAnswer a;
    a.ray = {hit, t, 0, face};
    return m.compare(impl, k, cgal_truth(k), a, CompareOptions{});
  };
  const auto only = [](Mismatch x) { return Mismatches(x); };
  BOOST_TEST(judge(c, Hit::hit, 0x1p-60, 0) == only(Mismatch::self_hit));
  BOOST_TEST(judge(c, Hit::hit, 0x1p-20 + 0x1p-60, 1) == 0u);
  BOOST_TEST(judge(c, Hit::miss, 0, -1) == only(Mismatch::skipped_surface));
  BOOST_TEST(judge(c, Hit::hit, 3, 2) == only(Mismatch::skipped_surface));
  BOOST_TEST(judge(c, Hit::hit, 2, 1) == only(Mismatch::t_error));
  Case primary = c;
  primary.spawn_face = -1;
  impl.t_range = RayRange{0, false};
  BOOST_TEST(judge(primary, Hit::hit, 0x1p-60, 0) == 0u);
  BOOST_TEST(judge(primary, Hit::hit, 3, 2) == only(Mismatch::wrong_face));
  // The lazy truth agrees where it decides, and never decides a farther face
  QuickTruth q;
  if (m.quick_truth(c, q)) {
    ImplAnswer a;
    a.ray = {Hit::hit, 0x1p-60, 0, 0};
    BOOST_TEST(m.compare_quick(impl, c, q, a, CompareOptions{}).value_or(0) == only(Mismatch::self_hit));
    a.ray = {Hit::hit, 3, 0, 2};
    BOOST_TEST(!m.compare_quick(impl, c, q, a, CompareOptions{}).has_value());
  }
}

BOOST_AUTO_TEST_SUITE_END()
