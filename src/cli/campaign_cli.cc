#include "campaign_cli.h"

#include <unistd.h>

#include <charconv>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string_view>

#include <fmt/format.h>

#include "minimize/minimize.h"
#include "pipeline/run.h"
#include "plugin_host/plugin_host.h"
#include "report/bugs.h"
#include "report/report.h"

namespace polyaudit::cli {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_interrupt(int) { g_stop = true; }

/// A shard number: decimal digits only (no sign, no spaces), below 2^32; nullopt otherwise.
std::optional<std::uint32_t> shard_number(std::string_view s) {
  if (s.empty() || s.size() > 10 || s.find_first_not_of("0123456789") != std::string_view::npos) return std::nullopt;
  std::uint64_t v = 0;
  std::from_chars(s.data(), s.data() + s.size(), v);
  if (v > UINT32_MAX) return std::nullopt;
  return std::uint32_t(v);
}

bool parse_shard(const std::string& s, std::uint32_t* k, std::uint32_t* n) {
  const std::size_t slash = s.find('/');
  if (slash == std::string::npos) return false;
  const auto a = shard_number(std::string_view(s).substr(0, slash)),
             b = shard_number(std::string_view(s).substr(slash + 1));
  if (!a || !b || *b == 0 || *a >= *b) return false;
  *k = *a, *n = *b;
  return true;
}

/// A whole number from the environment variable `var`: false when unset, *err when not a number.
bool env_count(const char* var, std::uint32_t* out, std::string* err) {
  const char* v = std::getenv(var);
  if (!v) return false;
  const auto n = shard_number(v);
  if (!n) *err = fmt::format("--shard auto: {}='{}' is not a whole number below 2^32", var, printable(v));
  *out = n.value_or(0);
  return true;
}

/// --shard auto[/N]: the array index of the scheduler running this process
/// (POLYAUDIT_SHARD_INDEX set by a workflow, e.g. a GitHub Actions matrix;
/// a Slurm job array; a Kubernetes Indexed Job), the count from /N or the
/// environment. *from names where it came from.
bool auto_shard(const std::string& s, std::uint32_t* k, std::uint32_t* n, std::string* from, std::string* err) {
  std::uint32_t count = 0, first = 0;
  bool have_count = false;
  if (s != "auto") {
    const auto given = s.rfind("auto/", 0) == 0 ? shard_number(std::string_view(s).substr(5)) : std::nullopt;
    if (!given || *given == 0) return false;
    count = *given, have_count = true;
  }
  const auto count_from = [&](const char* var) {
    if (!have_count && env_count(var, &count, err)) have_count = true;
  };
  if (env_count("POLYAUDIT_SHARD_INDEX", k, err)) {
    *from = "POLYAUDIT_SHARD_INDEX";
    count_from("POLYAUDIT_SHARD_COUNT");
  } else if (env_count("SLURM_ARRAY_TASK_ID", k, err)) {
    *from = "Slurm job array (SLURM_ARRAY_TASK_ID)";
    count_from("SLURM_ARRAY_TASK_COUNT");
    if (env_count("SLURM_ARRAY_TASK_MIN", &first, err)) *k -= std::min(*k, first);  // arrays may start at 1
  } else if (env_count("JOB_COMPLETION_INDEX", k, err)) {
    *from = "Kubernetes Indexed Job (JOB_COMPLETION_INDEX)";
    count_from("POLYAUDIT_SHARD_COUNT");
  } else if (err->empty()) {
    *err = "--shard auto: none of POLYAUDIT_SHARD_INDEX, SLURM_ARRAY_TASK_ID, JOB_COMPLETION_INDEX is set";
  }
  if (err->empty() && !have_count)
    *err = fmt::format("--shard auto: the shard count is unknown (give --shard auto/N or set {})",
                       *from == "POLYAUDIT_SHARD_INDEX" || from->find("Kubernetes") == 0 ? "POLYAUDIT_SHARD_COUNT"
                                                                                         : "SLURM_ARRAY_TASK_COUNT");
  if (err->empty() && *k >= count)
    *err = fmt::format("--shard auto: index {} from {} is not below the count {}", *k, *from, count);
  *n = count;
  return err->empty();
}

/// The request of parsed flags (as the C++ API's, converted by the same
/// run_request_of), then what only the command line knows: the stop flag, the
/// checkpoint, and a baseline's seed and case count where no flag gives them.
bool make_request(const CampaignFlags& f, bool is_fuzz, RunRequest* rq, std::string* err) {
  AuditRequest a;
  std::string from;
  if (f.shard.rfind("auto", 0) == 0) {
    if (auto_shard(f.shard, &a.shard, &a.shards, &from, err))
      fmt::print(stderr, "polyaudit: shard {}/{} from {}\n", a.shard, a.shards, from);
    else if (err->empty())
      *err = fmt::format("--shard: expected auto or auto/N with N > 0, got '{}'", f.shard);
  } else if (!parse_shard(f.shard, &a.shard, &a.shards)) {
    *err = fmt::format("--shard: expected K/N with 0 <= K < N, or auto[/N], got '{}'", f.shard);
  }
  if (!err->empty() || !plugin_fields(f.plugin, &a, err)) return false;
  a.implementations = f.impls;
  a.test = f.test;
  a.seed = f.seed, a.cases = f.cases, a.seconds = f.seconds, a.jobs = f.jobs;
  a.uniform = f.uniform;
  a.range = f.range;
  a.max_ulps = f.max_ulps, a.max_t_ulps = f.max_t_ulps;
  a.minimize = !f.no_minimize;
  a.minimize_seconds = f.minimize_seconds;
  a.log = f.log;
  a.log_all = f.log_all;
  a.log_each_signature_once = f.dedup;
  a.log_examples = f.log_examples;
  a.baseline = f.baseline;
  a.report = f.report, a.markdown = f.markdown, a.sarif = f.sarif, a.junit = f.junit, a.html = f.html;
  if (!run_request_of(a, FieldNames::flags, rq, err)) return false;
  rq->campaign.stop = &g_stop;
  // A baseline is compared like for like: its seed and case count, unless the command line says otherwise
  rq->seed_from_baseline = !f.baseline.empty() && f.seed_option->count() == 0;
  rq->cases_from_baseline = !f.baseline.empty() && f.seconds_option->count() == 0 && f.cases == 0;
  rq->checkpoint = is_fuzz ? f.checkpoint : "";
  rq->resume = f.resume;
  return true;
}

/// True when a plugin wrote to its stdout or stderr (its capture file is not empty).
bool printed_output(const Impl& impl) {
  std::error_code ec;  // no capture file: the plugin printed nothing
  const auto size = impl.plugin_output.empty() ? 0 : std::filesystem::file_size(impl.plugin_output, ec);
  return !ec && size > 0;
}

/// The buckets, the minimized witnesses a line each, then the tables and the summary lines.
void print_summary(const CampaignFlags& f, const RunOutcome& out) {
  const std::vector<Target>& targets = out.targets;
  const CampaignResult& r = out.result;
  const Baseline* baseline = out.baseline ? &*out.baseline : nullptr;
  // By default the bugs alone; --verbose: every bucket (its findings printed as they came) and the tables
  if (!f.quiet && !f.verbose) fmt::print("{}", bugs_text(targets, r, baseline));
  if (!f.quiet && f.verbose)
    fmt::print("{}{}{}", buckets_text(targets, r, baseline, ~std::size_t(0)), report_table(targets, r),
               affine_table(targets, r));
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const Impl& impl = *targets[t].impl;
    if (printed_output(impl))
      fmt::print("polyaudit: {} printed output, captured in {}\n", impl.name, impl.plugin_output);
    if (const std::uint64_t n = r.stats[t].range_filtered)
      fmt::print("polyaudit: {} {}: {} findings outside --range {} counted, not reported (their cases ran)\n",
                 impl.name, name(targets[t].kind), n, f.range);
    if (const std::uint64_t n = r.stats[t].refusals)
      fmt::print("polyaudit: {} refused {} of {} {} cases ({}; never compared)\n", impl.name, n, r.stats[t].cases,
                 name(targets[t].kind),
                 refusal_is_finding(impl) ? "inside its declared domain: each is a finding, class refused"
                                          : "no declared domain: counted, not findings");
  }
  std::uint64_t total = 0, cases = 0;
  for (const TargetStats& s : r.stats) total += s.mismatches, cases += s.cases;
  std::size_t buckets = 0;
  for (const TargetStats& s : r.stats) buckets += s.buckets.size();
  const CampaignResult::Timing& tm = r.timing;
  fmt::print(
      "polyaudit: {} cases, {} mismatches in {} distinct buckets, {} targets, {:.1f} s (start-up {:.1f}, campaign "
      "{:.1f}, minimizer {:.1f}, log {:.1f}, outputs {:.1f}){}\n",
      cases, total, buckets, targets.size(), tm.elapsed(), tm.start_up, tm.campaign, tm.minimize, tm.log, tm.outputs,
      r.interrupted ? " (interrupted: partial report)" : "");
  if (tm.maps_not_drawn)
    fmt::print("polyaudit: the HTML report leaves out the danger maps of {} implementations: --seconds had run out\n",
               tm.maps_not_drawn);
  for (const auto& [what, m] : {std::pair{"witnesses", &r.minimized}, std::pair{"bug witnesses", &r.minimized_bugs},
                                std::pair{"bucket witnesses", &r.minimized_buckets}}) {
    if (!m->enabled || !m->witnesses) continue;
    const std::string unreached =
        m->not_reached ? fmt::format("; {} not reached within --seconds, kept as found", m->not_reached) : "";
    if (m->verified)
      fmt::print("polyaudit: minimized {} of {} {}: median vertices={} bits={} ({} unconfirmed, kept as found){}\n",
                 m->verified, m->witnesses, what, m->median_vertices, m->median_bits, m->unverified, unreached);
    else  // no median over no witness
      fmt::print("polyaudit: minimized 0 of {} {} ({} unconfirmed, kept as found){}\n", m->witnesses, what,
                 m->unverified, unreached);
  }
}

/// A live progress line on stderr.
void print_progress(const Progress& p, const CampaignOptions& opt) {
  const double rate = p.seconds > 0 ? double(p.cases) / p.seconds : 0;
  const double eta = opt.cases ? 0 : std::max(0.0, opt.seconds - p.seconds);
  fmt::print(stderr, "\r{:>10} cases  {:>9.0f} cases/s  {:>7} mismatches  ETA {:>5.1f} s ", p.cases, rate, p.mismatches,
             eta);
}

}  // namespace

void add_campaign_options(CLI::App* sub, CampaignFlags& f) {
  sub->add_option("--impl", f.impls, "implementation name or glob (repeatable)");
  add_plugin_options(sub, f.plugin, false);
  sub->add_option("--test", f.test, "test kind, e.g. point-in-polygon");
  f.seed_option = sub->add_option("--seed", f.seed, "campaign seed (with --baseline: the baseline's)");
  f.seconds_option =
      sub->add_option("--seconds", f.seconds,
                      "time budget of the whole command: start-up and plugin probes, the campaign, the minimizer (the "
                      "last 10%) and the outputs (10% more when any is written; the HTML's danger maps stop at the "
                      "budget)")
          ->check(CLI::Range(0.0, 1e7));
  sub->add_option("--cases", f.cases, "cases per kind (overrides --seconds; deterministic)")
      ->check(CLI::Range(std::uint64_t(0), std::uint64_t(1) << 48));
  sub->add_option("--jobs", f.jobs, "threads (default: all cores)")->check(CLI::Range(0, 1024));
  sub->add_option("--max-ulps", f.max_ulps, "barycentric-error threshold in ulps (default 8)")
      ->check(CLI::Range(0.0, 1e300));
  sub->add_option("--max-t-ulps", f.max_t_ulps,
                  "t-error threshold in ulps of the exact t, in the implementation's scalar (default 8)")
      ->check(CLI::Range(0.0, 1e300));
  sub->add_option("--report", f.report, "write the JSON report to FILE");
  sub->add_option("--log", f.log,
                  "write mismatches to FILE (JSON Lines): a few examples per bucket, then every bucket's count");
  sub->add_flag("--log-all", f.log_all, "log every mismatch, not a few per bucket");
  sub->add_option("--log-examples", f.log_examples, "records kept per bucket in the log (default 8)")
      ->check(CLI::Range(std::size_t(1), std::size_t(1) << 20));
  sub->add_option("--baseline", f.baseline,
                  "an earlier --report: list new, unchanged and fixed buckets; exit 1 only for new ones. Without "
                  "--seconds and --cases it reruns the baseline's seed and case count (reproducible)");
  sub->add_option("--html", f.html, "write one self-contained HTML report (buckets, witnesses, danger maps)");
  sub->add_option("--markdown", f.markdown, "write a Markdown summary (for a pull-request comment)");
  sub->add_option("--sarif", f.sarif, "write SARIF 2.1.0 (for code scanning)");
  sub->add_option("--junit", f.junit,
                  "write JUnit XML (a testcase per implementation x class; skipped where it cannot arise)");
  sub->add_flag("--progress", f.progress, "live progress line on stderr (when a terminal)");
  sub->add_flag("--no-progress", f.no_progress, "no progress line");
  sub->add_flag("--quiet", f.quiet, "print only the summary line");
  sub->add_flag("--no-minimize", f.no_minimize, "keep witnesses as found");
  sub->add_option("--minimize-seconds", f.minimize_seconds, "minimizer bound per witness (within --seconds)");
  sub->add_option("--range", f.range,
                  "report only findings whose coordinates lie within LO..HI in magnitude, e.g. 2^-20..2^20 (a report "
                  "filter, not a domain: every case still runs; the rest are counted)");
  sub->add_flag("--uniform", f.uniform,
                "baseline: uniform random inputs instead of the degeneracy-targeted generators");
  sub->add_flag("--verbose", f.verbose,
                "a mismatch line for every finding, every bucket and the class tables (the default prints the bugs)");
}

ExitCode run_campaign_command(const CampaignFlags& f, bool is_fuzz) {
  RunRequest rq;
  std::string err;
  if (!make_request(f, is_fuzz, &rq, &err)) {
    fmt::print(stderr, "polyaudit: {}\n", err);
    return ExitCode::usage_or_input_error;
  }
  const bool show_progress = f.progress && !f.no_progress && !f.quiet && isatty(STDERR_FILENO);
  RunEvents ev;
  ev.on_notice = [](const std::string& notice) { fmt::print(stderr, "polyaudit: {}\n", notice); };
  // Every finding as it happens with --verbose; otherwise the minimized witnesses at the end
  if (f.verbose)
    ev.on_finding = [](const Finding& fd, const Target& t) {
      fmt::print("mismatch: {} {} {}\n", fmt::join(mismatch_names(fd.classes), ","), t.impl->name, replay_token(fd, t));
    };
  if (show_progress) ev.on_progress = [&rq](const Progress& p) { print_progress(p, rq.campaign); };
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  // Past a file-size limit a write fails (EFBIG) and the run stops cleanly, instead of dying silently
  std::signal(SIGXFSZ, SIG_IGN);
  const RunOutcome out = run_audit(rq, ev);
  if (show_progress) fmt::print(stderr, "\n");
  if (out.status == RunStatus::input_error) {
    fmt::print(stderr, "polyaudit: {}\n", out.error);
    return ExitCode::usage_or_input_error;
  }
  print_summary(f, out);
  if (out.status == RunStatus::output_error || out.status == RunStatus::host_error) {
    fmt::print(stderr, "polyaudit: {}\n", out.error);
    return ExitCode::internal_error;
  }
  if (out.status == RunStatus::oracle_disagreement) {
    fmt::print(stderr,
               "polyaudit: INTERNAL ERROR: {} oracle disagreements (the two exact oracles differ); the first {} "
               "with both truths in the report's oracle_disagreement_cases{}\n",
               out.result.oracle_disagreements, out.result.disagreements.size(),
               f.log.empty() ? "" : fmt::format(" and as oracle-disagreement records in {}", f.log));
    return ExitCode::internal_error;
  }
  if (!f.html.empty()) fmt::print("polyaudit: wrote HTML report {}\n", f.html);
  if (out.baseline) {
    // Bugs decide: a known bug seen in a new band (a new bucket of it) is no regression
    const std::size_t fresh = new_bug_count(out.targets, out.result, &*out.baseline);
    const std::size_t buckets = new_bucket_count(out.targets, out.result, &*out.baseline);
    fmt::print("polyaudit: {} new bug{} ({} new bucket{}) since the baseline {}\n", fresh, fresh == 1 ? "" : "s",
               buckets, buckets == 1 ? "" : "s", f.baseline);
    return fresh ? ExitCode::mismatches_found : ExitCode::ok;
  }
  for (const TargetStats& s : out.result.stats)
    if (s.mismatches) return ExitCode::mismatches_found;
  return ExitCode::ok;
}

}  // namespace polyaudit::cli
