// LogMerge, the library call behind `polyaudit merge`: counts add up over
// logs, each signature is kept once, a bucket keeps its examples' limit, a
// killed log's buckets have no known count, and overlapping logs are refused.
#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "report/merge.h"

namespace polyaudit::testing {
namespace {

/// A log file in the test's temporary folder, with `text` as its content.
std::string log_file(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "polyaudit-merge-test";
  std::filesystem::create_directories(dir);
  std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string finding(const std::string& token, const std::string& signature, const std::string& bucket) {
  return R"({"token":")" + token + R"(","signature":")" + signature + R"(","bucket":")" + bucket + "\"}\n";
}
std::string count(const std::string& bucket, int n) {
  return R"({"record":"bucket-count","implementation":"x","bucket":")" + bucket + R"(","count":)" + std::to_string(n) +
         "}\n";
}

}  // namespace

BOOST_AUTO_TEST_SUITE(report_formats)

BOOST_AUTO_TEST_CASE(merging_logs_adds_counts_and_keeps_each_signature_once) {
  // Shard 1: bucket b1 counted 5 (its last count record), b2 counted 1; shard 2: b1 counted 7
  const std::string a =
      log_file("a.jsonl", finding("1:0:k", "s1", "b1") + finding("1:1:k", "s2", "b1") + count("b1", 2) +
                              count("b1", 5) + finding("1:2:k", "s3", "b2") + count("b2", 1));
  const std::string b = log_file("b.jsonl", finding("1:9:k", "s1", "b1") + finding("1:8:k", "s4", "b1") +
                                                finding("1:7:k", "s5", "b1") + count("b1", 7));
  LogMerge m(2);
  std::string err, notice;
  BOOST_TEST_REQUIRE(m.add(a, &err, &notice), err);
  BOOST_TEST_REQUIRE(m.add(b, &err, &notice), err);
  BOOST_TEST(notice.empty());
  BOOST_TEST(m.records() == 6u);
  BOOST_TEST(m.signatures() == 5u);
  BOOST_TEST(m.kept() == 3u);  // b1 keeps 2 examples (s1, s2), b2 keeps s3
  const nlohmann::json s = m.summary()["buckets"];
  BOOST_TEST_REQUIRE(s.size() == 2u);
  BOOST_TEST(s[0]["bucket"] == "b1");
  BOOST_TEST(s[0]["count"] == 12);
  BOOST_TEST(s[0]["examples"] == 2);
  BOOST_TEST(s[1]["count"] == 1);
  BOOST_TEST(m.text().find(R"("count":12)") != std::string::npos);

  // The same log twice overlaps: refused, naming the line and the other log
  LogMerge twice;
  BOOST_TEST(twice.add(a, &err, &notice));
  BOOST_TEST(!twice.add(log_file("copy.jsonl", finding("1:0:k", "s1", "b1")), &err, &notice));
  BOOST_TEST(err.find("copy.jsonl:1: the same record as in") != std::string::npos, err);

  // A killed log: findings, no count record, a partial last line
  LogMerge killed;
  BOOST_TEST(killed.add(log_file("killed.jsonl", finding("2:0:k", "s9", "b9") + R"({"token":"2:1)"), &err, &notice));
  BOOST_TEST(notice.find("dropped a partial last record") != std::string::npos, notice);
  BOOST_TEST(killed.summary()["buckets"][0]["count_known"] == false);
  BOOST_TEST(killed.text().find("bucket-count") == std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace polyaudit::testing
