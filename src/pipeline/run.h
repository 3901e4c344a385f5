#pragma once
// One whole run of `audit` or `fuzz`, the library entry point behind both
// commands: select the targets (registering plugins), resume from a
// checkpoint, run the campaign with its log, minimize the witnesses, and
// write every output, all within the run's time budget.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "campaign/campaign.h"
#include "pipeline/plugins.h"
#include "report/buckets.h"
#include "report/outputs.h"

namespace polyaudit {

struct RunRequest {
  /// none: every implementation (the plugins alone when there are plugins);
  /// the plugins are always audited beside the implementations selected
  std::vector<std::string> impl_globs;
  std::optional<Kind> kind;  ///< none: every kind
  PluginRequest plugins;
  /// seconds bounds the whole command: start-up, the campaign, the minimizer
  /// (kMinimizeShare) and the outputs (kOutputShare), unless cases > 0, which
  /// runs to the count.
  CampaignOptions campaign;
  bool minimize = true;
  double minimize_seconds = 2;  ///< bound per witness, within the run's budget
  std::string log;              ///< JSONL log; empty: none
  bool log_each_signature_once = false;
  bool log_all = false;          ///< every finding, not a few per bucket
  std::size_t log_examples = 8;  ///< records kept per bucket (the first, smaller ones, a sample)
  std::string baseline;          ///< an earlier JSON report: which buckets are new
  /// Rerun the baseline's seed, and its case count (a --cases baseline): an
  /// unchanged implementation then has no new bucket, however busy the machine
  bool seed_from_baseline = false, cases_from_baseline = false;
  std::string checkpoint;  ///< empty: none (fuzz writes one)
  bool resume = false;
  OutputPaths outputs;
};

/// What the caller hears while the run goes on.
struct RunEvents {
  FindingSink on_finding;                             ///< every verified finding, serialized
  ProgressSink on_progress;                           ///< about every 0.2 s
  std::function<void(const std::string&)> on_notice;  ///< e.g. a partial log line dropped on resume
};

enum class RunStatus {
  ok,                   ///< ran; see the result for mismatches
  input_error,          ///< bad request or input (the error names it); nothing written
  output_error,         ///< a log, checkpoint or report could not be written (the error says what is safe)
  oracle_disagreement,  ///< the two exact oracles differ: an internal error
  host_error,           ///< polyaudit could not run plugin calls (descriptors, processes): an internal error
};

struct RunOutcome {
  RunStatus status = RunStatus::ok;
  std::string error;
  std::vector<Target> targets;
  /// The run's plugins, registered while an outcome holds them: its targets point at them
  std::shared_ptr<PluginRegistrations> plugins;
  CampaignResult result;
  std::optional<Baseline> baseline;  ///< read from RunRequest::baseline
};

/// The fraction of a timed run's budget kept for the minimizer.
inline constexpr double kMinimizeShare = 0.1;
/// The fraction kept for writing the outputs (report, HTML, ...), when any is asked for.
inline constexpr double kOutputShare = 0.1;
/// The shortest campaign of a timed run, however much of the budget start-up took.
inline constexpr double kLeastCampaign = 0.1;

/// Runs the whole pipeline for `request`.
RunOutcome run_audit(const RunRequest& rq, const RunEvents& ev);

}  // namespace polyaudit
