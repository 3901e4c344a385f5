#include "pipeline/run.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "minimize/witnesses.h"
#include "pipeline/recorder.h"
#include "plugin_host/plugin_host.h"
#include "report/report.h"

namespace polyaudit {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
Clock::duration as_duration(double seconds) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}
bool has_outputs(const OutputPaths& o) {
  return !o.report.empty() || !o.markdown.empty() || !o.sarif.empty() || !o.junit.empty() || !o.html.empty();
}

/// About how long the outputs take to write for this many buckets: per
/// bucket, as measured on 2 cores (make bench's budget_wall checks it); the
/// HTML's danger maps are not counted, they stop at the deadline themselves.
double output_estimate(const OutputPaths& o, std::size_t buckets) {
  double per_bucket = 0;
  if (!o.report.empty()) per_bucket += 2.5e-4;
  if (!o.html.empty()) per_bucket += 1.2e-4;
  for (const std::string* other : {&o.markdown, &o.sarif, &o.junit})
    if (!other->empty()) per_bucket += 2e-5;
  return per_bucket * double(buckets);
}

/// --seconds over the whole command (run.h): the campaign's share, and when
/// the campaign, the minimizer and the danger maps stop. Untimed (a --cases
/// run): no deadline.
class Budget {
 public:
  Budget(const RunRequest& rq, Clock::time_point start)
      : rq_(rq),
        start_(start),
        timed_(rq.campaign.cases == 0),
        seconds_(rq.campaign.seconds),
        output_share_(has_outputs(rq.outputs) ? kOutputShare : 0),
        minimize_share_(rq.minimize ? kMinimizeShare : 0) {
    report_alone_.report = rq.outputs.report;
  }
  bool timed() const { return timed_; }
  double seconds() const { return seconds_; }
  /// The campaign's share, less start-up so far.
  double campaign_seconds(double start_up) const {
    return std::max(kLeastCampaign, seconds_ * (1 - minimize_share_ - output_share_) - start_up);
  }
  /// Writing the outputs of `buckets` needs the rest: many buckets make long outputs, so the campaign stops.
  bool outputs_need_the_rest(std::size_t buckets) const {
    return timed_ && seconds_since(start_) + output_estimate(rq_.outputs, buckets) >= seconds_ * (1 - minimize_share_);
  }
  /// The minimizer stops where the outputs' share (or their estimate) begins.
  Clock::time_point minimize_deadline(std::size_t buckets) const {
    if (!timed_) return Clock::time_point::max();
    return start_ + as_duration(seconds_ - std::max(seconds_ * output_share_, output_estimate(rq_.outputs, buckets)));
  }
  /// The HTML's danger maps stop early enough for the JSON report, written after it, to end within the budget.
  Clock::time_point maps_deadline(std::size_t buckets) const {
    if (!timed_) return Clock::time_point::max();
    return start_ + as_duration(seconds_ - output_estimate(report_alone_, buckets));
  }

 private:
  const RunRequest& rq_;
  const Clock::time_point start_;
  const bool timed_;
  const double seconds_, output_share_, minimize_share_;
  OutputPaths report_alone_;
};

RunOutcome fail(RunStatus status, std::string error) {
  RunOutcome out;
  out.status = status;
  out.error = std::move(error);
  return out;
}

/// "--impl X: no implementation matches; nearest: ..." for the first glob
/// that matches nothing, or "".
std::string unmatched_impl_glob(const std::vector<std::string>& globs) {
  for (const std::string& g : globs) {
    const auto& all = registered_impls();
    if (std::any_of(all.begin(), all.end(), [&](const Impl& i) { return i.available && impl_matches(i, g); })) continue;
    return fmt::format("--impl {}: no implementation matches; nearest: {} (see `polyaudit list`)", g,
                       fmt::join(nearest_impl_names(g, 4), ", "));
  }
  return "";
}

/// A baseline run compared like for like: the baseline's seed and case
/// count where the request leaves them open; a timed comparison is warned about.
void settle_baseline_run(const RunRequest& rq, const Baseline& b, const RunEvents& ev, CampaignOptions* opt) {
  if (rq.seed_from_baseline && b.seed) opt->seed = *b.seed;
  if (rq.cases_from_baseline && b.cases_per_kind) {
    opt->cases = b.cases_per_kind;
    return;
  }
  if (opt->cases != 0 || !ev.on_notice) return;
  ev.on_notice(fmt::format(
      "--baseline on a timed run{}: a faster or slower run reaches other, rarer buckets, so 'new' buckets may be "
      "rarer ones, not regressions; record the baseline with --cases N and rerun without --seconds to compare like "
      "for like",
      rq.cases_from_baseline ? " (the baseline was timed, so there is no case count to rerun)" : ""));
}

/// Registers the plugins and selects the targets: the --impl selection, with the plugins beside it
/// (never instead of it) unless --impl names plugins itself.
bool select(const RunRequest& rq, const RunEvents& ev, RunOutcome* out, std::string* err) {
  out->plugins = std::make_shared<PluginRegistrations>();
  std::vector<std::string> notices;
  if (!register_plugins(rq.plugins, &out->plugins->impls, err, &notices)) return false;
  if (ev.on_notice)
    for (const std::string& n : notices) ev.on_notice(n);
  std::vector<std::string> globs = rq.impl_globs;
  const bool names_plugins =
      std::any_of(globs.begin(), globs.end(), [](const std::string& g) { return g.rfind("plugin:", 0) == 0; });
  if (!names_plugins)  // this run's plugins by name (a plugin's name holds no glob character)
    for (const Impl* impl : out->plugins->impls) globs.push_back(impl->name);
  if (std::string unmatched = unmatched_impl_glob(rq.impl_globs); !unmatched.empty()) return *err = unmatched, false;
  out->targets = select_targets(globs, rq.kind ? std::vector<Kind>{*rq.kind} : std::vector<Kind>{});
  if (out->targets.empty()) *err = "no implementation matches --impl/--test (see `polyaudit list`)";
  return err->empty();
}

/// Every file of the run before anything runs (a budget spent for a report that cannot be written is
/// lost): one role per file (an output over an input, or two outputs in one, would destroy data), and
/// every output writable.
bool check_files(const RunRequest& rq, std::string* err) {
  const OutputPaths& o = rq.outputs;
  const std::vector<std::pair<std::string, std::string>> outputs = {
      {"--report", o.report}, {"--markdown", o.markdown}, {"--sarif", o.sarif},           {"--junit", o.junit},
      {"--html", o.html},     {"--log", rq.log},          {"--checkpoint", rq.checkpoint}};
  std::vector<std::pair<std::string, std::string>> files = outputs;
  files.emplace_back("--baseline", rq.baseline);
  return check_one_role_per_file(files, err) && check_output_paths(outputs, err);
}

/// A finished campaign resumed (its report lost, say) is run again in full, its log kept: the outputs
/// get the true counts and exit code, never those of an empty remainder.
void restart_if_finished(const RunRequest& rq, const CampaignOptions& opt, const RunEvents& ev, Recorder& recorder,
                         CheckpointState* resumed) {
  const std::uint64_t shards = std::max<std::uint32_t>(1, opt.shards);
  if (opt.cases == 0 || resumed->blocks == 0 || (resumed->blocks * shards + opt.shard) * kBlockSize < opt.cases) return;
  if (ev.on_notice)
    ev.on_notice(
        fmt::format("{} records a finished campaign: running it again to rebuild its outputs with the "
                    "true counts (its log {} gains no record twice)",
                    rq.checkpoint, rq.log.empty() ? "(none)" : rq.log));
  recorder.forget_counts();
  *resumed = CheckpointState{};
}

}  // namespace

RunOutcome run_audit(const RunRequest& rq, const RunEvents& ev) {
  const Clock::time_point start = Clock::now();
  std::string err;
  if (!check_files(rq, &err)) return fail(RunStatus::input_error, err);
  RunOutcome out;
  if (!rq.baseline.empty()) {
    out.baseline.emplace();
    if (!read_baseline(rq.baseline, &*out.baseline, &err)) return fail(RunStatus::input_error, "--baseline: " + err);
  }
  if (!select(rq, ev, &out, &err)) return fail(RunStatus::input_error, err);
  CampaignOptions opt = rq.campaign;
  if (out.baseline) settle_baseline_run(rq, *out.baseline, ev, &opt);
  CheckpointState resumed;
  if (rq.resume && !rq.checkpoint.empty() && !read_checkpoint(rq.checkpoint, out.targets, opt, &resumed, &err))
    return fail(RunStatus::input_error, err);
  Recorder recorder(rq, opt, campaign_definition(out.targets, opt), resumed);
  if (!recorder.open(ev, &err)) return fail(RunStatus::input_error, err);
  restart_if_finished(rq, opt, ev, recorder, &resumed);
  opt.first_block = resumed.blocks;
  opt.abort = &recorder.failed();
  opt.host_failed = &plugin_host_failed();

  // --seconds bounds the whole command: start-up so far, the campaign, the minimizer and the outputs
  const Budget budget(rq, start);
  const double start_up = seconds_since(start);
  if (budget.timed()) opt.seconds = budget.campaign_seconds(start_up);
  std::atomic<bool> budget_spent{false};
  opt.budget_spent = &budget_spent;
  out.result = run_campaign(
      out.targets, opt, [&](const Finding& f, const Target& t) { recorder.on_finding(f, t, ev); },
      [&](const Progress& p) {
        recorder.on_progress(p);
        if (budget.outputs_need_the_rest(recorder.bucket_count())) budget_spent = true;
        if (ev.on_progress) ev.on_progress(p);
      });
  CampaignResult::Timing& timing = out.result.timing;
  timing.command_start = start, timing.start_up = start_up;
  timing.campaign = seconds_since(start) - start_up;  // its workers' merge included
  timing.budget = budget.timed() ? budget.seconds() : 0;
  timing.deadline = budget.maps_deadline(recorder.bucket_count());
  if (rq.minimize && !recorder.failed() && !plugin_host_failed()) {
    const Clock::time_point minimize_start = Clock::now();
    MinimizeOptions mo;
    mo.seconds = rq.minimize_seconds;
    mo.compare = opt.compare;
    mo.deadline = budget.minimize_deadline(recorder.bucket_count());
    minimize_witnesses(out.targets, out.result, mo, opt.jobs);
    timing.minimize = seconds_since(minimize_start);
  }
  const Clock::time_point log_start = Clock::now();
  recorder.finish(out.result.blocks_done, out.result.disagreements);
  timing.log = seconds_since(log_start);
  const Baseline* baseline = out.baseline ? &*out.baseline : nullptr;
  if (!recorder.error().empty())
    out.status = RunStatus::output_error, out.error = recorder.error();
  else if (!write_outputs(rq.outputs, out.targets, out.result, opt, baseline, &err))
    out.status = RunStatus::output_error,
    out.error = err + (rq.log.empty() ? "" : fmt::format(" (the log {} is complete)", rq.log));
  else if (plugin_host_failed())
    out.status = RunStatus::host_error,
    out.error = plugin_host_failure() + "; the run stopped there, and its outputs cover the cases before it";
  else if (out.result.oracle_disagreements)
    out.status = RunStatus::oracle_disagreement;
  return out;
}

}  // namespace polyaudit
