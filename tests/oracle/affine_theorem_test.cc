// The lecture's theorem, checked exactly: an affine map preserves barycentric
// coordinates, lambda(f(P); f(A), f(B), f(C)) = lambda(P; A, B, C).
#include <boost/test/unit_test.hpp>

#include "generate/generators.h"
#include "oracle/oracle.h"

using namespace polyaudit;

namespace {

/// The planar version of a case: everything in z = 0, the map acting on the plane.
Case planar(Case c) {
  for (Point3& p : c.polygon3) p.z = 0;
  c.query3.z = 0;
  c.transform.m[0][2] = c.transform.m[1][2] = 0;
  c.transform.m[2] = {0, 0, 1, 0};
  return c;
}

struct Tally {
  int checked = 0, singular = 0;
};

void check(const Case& c, Tally& tally) {
  const Truth a = cgal_truth(c), b = gmp_truth(c);
  BOOST_TEST(truth_difference(a, b) == "");
  if (a.triangle_degenerate) return;
  BOOST_TEST(!has(a.degeneracy, Degeneracy::non_planar), "the generator keeps P in the triangle's plane");
  if (a.image_degenerate) {  // a singular map (or an image collapsed by it): no lambda
    ++tally.singular;
    BOOST_TEST((a.image_lambda == std::array<mpq_class, 3>{}));
    return;
  }
  ++tally.checked;
  BOOST_TEST((a.image_lambda == a.lambda), "theorem fails?");
}

}  // namespace

BOOST_AUTO_TEST_SUITE(oracle)

BOOST_AUTO_TEST_CASE(affine_maps_preserve_barycentric_coordinates) {
  Tally in3d, in2d;
  for (std::uint64_t i = 0; i < 7500; ++i) {
    const Case c = generate(Kind::affine_barycentric, 77, i).value;
    check(c, in3d);
    check(planar(c), in2d);
  }
  BOOST_TEST_MESSAGE("theorem: " << in3d.checked << " 3D and " << in2d.checked << " 2D cases exact; "
                                 << in3d.singular + in2d.singular << " singular maps reported degenerate");
  BOOST_TEST(in3d.checked + in2d.checked >= 10000);
  BOOST_TEST(in3d.singular > 0);
}

BOOST_AUTO_TEST_CASE(singular_maps_report_a_degenerate_image) {
  Case c;
  c.kind = Kind::affine_barycentric;
  c.polygon3 = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}};
  c.query3 = {1, 1, 0};
  // projects out z: singular, though this triangle's image is a fine triangle
  c.transform.m = {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 0, 0}}};
  const Truth t = cgal_truth(c);
  BOOST_TEST(t.image_degenerate);
  BOOST_TEST(location_name(t, FillRule::evenodd) == "inside");  // the untransformed truth stands
  BOOST_TEST(truth_difference(t, gmp_truth(c)) == "");
}

BOOST_AUTO_TEST_SUITE_END()
