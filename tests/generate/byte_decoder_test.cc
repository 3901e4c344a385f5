// The fuzzers' byte decoder: total, and exact on the seeds it encodes.
#include <boost/test/unit_test.hpp>

#include "cases/case_json.h"
#include "generate/byte_decoder.h"
#include "generate/generators.h"
#include "generate/rng.h"

using namespace polyaudit;

BOOST_AUTO_TEST_SUITE(generators)

BOOST_AUTO_TEST_CASE(encoded_cases_decode_bit_for_bit) {
  for (Kind k : all_kinds())
    for (std::uint64_t i = 0; i < 300; ++i) {
      const Case c = generate(k, 13, i).value;
      if (!is_triangle_kind(k) && (is_planar_kind(k) ? c.polygon2.size() : c.polygon3.size()) > 128) continue;
      const auto bytes = encode_case(c);
      BOOST_TEST(bitwise_equal(decode_case(k, bytes.data(), bytes.size()), c), case_to_json(c).dump());
    }
}

BOOST_AUTO_TEST_CASE(any_bytes_decode_to_a_valid_case) {
  Rng rng(1, 2);
  for (int t = 0; t < 2000; ++t) {
    std::vector<std::uint8_t> bytes(rng.below(200));
    for (auto& b : bytes) b = std::uint8_t(rng.below(256));
    for (Kind k : all_kinds()) {
      const Case c = decode_case(k, bytes.data(), bytes.size());
      // valid input: it survives the strict reader
      std::vector<LocatedCase> back;
      std::string err;
      BOOST_TEST(parse_case_text(case_to_json(c).dump(), "decoded", &back, &err), err);
    }
  }
  // opcodes: a copy makes a query coincide with a vertex; a nudge moves it one ulp
  const std::uint8_t on_vertex[] = {0, 64 + 1, 64 + 2, 64 + 5, 64 + 2, 64 + 1, 64 + 7, 128 + 0, 128 + 1};
  Case c = decode_case(Kind::point_in_polygon, on_vertex, sizeof on_vertex);
  BOOST_TEST(c.query2.x == c.polygon2[0].x);
  BOOST_TEST(c.query2.y == c.polygon2[0].y);
  const std::uint8_t nudged[] = {0, 64, 64, 64 + 4, 64, 64, 64 + 4, 64 + 1, 224, 1};
  c = decode_case(Kind::point_in_polygon, nudged, sizeof nudged);
  BOOST_TEST(c.query2.y == std::nextafter(1.0, 2.0));
}

BOOST_AUTO_TEST_SUITE_END()
