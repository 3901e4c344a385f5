// The C++ API (<polyaudit/audit.h>) as a user's program calls it: twice in
// one process with the same plugin (each call registers its own plugins and
// removes them), a bad request refused as the command line refuses it and
// named by its field, and a file-size limit
// that fails the run's output instead of killing the program.
#include "polyaudit/audit.h"

#include <sys/resource.h>

#include <boost/test/unit_test.hpp>
#include <csignal>
#include <filesystem>
#include <string>

#include "impl/registry.h"

namespace polyaudit::testing {
namespace {

namespace fs = std::filesystem;

/// A plugin with a planted bug (wrong from 2^40 on), in a short audit.
AuditRequest planted_huge_audit() {
  AuditRequest rq;
  rq.plugins = {std::string(POLYAUDIT_TEST_PLUGINS) + ":planted_huge"};
  rq.executable = POLYAUDIT_EXE;
  rq.cases = 3000;
  rq.seed = 7;
  rq.jobs = 1;
  rq.minimize = false;
  return rq;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(pipeline)

BOOST_AUTO_TEST_CASE(a_program_audits_the_same_plugin_twice) {
  const std::size_t before = registered_impls().size();
  const AuditReport first = audit(planted_huge_audit());
  BOOST_TEST_REQUIRE(int(first.status) == int(AuditReport::Status::ok), first.error);
  BOOST_TEST(registered_impls().size() == before, "the call removes the plugins it registered");
  const AuditReport second = audit(planted_huge_audit());
  BOOST_TEST_REQUIRE(int(second.status) == int(AuditReport::Status::ok), second.error);
  BOOST_TEST_REQUIRE(first.targets.size() == 1u, "the plugin alone, once");
  BOOST_TEST_REQUIRE(second.targets.size() == 1u);
  BOOST_TEST(first.targets[0].implementation == second.targets[0].implementation);
  BOOST_TEST(first.mismatches > 0u, "the planted bug is found");
  BOOST_TEST(second.mismatches == first.mismatches, "the same seed finds the same");
  BOOST_TEST(second.buckets.size() == first.buckets.size());
  BOOST_TEST(first.exit_code() == 1);
}

BOOST_AUTO_TEST_CASE(two_shards_audit_what_one_run_audits) {
  const AuditReport whole = audit(planted_huge_audit());
  std::uint64_t cases = 0, mismatches = 0;
  for (std::uint32_t k = 0; k < 2; ++k) {
    AuditRequest rq = planted_huge_audit();
    rq.shard = k, rq.shards = 2;
    const AuditReport part = audit(rq);
    BOOST_TEST_REQUIRE(int(part.status) == int(AuditReport::Status::ok), part.error);
    BOOST_TEST(part.cases < whole.cases, "a shard runs a share");
    cases += part.cases, mismatches += part.mismatches;
  }
  BOOST_TEST(cases == whole.cases);
  BOOST_TEST(mismatches == whole.mismatches);
}

BOOST_AUTO_TEST_CASE(a_bad_request_is_refused_as_the_command_line_refuses_it) {
  struct Bad {
    void (*spoil)(AuditRequest*);
    const char* field;  ///< the member the error names
    const char* what;   ///< and what it says
  };
  const Bad bad[] = {
      {[](AuditRequest* r) { r->policy = "sideways"; }, "AuditRequest::policy", "sideways"},
      {[](AuditRequest* r) { r->test = "point-in-torus"; }, "AuditRequest::test", "point-in-torus"},
      {[](AuditRequest* r) { r->test = "point-in-polygon", r->max_t_ulps = 4; }, "AuditRequest::max_t_ulps",
       "ray kinds"},
      {[](AuditRequest* r) { r->plugins.clear(), r->policy = "closed"; }, "AuditRequest's scalar, policy",
       "give plugins too"},
      {[](AuditRequest* r) { r->shard = 2, r->shards = 2; }, "AuditRequest::shard", "0 <= K < N"},
  };
  for (const Bad& b : bad) {
    AuditRequest rq = planted_huge_audit();
    b.spoil(&rq);
    const AuditReport r = audit(rq);
    BOOST_TEST(int(r.status) == int(AuditReport::Status::input_error), b.field);
    BOOST_TEST(r.error.find(b.field) != std::string::npos, r.error);
    BOOST_TEST(r.error.find(b.what) != std::string::npos, r.error);
    BOOST_TEST(r.exit_code() == 2);
  }
}

BOOST_AUTO_TEST_CASE(a_file_size_limit_fails_the_output_and_spares_the_program) {
  const fs::path dir = fs::temp_directory_path() / ("polyaudit-api-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  AuditRequest rq = planted_huge_audit();
  rq.log = (dir / "log.jsonl").string();
  rq.log_all = true;  // a record per case: far past the limit below
  // The default disposition kills the process: as in a user's program
  const auto disposition = std::signal(SIGXFSZ, SIG_DFL);
  rlimit before{};
  ::getrlimit(RLIMIT_FSIZE, &before);
  rlimit small = before;
  small.rlim_cur = 4096;
  ::setrlimit(RLIMIT_FSIZE, &small);
  const AuditReport r = audit(rq);
  ::setrlimit(RLIMIT_FSIZE, &before);
  std::signal(SIGXFSZ, disposition);
  // Reached only if SIGXFSZ did not kill this process
  BOOST_TEST(int(r.status) == int(AuditReport::Status::output_error), r.error);
  BOOST_TEST(r.error.find("log.jsonl") != std::string::npos, r.error);
  sigset_t pending;
  sigpending(&pending);
  BOOST_TEST(!sigismember(&pending, SIGXFSZ), "no SIGXFSZ is left pending");
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace polyaudit::testing
