// Bugs from hand-made buckets: bands and places merge, echoes fold by the
// buckets their findings point to, extreme bands alone are a range limit,
// and the ranking.
#include <boost/test/unit_test.hpp>

#include "check/bucket.h"
#include "impl/registry.h"
#include "report/bugs.h"

using namespace polyaudit;

namespace {

/// A bucket of `count` findings with this key, added to s under its id.
Bucket& add_bucket(const Target& t, TargetStats& s, Mismatches classes, LocationClass location, MagnitudeBand band,
                   std::uint64_t count, std::uint64_t first) {
  const BucketKey key{classes, location, band};
  const std::string id = bucket_id(*t.impl, t.kind, key);
  Bucket& b = s.buckets[id];
  b.id = id, b.key = key, b.count = count, b.first_index = first;
  b.witness.value.kind = t.kind;
  return b;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(report_formats)

BOOST_AUTO_TEST_CASE(buckets_fold_into_ranked_bugs) {
  Impl impl;
  impl.name = impl.algorithm = "hand-made";
  impl.kinds = {Kind::point_in_polygon};
  const Target t{&impl, Kind::point_in_polygon};
  TargetStats s;
  const auto wrong = Mismatches(Mismatch::misclassified), echo = Mismatches(Mismatch::inconsistent);
  add_bucket(t, s, wrong, LocationClass::near_edge, MagnitudeBand::normal, 40, 7);
  const Bucket& huge = add_bucket(t, s, wrong, LocationClass::near_edge, MagnitudeBand::huge, 10, 3);
  add_bucket(t, s, wrong, LocationClass::strict, MagnitudeBand::overflowing, 500, 1);
  add_bucket(t, s, wrong, LocationClass::near_vertex, MagnitudeBand::normal, 5, 2);
  // 12 inconsistencies, 7 of them echoing the huge near-edge bucket: folded into the near-edge bug
  Bucket& folded = add_bucket(t, s, echo, LocationClass::near_edge, MagnitudeBand::normal, 12, 4);
  folded.echo_of[huge.id] = 7;
  // 9 inconsistencies, 4 echoing: under half, a bug of its own
  Bucket& alone = add_bucket(t, s, echo, LocationClass::near_vertex, MagnitudeBand::normal, 9, 5);
  alone.echo_of[huge.id] = 4;
  // t-errors of two location classes: a wrong value, one bug wherever it lies
  add_bucket(t, s, Mismatches(Mismatch::t_error), LocationClass::strict, MagnitudeBand::normal, 2, 8);
  add_bucket(t, s, Mismatches(Mismatch::t_error), LocationClass::on_edge, MagnitudeBand::huge, 1, 9);
  // On the boundary, each location class is a place of its own
  add_bucket(t, s, wrong, LocationClass::on_vertex, MagnitudeBand::normal, 3, 10);
  const std::vector<Bug> bugs = target_bugs(t, s);
  BOOST_TEST_REQUIRE(bugs.size() == 5u);
  // Ranked: normal-band bugs by their normal-band findings, the range limit
  // last. Near-edge and near-vertex are one place; strict, whose findings all
  // overflow, is a range limit
  BOOST_TEST(bugs[0].count == 55u);
  BOOST_TEST((bugs[0].place == "near-boundary" && bugs[0].classes == wrong));
  BOOST_TEST(bugs[0].buckets.size() == 3u);
  BOOST_TEST(bugs[0].locations.at(LocationClass::near_edge) == 50u);
  BOOST_TEST(bugs[0].locations.at(LocationClass::near_vertex) == 5u);
  BOOST_TEST(bugs[0].bands.at(MagnitudeBand::normal) == 45u);
  BOOST_TEST(bugs[0].bands.at(MagnitudeBand::huge) == 10u);
  BOOST_TEST(bugs[0].echo_count == 12u);
  BOOST_TEST(bugs[0].first_index == 2u);
  BOOST_TEST((bugs[0].witness->key.band == MagnitudeBand::normal));  // the most realistic band's largest
  BOOST_TEST((bugs[0].witness->key.location == LocationClass::near_edge));
  BOOST_TEST((bugs[1].classes == echo && bugs[1].count == 9u));
  // Equal counts: the one with more normal-band findings first (3 against 2)
  BOOST_TEST((bugs[2].place == "on-vertex" && bugs[2].count == 3u));
  BOOST_TEST((bugs[3].place == "anywhere" && bugs[3].count == 3u && bugs[3].locations.size() == 2u));
  BOOST_TEST(bugs[4].range_limit);
  BOOST_TEST(bugs[4].count == 500u);
  BOOST_TEST(bugs[4].label().find("range limit: misclassified strict") == 0u);
  BOOST_TEST(bugs[4].label().find("2^510") != std::string::npos);
  // Ids depend on neither the bands nor the location classes: the bug's id stays without its huge bucket,
  // and without its near-vertex one
  const std::string id = bugs[0].id, huge_id = huge.id;
  s.buckets.erase(huge_id);
  BOOST_TEST(target_bugs(t, s).front().id == id);
  s.buckets.erase(bucket_id(impl, t.kind, BucketKey{wrong, LocationClass::near_vertex, MagnitudeBand::normal}));
  BOOST_TEST(target_bugs(t, s).front().id == id);
}

BOOST_AUTO_TEST_SUITE_END()
