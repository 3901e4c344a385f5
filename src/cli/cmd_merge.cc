// polyaudit merge LOG...: the logs of several machines or shards as one
// (the library's LogMerge, report/merge.h).
#include <fmt/format.h>

#include "commands.h"
#include "io/text_file.h"
#include "report/merge.h"
#include "report/outputs.h"

namespace polyaudit::cli {

std::function<ExitCode()> setup_merge(CLI::App* sub) {
  struct Flags {
    std::vector<std::string> logs;
    std::string out, summary;
    std::size_t examples = 8;
  };
  auto f = std::make_shared<Flags>();
  sub->add_option("logs", f->logs, "JSONL logs (from audit or fuzz --log)")->required();
  sub->add_option("--out", f->out, "the merged log (written atomically)")->required();
  sub->add_option("--log-examples", f->examples, "findings kept per bucket (default 8)")
      ->check(CLI::Range(std::size_t(1), std::size_t(1) << 20));
  sub->add_option("--summary", f->summary, "write the merged buckets as JSON, largest first");
  return [f] {
    std::string err;
    // Each file once, in one role: a log given twice, or the output over an input, is refused
    std::vector<std::pair<std::string, std::string>> files;
    for (std::size_t k = 0; k < f->logs.size(); ++k) files.emplace_back(fmt::format("log {}", k + 1), f->logs[k]);
    files.emplace_back("--out", f->out), files.emplace_back("--summary", f->summary);
    if (!check_one_role_per_file(files, &err)) {
      fmt::print(stderr, "polyaudit: merge: {}\n", err);
      return ExitCode::usage_or_input_error;
    }
    LogMerge m(f->examples);
    for (const std::string& path : f->logs) {
      std::string notice;
      const bool added = m.add(path, &err, &notice);
      if (!notice.empty()) fmt::print(stderr, "polyaudit: {}\n", notice);
      if (!added) {
        fmt::print(stderr, "polyaudit: {}\n", err);
        return ExitCode::usage_or_input_error;
      }
    }
    if (!write_file_atomically(f->out, m.text(), &err) ||
        (!f->summary.empty() && !write_file_atomically(f->summary, m.summary().dump(1) + "\n", &err))) {
      fmt::print(stderr, "polyaudit: {}\n", err);
      return ExitCode::internal_error;
    }
    fmt::print("merge: {} records, {} distinct signatures, {} kept in {} buckets, written to {}\n", m.records(),
               m.signatures(), m.kept(), m.buckets(), f->out);
    return ExitCode::ok;
  };
}

}  // namespace polyaudit::cli
