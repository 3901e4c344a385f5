// The C++ API (include/polyaudit/audit.h): the request as the command
// line's (pipeline/request.h), one run_audit, and the report read off the
// same JSON `--report` writes.
#include "polyaudit/audit.h"

#include <csignal>
#include <ctime>

#include "kinds/builtin.h"
#include "pipeline/request.h"
#include "report/report.h"

namespace polyaudit {
namespace {

using nlohmann::json;

AuditFinding finding_of(const json& record) {
  AuditFinding f;
  f.token = record.value("token", "");
  f.signature = record.value("signature", "");
  f.classes = record.value("classes", std::vector<std::string>{});
  if (f.classes.empty() && record.contains("class")) f.classes = {record.value("class", "")};
  f.case_json = record.contains("case") ? record["case"].dump() : "";
  f.expected_json = record.contains("expected") ? record["expected"].dump() : "";
  f.got_json = record.contains("got") ? record["got"].dump() : "";
  f.minimized = record.value("minimized", false);
  return f;
}

AuditReport::Status status_of(RunStatus s) {
  switch (s) {
    case RunStatus::ok: return AuditReport::Status::ok;
    case RunStatus::input_error: return AuditReport::Status::input_error;
    case RunStatus::output_error: return AuditReport::Status::output_error;
    case RunStatus::oracle_disagreement: return AuditReport::Status::oracle_disagreement;
    case RunStatus::host_error: return AuditReport::Status::host_error;
  }
  return AuditReport::Status::host_error;
}

/// The report's values, from the JSON report of the same run.
void read_report(const json& j, AuditReport* out) {
  out->oracle_disagreements = j.value("oracle_disagreements", std::uint64_t(0));
  out->seconds = j.value("seconds", 0.0);
  for (const json& r : j["results"]) {
    AuditTarget t;
    t.implementation = r.value("impl", ""), t.test = r.value("test", "");
    t.lane = r.value("lane", ""), t.policy = r.value("policy", "");
    t.cases = r.value("cases", std::uint64_t(0)), t.mismatches = r.value("mismatches", std::uint64_t(0));
    for (const auto& [c, n] : r["by_class"].items()) t.by_class[c] = n.get<std::uint64_t>();
    out->cases += t.cases, out->mismatches += t.mismatches;
    for (const json& b : r.value("buckets", json::array())) {
      AuditBucket bucket;
      bucket.id = b.value("id", ""), bucket.label = b.value("label", "");
      bucket.implementation = t.implementation, bucket.test = t.test;
      bucket.count = b.value("count", std::uint64_t(0));
      bucket.is_new = b.value("baseline", "") == "new";
      if (b.contains("witness")) bucket.witness = finding_of(b["witness"]);
      out->buckets.push_back(std::move(bucket));
    }
    out->targets.push_back(std::move(t));
  }
}

/// Blocks SIGXFSZ in the calling thread (and so in every thread the run
/// starts) while it lives: past a file-size limit a write then fails with
/// EFBIG, which the run reports as an output error, instead of the signal
/// killing the user's program. The caller's own disposition is untouched,
/// and a signal left pending by the run is taken before the mask returns.
class FileSizeSignalBlocked {
 public:
  FileSizeSignalBlocked() {
    sigemptyset(&xfsz_);
    sigaddset(&xfsz_, SIGXFSZ);
    pthread_sigmask(SIG_BLOCK, &xfsz_, &before_);
  }
  FileSizeSignalBlocked(const FileSizeSignalBlocked&) = delete;
  FileSizeSignalBlocked& operator=(const FileSizeSignalBlocked&) = delete;
  ~FileSizeSignalBlocked() {
    const timespec now{0, 0};
    while (sigtimedwait(&xfsz_, nullptr, &now) == SIGXFSZ) {
    }
    pthread_sigmask(SIG_SETMASK, &before_, nullptr);
  }

 private:
  sigset_t xfsz_{}, before_{};
};

}  // namespace

int AuditReport::exit_code() const {
  switch (status) {
    case Status::ok: break;
    case Status::input_error: return 2;
    case Status::output_error:
    case Status::oracle_disagreement:
    case Status::host_error: return 3;
  }
  if (oracle_disagreements) return 3;
  for (const AuditBucket& b : buckets)
    if (b.is_new) return 1;
  return mismatches && !has_baseline ? 1 : 0;
}

AuditReport audit(const AuditRequest& request) {
  register_builtin_kinds();
  AuditReport out;
  RunRequest rq;
  if (!run_request_of(request, FieldNames::members, &rq, &out.error)) {
    out.status = AuditReport::Status::input_error;
    return out;
  }
  const FileSizeSignalBlocked blocked;
  const RunOutcome run = run_audit(rq, RunEvents{});
  out.status = status_of(run.status);
  out.error = run.error;
  out.has_baseline = run.baseline.has_value();
  if (run.status == RunStatus::input_error) return out;
  read_report(report_json(run.targets, run.result, rq.campaign, run.baseline ? &*run.baseline : nullptr), &out);
  return out;
}

}  // namespace polyaudit
