#include "polyaudit/pipeline/run.h"

#include <unistd.h>

#include <mutex>
#include <set>

#include <fmt/format.h>

#include "polyaudit/campaign/checkpoint.h"
#include "polyaudit/minimize/witnesses.h"
#include "polyaudit/report/jsonl.h"
#include "polyaudit/report/report.h"

namespace polyaudit {
namespace {

using Clock = std::chrono::steady_clock;

/// Before a resumed run appends to its log: the signatures already there (so
/// that blocks re-run after the checkpoint log nothing twice), and the partial
/// last record of a killed run cut off and reported.
bool reopen_log_for_resume(const std::string& path, const RunEvents& ev, std::set<std::string>* signatures,
                           std::string* err) {
  if (::access(path.c_str(), F_OK) != 0) return true;  // killed before its first record
  JsonRecords log;
  std::vector<std::string> logged;
  if (!read_jsonl(path, &log, err) || !record_signatures(path, log, &logged, err)) return false;
  signatures->insert(logged.begin(), logged.end());
  if (log.partial_bytes && ev.on_notice) ev.on_notice(partial_line_notice(path, log) + "; its finding is found again");
  return drop_partial_line(path, log, err);
}

/// The log and checkpoint of a running campaign; their first write error is kept.
class Recorder {
 public:
  Recorder(const RunRequest& rq, const CampaignOptions& opt) : rq_(rq), opt_(opt), checkpointed_(opt.first_block) {}

  bool open(const RunEvents& ev, std::string* err) {
    if (rq_.log.empty()) return true;
    return (!rq_.resume || reopen_log_for_resume(rq_.log, ev, &seen_, err)) && log_.open(rq_.log, !rq_.resume, err);
  }

  void on_finding(const Finding& f, const Target& t, const RunEvents& ev) {
    if (rq_.log_each_signature_once && !seen_.insert(finding_signature(f, t)).second) return;
    if (ev.on_finding) ev.on_finding(f, t);
    if (log_.is_open() && !log_.write(finding_record(f, t)) && error_.empty())
      error_ = fmt::format("{}: write failed", rq_.log);
  }

  /// A checkpoint about every half second, of blocks whose findings are all in the log.
  void on_progress(const Progress& p) {
    if (rq_.checkpoint.empty() || p.blocks_committed <= checkpointed_ || p.seconds - checkpointed_at_ < 0.5) return;
    checkpoint(p.blocks_committed);
    checkpointed_at_ = p.seconds;
  }

  void checkpoint(std::uint64_t blocks) {
    std::string err;
    if (!rq_.checkpoint.empty() && !write_checkpoint(rq_.checkpoint, opt_, blocks, &err) && error_.empty())
      error_ = err;
    checkpointed_ = blocks;
  }

  const std::string& error() const { return error_; }

 private:
  const RunRequest& rq_;
  const CampaignOptions& opt_;
  JsonlLog log_;
  std::set<std::string> seen_;
  std::uint64_t checkpointed_;
  double checkpointed_at_ = 0;
  std::string error_;
};

RunOutcome fail(RunStatus status, std::string error) {
  RunOutcome out;
  out.status = status;
  out.error = std::move(error);
  return out;
}

}  // namespace

RunOutcome run_audit(const RunRequest& rq, const RunEvents& ev) {
  const Clock::time_point start = Clock::now();
  std::string err;
  std::vector<const Impl*> plugins;
  if (!register_plugins(rq.plugins, &plugins, &err)) return fail(RunStatus::input_error, err);
  std::vector<std::string> globs = rq.impl_globs;
  // Plugins are audited with the --impl selection, never instead of it
  if (!rq.plugins.specs.empty()) globs.push_back("plugin:*");
  RunOutcome out;
  out.targets = select_targets(globs, rq.kind ? std::vector<Kind>{*rq.kind} : std::vector<Kind>{});
  if (out.targets.empty())
    return fail(RunStatus::input_error, "no implementation matches --impl/--test (see `polyaudit list`)");
  CampaignOptions opt = rq.campaign;
  if (rq.resume && !rq.checkpoint.empty() && !read_checkpoint(rq.checkpoint, opt, &opt.first_block, &err))
    return fail(RunStatus::input_error, err);
  Recorder recorder(rq, opt);
  if (!recorder.open(ev, &err)) return fail(RunStatus::input_error, err);

  // The campaign leaves the minimizer its share of a timed budget
  if (rq.minimize && opt.cases == 0) opt.seconds = rq.campaign.seconds * (1 - kMinimizeShare);
  out.result = run_campaign(
      out.targets, opt, [&](const Finding& f, const Target& t) { recorder.on_finding(f, t, ev); },
      [&](const Progress& p) {
        recorder.on_progress(p);
        if (ev.on_progress) ev.on_progress(p);
      });
  if (rq.minimize) {
    MinimizeOptions mo;
    mo.seconds = rq.minimize_seconds;
    mo.compare = opt.compare;
    if (opt.cases == 0)
      mo.deadline =
          start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(rq.campaign.seconds));
    minimize_witnesses(out.targets, out.result, mo, opt.jobs);
  }
  recorder.checkpoint(out.result.blocks_done);
  if (!write_outputs(rq.outputs, out.targets, out.result, opt, &err))
    out.status = RunStatus::output_error, out.error = err;
  else if (!recorder.error().empty())
    out.status = RunStatus::output_error, out.error = recorder.error();
  else if (out.result.oracle_disagreements)
    out.status = RunStatus::oracle_disagreement;
  return out;
}

}  // namespace polyaudit
