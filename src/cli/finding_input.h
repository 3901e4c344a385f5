#pragma once
// Reading findings back: a case file, a JSONL log, a JSON report's
// witnesses, or a corpus entry, each as cases with what was found on them.
#include <string>
#include <vector>

#include "polyaudit/check/compare.h"

namespace polyaudit::cli {

struct InputFinding {
  Case value;
  std::string impl;        ///< empty for a plain case
  Mismatches classes = 0;  ///< empty for a plain case
  std::string token;
  std::string where;       ///< "<path>:<line>"
};

/// Reads every finding in `path`; errors name the file, line and field.
bool read_findings(const std::string& path, std::vector<InputFinding>* out, std::string* err);

/// Parses mismatch class names; false and *err on an unknown one.
bool parse_classes(const nlohmann::json& names, Mismatches* out, std::string* err);

}  // namespace polyaudit::cli
