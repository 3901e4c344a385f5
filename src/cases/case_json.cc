#include "cases/case_json.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>

#include <fmt/format.h>

#include "cases/case_reader.h"
#include "cases/json_text.h"
#include "io/text_file.h"
#include "kinds/kind_module.h"

namespace polyaudit {
namespace {

using nlohmann::json;

/// A cells case's "cells": an array of at least two polygons of the kind.
bool read_cells(const CaseReader& r, const json& obj, const KindModule& m, Case* c) {
  const json& cells = obj["cells"];
  if (!cells.is_array()) return r.fail("cells", fmt::format("expected an array of cells, got {}", cells.type_name()));
  if (cells.size() < 2) return r.fail("cells", fmt::format("need at least 2 cells, got {}", cells.size()));
  if (cells.size() > 4096) return r.fail("cells", fmt::format("{} cells: more than the limit of 4096", cells.size()));
  c->cells.resize(cells.size());
  std::size_t total = 0;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    c->cells[k].kind = c->kind;
    const std::string field = fmt::format("cells[{}]", k);
    if (!m.read_polygon(r, cells[k], field, &c->cells[k])) return false;
    total += vertex_count(c->cells[k]);
    if (total > kMaxCaseVertices)
      return r.fail(field, fmt::format("more than the limit of {} vertices in all cells", kMaxCaseVertices));
  }
  return true;
}

}  // namespace

nlohmann::json case_to_json(const Case& c) {
  const KindModule& m = kind_module(c.kind);
  json j;
  j["kind"] = std::string(name(c.kind));
  if (is_cells_case(c)) {
    json cells = json::array();
    for (const Case& cell : c.cells) cells.push_back(m.write_polygon(cell));
    j["cells"] = cells;
  } else {
    j[std::string(m.polygon_field(c.kind))] = m.write_polygon(c);
  }
  m.write_query(c, j);
  return j;
}

bool case_from_json(const nlohmann::json& in, Case* out, std::string* err) {
  CaseReader r{err};
  const json* jp = &in;
  if (in.is_object() && in.contains("case") && in["case"].is_object()) jp = &in["case"];
  const json& j = *jp;
  if (!j.is_object()) return r.fail("(case)", fmt::format("expected an object, got {}", j.type_name()));
  const json* kind = r.member(j, "kind");
  if (!kind) return false;
  if (!kind->is_string()) return r.fail("kind", fmt::format("expected a string, got {}", kind->type_name()));
  auto k = parse_kind(kind->get_ref<const std::string&>());
  if (!k) return r.fail("kind", fmt::format("unknown kind '{}'", kind->get<std::string>()));
  Case c;
  c.kind = *k;
  const KindModule& m = kind_module(c.kind);
  const bool cells = j.contains("cells");
  if (cells && !has_cells_checks(c.kind))
    return r.fail("cells", fmt::format("kind '{}' has no cells cases", name(c.kind)));
  const std::string polygon(m.polygon_field(c.kind));
  std::set<std::string> allowed{"kind", "note", cells ? "cells" : polygon};
  allowed.insert(m.query_fields->begin(), m.query_fields->end());
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!allowed.count(it.key())) return r.fail(it.key(), fmt::format("unknown field for kind '{}'", name(c.kind)));
  if (cells) {
    if (!read_cells(r, j, m, &c)) return false;
  } else {
    const json* p = r.member(j, polygon);
    if (!p || !m.read_polygon(r, *p, polygon, &c)) return false;
  }
  if (!m.read_query(r, j, &c)) return false;
  *out = std::move(c);
  return true;
}

bool parse_case_text(const std::string& text, const std::string& path, std::vector<LocatedCase>* out,
                     std::string* err) {
  JsonRecords records;
  if (!parse_json_records(text, path, JsonReadOptions{}, &records, err)) return false;
  if (records.records.empty()) {
    *err = fmt::format("{}:1: no case in file", path);
    return false;
  }
  for (JsonRecord& r : records.records) {
    if (is_summary_record(r.value)) continue;
    LocatedCase lc;
    lc.line = r.line;
    std::string why;
    if (!case_from_json(r.value, &lc.value, &why)) {
      *err = fmt::format("{}:{}: {}", path, r.line, why);
      return false;
    }
    out->push_back(std::move(lc));
  }
  return true;
}

bool read_case_file(const std::string& path, std::vector<LocatedCase>* out, std::string* err) {
  std::string text;
  return read_text_file(path, &text, err) && parse_case_text(text, path, out, err);
}

}  // namespace polyaudit
