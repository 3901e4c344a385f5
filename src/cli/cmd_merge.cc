// polyaudit merge LOG...: the logs of several machines or shards as one,
// each finding signature once (the first seen).
#include <fstream>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.h"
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
    for (const std::string& path : f->logs) {
      std::ifstream in(path);
      if (!in) {
        fmt::print(stderr, "polyaudit: {}: cannot open\n", path);
        return ExitCode::usage_or_input_error;
      }
      std::string line;
      for (int n = 1; std::getline(in, line); ++n) {
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
        if (j.is_discarded() || !j.is_object()) {
          fmt::print(stderr, "polyaudit: {}:{}: invalid JSON record\n", path, n);
          return ExitCode::usage_or_input_error;
        }
        if (!j.contains("signature") || !j["signature"].is_string()) {
          fmt::print(stderr, "polyaudit: {}:{}: field 'signature': missing or not a string\n", path, n);
          return ExitCode::usage_or_input_error;
        }
        ++records;
        if (seen.insert(j["signature"].get<std::string>()).second) merged += j.dump() + "\n";
      }
    }
    std::string err;
    if (!write_file_atomically(f->out, merged, &err)) {
      fmt::print(stderr, "polyaudit: {}\n", err);
      return ExitCode::internal_error;
    }
    fmt::print("merge: {} records, {} distinct signatures, written to {}\n", records, seen.size(), f->out);
    return ExitCode::ok;
  };
}

}  // namespace polyaudit::cli
