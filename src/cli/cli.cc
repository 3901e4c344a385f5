// polyaudit: the command-line driver, as a function a custom audit binary can call.
#include <cstdio>
#include <vector>

#include "commands.h"
#include "kinds/builtin.h"

namespace polyaudit::cli {
namespace {

const Command kCommands[] = {
    {"audit", "audit implementations against the exact oracles", setup_audit},
    {"fuzz", "long campaigns: sharded, resumable, deduplicated by signature", setup_fuzz},
    {"merge", "merge JSONL logs of several machines or shards, one record per signature", setup_merge},
    {"list", "list implementations, kinds, policies and lanes", setup_list},
    {"eval", "evaluate case files: exact truth and every applicable answer", setup_eval},
    {"minimize", "shrink findings (case, log, report) to readable witnesses", setup_minimize},
    {"corpus", "the regression corpus: add findings, update after a change", setup_corpus},
    {"replay", "re-run corpus entries; exit 1 when any answer differs", setup_replay},
    {"show", "draw a case as SVG, with the doubles around it", setup_show},
    {"grid", "danger maps: the ulp grid around a degenerate configuration, PNG and SVG", setup_grid},
    {"serve-plugin", "", setup_serve_plugin},
};

}  // namespace

bool load_findings(const std::string& path, std::vector<RecordedFinding>* out) {
  std::string notice, err;
  if (!read_findings(path, out, &notice, &err)) {
    std::fprintf(stderr, "polyaudit: %s\n", err.c_str());
    return false;
  }
  if (!notice.empty()) std::fprintf(stderr, "polyaudit: %s\n", notice.c_str());
  return true;
}

int run(int argc, char** argv) {
  register_builtin_kinds();
  CLI::App app{"polyaudit: exact-arithmetic robustness checker for floating-point inside tests"};
  app.require_subcommand(1);
  std::vector<std::pair<CLI::App*, std::function<ExitCode()>>> runs;
  for (const Command& c : kCommands) {
    CLI::App* sub = app.add_subcommand(c.name, c.help);
    runs.emplace_back(sub, c.setup(sub));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : int(ExitCode::usage_or_input_error);
  }
  try {
    for (auto& [sub, run] : runs)
      if (sub->parsed()) return int(run());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "polyaudit: internal error: %s\n", e.what());
    return int(ExitCode::internal_error);
  }
  return int(ExitCode::usage_or_input_error);
}

}  // namespace polyaudit::cli
