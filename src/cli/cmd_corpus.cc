// polyaudit corpus add|update, and polyaudit replay: the regression corpus.
#include <filesystem>

#include <fmt/format.h>

#include "commands.h"
#include "polyaudit/corpus/finding_input.h"
#include "polyaudit/cases/case_json.h"
#include "polyaudit/corpus/corpus.h"
#include "polyaudit/generate/byte_decoder.h"
#include "polyaudit/oracle/oracle.h"
#include "polyaudit/minimize/minimize.h"
#include "polyaudit/io/text_file.h"
#include "polyaudit/report/report.h"

namespace polyaudit::cli {
namespace {

/// Minimizes a finding (when it names an implementation) and makes its entry.
bool entry_for(const RecordedFinding& in, bool do_minimize, double seconds, CorpusEntry* out, std::string* err) {
  if (in.impl.empty()) {
    *out = make_entry(in.value, nlohmann::json::object(), "");
    return true;
  }
  const Impl* impl = find_impl(in.impl);
  if (!impl || !applies(*impl, in.value.kind)) {
    *err = fmt::format("{}: field 'implementation': no implementation '{}' for kind '{}'", in.where, in.impl,
                       name(in.value.kind));
    return false;
  }
  Finding f;
  f.value = in.value;
  Scratch s;
  MinimizeOptions opt;
  opt.seconds = seconds;
  f.classes = in.classes ? in.classes : classify_case(*impl, in.value, opt.compare, s, &f.truth);
  if (do_minimize && f.classes) {
    const Minimized m = minimize(*impl, in.value, f.classes, opt);
    if (!m.verified) {
      *err = fmt::format("{}: the second oracle disagrees on the minimized case (internal error)", in.where);
      return false;
    }
    f.value = m.value, f.truth = m.truth, f.minimized = true;
  } else {
    f.truth = cgal_truth(f.value);
  }
  const nlohmann::json found_by{{"implementation", impl->name}, {"classes", mismatch_names(f.classes)},
                                {"token", in.token}, {"minimized", f.minimized}};
  *out = make_entry(f.value, found_by, finding_signature(f, Target{impl, in.value.kind}));
  return true;
}

}  // namespace

std::function<ExitCode()> setup_corpus(CLI::App* sub) {
  struct Flags {
    std::string dir = "tests/corpus";
    std::vector<std::string> files;
    bool no_minimize = false;
    double seconds = 2;
  };
  auto f = std::make_shared<Flags>();
  sub->require_subcommand(1);
  CLI::App* add = sub->add_subcommand("add", "add findings (log, report, case) to the corpus, minimized");
  add->add_option("files", f->files, "JSONL logs, JSON reports or case files")->required();
  add->add_option("--dir", f->dir, "corpus directory");
  add->add_flag("--no-minimize", f->no_minimize, "record the cases as found");
  add->add_option("--minimize-seconds", f->seconds, "minimizer bound per finding");
  CLI::App* update = sub->add_subcommand("update", "re-record every entry after a deliberate change; print the diff");
  update->add_option("--dir", f->dir, "corpus directory");
  CLI::App* seeds = sub->add_subcommand("seeds", "write fuzzer seed corpora (one folder per fuzz target) from the corpus");
  seeds->add_option("--dir", f->dir, "corpus directory");
  auto out = std::make_shared<std::string>();
  seeds->add_option("--out", *out, "folder for the seeds")->required();
  return [f, add, update, seeds, out] {
    if (seeds->parsed()) {
      int written = 0;
      std::string err;
      for (const std::string& path : corpus_files(f->dir)) {
        CorpusEntry e;
        if (!read_entry_file(path, &e, &err)) {
          fmt::print(stderr, "polyaudit: {}\n", err);
          return ExitCode::usage_or_input_error;
        }
        std::string target(name(e.value.kind));
        for (char& c : target)
          if (c == '-') c = '_';
        const auto bytes = encode_case(e.value);
        const std::filesystem::path dir = std::filesystem::path(*out) / ("fuzz_" + target);
        std::filesystem::create_directories(dir);
        std::filesystem::create_directories(std::filesystem::path(*out) / "fuzz_case_parser");
        if (!write_file_atomically((dir / e.signature).string(), std::string(bytes.begin(), bytes.end()), &err) ||
            !write_file_atomically((std::filesystem::path(*out) / "fuzz_case_parser" / e.signature).string(),
                                   case_to_json(e.value).dump(), &err)) {
          fmt::print(stderr, "polyaudit: {}\n", err);
          return ExitCode::internal_error;
        }
        ++written;
      }
      fmt::print("corpus: {} seeds written to {}\n", written, *out);
      return ExitCode::ok;
    }
    std::string err;
    if (add->parsed()) {
      int added = 0, known = 0;
      for (const std::string& file : f->files) {
        std::vector<RecordedFinding> input;
        if (!load_findings(file, &input)) return ExitCode::usage_or_input_error;
        for (const RecordedFinding& in : input) {
          CorpusEntry e;
          if (!entry_for(in, !f->no_minimize, f->seconds, &e, &err)) {
            fmt::print(stderr, "polyaudit: {}\n", err);
            return ExitCode::usage_or_input_error;
          }
          const std::string path = (std::filesystem::path(f->dir) / std::string(name(e.value.kind)) / (e.signature + ".json")).string();
          if (std::filesystem::exists(path)) {
            ++known;
            continue;
          }
          std::string written;
          if (!write_entry(f->dir, e, &written, &err)) {
            fmt::print(stderr, "polyaudit: {}\n", err);
            return ExitCode::internal_error;
          }
          fmt::print("corpus: added {}\n", written);
          ++added;
        }
      }
      fmt::print("corpus: {} added, {} already present\n", added, known);
      return ExitCode::ok;
    }
    (void)update;
    int changed = 0;
    const auto files = corpus_files(f->dir);
    for (const std::string& path : files) {
      CorpusEntry e;
      if (!read_entry_file(path, &e, &err)) {
        fmt::print(stderr, "polyaudit: {}\n", err);
        return ExitCode::usage_or_input_error;
      }
      const std::vector<Difference> diff = replay_entry(e);
      if (diff.empty()) continue;
      for (const Difference& d : diff) fmt::print("{}: {}: {} -> {}\n", path, d.field, d.recorded, d.received);
      e.expected = record_expected(e.value);
      e.answers = record_answers(e.value);
      if (!write_file_atomically(path, entry_to_json(e).dump(1) + "\n", &err)) {
        fmt::print(stderr, "polyaudit: {}\n", err);
        return ExitCode::internal_error;
      }
      ++changed;
    }
    fmt::print("corpus: {} of {} entries re-recorded\n", changed, files.size());
    return ExitCode::ok;
  };
}

std::function<ExitCode()> setup_replay(CLI::App* sub) {
  auto target = std::make_shared<std::string>();
  sub->add_option("path", *target, "a corpus file or directory")->required();
  return [target] {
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
      const std::vector<Difference> diff = replay_entry(e);
      for (const Difference& d : diff)
        fmt::print("replay: {}: {}: expected {}, received {}\n", path, d.field, d.recorded, d.received);
      if (!diff.empty()) ++differing;
    }
    fmt::print("replay: {} entries, {} differ\n", files.size(), differing);
    return differing ? ExitCode::mismatches_found : ExitCode::ok;
  };
}

}  // namespace polyaudit::cli
