#pragma once
// polyaudit's C++ API: run an audit from your own program and get its report
// as a value. Installed with the package (find_package(polyaudit CONFIG);
// link polyaudit::polyaudit). It includes nothing but the standard library.
//
//   polyaudit::AuditRequest rq;
//   rq.plugins = {"build/libmine.so"};
//   rq.cases = 20000;
//   const polyaudit::AuditReport r = polyaudit::audit(rq);
//   for (const polyaudit::AuditBucket& b : r.buckets) std::cout << b.label << '\n';
//
// The request holds the options of `polyaudit audit` (README, "Command
// line"), under the same names; the report holds what its JSON report does.
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#ifndef POLYAUDIT_API
#define POLYAUDIT_API __attribute__((visibility("default")))
#endif

namespace polyaudit {

struct AuditRequest {
  /// --impl: built-ins (and plugins) by glob; none: every built-in, or the plugins alone when there are plugins
  std::vector<std::string> implementations;
  std::string test;  ///< --test: one kind ("point-in-polygon", ...); empty: every kind
  /// --plugin LIB[:SYMBOL][=NAME]: users' code through the C ABI of <polyaudit/plugin.h>
  std::vector<std::string> plugins;
  /// The conventions of plugins without a descriptor, or overriding theirs; empty: the descriptors'
  std::string scalar, policy, fill_rule, domain;
  std::optional<double> t_min, t_max;
  std::optional<bool> t_min_inclusive;
  bool spawn_face = false;    ///< --spawn-face: a ray-mesh plugin has the spawn signature (plugin.h)
  int timeout_ms = 1000;      ///< --timeout-ms, per plugin call
  long plugin_memory_mb = 0;  ///< --plugin-memory: each plugin child's address space in MiB (0: no limit)
  /// The polyaudit executable that serves plugin calls in child processes:
  /// the installed one (polyaudit::polyaudit defines POLYAUDIT_EXECUTABLE_PATH);
  /// empty: the current executable.
#ifdef POLYAUDIT_EXECUTABLE_PATH
  std::string executable = POLYAUDIT_EXECUTABLE_PATH;
#else
  std::string executable;
#endif

  std::uint64_t seed = 1;                 ///< --seed
  std::uint64_t cases = 0;                ///< --cases per kind and lane; 0: by time
  double seconds = 30;                    ///< --seconds, the whole run's budget when cases is 0
  int jobs = 0;                           ///< --jobs; 0: every core
  bool uniform = false;                   ///< --uniform: the baseline generator
  std::uint32_t shard = 0, shards = 1;    ///< `fuzz --shard K/N`: this run's share of the cases
  double max_ulps = -1, max_t_ulps = -1;  ///< --max-ulps, --max-t-ulps; < 0: the defaults

  bool minimize = true;                              ///< false: --no-minimize
  double minimize_seconds = 2;                       ///< --minimize-seconds per witness
  std::string log;                                   ///< --log FILE.jsonl
  bool log_all = false;                              ///< --log-all
  bool log_each_signature_once = false;              ///< a log record per signature (as `fuzz` logs)
  std::size_t log_examples = 8;                      ///< --log-examples: records kept per bucket
  std::string baseline;                              ///< --baseline REPORT.json: which bugs are new
  std::string report, markdown, sarif, junit, html;  ///< --report, --markdown, --sarif, --junit, --html
  /// --range LO..HI (e.g. "2^-20..2^20"): a report filter, not a domain. Every case still runs and is
  /// judged; a finding with a non-zero coordinate outside LO <= |x| <= HI is counted, not reported
  std::string range;
};

/// One verified finding: every double as a hexfloat (exact), in JSON text.
struct AuditFinding {
  std::string token;      ///< the replay token (`polyaudit eval --token`)
  std::string signature;  ///< stable across runs and machines
  std::vector<std::string> classes;
  std::string case_json;      ///< the case, as polyaudit's case files hold it
  std::string expected_json;  ///< the exact answer, with its location
  std::string got_json;       ///< the implementation's answer
  bool minimized = false;     ///< case_json is the minimizer's output
};

/// A bucket: one root cause, as polyaudit tells them apart.
struct AuditBucket {
  std::string id, label;  ///< a stable id; classes, location class, magnitude band
  std::string implementation, test;
  std::uint64_t count = 0;  ///< findings in it
  bool is_new = false;      ///< absent from the baseline (with AuditRequest::baseline)
  AuditFinding witness;     ///< its smallest finding
};

/// One implementation audited on one kind.
struct AuditTarget {
  std::string implementation, test, lane, policy;
  std::uint64_t cases = 0, mismatches = 0;
  std::map<std::string, std::uint64_t> by_class;  ///< every mismatch class with its count (zeros too)
};

struct AuditReport {
  enum class Status {
    ok,                   ///< ran; mismatches() says whether anything was found
    input_error,          ///< a bad request or input file (error names it); nothing written
    output_error,         ///< an output could not be written (error says what is safe)
    oracle_disagreement,  ///< the two exact oracles differ: an internal error
    host_error,           ///< plugin children could not be run: an internal error
  };
  Status status = Status::ok;
  std::string error;
  std::vector<AuditTarget> targets;
  std::vector<AuditBucket> buckets;  ///< every target's, largest first within a target
  std::uint64_t cases = 0, mismatches = 0, oracle_disagreements = 0;
  double seconds = 0;
  bool has_baseline = false;  ///< then only new buckets count as found
  /// The exit code `polyaudit audit` gives: 0 nothing found (nothing new, with a baseline), 1 mismatches (new
  /// buckets), 2 input error, 3 internal error.
  POLYAUDIT_API int exit_code() const;
};

/// Runs one audit, as `polyaudit audit` does with the same options. A
/// program may call it again, with the same plugins or others: each call
/// registers its own plugins and removes them when it returns. While it runs
/// SIGXFSZ is blocked in the calling thread (and the run's threads), so a
/// file-size limit fails a write (Status::output_error) instead of killing
/// the program. Calls must not overlap (one audit at a time per process).
POLYAUDIT_API AuditReport audit(const AuditRequest& request);

}  // namespace polyaudit
