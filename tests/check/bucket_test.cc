// Buckets: the location class and magnitude band of a finding, its traits,
// and an id that depends on the key alone, never on the case.
#include <boost/test/unit_test.hpp>

#include "campaign/campaign.h"
#include "check/bucket.h"
#include "oracle/oracle.h"
#include "test_print.h"

namespace polyaudit::testing {
namespace {

Case triangle_case(Point2 q, double scale = 1) {
  Case c;
  c.kind = Kind::point_in_polygon;
  c.polygon2 = {{0, 0}, {4 * scale, 0}, {0, 4 * scale}};
  c.query2 = q;
  return c;
}

BucketKey key_of(const Impl& impl, const Case& c) { return bucket_key(impl, c, cgal_truth(c), Mismatches(1)); }

}  // namespace

BOOST_AUTO_TEST_SUITE(check)

BOOST_AUTO_TEST_CASE(bucket_location_class_is_exact_on_and_ulp_near) {
  const Impl& impl = *find_impl("crossing-parity/double");
  BOOST_TEST(key_of(impl, triangle_case({0, 0})).location == LocationClass::on_vertex);
  BOOST_TEST(key_of(impl, triangle_case({2, 0})).location == LocationClass::on_edge);
  BOOST_TEST(key_of(impl, triangle_case({1, 1})).location == LocationClass::strict);
  // 100 ulps of 2 above the edge y = 0 is near it; 1000 ulps is not
  const double ulp2 = std::nextafter(2.0, 3.0) - 2.0;
  BOOST_TEST(key_of(impl, triangle_case({2, 100 * ulp2})).location == LocationClass::near_edge);
  BOOST_TEST(key_of(impl, triangle_case({2, 1000 * ulp2})).location == LocationClass::strict);
  // near the hypotenuse x + y = 4 (not axis-aligned: the exact orientation decides)
  BOOST_TEST(key_of(impl, triangle_case({2 + 64 * ulp2, 2})).location == LocationClass::near_edge);
  BOOST_TEST(key_of(impl, triangle_case({std::nextafter(4.0, 5.0), 0})).location == LocationClass::near_vertex);
  // in the float lane an ulp is 2^29 times larger: 1000 double ulps are within one float ulp
  const Impl& f32 = *find_impl("crossing-parity/float");
  BOOST_TEST(key_of(f32, triangle_case({2, 1000 * ulp2})).location == LocationClass::near_edge);
}

BOOST_AUTO_TEST_CASE(bucket_magnitude_band_in_the_lanes_precision) {
  const Impl& impl = *find_impl("crossing-parity/double");
  const Impl& f32 = *find_impl("crossing-parity/float");
  BOOST_TEST(key_of(impl, triangle_case({1, 1})).band == MagnitudeBand::normal);
  BOOST_TEST(key_of(impl, triangle_case({0x1p41, 0x1p41}, 0x1p41)).band == MagnitudeBand::huge);
  BOOST_TEST(key_of(impl, triangle_case({0x1p600, 0x1p600}, 0x1p600)).band == MagnitudeBand::overflowing);
  BOOST_TEST(key_of(impl, triangle_case({0x1p-600, 0x1p-600}, 0x1p-600)).band == MagnitudeBand::tiny);
  BOOST_TEST(key_of(impl, triangle_case({0x1p-1060, 0x1p-1060}, 0x1p-1060)).band == MagnitudeBand::subnormal);
  // 2^30 is normal in double, huge in float; 2^-130 is subnormal in float
  BOOST_TEST(key_of(impl, triangle_case({0x1p30, 0x1p30}, 0x1p30)).band == MagnitudeBand::normal);
  BOOST_TEST(key_of(f32, triangle_case({0x1p30, 0x1p30}, 0x1p30)).band == MagnitudeBand::huge);
  BOOST_TEST(key_of(f32, triangle_case({1, 1})).band == MagnitudeBand::normal);
  Case sub = triangle_case({1, 1});
  sub.polygon2[0] = {0x1p-130, 0};
  BOOST_TEST(key_of(f32, sub).band == MagnitudeBand::subnormal);
}

BOOST_AUTO_TEST_CASE(bucket_traits_read_off_the_case) {
  Case c = triangle_case({1, 1});
  BOOST_TEST(case_traits(c, cgal_truth(c)) == Traits(0));
  std::swap(c.polygon2[1], c.polygon2[2]);  // clockwise
  BOOST_TEST(case_traits(c, cgal_truth(c)) == Traits(Trait::clockwise));
  c.query2.x = -0.0;
  BOOST_TEST(trait_names(case_traits(c, cgal_truth(c))) == (std::vector<std::string>{"clockwise", "signed-zero"}));
}

BOOST_AUTO_TEST_CASE(bucket_id_depends_on_the_key_not_the_case) {
  const Impl& impl = *find_impl("crossing-parity/double");
  const Case a = triangle_case({1, 1}), b = triangle_case({0.5, 2.25});
  BOOST_TEST(key_of(impl, a) == key_of(impl, b));
  BOOST_TEST(bucket_id(impl, Kind::point_in_polygon, key_of(impl, a)) ==
             bucket_id(impl, Kind::point_in_polygon, key_of(impl, b)));
  BucketKey other = key_of(impl, a);
  other.band = MagnitudeBand::huge;
  BOOST_TEST(bucket_id(impl, Kind::point_in_polygon, other) !=
             bucket_id(impl, Kind::point_in_polygon, key_of(impl, a)));
  BOOST_TEST(bucket_id(*find_impl("crossing-parity/float"), Kind::point_in_polygon, key_of(impl, a)) !=
             bucket_id(impl, Kind::point_in_polygon, key_of(impl, a)));
}

BOOST_AUTO_TEST_CASE(bucket_label_names_what_every_and_most_findings_had) {
  BucketKey k{Mismatches(Mismatch::misclassified), LocationClass::strict, MagnitudeBand::normal};
  Prevalence p;
  for (int i = 0; i < 10; ++i) p.add(Shared{0, Traits(Trait::clockwise) | (i < 9 ? Traits(Trait::signed_zero) : 0), 0});
  BOOST_TEST(bucket_label(k, p.at_least(1.0), p.at_least(kMostlyShare)) ==
             "misclassified strict normal; always: clockwise; mostly: signed-zero");
  BOOST_TEST(bucket_label(k, {}, {}) == "misclassified strict normal");
}

BOOST_AUTO_TEST_CASE(buckets_merge_the_same_in_any_order) {
  Finding f1, f2, f3;
  f1.index = 5, f2.index = 2, f3.index = 9;
  f1.value = triangle_case({1, 1}), f2.value = triangle_case({1, 1}, 3), f3.value = triangle_case({0.5, 0.5});
  for (Finding* f : {&f1, &f2, &f3}) f->bucket.assign(16, 'b'), f->seconds = double(f->index);
  Bucket x, y, z;
  add_to_bucket(x, f1), add_to_bucket(x, f2), add_to_bucket(x, f3);
  add_to_bucket(y, f3), add_to_bucket(z, f2), add_to_bucket(z, f1);
  merge_bucket(y, z);
  for (const Bucket* b : {&x, &y}) {
    BOOST_TEST(b->count == 3u);
    BOOST_TEST(b->first_index == 2u);
    BOOST_TEST(b->witness.index == 5u);  // the smallest: fewest significant bits, then the earliest
    BOOST_TEST(b->examples.size() == 3u);
    BOOST_TEST(b->examples.front().index == 2u);
  }
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace polyaudit::testing
