#include "report/finding_read.h"

#include <map>

#include <fmt/format.h>

#include "cases/case_json.h"

namespace polyaudit {

using nlohmann::json;

bool parse_classes(const json& names, Mismatches* out, std::string* err) {
  if (!names.is_array()) {
    *err = "expected an array of class names";
    return false;
  }
  *out = 0;
  for (const json& n : names) {
    bool known = false;
    for (Mismatch m : kAllMismatches)
      if (n.is_string() && n.get<std::string>() == name(m)) *out |= Mismatches(m), known = true;
    if (!known) {
      *err = fmt::format("unknown mismatch class {}", n.dump());
      return false;
    }
  }
  return true;
}

bool finding_from_json(const json& record, const json& origin, const std::string& where, RecordedFinding* out,
                       std::string* err) {
  std::string why;
  if (!case_from_json(record, &out->value, &why)) {
    *err = fmt::format("{}: {}", where, why);
    return false;
  }
  out->where = where;
  if (!origin.is_object()) return true;
  if (origin.contains("implementation")) {
    if (!origin["implementation"].is_string()) {
      *err = fmt::format("{}: field 'implementation': expected a string", where);
      return false;
    }
    out->impl = origin["implementation"].get<std::string>();
  }
  if (origin.contains("classes") && !parse_classes(origin["classes"], &out->classes, &why)) {
    *err = fmt::format("{}: field 'classes': {}", where, why);
    return false;
  }
  out->token = origin.contains("token") && origin["token"].is_string() ? origin["token"].get<std::string>() : "";
  return true;
}

bool is_report(const json& j) { return j.is_object() && j.contains("results"); }

bool findings_from_report(const json& report, ReportWitnesses which, const std::string& path,
                          std::vector<RecordedFinding>* out, std::string* err) {
  if (!report["results"].is_array()) {
    *err = fmt::format("{}:1: field 'results': expected an array", path);
    return false;
  }
  const auto add = [&](const json& w, const std::string& impl) {
    // A witness names its classes "class" (a class witness) or "classes"; its implementation is the result's
    json origin = w.is_object() ? w : json::object();
    origin["implementation"] = impl;
    if (origin.contains("class")) origin["classes"] = origin["class"];
    RecordedFinding f;
    if (!finding_from_json(w, origin, path + ":1", &f, err)) return false;
    out->push_back(std::move(f));
    return true;
  };
  for (std::size_t i = 0; i < report["results"].size(); ++i) {
    const json& r = report["results"][i];
    if (!r.is_object()) {
      *err = fmt::format("{}:1: field 'results[{}]': expected an object", path, i);
      return false;
    }
    const std::string impl = r.value("impl", "");
    if (which == ReportWitnesses::bugs && r.contains("bugs") && r["bugs"].is_array()) {
      // Each bug's witness is its witness bucket's
      std::map<std::string, const json*> buckets;  // into the report: no copy
      if (r.contains("buckets") && r["buckets"].is_array())
        for (const json& b : r["buckets"])
          if (b.is_object() && b.contains("id") && b["id"].is_string()) buckets[b["id"].get<std::string>()] = &b;
      for (std::size_t k = 0; k < r["bugs"].size(); ++k) {
        const json& bug = r["bugs"][k];
        const json* bucket = nullptr;
        if (bug.is_object() && bug.contains("witness") && bug["witness"].is_object() &&
            bug["witness"].contains("bucket") && bug["witness"]["bucket"].is_string())
          if (const auto it = buckets.find(bug["witness"]["bucket"].get<std::string>()); it != buckets.end())
            bucket = it->second;
        if (!bucket || !bucket->contains("witness")) {
          *err = fmt::format(
              "{}:1: field 'results[{}].bugs[{}].witness.bucket': expected the id of one of the "
              "result's buckets, with its witness",
              path, i, k);
          return false;
        }
        if (!add((*bucket)["witness"], impl)) return false;
      }
      continue;
    }
    for (const json& w : r.value("witnesses", json::array()))
      if (!add(w, impl)) return false;
  }
  return true;
}

}  // namespace polyaudit
