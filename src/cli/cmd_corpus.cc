// polyaudit corpus add|update, and polyaudit replay: the regression corpus.
#include <fmt/format.h>

#include "commands.h"
#include "corpus/maintain.h"
#include "plugin_flags.h"

namespace polyaudit::cli {
namespace {

struct CorpusFlags {
  std::string dir = "tests/corpus";
  std::vector<std::string> files;
  bool no_minimize = false;
  bool classes_only = false;
  double seconds = 2;
  std::string seeds_out;
  PluginFlags plugin;
};

/// The exit code of a corpus operation, its error printed.
ExitCode exit_code(CorpusStatus st, const std::string& err) {
  if (st == CorpusStatus::ok) return ExitCode::ok;
  fmt::print(stderr, "polyaudit: {}\n", err);
  return st == CorpusStatus::input_error ? ExitCode::usage_or_input_error : ExitCode::internal_error;
}

ExitCode run_add(const CorpusFlags& f) {
  AddResult added;
  std::vector<std::string> notices;
  std::string err;
  const EntryOptions opt{!f.no_minimize, f.seconds, f.classes_only ? ReportWitnesses::classes : ReportWitnesses::bugs};
  const CorpusStatus st = add_findings(f.dir, f.files, opt, &added, &notices, &err);
  for (const std::string& n : notices) fmt::print(stderr, "polyaudit: {}\n", n);
  for (const std::string& path : added.added) fmt::print("corpus: added {}\n", path);
  if (st != CorpusStatus::ok) return exit_code(st, err);
  fmt::print("corpus: {} added, {} already present\n", added.added.size(), added.known);
  return ExitCode::ok;
}

ExitCode run_update(const CorpusFlags& f) {
  std::vector<UpdatedEntry> updated;
  std::size_t files = 0;
  std::string err;
  const CorpusStatus st = update_corpus(f.dir, &updated, &files, &err);
  for (const UpdatedEntry& u : updated)
    for (const Difference& d : u.changes) fmt::print("{}: {}: {} -> {}\n", u.path, d.field, d.recorded, d.received);
  if (st != CorpusStatus::ok) return exit_code(st, err);
  fmt::print("corpus: {} of {} entries re-recorded\n", updated.size(), files);
  return ExitCode::ok;
}

ExitCode run_seeds(const CorpusFlags& f) {
  int written = 0;
  std::string err;
  if (const CorpusStatus st = write_fuzz_seeds(f.dir, f.seeds_out, &written, &err); st != CorpusStatus::ok)
    return exit_code(st, err);
  fmt::print("corpus: {} seeds written to {}\n", written, f.seeds_out);
  return ExitCode::ok;
}

}  // namespace

std::function<ExitCode()> setup_corpus(CLI::App* sub) {
  auto f = std::make_shared<CorpusFlags>();
  sub->require_subcommand(1);
  CLI::App* add =
      sub->add_subcommand("add", "add findings (log, report: each bug's witness, case) to the corpus, minimized");
  add->add_option("files", f->files, "JSONL logs, JSON reports or case files")->required();
  add->add_option("--dir", f->dir, "corpus directory");
  add->add_flag("--no-minimize", f->no_minimize, "record the cases as found");
  add->add_flag("--classes-only", f->classes_only,
                "from a JSON report, add the first witness of each class (default: each bug's witness)");
  add->add_option("--minimize-seconds", f->seconds, "minimizer bound per finding");
  add_plugin_options(add, f->plugin, true);
  CLI::App* update = sub->add_subcommand("update", "re-record every entry after a deliberate change; print the diff");
  update->add_option("--dir", f->dir, "corpus directory");
  add_plugin_options(update, f->plugin, true);
  CLI::App* seeds =
      sub->add_subcommand("seeds", "write fuzzer seed corpora (one folder per fuzz target) from the corpus");
  seeds->add_option("--dir", f->dir, "corpus directory");
  seeds->add_option("--out", f->seeds_out, "folder for the seeds")->required();
  return [f, add, seeds] {
    if (seeds->parsed()) return run_seeds(*f);
    if (!load_plugins(f->plugin)) return ExitCode::usage_or_input_error;
    if (add->parsed()) return run_add(*f);
    return run_update(*f);
  };
}

std::function<ExitCode()> setup_replay(CLI::App* sub) {
  auto target = std::make_shared<std::string>();
  auto plugin = std::make_shared<PluginFlags>();
  sub->add_option("path", *target, "a corpus file or directory")->required();
  add_plugin_options(sub, *plugin, true);
  return [target, plugin] {
    if (!load_plugins(*plugin, false)) return ExitCode::usage_or_input_error;
    const auto files = corpus_files(*target);
    if (files.empty()) {
      fmt::print(stderr, "polyaudit: {}: no corpus files\n", *target);
      return ExitCode::usage_or_input_error;
    }
    int differing = 0;
    for (const std::string& path : files) {
      CorpusEntry e;
      std::string err;
      if (!read_entry_file(path, &e, &err)) {
        fmt::print(stderr, "polyaudit: {}\n", err);
        return ExitCode::usage_or_input_error;
      }
      bool differs = false;
      for (const Difference& d : replay_entry(e)) {
        fmt::print("replay: {}: {}: expected {}, received {}{}\n", path, d.field, d.recorded, d.received,
                   d.informative ? " (informative: a built-in beside the plugins)" : "");
        differs |= !d.informative;
      }
      if (differs) ++differing;
    }
    fmt::print("replay: {} entries, {} differ\n", files.size(), differing);
    return differing ? ExitCode::mismatches_found : ExitCode::ok;
  };
}

}  // namespace polyaudit::cli
