#include "report/merge.h"

#include <algorithm>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "cases/json_text.h"
#include "report/jsonl.h"

namespace polyaudit {

bool LogMerge::add(const std::string& path, std::string* err, std::string* notice) {
  JsonRecords log;
  if (!read_jsonl(path, &log, err)) return false;
  if (log.partial_bytes && notice) *notice = partial_line_notice(path, log);
  std::map<std::string, nlohmann::json> last_count;  // this log's
  for (const JsonRecord& r : log.records) {
    const auto bad = [&](const std::string& what) {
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
      findings_ += r.value.dump() + "\n";
      continue;
    }
    if (!r.value.contains("signature") || !r.value["signature"].is_string())
      return bad("field 'signature': missing or not a string");
    const std::string id = fmt::format("{} {}", r.value.value("token", ""), r.value["signature"].get<std::string>());
    if (const auto [it, fresh] = record_logs_.emplace(id, path); !fresh && it->second != path)
      return bad(fmt::format("the same record as in {} (token {}): the logs overlap; merge each log once", it->second,
                             r.value.value("token", "?")));
    ++records_;
    if (!seen_.insert(r.value["signature"].get<std::string>()).second) continue;
    // A record of a log written before buckets has none: kept, in no bucket
    if (r.value.contains("bucket") && r.value["bucket"].is_string()) {
      Bucket& b = buckets_[r.value["bucket"].get<std::string>()];
      if (b.examples >= examples_) continue;
      ++b.examples;
    }
    findings_ += r.value.dump() + "\n";
    ++kept_;
  }
  for (const auto& [id, record] : last_count) {
    Bucket& b = buckets_[id];
    b.count += record["count"].get<std::uint64_t>();
    if (b.header.is_null()) b.header = record;
  }
  return true;
}

std::string LogMerge::text() const {
  std::string out = findings_;
  for (const auto& [id, b] : buckets_) {
    if (b.header.is_null()) continue;  // findings of a log killed before its counts: no count to add
    nlohmann::json r = b.header;
    r["bucket"] = id, r["count"] = b.count, r["examples"] = b.examples;
    out += r.dump() + "\n";
  }
  return out;
}

nlohmann::json LogMerge::summary() const {
  std::vector<std::pair<std::string, const Bucket*>> order;
  order.reserve(buckets_.size());
  for (const auto& [id, b] : buckets_) order.emplace_back(id, &b);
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

}  // namespace polyaudit
