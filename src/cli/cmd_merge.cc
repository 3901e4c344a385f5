// polyaudit merge LOG...: the logs of several machines or shards as one.
// Each finding signature is kept once; a bucket keeps at most --log-examples
// findings; bucket counts add up over the logs (within one log, the last
// count record of a bucket is its count: a resumed run writes cumulative ones).
#include <map>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "polyaudit/io/text_file.h"
#include "polyaudit/report/jsonl.h"
#include "polyaudit/report/outputs.h"

namespace polyaudit::cli {
namespace {

struct MergedBucket {
  nlohmann::json header;  ///< the count record's implementation, lane, kind, label
  std::uint64_t count = 0;
  std::size_t examples = 0;
};

/// The merged buckets as a JSON summary, largest first.
nlohmann::json bucket_summary(const std::map<std::string, MergedBucket>& buckets) {
  std::vector<std::pair<std::string, const MergedBucket*>> order;
  order.reserve(buckets.size());
  for (const auto& [id, b] : buckets) order.emplace_back(id, &b);
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.second->count > b.second->count; });
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [id, b] : order) {
    // A killed or stopped log has findings but no count records: its buckets' counts are not known
    nlohmann::json e = b->header.is_object() ? b->header : nlohmann::json::object();
    e.erase("record");
    e["bucket"] = id, e["count"] = b->count, e["examples"] = b->examples;
    if (!b->header.is_object()) e["count_known"] = false;
    out.push_back(e);
  }
  return {{"buckets", out}};
}

/// What the merge holds so far.
struct Merge {
  std::size_t examples = 8;  ///< per bucket
  std::set<std::string> seen;
  std::map<std::string, std::string> record_logs;  ///< "token signature" of each finding record -> its log
  std::map<std::string, MergedBucket> buckets;
  std::string text;
  std::size_t records = 0, kept = 0;
};

/// Adds one log: its findings (each signature once, up to m.examples per
/// bucket) and its buckets' last counts. False and *err naming the line.
bool add_log(const std::string& path, Merge& m, std::string* err) {
  JsonRecords log;
  if (!read_jsonl(path, &log, err)) return false;
  if (log.partial_bytes) fmt::print(stderr, "polyaudit: {}\n", partial_line_notice(path, log));
  std::map<std::string, nlohmann::json> last_count;  // this log's
  for (const JsonRecord& r : log.records) {
    const auto bad = [&](const char* what) {
      *err = fmt::format("{}:{}: {}", path, r.line, what);
      return false;
    };
    if (is_bucket_count_record(r.value)) {
      if (!r.value.contains("bucket") || !r.value["bucket"].is_string() || !r.value.contains("count") ||
          !r.value["count"].is_number_unsigned())
        return bad("field 'bucket'/'count': missing in a bucket-count record");
      last_count[r.value["bucket"].get<std::string>()] = r.value;
      continue;
    }
    if (is_summary_record(r.value)) {  // an oracle disagreement: kept as it is, for investigation
      m.text += r.value.dump() + "\n";
      continue;
    }
    if (!r.value.contains("signature") || !r.value["signature"].is_string())
      return bad("field 'signature': missing or not a string");
    // The same record in two logs: the logs overlap (one log twice, or a copy), and their counts would add up twice
    const std::string id = fmt::format("{} {}", r.value.value("token", ""), r.value["signature"].get<std::string>());
    if (const auto [it, fresh] = m.record_logs.emplace(id, path); !fresh && it->second != path)
      return bad(fmt::format("the same record as in {} (token {}): the logs overlap; merge each log once", it->second,
                             r.value.value("token", "?"))
                     .c_str());
    ++m.records;
    if (!m.seen.insert(r.value["signature"].get<std::string>()).second) continue;
    // A record of a log written before buckets has none: kept, in no bucket
    if (r.value.contains("bucket") && r.value["bucket"].is_string()) {
      MergedBucket& b = m.buckets[r.value["bucket"].get<std::string>()];
      if (b.examples >= m.examples) continue;
      ++b.examples;
    }
    m.text += r.value.dump() + "\n";
    ++m.kept;
  }
  for (const auto& [id, record] : last_count) {
    MergedBucket& b = m.buckets[id];
    b.count += record["count"].get<std::uint64_t>();
    if (b.header.is_null()) b.header = record;
  }
  return true;
}

}  // namespace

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
    Merge m;
    m.examples = f->examples;
    std::string err;
    // Each file once, in one role: a log given twice, or the output over an input, is refused
    std::vector<std::pair<std::string, std::string>> files;
    for (std::size_t k = 0; k < f->logs.size(); ++k) files.emplace_back(fmt::format("log {}", k + 1), f->logs[k]);
    files.emplace_back("--out", f->out), files.emplace_back("--summary", f->summary);
    if (!check_one_role_per_file(files, &err)) {
      fmt::print(stderr, "polyaudit: merge: {}\n", err);
      return ExitCode::usage_or_input_error;
    }
    for (const std::string& path : f->logs)
      if (!add_log(path, m, &err)) {
        fmt::print(stderr, "polyaudit: {}\n", err);
        return ExitCode::usage_or_input_error;
      }
    for (const auto& [id, b] : m.buckets) {
      if (b.header.is_null()) continue;  // findings of a log killed before its counts: no count to add
      nlohmann::json r = b.header;
      r["bucket"] = id, r["count"] = b.count, r["examples"] = b.examples;
      m.text += r.dump() + "\n";
    }
    if (!write_file_atomically(f->out, m.text, &err) ||
        (!f->summary.empty() && !write_file_atomically(f->summary, bucket_summary(m.buckets).dump(1) + "\n", &err))) {
      fmt::print(stderr, "polyaudit: {}\n", err);
      return ExitCode::internal_error;
    }
    fmt::print("merge: {} records, {} distinct signatures, {} kept in {} buckets, written to {}\n", m.records,
               m.seen.size(), m.kept, m.buckets.size(), f->out);
    return ExitCode::ok;
  };
}

}  // namespace polyaudit::cli
