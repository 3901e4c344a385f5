// polyaudit merge LOG...: the logs of several machines or shards as one,
// each finding signature once (the first seen).
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "polyaudit/io/text_file.h"
#include "polyaudit/report/jsonl.h"
#include "polyaudit/report/report.h"

namespace polyaudit::cli {

std::function<ExitCode()> setup_merge(CLI::App* sub) {
  struct Flags {
    std::vector<std::string> logs;
    std::string out;
  };
  auto f = std::make_shared<Flags>();
  sub->add_option("logs", f->logs, "JSONL logs (from audit or fuzz --log)")->required();
  sub->add_option("--out", f->out, "the merged log (written atomically)")->required();
  return [f] {
    std::set<std::string> seen;
    std::string merged;
    std::size_t records = 0;
    std::string err;
    for (const std::string& path : f->logs) {
      JsonRecords log;
      if (!read_jsonl(path, &log, &err)) {
        fmt::print(stderr, "polyaudit: {}\n", err);
        return ExitCode::usage_or_input_error;
      }
      if (log.partial_bytes) fmt::print(stderr, "polyaudit: {}\n", partial_line_notice(path, log));
      std::vector<std::string> signatures;
      if (!record_signatures(path, log, &signatures, &err)) {
        fmt::print(stderr, "polyaudit: {}\n", err);
        return ExitCode::usage_or_input_error;
      }
      records += signatures.size();
      for (std::size_t k = 0; k < signatures.size(); ++k)
        if (seen.insert(signatures[k]).second) merged += log.records[k].value.dump() + "\n";
    }
    if (!write_file_atomically(f->out, merged, &err)) {
      fmt::print(stderr, "polyaudit: {}\n", err);
      return ExitCode::internal_error;
    }
    fmt::print("merge: {} records, {} distinct signatures, written to {}\n", records, seen.size(), f->out);
    return ExitCode::ok;
  };
}

}  // namespace polyaudit::cli
