// Corpus files: round trip, and bad content refused naming file and field.
#include <cstdio>
#include <fstream>

#include <boost/test/unit_test.hpp>

#include "cases/case_json.h"
#include "corpus/corpus.h"

using namespace polyaudit;

namespace {

std::string error_of(const std::string& text) {
  const std::string path = "corpus_test_entry.json";
  {
    std::ofstream out(path);
    out << text;
  }
  CorpusEntry e;
  std::string err;
  const bool ok = read_entry_file(path, &e, &err);
  std::remove(path.c_str());
  return ok ? "" : err;
}

Case square_query() {
  Case c;
  c.kind = Kind::point_in_polygon;
  c.polygon2 = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  c.query2 = {4, 2};
  return c;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(corpus_files)

BOOST_AUTO_TEST_CASE(entries_round_trip_and_replay_clean) {
  const CorpusEntry e = make_entry(square_query(), {}, "");
  BOOST_TEST(e.signature.size() == 16u);
  BOOST_TEST(e.expected["evenodd"]["location"] == "on-edge(1)");
  BOOST_TEST(e.answers.contains("crossing-parity/double"));
  CorpusEntry back;
  std::string err;
  BOOST_TEST_REQUIRE(entry_from_json(entry_to_json(e), &back, &err), err);
  BOOST_TEST(bitwise_equal(back.value, e.value));
  BOOST_TEST(replay_entry(back).empty());
  // a recorded answer that is not what the build gives is a difference
  back.answers["crossing-parity/double"] = {{"side", "inside"}};
  back.answers["no-such-impl/double"] = {{"side", "inside"}};
  const auto diff = replay_entry(back);
  BOOST_TEST_REQUIRE(diff.size() == 2u);
  BOOST_TEST(diff[0].field == "answers.crossing-parity/double");
  BOOST_TEST(diff[1].received == "(no such implementation)");
}

BOOST_AUTO_TEST_CASE(bad_entries_name_file_and_field) {
  const std::string c = case_to_json(square_query()).dump();
  BOOST_TEST(error_of("{").rfind("corpus_test_entry.json:1: invalid JSON", 0) == 0);
  BOOST_TEST(error_of("[]") == "corpus_test_entry.json:1: field '(entry)': expected an object, got array");
  BOOST_TEST(error_of(R"({"case":)" + c + R"(,"expected":{},"answers":{}})") ==
             "corpus_test_entry.json:1: field 'signature': missing");
  BOOST_TEST(error_of(R"({"signature":"ab","case":)" + c + R"(,"expected":{},"answers":{}})") ==
             "corpus_test_entry.json:1: field 'expected': expected an object with 'evenodd' and 'nonzero'");
  BOOST_TEST(
      error_of(R"({"signature":"ab","case":)" + c + R"(,"expected":{"evenodd":{},"nonzero":{}},"answers":{"x":1}})") ==
      "corpus_test_entry.json:1: field 'answers.x': expected an answer object");
  BOOST_TEST(error_of(R"({"signature":"ab","case":{"kind":"point-in-polygon"},"expected":{},"answers":{}})") ==
             "corpus_test_entry.json:1: field 'case': field 'polygon': missing");
  BOOST_TEST(error_of(R"({"signature":"ab","kind":"ray-polygon","case":)" + c +
                      R"(,"expected":{"evenodd":{},"nonzero":{}},"answers":{}})") ==
             "corpus_test_entry.json:1: field 'kind': does not match the case's kind");
  // A plugin's contract is input: malformed, it is an error, never a "difference"
  const std::string head = R"({"signature":"ab","case":)" + c + R"(,"expected":{"evenodd":{},"nonzero":{}},)";
  BOOST_TEST(error_of(head + R"("answers":{"plugin:p":{"side":"inside"}},"contracts":{"plugin:p":5}})") ==
             "corpus_test_entry.json:1: field 'contracts.plugin:p': expected an object, got number");
  BOOST_TEST(error_of(head + R"("answers":{"plugin:p":{"side":"inside"}},"contracts":{"plugin:p":{"kind":)"
                             R"("point-in-polygon","scalar":"double","policy":"sideways"}}})") ==
             "corpus_test_entry.json:1: field 'contracts.plugin:p.policy': unknown policy \"sideways\"");
  BOOST_TEST(error_of(head + R"("answers":{},"contracts":{"plugin:p":{"kind":"point-in-polygon","scalar":)"
                             R"("double","policy":"closed"}}})") ==
             "corpus_test_entry.json:1: field 'answers.plugin:p': missing: the entry records its contract");
  // A whole, valid entry in a file not named after its signature
  BOOST_TEST(error_of(head + R"("answers":{}})") ==
             "corpus_test_entry.json:1: field 'signature': 'ab' does not match the file's name");
}

BOOST_AUTO_TEST_SUITE_END()
