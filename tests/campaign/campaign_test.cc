// Campaigns: deterministic, sharded into disjoint parts that cover everything,
// and their logs and reports carry the fixed fields.
#include <cstdio>
#include <fstream>
#include <set>

#include <fmt/format.h>
#include <unistd.h>
#include <boost/test/unit_test.hpp>
#include <filesystem>

#include "campaign/campaign.h"
#include "campaign/ulp_histogram.h"
#include "check/compare.h"
#include "check/test_impls.h"
#include "generate/generators.h"
#include "io/text_file.h"
#include "oracle/oracle.h"
#include "report/jsonl.h"
#include "report/report.h"

using namespace polyaudit;
using namespace polyaudit::testing;

namespace {

struct Run {
  CampaignResult result;
  std::set<std::pair<std::uint64_t, std::string>> findings;  // (index, source)
  std::vector<nlohmann::json> records;
};

Run run(const std::vector<Target>& targets, std::uint32_t shard, std::uint32_t shards, int jobs,
        std::uint64_t cases = 1000) {
  CampaignOptions opt;
  opt.seed = 11;
  opt.cases = cases;
  opt.jobs = jobs;
  opt.shard = shard;
  opt.shards = shards;
  Run r;
  r.result = run_campaign(
      targets, opt,
      [&](const Finding& f, const Target& t) {
        r.findings.insert({f.index, std::string(name(f.source))});
        r.records.push_back(finding_record(f, t));
      },
      nullptr);
  return r;
}

const Impl& crossing() { return *find_impl("crossing-parity/double"); }

}  // namespace

BOOST_AUTO_TEST_SUITE(campaign)

BOOST_AUTO_TEST_CASE(shards_are_disjoint_and_cover_everything) {
  const std::vector<Target> targets{{&crossing(), Kind::point_in_polygon}};
  const Run whole = run(targets, 0, 1, 2);
  BOOST_TEST_REQUIRE(!whole.findings.empty());
  std::set<std::pair<std::uint64_t, std::string>> together;
  std::uint64_t cases = 0;
  for (std::uint32_t k = 0; k < 3; ++k) {
    const Run part = run(targets, k, 3, 1);
    cases += part.result.stats[0].cases;
    for (const auto& f : part.findings) BOOST_TEST(together.insert(f).second, "index " << f.first << " in two shards");
  }
  BOOST_TEST(cases == whole.result.stats[0].cases);
  BOOST_TEST((together == whole.findings));
}

BOOST_AUTO_TEST_CASE(same_seed_same_findings) {
  const std::vector<Target> targets = select_targets({"*/double"}, {Kind::point_in_triangle});
  const Run a = run(targets, 0, 1, 2, 512), b = run(targets, 0, 1, 1, 512);
  BOOST_TEST((a.findings == b.findings));
  for (std::size_t t = 0; t < targets.size(); ++t)
    BOOST_TEST(a.result.stats[t].mismatches == b.result.stats[t].mismatches);
}

BOOST_AUTO_TEST_CASE(log_records_and_report_have_the_fixed_fields) {
  const std::vector<Target> targets{{&crossing(), Kind::point_in_polygon},
                                    {find_impl("woop-watertight/float"), Kind::ray_triangle}};
  const Run r = run(targets, 0, 1, 2);
  BOOST_TEST_REQUIRE(!r.records.empty());
  for (const auto& rec : r.records) {
    for (const char* field : {"seed", "index", "implementation", "lane", "kind", "policy", "classes", "degeneracy",
                              "case", "expected", "got", "token", "signature"})
      BOOST_TEST(rec.contains(field), field);
    // every double in the case is a hexfloat string
    const std::string text = rec["case"].dump();
    BOOST_TEST(text.find("0x") != std::string::npos);
  }
  CampaignOptions opt;
  opt.seed = 11;
  const nlohmann::json rep = report_json(targets, r.result, opt);
  for (const char* field : {"tool", "version", "build", "seed", "results", "oracle_disagreements"})
    BOOST_TEST(rep.contains(field), field);
  BOOST_TEST(rep["oracle_disagreements"] == 0);
  for (const char* field : {"compiler", "flags", "lanes"}) BOOST_TEST(rep["build"].contains(field), field);
  for (const auto& res : rep["results"])
    for (const char* field : {"impl", "test", "policy", "fill_rule", "cases", "seconds", "mismatches", "by_class",
                              "by_degeneracy", "first_mismatch_seconds", "witnesses"})
      BOOST_TEST(res.contains(field), field);
  const auto& w = rep["results"][0]["witnesses"][0];
  for (const char* field : {"class", "degeneracy", "case", "expected", "got"}) BOOST_TEST(w.contains(field), field);
}

// The report's text, its entries built and written on every core, is the DOM's dump(1) but for the
// command's running time
BOOST_AUTO_TEST_CASE(report_text_written_in_parallel_is_the_dom_s_dump) {
  const std::vector<Target> targets{{&crossing(), Kind::point_in_polygon},
                                    {find_impl("woop-watertight/float"), Kind::ray_triangle},
                                    {find_impl("moller-trumbore/double"), Kind::ray_triangle}};
  Run r = run(targets, 0, 1, 2);
  CampaignOptions opt;
  opt.seed = 11;
  const auto without_time = [](std::string text) {
    const std::size_t at = text.find("\n \"seconds\": ");
    BOOST_TEST_REQUIRE(at != std::string::npos);
    return text.erase(at, text.find('\n', at + 1) - at);
  };
  const std::string text = report_json_text(targets, r.result, opt);
  const std::string dom = report_json(targets, r.result, opt).dump(1) + "\n";
  BOOST_TEST(nlohmann::json::parse(text)["results"].size() == 3);
  BOOST_TEST(without_time(text) == without_time(dom));
  // No target: an empty array
  const std::string none = report_json_text({}, CampaignResult{}, opt);
  BOOST_TEST(nlohmann::json::parse(none)["results"].empty());
  BOOST_TEST(without_time(none) == without_time(report_json({}, CampaignResult{}, opt).dump(1) + "\n"));
}

BOOST_AUTO_TEST_CASE(jsonl_log_is_flushed_per_record) {
  const std::string path = "campaign_test_log.jsonl";
  std::string err;
  {
    JsonlLog log;
    BOOST_TEST_REQUIRE(log.open(path, true, &err), err);
    BOOST_TEST(log.write({{"a", 1}}));
    // readable before the log is closed: nothing waits in a buffer
    std::ifstream in(path);
    std::string line;
    BOOST_TEST(std::getline(in, line).good());
    BOOST_TEST(line == R"({"a":1})");
  }
  std::remove(path.c_str());
}

BOOST_AUTO_TEST_CASE(jsonl_reader_drops_only_a_partial_last_line) {
  const std::string path = "campaign_test_partial.jsonl";
  std::string err;
  auto write = [&](const std::string& text) { std::ofstream(path, std::ios::binary) << text; };
  JsonRecords c;
  // a killed writer: two records, then a prefix of the third
  write("{\"a\":1}\n\n{\"a\":2}\n{\"a\":");
  BOOST_TEST_REQUIRE(read_jsonl(path, &c, &err), err);
  BOOST_TEST(c.records.size() == 2u);
  BOOST_TEST(c.records[1].line == 3);
  BOOST_TEST(c.partial_line == 4);
  BOOST_TEST(c.partial_bytes == 5u);
  BOOST_TEST(partial_line_notice(path, c) ==
             "campaign_test_partial.jsonl:4: dropped a partial last record (5 bytes, no newline: its writer was "
             "killed mid-record)");
  // cut, then appended to: every line is a whole record again
  BOOST_TEST_REQUIRE(drop_partial_line(path, c, &err), err);
  {
    JsonlLog log;
    BOOST_TEST_REQUIRE(log.open(path, false, &err), err);
    BOOST_TEST(log.write({{"a", 3}}));
  }
  BOOST_TEST_REQUIRE(read_jsonl(path, &c, &err), err);
  BOOST_TEST(c.records.size() == 3u);
  BOOST_TEST(c.partial_bytes == 0u);
  BOOST_TEST(c.records[2].value["a"] == 3);
  // a whole record without its newline is kept, and appending does not glue onto it
  write("{\"a\":1}");
  {
    JsonlLog log;
    BOOST_TEST_REQUIRE(log.open(path, false, &err), err);
    BOOST_TEST(log.write({{"a", 2}}));
  }
  BOOST_TEST_REQUIRE(read_jsonl(path, &c, &err), err);
  BOOST_TEST(c.records.size() == 2u);
  // damage anywhere but the end is an error, with the line
  write("{\"a\":1}\n{\"a\":\n{\"a\":3}\n");
  BOOST_TEST(!read_jsonl(path, &c, &err));
  BOOST_TEST(err.find("campaign_test_partial.jsonl:2: not a JSON object") == 0, err);
  std::remove(path.c_str());
}

BOOST_AUTO_TEST_CASE(atomic_writes_leave_no_temp_file) {
  namespace fs = std::filesystem;
  std::string err;
  const fs::path dir = fs::temp_directory_path() / fmt::format("polyaudit-atomic-{}", ::getpid());
  fs::create_directories(dir);
  const std::string target = (dir / "report.json").string();
  // A symlink planted where a fixed temporary name would be is never written through
  { std::ofstream(dir / "victim") << "precious"; }
  fs::create_symlink(dir / "victim", dir / "report.json.tmp");
  BOOST_TEST_REQUIRE(write_file_atomically(target, "{}\n", &err), err);
  std::string victim, report;
  BOOST_TEST_REQUIRE(read_text_file((dir / "victim").string(), &victim, &err), err);
  BOOST_TEST_REQUIRE(read_text_file(target, &report, &err), err);
  BOOST_TEST(victim == "precious");
  BOOST_TEST(report == "{}\n");
  // Only the three files: no temporary left behind
  BOOST_TEST(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 3);
  // Not a regular file: refused, the device untouched
  BOOST_TEST(!write_file_atomically("/dev/null", "{}", &err));
  BOOST_TEST(err.find("/dev/null: is not a regular file (a character device)") == 0, err);
  BOOST_TEST(!write_file_atomically("/nonexistent/dir/report.json", "{}", &err));
  BOOST_TEST(err.find("/nonexistent/dir/report.json: cannot write") == 0, err);
  fs::remove_all(dir);
}

// The affine drift tables add an error known only within bounds when every
// error there would land alike: one bin (a sixteenth of an octave) and not
// above the maximum so far. Then the table is what the exact error makes it.
BOOST_AUTO_TEST_CASE(an_error_within_bounds_is_added_only_where_every_error_there_lands_alike) {
  UlpHistogram h;
  BOOST_TEST(!h.adds_alike(1.0, 1.0));  // empty: the maximum is not known
  h.add(4.0);
  BOOST_TEST(h.adds_alike(1.0, 1.01));   // within one bin, below the maximum
  BOOST_TEST(!h.adds_alike(1.0, 1.1));   // across a bin's edge (2^(1/16) = 1.044)
  BOOST_TEST(!h.adds_alike(3.99, 4.1));  // above the maximum: it would move
  BOOST_TEST(h.adds_alike(4.0, 4.0));
  BOOST_TEST(!h.adds_alike(-1.0, 1.0));
  h.add(1.0);
  BOOST_TEST(h.max() == 4.0);
}

// And the campaign's drift tables with that rule are those of the full
// truth: here, against each case's error from the full truth alone.
BOOST_AUTO_TEST_CASE(the_affine_drift_tables_are_those_of_the_full_truth) {
  const std::vector<Target> targets = select_targets({"affine+barycentric-3d/double"}, {Kind::affine_barycentric});
  BOOST_TEST_REQUIRE(targets.size() == 1u);
  const Impl& impl = *targets.front().impl;
  for (bool uniform : {true, false}) {
    CampaignOptions opt;
    opt.seed = 3, opt.cases = 3000, opt.jobs = 1, opt.uniform_inputs = uniform;
    const CampaignResult r = run_campaign(targets, opt, nullptr, nullptr);
    UlpHistogram exact;  // every case's error from the full truth
    std::uint64_t failed = 0;
    Scratch scratch;
    for (std::uint64_t i = 0; i < opt.cases; ++i) {
      const Generated g = generate(Kind::affine_barycentric, opt.seed, i, GenOptions{false, uniform});
      const ImplAnswer got = run_impl(impl, g.value, scratch);
      if (!answered(got)) continue;
      const Truth t = cgal_truth(g.value);
      if (t.triangle_degenerate || t.image_degenerate) continue;
      const double err = barycentric_error_ulps(t, got.bary, impl.lane);
      if (std::isfinite(err))
        exact.add(err);
      else
        ++failed;
    }
    const FamilyStats& all = r.stats.front().families.back();  // the slot of every case
    BOOST_TEST(all.ulps.count() == exact.count());
    BOOST_TEST(all.failed == failed);
    BOOST_TEST(all.ulps.max() == exact.max());
    for (double q : {0.1, 0.5, 0.9, 0.99}) BOOST_TEST(all.ulps.quantile(q) == exact.quantile(q), "quantile " << q);
  }
}

BOOST_AUTO_TEST_SUITE_END()
