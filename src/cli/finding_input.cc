#include "finding_input.h"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "polyaudit/cases/case_json.h"
#include "polyaudit/report/jsonl.h"

namespace polyaudit::cli {
namespace {

using nlohmann::json;

/// One record: a case, a log record, a report witness or a corpus entry.
bool read_record(const json& j, const std::string& where, InputFinding* f, std::string* err) {
  std::string why;
  if (!case_from_json(j, &f->value, &why)) {
    *err = fmt::format("{}: {}", where, why);
    return false;
  }
  f->where = where;
  const json* origin = &j;
  if (j.contains("found_by") && j["found_by"].is_object()) origin = &j["found_by"];
  if (origin->contains("implementation")) {
    if (!(*origin)["implementation"].is_string()) {
      *err = fmt::format("{}: field 'implementation': expected a string", where);
      return false;
    }
    f->impl = (*origin)["implementation"].get<std::string>();
  }
  if (origin->contains("classes") && !parse_classes((*origin)["classes"], &f->classes, &why)) {
    *err = fmt::format("{}: field 'classes': {}", where, why);
    return false;
  }
  f->token = origin->value("token", std::string());
  return true;
}

}  // namespace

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

bool read_findings(const std::string& path, std::vector<InputFinding>* out, std::string* err) {
  std::ifstream in(path);
  if (!in) {
    *err = fmt::format("{}: cannot open", path);
    return false;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  json whole;
  std::string why;
  if (!parse_json_document(text, path, &whole, &why)) {
    // not one document: JSON Lines, or an error worth reporting as it is
    if (text.find('\n') == std::string::npos || text.find('\n') + 1 >= text.size()) {
      *err = why;
      return false;
    }
    whole = json(json::value_t::discarded);
  }
  if (!whole.is_discarded() && whole.is_object() && whole.contains("results")) {
    // A JSON report: its witnesses, with their implementation and classes
    if (!whole["results"].is_array()) {
      *err = fmt::format("{}:1: field 'results': expected an array", path);
      return false;
    }
    for (const json& r : whole["results"])
      for (const json& w : r.value("witnesses", json::array())) {
        InputFinding f;
        json rec = w;
        rec["implementation"] = r.value("impl", "");
        if (rec.contains("class")) rec["classes"] = rec["class"];
        if (!read_record(rec, path + ":1", &f, err)) return false;
        out->push_back(std::move(f));
      }
    return true;
  }
  if (!whole.is_discarded()) {
    InputFinding f;
    if (!read_record(whole, path + ":1", &f, err)) return false;
    out->push_back(std::move(f));
    return true;
  }
  // JSON Lines (a log); parse_case_text gives the precise error for bad lines.
  // A killed writer's partial last line is reported and left out.
  JsonlContents log;
  if (parse_jsonl(text, path, &log, &why) && log.partial_bytes) {
    fmt::print(stderr, "polyaudit: {}\n", partial_line_notice(path, log));
    text.resize(log.complete_bytes);
  }
  std::vector<LocatedCase> cases;
  if (!parse_case_text(text, path, &cases, err)) return false;
  std::istringstream lines(text);
  std::string row;
  for (int line = 1; std::getline(lines, row); ++line) {
    if (row.find_first_not_of(" \t\r") == std::string::npos) continue;
    InputFinding f;
    if (!read_record(json::parse(row), fmt::format("{}:{}", path, line), &f, err)) return false;
    out->push_back(std::move(f));
  }
  return true;
}

}  // namespace polyaudit::cli
