#include "corpus/finding_input.h"

#include <fmt/format.h>

#include "cases/json_text.h"
#include "io/text_file.h"

namespace polyaudit {

bool read_findings(const std::string& path, std::vector<RecordedFinding>* out, std::string* notice, std::string* err,
                   ReportWitnesses which) {
  std::string text;
  if (!read_text_file(path, &text, err)) return false;
  JsonRecords records;
  if (!parse_json_records(text, path, JsonReadOptions{.allow_partial_last_line = true}, &records, err)) return false;
  if (records.records.empty()) {
    *err = fmt::format("{}:1: no case in file", path);
    return false;
  }
  *notice = partial_line_notice(path, records);
  if (records.layout == JsonLayout::document && is_report(records.records[0].value))
    return findings_from_report(records.records[0].value, which, path, out, err);
  for (const JsonRecord& r : records.records) {
    if (is_summary_record(r.value)) continue;
    // A corpus entry names its finding in "found_by"; a log record is its own origin
    const bool entry = r.value.is_object() && r.value.contains("found_by") && r.value["found_by"].is_object();
    RecordedFinding f;
    if (!finding_from_json(r.value, entry ? r.value["found_by"] : r.value, fmt::format("{}:{}", path, r.line), &f, err))
      return false;
    out->push_back(std::move(f));
  }
  return true;
}

}  // namespace polyaudit
