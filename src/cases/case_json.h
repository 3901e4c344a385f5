#pragma once
// Reading and writing cases as JSON. Every double is written as a hexfloat
// string; reading accepts hexfloat or decimal, as strings or JSON numbers.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cases/case.h"
#include "cases/json_text.h"

namespace polyaudit {

/// The JSON object of a case, one line when dumped.
nlohmann::json case_to_json(const Case& c);

/// Parses one case object. On failure returns false and sets *err to
/// "field '<path>': <problem>". A log record's "case" member is accepted too.
bool case_from_json(const nlohmann::json& in, Case* out, std::string* err);

/// A case read from a file, with the line its record starts on.
struct LocatedCase {
  Case value;
  int line = 0;
};

/// Reads a file that holds one JSON document (any layout) or JSON Lines.
/// Errors read "<path>:<line>: <problem>", the line being where the record starts.
bool read_case_file(const std::string& path, std::vector<LocatedCase>* out, std::string* err);

/// Same as read_case_file, on text already in memory; `path` only names it.
bool parse_case_text(const std::string& text, const std::string& path, std::vector<LocatedCase>* out, std::string* err);

}  // namespace polyaudit
