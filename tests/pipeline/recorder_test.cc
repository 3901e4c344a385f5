// The recorder on its own: what it logs and counts, and what it does when
// a write fails (a file-size limit: the failing sink). The first failure
// stops the run, the log keeps only complete records, nothing is written
// after it, and the message names the file, what is safe and how to go on.
#include <sys/resource.h>

#include <boost/test/unit_test.hpp>
#include <csignal>
#include <filesystem>
#include <map>

#include "impl/registry.h"
#include "io/text_file.h"
#include "pipeline/recorder.h"

namespace polyaudit::testing {
namespace {

namespace fs = std::filesystem;

/// Real findings: a short campaign of one built-in with many buckets.
struct Findings {
  std::vector<Target> targets{{find_impl("crossing-parity/double"), Kind::point_in_polygon}};
  CampaignOptions opt;
  std::vector<Finding> all;
  Findings() {
    opt.cases = 3000;
    opt.seed = 5;
    run_campaign(
        targets, opt, [&](const Finding& f, const Target&) { all.push_back(f); }, nullptr);
  }
};

const Findings& findings() {
  static const Findings f;
  return f;
}

/// A fresh directory, removed afterwards.
struct TempDir {
  fs::path path = fs::temp_directory_path() / fs::path("polyaudit-recorder-" + std::to_string(::getpid()));
  TempDir() { fs::remove_all(path), fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

/// Writes to regular files fail beyond `bytes` (EFBIG) while it lives.
struct FileSizeLimit {
  rlimit old{};
  explicit FileSizeLimit(rlim_t bytes) {
    std::signal(SIGXFSZ, SIG_IGN);
    ::getrlimit(RLIMIT_FSIZE, &old);
    rlimit lim = old;
    lim.rlim_cur = bytes;
    ::setrlimit(RLIMIT_FSIZE, &lim);
  }
  ~FileSizeLimit() { ::setrlimit(RLIMIT_FSIZE, &old); }
};

/// Every line of the file a complete JSON object.
std::vector<nlohmann::json> records(const fs::path& p) {
  JsonRecords r;
  std::string err;
  BOOST_REQUIRE_MESSAGE(read_jsonl(p.string(), &r, &err), err);
  BOOST_TEST(r.partial_bytes == 0u);
  std::vector<nlohmann::json> out;
  for (const JsonRecord& x : r.records) out.push_back(x.value);
  return out;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(pipeline)

BOOST_AUTO_TEST_CASE(recorder_logs_a_few_per_bucket_and_counts_every_finding) {
  const Findings& in = findings();
  BOOST_REQUIRE(in.all.size() > 50u);
  TempDir dir;
  RunRequest rq;
  rq.log = (dir.path / "log.jsonl").string();
  rq.log_examples = 2;
  Recorder rec(rq, in.opt, nlohmann::json::object(), CheckpointState{});
  std::string err;
  BOOST_REQUIRE_MESSAGE(rec.open(RunEvents{}, &err), err);
  std::map<std::string, std::uint64_t> expected;
  std::uint64_t heard = 0;
  RunEvents ev;
  ev.on_finding = [&](const Finding&, const Target&) { ++heard; };
  for (const Finding& f : in.all) rec.on_finding(f, in.targets[f.target], ev), ++expected[f.bucket];
  rec.finish(~std::uint64_t(0), {});
  BOOST_TEST(!rec.failed());
  BOOST_TEST(heard == in.all.size());
  std::map<std::string, std::uint64_t> logged, counted;
  for (const nlohmann::json& r : records(dir.path / "log.jsonl")) {
    if (r.value("record", "") == "bucket-count") {
      counted[r["bucket"]] = r["count"].get<std::uint64_t>();
      BOOST_TEST(r["examples"].get<std::uint64_t>() == logged[r["bucket"]]);
      BOOST_TEST(r["implementation"] == "crossing-parity/double");
      BOOST_TEST(!r["bucket_label"].get<std::string>().empty());
    } else {
      ++logged[r["bucket"]];
    }
  }
  BOOST_TEST((counted == expected));  // every finding counted, in its bucket
  for (const auto& [bucket, n] : logged) BOOST_TEST(n <= 2u, bucket);
}

BOOST_AUTO_TEST_CASE(a_failed_log_write_stops_the_recorder_with_a_message) {
  const Findings& in = findings();
  TempDir dir;
  const fs::path log = dir.path / "log.jsonl";
  RunRequest rq;
  rq.log = log.string();
  rq.log_all = true;
  Recorder rec(rq, in.opt, nlohmann::json::object(), CheckpointState{});
  std::string err;
  BOOST_REQUIRE_MESSAGE(rec.open(RunEvents{}, &err), err);
  {
    FileSizeLimit limit(6000);  // a few records fit, then the "disk" is full
    for (const Finding& f : in.all) rec.on_finding(f, in.targets[f.target], RunEvents{});
  }
  BOOST_TEST(rec.failed());
  BOOST_TEST(rec.error().find(log.string() + ": write failed") == 0u, rec.error());
  BOOST_TEST(rec.error().find("complete records") != std::string::npos, rec.error());
  BOOST_TEST(rec.error().find("run the command again") != std::string::npos, rec.error());
  const std::vector<nlohmann::json> kept = records(log);  // complete records only
  BOOST_TEST(!kept.empty());
  BOOST_TEST(kept.size() < in.all.size());
  BOOST_TEST(rec.error().find(std::to_string(kept.size()) + " complete records") != std::string::npos, rec.error());
  // Nothing after the failure: no more findings, no counts
  const auto size = fs::file_size(log);
  rec.on_finding(in.all.front(), in.targets[0], RunEvents{});
  rec.finish(~std::uint64_t(0), {});
  BOOST_TEST(fs::file_size(log) == size);
}

BOOST_AUTO_TEST_CASE(a_failed_checkpoint_write_says_a_resume_starts_over) {
  const Findings& in = findings();
  TempDir dir;
  RunRequest rq;
  rq.checkpoint = (dir.path / "run.checkpoint").string();
  Recorder rec(rq, in.opt, nlohmann::json::object(), CheckpointState{});
  std::string err;
  BOOST_REQUIRE_MESSAGE(rec.open(RunEvents{}, &err), err);
  for (const Finding& f : in.all) rec.on_finding(f, in.targets[f.target], RunEvents{});
  {
    FileSizeLimit limit(16);  // no checkpoint fits
    Progress p;
    p.blocks_committed = 1, p.seconds = 1;
    rec.on_progress(p);
  }
  BOOST_TEST(rec.failed());
  BOOST_TEST(rec.error().find(rq.checkpoint + ": write failed") == 0u, rec.error());
  BOOST_TEST(rec.error().find("was not written yet (a resume starts from the beginning)") != std::string::npos,
             rec.error());
  BOOST_TEST(rec.error().find("--resume") != std::string::npos, rec.error());
  BOOST_TEST(!fs::exists(rq.checkpoint));  // no torn checkpoint left behind
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace polyaudit::testing
