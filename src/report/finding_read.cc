#include "report/finding_read.h"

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

bool findings_from_report(const json& report, const std::string& path, std::vector<RecordedFinding>* out,
                          std::string* err) {
  if (!report["results"].is_array()) {
    *err = fmt::format("{}:1: field 'results': expected an array", path);
    return false;
  }
  for (const json& r : report["results"]) {
    if (!r.is_object()) {
      *err = fmt::format("{}:1: field 'results[]': expected an object", path);
      return false;
    }
    for (const json& w : r.value("witnesses", json::array())) {
      // A witness names its classes "class"; its implementation is the result's
      json origin = w.is_object() ? w : json::object();
      origin["implementation"] = r.value("impl", "");
      if (origin.contains("class")) origin["classes"] = origin["class"];
      RecordedFinding f;
      if (!finding_from_json(w, origin, path + ":1", &f, err)) return false;
      out->push_back(std::move(f));
    }
  }
  return true;
}

}  // namespace polyaudit
