#include "polyaudit/pipeline/run.h"

#include <unistd.h>

#include <mutex>
#include <set>

#include <fmt/format.h>

#include "polyaudit/minimize/witnesses.h"
#include "polyaudit/pipeline/recorder.h"
#include "polyaudit/report/report.h"

namespace polyaudit {
namespace {

using Clock = std::chrono::steady_clock;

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
  // Every output path before anything runs: a budget spent for a report that cannot be written is lost
  const OutputPaths& o = rq.outputs;
  if (!check_output_paths({{"--report", o.report},
                           {"--markdown", o.markdown},
                           {"--sarif", o.sarif},
                           {"--junit", o.junit},
                           {"--html", o.html},
                           {"--log", rq.log},
                           {"--checkpoint", rq.checkpoint}},
                          &err))
    return fail(RunStatus::input_error, err);
  RunOutcome out;
  if (!rq.baseline.empty()) {
    out.baseline.emplace();
    if (!read_baseline(rq.baseline, &*out.baseline, &err)) return fail(RunStatus::input_error, "--baseline: " + err);
  }
  std::vector<const Impl*> plugins;
  if (!register_plugins(rq.plugins, &plugins, &err)) return fail(RunStatus::input_error, err);
  std::vector<std::string> globs = rq.impl_globs;
  // Plugins are audited with the --impl selection, never instead of it
  if (!rq.plugins.specs.empty()) globs.push_back("plugin:*");
  out.targets = select_targets(globs, rq.kind ? std::vector<Kind>{*rq.kind} : std::vector<Kind>{});
  if (out.targets.empty())
    return fail(RunStatus::input_error, "no implementation matches --impl/--test (see `polyaudit list`)");
  CampaignOptions opt = rq.campaign;
  CheckpointState resumed;
  if (rq.resume && !rq.checkpoint.empty() && !read_checkpoint(rq.checkpoint, opt, &resumed, &err))
    return fail(RunStatus::input_error, err);
  opt.first_block = resumed.blocks;
  Recorder recorder(rq, opt, resumed);
  if (!recorder.open(ev, &err)) return fail(RunStatus::input_error, err);
  opt.abort = &recorder.failed();

  // The campaign leaves the minimizer its share of a timed budget
  if (rq.minimize && opt.cases == 0) opt.seconds = rq.campaign.seconds * (1 - kMinimizeShare);
  out.result = run_campaign(
      out.targets, opt, [&](const Finding& f, const Target& t) { recorder.on_finding(f, t, ev); },
      [&](const Progress& p) {
        recorder.on_progress(p);
        if (ev.on_progress) ev.on_progress(p);
      });
  if (rq.minimize && !recorder.failed()) {
    MinimizeOptions mo;
    mo.seconds = rq.minimize_seconds;
    mo.compare = opt.compare;
    if (opt.cases == 0)
      mo.deadline =
          start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(rq.campaign.seconds));
    minimize_witnesses(out.targets, out.result, mo, opt.jobs);
  }
  recorder.finish(out.result.blocks_done);
  const Baseline* baseline = out.baseline ? &*out.baseline : nullptr;
  if (!recorder.error().empty())
    out.status = RunStatus::output_error, out.error = recorder.error();
  else if (!write_outputs(rq.outputs, out.targets, out.result, opt, baseline, &err))
    out.status = RunStatus::output_error,
    out.error = err + (rq.log.empty() ? "" : fmt::format(" (the log {} is complete)", rq.log));
  else if (out.result.oracle_disagreements)
    out.status = RunStatus::oracle_disagreement;
  return out;
}

}  // namespace polyaudit
