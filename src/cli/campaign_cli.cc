#include "campaign_cli.h"

#include <unistd.h>

#include <csignal>
#include <fstream>
#include <set>
#include <thread>

#include <fmt/format.h>

#include "polyaudit/minimize/minimize.h"
#include "polyaudit/plugin_host/plugin_host.h"
#include "polyaudit/report/formats.h"
#include "polyaudit/report/jsonl.h"
#include "polyaudit/report/report.h"

namespace polyaudit::cli {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_interrupt(int) { g_stop = true; }

bool parse_shard(const std::string& s, std::uint32_t* k, std::uint32_t* n) {
  unsigned a = 0, b = 0;
  char slash = 0;
  if (std::sscanf(s.c_str(), "%u%c%u", &a, &slash, &b) != 3 || slash != '/' || b == 0 || a >= b) return false;
  *k = a, *n = b;
  return true;
}

std::string generator_name(const CampaignOptions& opt) { return opt.uniform_inputs ? "uniform" : "targeted"; }

/// The checkpoint: which blocks per group are done, for one seed, shard and generator.
bool read_checkpoint(const std::string& path, const CampaignOptions& opt, std::uint64_t* blocks, std::string* err) {
  std::ifstream in(path);
  if (!in) return true;  // nothing to resume yet
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("blocks_done") || !j["blocks_done"].is_number_unsigned()) {
    *err = fmt::format("{}:1: field 'blocks_done': missing or not a count (corrupt checkpoint)", path);
    return false;
  }
  if (j.value("seed", std::uint64_t(0)) != opt.seed || j.value("shard", std::string()) != fmt::format("{}/{}", opt.shard, opt.shards) ||
      j.value("generator", std::string("targeted")) != generator_name(opt)) {
    *err = fmt::format("{}:1: field 'seed'/'shard'/'generator': checkpoint is for another campaign", path);
    return false;
  }
  *blocks = j["blocks_done"].get<std::uint64_t>();
  return true;
}

bool write_checkpoint(const std::string& path, const CampaignOptions& opt, std::uint64_t blocks, std::string* err) {
  const nlohmann::json cp{{"seed", opt.seed}, {"shard", fmt::format("{}/{}", opt.shard, opt.shards)},
                          {"generator", generator_name(opt)}, {"blocks_done", blocks}};
  return write_file_atomically(path, cp.dump() + "\n", err);
}

/// Before a resumed run appends to its log: the signatures already there (so
/// that blocks re-run after the checkpoint log nothing twice), and the partial
/// last record of a killed run cut off and reported.
bool reopen_log_for_resume(const std::string& path, std::set<std::string>* signatures, std::string* err) {
  if (::access(path.c_str(), F_OK) != 0) return true;  // killed before its first record
  JsonlContents log;
  if (!read_jsonl(path, &log, err)) return false;
  std::vector<std::string> logged;
  if (!record_signatures(path, log, &logged, err)) return false;
  signatures->insert(logged.begin(), logged.end());
  if (log.partial_bytes) fmt::print(stderr, "polyaudit: {}; its finding is found again\n", partial_line_notice(path, log));
  return drop_partial_line(path, log, err);
}

}  // namespace

std::string self_executable() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  return n > 0 ? std::string(buf, std::size_t(n)) : std::string("polyaudit");
}

void add_campaign_options(CLI::App* sub, CampaignFlags& f) {
  sub->add_option("--impl", f.impls, "implementation name or glob (repeatable)");
  sub->add_option("--plugin", f.plugins, "audit your own function: PATH.so:SYMBOL (with --test; repeatable)");
  sub->add_option("--policy", f.policy, "a plugin's boundary convention: closed, open, half-open, reports-boundary, any");
  sub->add_option("--fill-rule", f.fill_rule, "a plugin's fill rule: evenodd or nonzero");
  sub->add_option("--timeout-ms", f.timeout_ms, "a plugin call slower than this is a `timeout`");
  sub->add_option("--test", f.test, "test kind, e.g. point-in-polygon");
  sub->add_option("--seed", f.seed, "campaign seed");
  sub->add_option("--seconds", f.seconds, "wall-clock budget in seconds")->check(CLI::Range(0.0, 1e7));
  sub->add_option("--cases", f.cases, "cases per kind (overrides --seconds; deterministic)")
      ->check(CLI::Range(std::uint64_t(0), std::uint64_t(1) << 48));
  sub->add_option("--jobs", f.jobs, "threads (default: all cores)")->check(CLI::Range(0, 1024));
  sub->add_option("--max-ulps", f.max_ulps, "barycentric-error threshold in ulps");
  sub->add_option("--report", f.report, "write the JSON report to FILE");
  sub->add_option("--log", f.log, "append every mismatch to FILE (JSON Lines)");
  sub->add_option("--markdown", f.markdown, "write a Markdown summary (for a pull-request comment)");
  sub->add_option("--sarif", f.sarif, "write SARIF 2.1.0 (for code scanning)");
  sub->add_option("--junit", f.junit, "write JUnit XML (a testcase per implementation x class)");
  sub->add_flag("--progress", f.progress, "live progress line on stderr (when a terminal)");
  sub->add_flag("--no-progress", f.no_progress, "no progress line");
  sub->add_flag("--quiet", f.quiet, "print only the summary line");
  sub->add_flag("--no-minimize", f.no_minimize, "keep witnesses as found");
  sub->add_option("--minimize-seconds", f.minimize_seconds, "minimizer bound per witness");
  sub->add_flag("--uniform", f.uniform, "baseline: uniform random inputs instead of the degeneracy-targeted generators");
  sub->add_flag("--verbose", f.verbose, "a mismatch line for every finding, not only the first of each class");
}

ExitCode run_campaign_command(const CampaignFlags& f, bool is_fuzz) {
  std::vector<Kind> kinds;
  if (!f.test.empty()) {
    const auto k = parse_kind(f.test);
    if (!k) {
      fmt::print(stderr, "polyaudit: --test: unknown kind '{}'\n", f.test);
      return ExitCode::usage_or_input_error;
    }
    kinds.push_back(*k);
  }
  if (!f.plugins.empty()) {
    const auto policy = parse_policy(f.policy);
    const auto fill = parse_fill_rule(f.fill_rule);
    if (!policy || !fill || kinds.size() != 1 || !plugin_kind_supported(kinds[0]) || f.timeout_ms <= 0) {
      fmt::print(stderr, "polyaudit: --plugin: {}\n",
                 !policy ? fmt::format("--policy: unknown policy '{}'", f.policy)
                 : !fill ? fmt::format("--fill-rule: unknown fill rule '{}'", f.fill_rule)
                 : f.timeout_ms <= 0 ? std::string("--timeout-ms must be positive")
                 : kinds.empty() ? std::string("--test KIND is required with a plugin")
                                 : fmt::format("kind '{}' has no plugin signature (see include/polyaudit/plugin.h)", f.test));
      return ExitCode::usage_or_input_error;
    }
    enable_plugins(self_executable(), f.timeout_ms);
    for (const std::string& spec : f.plugins) {
      std::string why;
      if (!probe_plugin(spec, kinds[0], &why)) {
        fmt::print(stderr, "polyaudit: --plugin {}: {}\n", spec, why);
        return ExitCode::usage_or_input_error;
      }
      register_implementation(make_plugin_impl(spec, kinds[0], *policy, *fill));
    }
  }
  std::vector<std::string> globs = f.impls;
  if (!f.plugins.empty() && globs.empty()) globs.push_back("plugin:*");
  const std::vector<Target> targets = builtin_targets(globs, kinds);
  if (targets.empty()) {
    fmt::print(stderr, "polyaudit: no implementation matches --impl/--test (see `polyaudit list`)\n");
    return ExitCode::usage_or_input_error;
  }
  CampaignOptions opt;
  opt.seed = f.seed;
  opt.seconds = f.seconds;
  opt.cases = f.cases;
  opt.jobs = f.jobs > 0 ? f.jobs : int(std::max(1u, std::thread::hardware_concurrency()));
  opt.compare.max_ulps = f.max_ulps;
  opt.uniform_inputs = f.uniform;
  opt.stop = &g_stop;
  if (!parse_shard(f.shard, &opt.shard, &opt.shards)) {
    fmt::print(stderr, "polyaudit: --shard: expected K/N with 0 <= K < N, got '{}'\n", f.shard);
    return ExitCode::usage_or_input_error;
  }
  std::string err;
  if (f.resume && !read_checkpoint(f.checkpoint, opt, &opt.first_block, &err)) {
    fmt::print(stderr, "polyaudit: {}\n", err);
    return ExitCode::usage_or_input_error;
  }
  std::set<std::string> seen;
  JsonlLog log;
  if (!f.log.empty() && ((f.resume && !reopen_log_for_resume(f.log, &seen, &err)) || !log.open(f.log, !f.resume, &err))) {
    fmt::print(stderr, "polyaudit: {}\n", err);
    return ExitCode::usage_or_input_error;
  }
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);

  bool log_failed = false;
  auto sink = [&](const Finding& fd, const Target& t) {
    if (f.dedup && !seen.insert(finding_signature(fd, t)).second) return;
    // Every finding as it happens with --verbose; otherwise the minimized witnesses at the end
    if (f.verbose)
      fmt::print("mismatch: {} {} {}\n", fmt::join(mismatch_names(fd.classes), ","), t.impl->name, replay_token(fd, t));
    if (log.is_open() && !log.write(finding_record(fd, t))) log_failed = true;
  };
  const bool show_progress = f.progress && !f.no_progress && !f.quiet && isatty(STDERR_FILENO);
  const bool checkpoints = is_fuzz && !f.checkpoint.empty();
  std::uint64_t checkpointed = opt.first_block;
  double checkpointed_at = 0;
  bool checkpoint_failed = false;
  auto progress = [&](const Progress& p) {
    // A checkpoint about every half second, of blocks whose findings are all in the log
    if (checkpoints && p.blocks_committed > checkpointed && p.seconds - checkpointed_at >= 0.5) {
      checkpoint_failed |= !write_checkpoint(f.checkpoint, opt, p.blocks_committed, &err);
      checkpointed = p.blocks_committed, checkpointed_at = p.seconds;
    }
    if (!show_progress) return;
    const double rate = p.seconds > 0 ? p.cases / p.seconds : 0;
    const double eta = opt.cases ? 0 : std::max(0.0, opt.seconds - p.seconds);
    fmt::print(stderr, "\r{:>10} cases  {:>9.0f} cases/s  {:>7} mismatches  ETA {:>5.1f} s ", p.cases, rate,
               p.mismatches, eta);
  };
  CampaignResult r = run_campaign(targets, opt, sink, progress);
  if (show_progress) fmt::print(stderr, "\n");
  MinimizeSummary minimized;
  if (!f.no_minimize) {
    MinimizeOptions mo;
    mo.seconds = f.minimize_seconds;
    mo.compare = opt.compare;
    minimized = minimize_witnesses(targets, r, mo, opt.jobs);
  }

  if (!f.quiet && !f.verbose)
    for (std::size_t t = 0; t < targets.size(); ++t)
      for (const Finding& w : r.stats[t].witnesses) {
        const CaseSize size = case_size(w.value, w.truth.degeneracy);
        fmt::print("mismatch: {} {} {} signature={} vertices={} bits={}{}\n", fmt::join(mismatch_names(w.classes), ","),
                   targets[t].impl->name, replay_token(w, targets[t]), finding_signature(w, targets[t]), size.vertices,
                   size.max_bits, w.minimized ? "" : " (as found)");
      }
  if (!f.quiet) fmt::print("{}{}", report_table(targets, r), affine_table(targets, r));
  std::uint64_t total = 0, cases = 0;
  for (const TargetStats& s : r.stats) total += s.mismatches, cases += s.cases;
  fmt::print("polyaudit: {} cases, {} mismatches, {} targets, {:.1f} s{}\n", cases, total, targets.size(), r.seconds,
             r.interrupted ? " (interrupted: partial report)" : "");
  if (!f.no_minimize && minimized.witnesses)
    fmt::print("polyaudit: minimized {} of {} witnesses: median vertices={} bits={} ({} unconfirmed, kept as found)\n",
               minimized.verified, minimized.witnesses, minimized.median_vertices, minimized.median_bits,
               minimized.unverified);
  nlohmann::json report = report_json(targets, r, opt);
  report["minimize"] = {{"enabled", !f.no_minimize}, {"witnesses", minimized.witnesses},
                        {"verified", minimized.verified}, {"unverified", minimized.unverified},
                        {"median_vertices", minimized.median_vertices}, {"median_bits", minimized.median_bits}};
  if (!f.report.empty() && !write_file_atomically(f.report, report.dump(1) + "\n", &err)) {
    fmt::print(stderr, "polyaudit: {}\n", err);
    return ExitCode::internal_error;
  }
  const std::pair<const std::string*, std::string> extra[] = {
      {&f.markdown, f.markdown.empty() ? "" : report_markdown(targets, r)},
      {&f.sarif, f.sarif.empty() ? "" : report_sarif(targets, r).dump(1) + "\n"},
      {&f.junit, f.junit.empty() ? "" : report_junit(targets, r)}};
  for (const auto& [path, text] : extra)
    if (!path->empty() && !write_file_atomically(*path, text, &err)) {
      fmt::print(stderr, "polyaudit: {}\n", err);
      return ExitCode::internal_error;
    }
  if (checkpoints) {
    if (!write_checkpoint(f.checkpoint, opt, r.blocks_done, &err) || checkpoint_failed) {
      fmt::print(stderr, "polyaudit: {}\n", err);
      return ExitCode::internal_error;
    }
  }
  if (log_failed) {
    fmt::print(stderr, "polyaudit: {}: write failed\n", f.log);
    return ExitCode::internal_error;
  }
  if (r.oracle_disagreements) {
    fmt::print(stderr, "polyaudit: INTERNAL ERROR: {} oracle disagreements (the two exact oracles differ)\n",
               r.oracle_disagreements);
    return ExitCode::internal_error;
  }
  return total ? ExitCode::mismatches_found : ExitCode::ok;
}

}  // namespace polyaudit::cli
