#include "report/buckets.h"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "cases/json_text.h"
#include "io/text_file.h"
#include "report/report.h"

namespace polyaudit {

using nlohmann::json;

namespace {

/// A witness's size as `mismatch:` lines print it: vertices, and the most significant bits of any coordinate.
std::pair<std::size_t, int> witness_size(const Finding& f) {
  const CaseMeasure m = measure_case(f.value);
  return {m.vertices, m.max_bits};
}

}  // namespace

std::string target_key(const Target& t) {
  return fmt::format("{}|{}|{}", t.impl->name, name(t.impl->lane), name(t.kind));
}

namespace {

/// The key of a report's result (its fields checked), as target_key says it.
std::string target_key_of(const json& result) {
  return fmt::format("{}|{}|{}", result["impl"].get<std::string>(), result["lane"].get<std::string>(),
                     result["test"].get<std::string>());
}

/// Why a baseline's bucket cannot be carried into this run's report ("" if it can): the fields
/// polyaudit reads or copies must have their report-schema types.
std::string bucket_problem(const json& b) {
  if (!b.is_object()) return "expected an object";
  if (!b.contains("id") || !b["id"].is_string() || b["id"].get<std::string>().size() != 16)
    return "field 'id': expected 16 hex digits";
  for (const char* text : {"label", "baseline"})
    if (b.contains(text) && !b[text].is_string()) return fmt::format("field '{}': expected a string", text);
  for (const char* count : {"count", "first_index"})
    if (b.contains(count) && !b[count].is_number_unsigned()) return fmt::format("field '{}': expected a count", count);
  if (b.contains("key")) {
    const json& k = b["key"];
    if (!k.is_object()) return "field 'key': expected an object";
    if (k.contains("location") && !k["location"].is_string()) return "field 'key.location': expected a string";
    if (k.contains("classes") && !(k["classes"].is_array() && std::all_of(k["classes"].begin(), k["classes"].end(),
                                                                          [](const json& c) { return c.is_string(); })))
      return "field 'key.classes': expected an array of class names";
  }
  return "";
}

/// Why a baseline's bug cannot be compared with this run's ("" if it can).
std::string bug_problem(const json& b) {
  if (!b.is_object()) return "expected an object";
  if (!b.contains("id") || !b["id"].is_string() || b["id"].get<std::string>().size() != 16)
    return "field 'id': expected 16 hex digits";
  if (b.contains("label") && !b["label"].is_string()) return "field 'label': expected a string";
  if (b.contains("place") && !b["place"].is_string()) return "field 'place': expected a string";
  if (b.contains("classes") && !(b["classes"].is_array() && std::all_of(b["classes"].begin(), b["classes"].end(),
                                                                        [](const json& c) { return c.is_string(); })))
    return "field 'classes': expected an array of class names";
  return "";
}

}  // namespace

bool read_baseline(const std::string& path, Baseline* out, std::string* err) {
  std::error_code ec;
  if (const auto size = std::filesystem::file_size(path, ec); !ec && size > kMaxBaselineBytes) {
    *err = fmt::format(
        "{}: {} bytes, more than a baseline may have ({} MiB; a report of `audit --report` is far "
        "smaller)",
        path, size, kMaxBaselineBytes >> 20);
    return false;
  }
  std::string text;
  if (!read_text_file(path, &text, err)) return false;
  json j;
  if (!parse_json_document(text, path, &j, err)) return false;  // the parse error, with its line
  const auto bad = [&](const std::string& where, const std::string& what) {
    *err =
        fmt::format("{}:1: field '{}': {} (expected a JSON report of `polyaudit audit --report`)", path, where, what);
    return false;
  };
  if (!j.is_object() || !j.contains("results") || !j["results"].is_array()) return bad("results", "missing");
  out->path = path;
  if (j.contains("seed") && j["seed"].is_number_unsigned()) out->seed = j["seed"].get<std::uint64_t>();
  if (j.contains("cases_per_kind") && j["cases_per_kind"].is_number_unsigned())
    out->cases_per_kind = j["cases_per_kind"].get<std::uint64_t>();
  for (std::size_t r = 0; r < j["results"].size(); ++r) {
    const json& e = j["results"][r];
    const std::string where = fmt::format("results[{}]", r);
    for (const char* field : {"impl", "lane", "test"})
      if (!e.is_object() || !e.contains(field) || !e[field].is_string())
        return bad(where, fmt::format("no '{}'", field));
    if (!e.contains("buckets") || !e["buckets"].is_array())
      return bad(where, "no 'buckets' (a report written before buckets existed)");
    auto& known = out->buckets[target_key_of(e)];
    for (std::size_t b = 0; b < e["buckets"].size(); ++b) {
      const json& bucket = e["buckets"][b];
      if (const std::string why = bucket_problem(bucket); !why.empty())
        return bad(fmt::format("{}.buckets[{}]", where, b), why);
      if (bucket.value("baseline", "") == "absent") continue;  // gone already in that run
      known[bucket["id"].get<std::string>()] = bucket;
    }
    if (!e.contains("bugs")) continue;  // a report written before bugs existed
    if (!e["bugs"].is_array()) return bad(where + ".bugs", "expected an array");
    auto& bugs = out->bugs[target_key_of(e)];
    for (std::size_t b = 0; b < e["bugs"].size(); ++b) {
      const json& bug = e["bugs"][b];
      if (const std::string why = bug_problem(bug); !why.empty()) return bad(fmt::format("{}.bugs[{}]", where, b), why);
      json& kept = bugs[bug["id"].get<std::string>()] = {{"id", bug["id"]}, {"label", bug.value("label", "")}};
      for (const char* field : {"classes", "place"})
        if (bug.contains(field)) kept[field] = bug[field];
    }
  }
  return true;
}

BucketDiff diff_buckets(const Target& t, const TargetStats& s, const Baseline* baseline) {
  BucketDiff d;
  const std::map<std::string, json>* known = nullptr;
  if (baseline) {
    const auto it = baseline->buckets.find(target_key(t));
    if (it != baseline->buckets.end()) known = &it->second;
  }
  for (const Bucket* b : buckets_by_count(s.buckets))
    (known && known->count(b->id) ? d.unchanged : d.fresh).push_back(b);
  if (known)
    for (const auto& [id, entry] : *known)
      if (!s.buckets.count(id)) d.absent.push_back(entry);
  return d;
}

std::size_t new_bucket_count(const std::vector<Target>& targets, const CampaignResult& r, const Baseline* baseline) {
  std::size_t n = 0;
  for (std::size_t t = 0; t < targets.size(); ++t) n += diff_buckets(targets[t], r.stats[t], baseline).fresh.size();
  return n;
}

std::string_view baseline_state(const Baseline* baseline, const BucketDiff& d, const Bucket* b) {
  if (!baseline) return "new";
  for (const Bucket* u : d.unchanged)
    if (u == b) return "unchanged";
  return "new";
}

json bucket_json(const Target& t, const Bucket& b, std::string_view state) {
  json witness = finding_record(b.witness, t);
  witness["minimized"] = b.witness.minimized;
  const auto [vertices, bits] = witness_size(b.witness);
  witness["vertices"] = vertices;
  witness["bits"] = bits;
  json examples = json::array();
  for (const Finding& f : b.examples) examples.push_back(finding_record(f, t));
  json j{{"id", b.id},
         {"label", b.label()},
         {"key", bucket_key_json(b.key)},
         {"always", shared_json(b.always)},
         {"mostly", shared_json(b.prevalence.at_least(kMostlyShare))},
         {"count", b.count},
         {"first_index", b.first_index},
         {"first_seconds", b.first_seconds},
         {"baseline", std::string(state)}};
  j["witness"] = std::move(witness);  // moved, not copied (an initializer list copies)
  j["examples"] = std::move(examples);
  return j;
}

json buckets_json(const Target& t, const TargetStats& s, const Baseline* baseline) {
  const BucketDiff d = diff_buckets(t, s, baseline);
  json out = json::array();
  for (const Bucket* b : buckets_by_count(s.buckets)) out.push_back(bucket_json(t, *b, baseline_state(baseline, d, b)));
  for (json absent : d.absent) {
    absent["baseline"] = "absent";
    out.push_back(std::move(absent));
  }
  return out;
}

std::string buckets_text(const std::vector<Target>& targets, const CampaignResult& r, const Baseline* baseline,
                         std::size_t per_target) {
  std::string out;
  std::size_t total = 0;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const TargetStats& s = r.stats[t];
    const BucketDiff d = diff_buckets(targets[t], s, baseline);
    total += s.buckets.size();
    if (s.buckets.empty() && d.absent.empty()) continue;
    out += fmt::format("{} {} ({}): {} distinct bucket{}", targets[t].impl->name, name(targets[t].kind),
                       name(targets[t].impl->lane), s.buckets.size(), s.buckets.size() == 1 ? "" : "s");
    if (baseline)
      out += fmt::format(" ({} new, {} unchanged, {} fixed since baseline)", d.fresh.size(), d.unchanged.size(),
                         d.absent.size());
    out += "\n";
    std::size_t shown = 0;
    for (const Bucket* b : buckets_by_count(s.buckets)) {
      if (shown++ == per_target) {
        out += fmt::format("  ... {} more in the report\n", s.buckets.size() - per_target);
        break;
      }
      const auto [vertices, bits] = witness_size(b->witness);
      out +=
          fmt::format("  {}{} {:>8}  {}  witness {} vertices={} bits={}{}\n", b->id,
                      baseline ? (baseline_state(baseline, d, b) == "new" ? " NEW" : "    ") : "", b->count, b->label(),
                      replay_token(b->witness, targets[t]), vertices, bits, b->witness.minimized ? "" : " (as found)");
    }
  }
  return fmt::format("buckets: {} distinct over {} targets\n", total, targets.size()) + out;
}

}  // namespace polyaudit
