#include "pipeline/request.h"

#include <algorithm>
#include <thread>

#include <fmt/format.h>

namespace polyaudit {
namespace {

/// A field's name in errors: its flag, or its AuditRequest member.
struct Field {
  const char* flag;
  const char* member;
  std::string in(FieldNames names) const {
    return names == FieldNames::flags ? flag : fmt::format("AuditRequest::{}", member);
  }
};

/// *out = parse(text) unless text is empty; false and *err naming the field otherwise.
template <class T, class Parse>
bool parse_field(const std::string& text, Field field, FieldNames names, Parse parse, std::optional<T>* out,
                 std::string* err) {
  if (text.empty()) return true;
  *out = parse(text);
  if (!*out) *err = fmt::format("{}: cannot read '{}'", field.in(names), text);
  return bool(*out);
}

/// A threshold for answers the kind does not give is a mistake, not a no-op.
bool thresholds_apply(const AuditRequest& a, std::optional<Kind> kind, FieldNames names, std::string* err) {
  if (!kind) return true;
  if (a.max_t_ulps >= 0 && !answers_t(*kind))
    *err = fmt::format("{} applies to ray kinds, not to '{}'", Field{"--max-t-ulps", "max_t_ulps"}.in(names), a.test);
  if (a.max_ulps >= 0 && !is_barycentric_kind(*kind))
    *err =
        fmt::format("{} applies to barycentric kinds, not to '{}'", Field{"--max-ulps", "max_ulps"}.in(names), a.test);
  return err->empty();
}

}  // namespace

bool plugin_request_of(const AuditRequest& a, std::optional<Kind> kind, FieldNames names, PluginRequest* rq,
                       std::string* err) {
  rq->specs = a.plugins;
  rq->kind = kind;
  rq->timeout_ms = a.timeout_ms;
  rq->memory_mb = a.plugin_memory_mb;
  rq->server = a.executable.empty() ? self_executable() : a.executable;
  rq->t_min = a.t_min, rq->t_max = a.t_max, rq->t_min_inclusive = a.t_min_inclusive;
  rq->spawn_face = a.spawn_face;
  if (!a.domain.empty()) rq->domain = a.domain == "any" ? "" : a.domain;
  if (!parse_field(a.scalar, {"--scalar", "scalar"}, names, parse_scalar, &rq->single, err) ||
      !parse_field(a.policy, {"--policy", "policy"}, names, parse_policy, &rq->policy, err) ||
      !parse_field(a.fill_rule, {"--fill-rule", "fill_rule"}, names, parse_fill_rule, &rq->fill_rule, err))
    return false;
  const bool conventions = rq->single || rq->policy || rq->fill_rule || rq->t_min || rq->t_max || rq->t_min_inclusive ||
                           rq->domain || a.plugin_memory_mb || a.spawn_face;
  if (conventions && a.plugins.empty())
    *err = names == FieldNames::flags
               ? "--scalar, --policy, --fill-rule, --t-*, --domain, --spawn-face and --plugin-memory describe a "
                 "plugin: give --plugin too"
               : "AuditRequest's scalar, policy, fill_rule, t_*, domain, spawn_face and plugin_memory_mb describe a "
                 "plugin: give plugins too";
  return err->empty();
}

bool run_request_of(const AuditRequest& a, FieldNames names, RunRequest* rq, std::string* err) {
  if (!a.test.empty() && !(rq->kind = parse_kind(a.test))) {
    *err = fmt::format("{}: unknown kind '{}'", Field{"--test", "test"}.in(names), a.test);
    return false;
  }
  if (a.shards == 0 || a.shard >= a.shards) {
    *err =
        fmt::format("{}: shard {} of {}: expected 0 <= K < N", Field{"--shard", "shard"}.in(names), a.shard, a.shards);
    return false;
  }
  if (!thresholds_apply(a, rq->kind, names, err) || !plugin_request_of(a, rq->kind, names, &rq->plugins, err))
    return false;
  rq->impl_globs = a.implementations;
  CampaignOptions& opt = rq->campaign;
  opt.seed = a.seed, opt.cases = a.cases, opt.seconds = a.seconds;
  opt.shard = a.shard, opt.shards = a.shards;
  opt.jobs = a.jobs > 0 ? a.jobs : int(std::max(1u, std::thread::hardware_concurrency()));
  opt.uniform_inputs = a.uniform;
  if (!a.range.empty()) {
    // The magnitude item of a domain, parsed as --domain parses it
    std::string why;
    const std::optional<Domain> d = parse_domain("magnitude=" + a.range, &why);
    if (!d || d->min_magnitude > d->max_magnitude) {
      *err = fmt::format("{}: expected LO..HI, magnitudes such as 2^-20..2^20, got '{}'{}",
                         Field{"--range", "range"}.in(names), a.range, why.empty() ? "" : " (" + why + ")");
      return false;
    }
    opt.report_range = {a.range, d->min_magnitude, d->max_magnitude};
  }
  if (a.max_ulps >= 0) opt.compare.max_ulps = a.max_ulps;
  if (a.max_t_ulps >= 0) opt.compare.max_t_ulps = a.max_t_ulps;
  rq->minimize = a.minimize;
  rq->minimize_seconds = a.minimize_seconds;
  rq->log = a.log;
  rq->log_all = a.log_all;
  rq->log_each_signature_once = a.log_each_signature_once;
  rq->log_examples = a.log_examples;
  rq->baseline = a.baseline;
  rq->seed_from_baseline = rq->cases_from_baseline = false;  // the request says what it runs
  rq->outputs = OutputPaths{a.report, a.markdown, a.sarif, a.junit, a.html};
  return true;
}

}  // namespace polyaudit
