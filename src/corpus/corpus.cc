#include "corpus/corpus.h"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "cases/case_json.h"
#include "check/domain.h"
#include "impl/registry.h"
#include "io/text_file.h"
#include "oracle/oracle.h"
#include "report/report.h"

namespace polyaudit {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// impl's answer to c as recorded: a cells case's is every cell's, in order.
json recorded_answer(const Impl& impl, const Case& c, Scratch& s) {
  if (!is_cells_case(c)) return answer_to_json(c.kind, run_impl(impl, c, s));
  json cells = json::array();
  for (std::size_t k = 0; k < c.cells.size(); ++k)
    cells.push_back(answer_to_json(c.kind, run_impl(impl, cell_case(c, k), s)));
  return cells;
}

}  // namespace

json record_expected(const Case& c) {
  json out;
  for (FillRule rule : {FillRule::evenodd, FillRule::nonzero}) {
    json& j = out[std::string(name(rule))];
    if (!is_cells_case(c)) {
      j = truth_to_json(cgal_truth(c), rule);
      continue;
    }
    j = json::array();
    for (std::size_t k = 0; k < c.cells.size(); ++k) j.push_back(truth_to_json(cgal_truth(cell_case(c, k)), rule));
  }
  return out;
}

void record_answers(const Case& c, json* answers, json* contracts) {
  *answers = json::object(), *contracts = json::object();
  Scratch s;
  for (const Impl& impl : registered_impls()) {
    if (!impl.available || !in_contract(impl, c)) continue;
    (*answers)[impl.name] = recorded_answer(impl, c, s);
    if (!impl.plugin.empty()) (*contracts)[impl.name] = contract_json(impl);
  }
}

CorpusEntry make_entry(const Case& c, json found_by, std::string signature) {
  CorpusEntry e;
  e.value = c;
  e.found_by = found_by.is_null() ? json::object() : std::move(found_by);
  e.signature = signature.empty() ? content_hash(case_to_json(c).dump()) : std::move(signature);
  e.expected = record_expected(c);
  record_answers(c, &e.answers, &e.contracts);
  return e;
}

json entry_to_json(const CorpusEntry& e) {
  json j{{"signature", e.signature}, {"kind", std::string(name(e.value.kind))},
         {"found_by", e.found_by},   {"case", case_to_json(e.value)},
         {"expected", e.expected},   {"answers", e.answers}};
  if (!e.contracts.empty()) j["contracts"] = e.contracts;
  return j;
}

bool entry_from_json(const json& j, CorpusEntry* out, std::string* err) {
  auto fail = [&](const std::string& field, const std::string& what) {
    *err = fmt::format("field '{}': {}", field, what);
    return false;
  };
  if (!j.is_object()) return fail("(entry)", fmt::format("expected an object, got {}", j.type_name()));
  for (const char* f : {"signature", "case", "expected", "answers"})
    if (!j.contains(f)) return fail(f, "missing");
  if (!j["signature"].is_string() || j["signature"].get<std::string>().empty())
    return fail("signature", "expected a non-empty string");
  std::string why;
  if (!case_from_json(j["case"], &out->value, &why)) return fail("case", why);
  if (!j["expected"].is_object() || !j["expected"].contains("evenodd") || !j["expected"].contains("nonzero"))
    return fail("expected", "expected an object with 'evenodd' and 'nonzero'");
  if (!j["answers"].is_object())
    return fail("answers", fmt::format("expected an object, got {}", j["answers"].type_name()));
  // A cells case records every cell's answer, in order
  const bool cells = is_cells_case(out->value);
  for (auto it = j["answers"].begin(); it != j["answers"].end(); ++it)
    if (cells ? !(it->is_array() && it->size() == out->value.cells.size()) : !it->is_object())
      return fail("answers." + it.key(),
                  cells ? fmt::format("expected an array of {} answers, one per cell", out->value.cells.size())
                        : std::string("expected an answer object"));
  if (j.contains("contracts") && !j["contracts"].is_object())
    return fail("contracts", fmt::format("expected an object, got {}", j["contracts"].type_name()));
  // Each plugin's contract: kind, scalar and policy as contract_json writes them, beside its answer
  const json& contracts = j.contains("contracts") ? j["contracts"] : json::object();
  for (auto it = contracts.begin(); it != contracts.end(); ++it) {
    const std::string& plugin = it.key();
    const json& contract = *it;
    const std::string field = "contracts." + plugin;
    if (!contract.is_object()) return fail(field, fmt::format("expected an object, got {}", contract.type_name()));
    for (const char* key : {"kind", "scalar", "policy"})
      if (!contract.contains(key) || !contract[key].is_string())
        return fail(field + "." + key, "missing or not a string");
    if (contract["kind"] != std::string(name(out->value.kind)))
      return fail(field + ".kind", "does not match the case's kind");
    if (!parse_policy(contract["policy"].get<std::string>()))
      return fail(field + ".policy", fmt::format("unknown policy {}", contract["policy"].dump()));
    if (!j["answers"].contains(plugin)) return fail("answers." + plugin, "missing: the entry records its contract");
  }
  if (j.contains("kind") && j["kind"] != std::string(name(out->value.kind)))
    return fail("kind", "does not match the case's kind");
  out->signature = j["signature"].get<std::string>();
  out->found_by = j.value("found_by", json::object());
  out->expected = j["expected"];
  out->answers = j["answers"];
  out->contracts = j.value("contracts", json::object());
  return true;
}

bool read_entry_file(const std::string& path, CorpusEntry* out, std::string* err) {
  std::string text;
  json j;
  if (!read_text_file(path, &text, err) || !parse_json_document(text, path, &j, err)) return false;
  std::string why;
  if (!entry_from_json(j, out, &why)) {
    *err = fmt::format("{}:1: {}", path, why);
    return false;
  }
  // An entry lives at <kind>/<signature>.json: a file renamed or moved is not what it says
  const fs::path p(path);
  if (p.filename().string() != out->signature + ".json") {
    *err = fmt::format("{}:1: field 'signature': '{}' does not match the file's name", path, out->signature);
    return false;
  }
  if (p.has_parent_path() && p.parent_path().filename().string() != name(out->value.kind)) {
    *err = fmt::format("{}:1: field 'kind': a {} entry in the folder '{}'", path, name(out->value.kind),
                       p.parent_path().filename().string());
    return false;
  }
  return true;
}

std::string entry_path(const std::string& dir, const CorpusEntry& e) {
  return (fs::path(dir) / std::string(name(e.value.kind)) / (e.signature + ".json")).string();
}

bool write_entry(const std::string& dir, const CorpusEntry& e, std::string* path, std::string* err) {
  const fs::path folder = fs::path(dir) / std::string(name(e.value.kind));
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) {
    *err = fmt::format("{}: cannot create: {}", folder.string(), ec.message());
    return false;
  }
  *path = entry_path(dir, e);
  return write_file_atomically(*path, entry_to_json(e).dump(1) + "\n", err);
}

std::vector<std::string> corpus_files(const std::string& path) {
  std::vector<std::string> out;
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) return {path};
  for (auto it = fs::recursive_directory_iterator(path, ec); !ec && it != fs::recursive_directory_iterator(); ++it)
    if (it->is_regular_file() && it->path().extension() == ".json") out.push_back(it->path().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Difference> replay_entry(const CorpusEntry& e) {
  std::vector<Difference> out;
  const json expected = record_expected(e.value);
  for (const char* rule : {"evenodd", "nonzero"})
    if (e.expected[rule] != expected[rule])
      out.push_back({fmt::format("expected.{}", rule), e.expected[rule].dump(), expected[rule].dump()});
  const std::string diff = oracles_difference(e.value);
  if (!diff.empty()) out.push_back({"oracles", "agreement", diff});
  Scratch s;
  for (auto it = e.answers.begin(); it != e.answers.end(); ++it) {
    const Impl* impl = find_impl(it.key());
    // A plugin entry requires its plugins' answers; beside them a built-in's is for information
    const bool informative = !e.contracts.empty() && !e.contracts.contains(it.key());
    if (!impl) {
      out.push_back({"answers." + it.key(), it->dump(), "(no such implementation)", informative});
      continue;
    }
    if (!impl->available) continue;
    if (e.contracts.contains(it.key()) && e.contracts[it.key()] != contract_json(*impl)) {
      out.push_back({"contracts." + it.key(), e.contracts[it.key()].dump(), contract_json(*impl).dump()});
      continue;
    }
    const json got = recorded_answer(*impl, e.value, s);
    if (got != *it) out.push_back({"answers." + it.key(), it->dump(), got.dump(), informative});
  }
  return out;
}

}  // namespace polyaudit
