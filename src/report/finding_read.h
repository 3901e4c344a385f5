#pragma once
// Reading findings back from the formats report/ writes: a JSONL log record
// (jsonl.h) and the witnesses of a JSON report (report.h). The writers'
// counterpart, field for field; docs/schema/ defines both formats.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "check/compare.h"

namespace polyaudit {

/// A finding read back: a case, and what was found on it when the record says.
struct RecordedFinding {
  Case value;
  std::string impl;        ///< empty for a plain case
  Mismatches classes = 0;  ///< empty for a plain case
  std::string token;
  std::string where;  ///< "<path>:<line>"
};

/// Parses mismatch class names; false and *err on an unknown one.
bool parse_classes(const nlohmann::json& names, Mismatches* out, std::string* err);

/// A record holding a case: its "case" member (or the record itself) and,
/// from `origin`, the implementation, classes and token. A log record is its
/// own origin; a corpus entry's origin is its "found_by". *err names `where`
/// and the field.
bool finding_from_json(const nlohmann::json& record, const nlohmann::json& origin, const std::string& where,
                       RecordedFinding* out, std::string* err);

/// True when j is a JSON report (report_json's output).
bool is_report(const nlohmann::json& j);

/// Which witnesses of a JSON report are its findings.
enum class ReportWitnesses {
  bugs,    ///< each bug's (results[].bugs[].witness: its bucket's), or, in a report without bugs, the classes'
  classes  ///< the first witness of each class (results[].witnesses[])
};

/// The witnesses of a JSON report, with their implementation and classes.
bool findings_from_report(const nlohmann::json& report, ReportWitnesses which, const std::string& path,
                          std::vector<RecordedFinding>* out, std::string* err);

}  // namespace polyaudit
