// The C++ API (include/polyaudit/audit.h): the request as RunRequest, one
// run_audit, and the report read off the same JSON `--report` writes.
#include "polyaudit/audit.h"

#include <thread>

#include <fmt/format.h>

#include "polyaudit/pipeline/run.h"
#include "polyaudit/report/report.h"

namespace polyaudit {
namespace {

using nlohmann::json;

/// *out = parse(text) unless text is empty; false and *err naming the field otherwise.
template <class T, class Parse>
bool parse_field(const std::string& text, const char* field, Parse parse, std::optional<T>* out, std::string* err) {
  if (text.empty()) return true;
  *out = parse(text);
  if (!*out) *err = fmt::format("AuditRequest::{}: unknown value '{}'", field, text);
  return bool(*out);
}

bool to_run_request(const AuditRequest& a, RunRequest* rq, std::string* err) {
  std::optional<Kind> kind;
  if (!parse_field(a.test, "test", parse_kind, &kind, err)) return false;
  rq->kind = kind;
  rq->impl_globs = a.implementations;
  PluginRequest& p = rq->plugins;
  p.specs = a.plugins;
  p.kind = kind;
  if (!parse_field(a.scalar, "scalar", parse_scalar, &p.single, err) ||
      !parse_field(a.policy, "policy", parse_policy, &p.policy, err) ||
      !parse_field(a.fill_rule, "fill_rule", parse_fill_rule, &p.fill_rule, err))
    return false;
  p.t_min = a.t_min, p.t_max = a.t_max, p.t_min_inclusive = a.t_min_inclusive;
  if (!a.domain.empty()) p.domain = a.domain == "any" ? "" : a.domain;
  p.timeout_ms = a.timeout_ms;
  p.memory_mb = a.plugin_memory_mb;
  p.server = a.executable.empty() ? self_executable() : a.executable;
  CampaignOptions& opt = rq->campaign;
  opt.seed = a.seed, opt.cases = a.cases, opt.seconds = a.seconds;
  opt.jobs = a.jobs > 0 ? a.jobs : int(std::max(1u, std::thread::hardware_concurrency()));
  opt.uniform_inputs = a.uniform;
  if (a.max_ulps >= 0) opt.compare.max_ulps = a.max_ulps;
  if (a.max_t_ulps >= 0) opt.compare.max_t_ulps = a.max_t_ulps;
  rq->minimize = a.minimize;
  rq->minimize_seconds = a.minimize_seconds;
  rq->log = a.log;
  rq->log_all = a.log_all;
  rq->baseline = a.baseline;
  rq->seed_from_baseline = rq->cases_from_baseline = false;  // the request says what it runs
  rq->outputs = OutputPaths{a.report, a.markdown, a.sarif, a.junit, a.html};
  return true;
}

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
  AuditReport out;
  RunRequest rq;
  if (!to_run_request(request, &rq, &out.error)) {
    out.status = AuditReport::Status::input_error;
    return out;
  }
  const RunOutcome run = run_audit(rq, RunEvents{});
  out.status = status_of(run.status);
  out.error = run.error;
  out.has_baseline = run.baseline.has_value();
  if (run.status == RunStatus::input_error) return out;
  read_report(report_json(run.targets, run.result, rq.campaign, run.baseline ? &*run.baseline : nullptr), &out);
  return out;
}

}  // namespace polyaudit
