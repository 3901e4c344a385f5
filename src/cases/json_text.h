#pragma once
// JSON text as every reader of polyaudit's formats takes it: strict (no
// duplicated keys, bounded sizes), with errors that name the file and line.
// One function decides whether a text is one document or JSON Lines.
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace polyaudit {

/// The largest record (a line of JSON Lines) and the largest file read.
inline constexpr std::size_t kMaxRecordBytes = std::size_t(8) << 20;  // 8 MiB: 100 000 vertices fit
inline constexpr std::size_t kMaxFileBytes = kMaxRecordBytes * 4;

/// Parses one JSON document strictly (no duplicated keys, at most
/// kMaxFileBytes); errors read "<path>:<line>: ...".
bool parse_json_document(const std::string& text, const std::string& path, nlohmann::json* out, std::string* err);

/// How a text holds its records.
enum class JsonLayout {
  document,  ///< one JSON value of any layout (a case, a report, a corpus entry)
  lines,     ///< JSON Lines: one value per line (a log, a list of cases)
};

/// One record with the 1-based line it starts on.
struct JsonRecord {
  int line = 0;
  nlohmann::json value;
};

/// The records of a text. A killed writer of JSON Lines leaves one kind of
/// damage, an unterminated last line that does not parse; when the reader
/// allows it, that line is left out and described here rather than an error.
struct JsonRecords {
  JsonLayout layout = JsonLayout::document;
  std::vector<JsonRecord> records;
  std::size_t complete_bytes = 0;  ///< the text's length without the partial line
  std::size_t partial_bytes = 0;   ///< 0 when the last record is complete
  int partial_line = 0;
};

/// A log's bucket-count record ({"record": "bucket-count", ...}): the count
/// of a bucket, not a finding.
bool is_bucket_count_record(const nlohmann::json& record);
/// Any record of a log that is no finding ({"record": ...}: a bucket's count,
/// an oracle disagreement); readers of findings and cases skip them.
bool is_summary_record(const nlohmann::json& record);

struct JsonReadOptions {
  bool allow_partial_last_line = false;  ///< logs: a killed writer's last line is dropped
  bool lines_only = false;               ///< logs: never one document
  bool limit_file_size = true;           ///< refuse texts over kMaxFileBytes
  bool strict_keys = true;               ///< refuse duplicated keys
  bool objects_only = false;             ///< every record must be a JSON object
};

/// Reads the records of a text: one document of any layout first; if that
/// fails and the first line is a complete value, JSON Lines (blank lines
/// skipped; a blank text has no records). False and *err
/// "<path>:<line>: ..." on the first bad record.
bool parse_json_records(const std::string& text, const std::string& path, const JsonReadOptions& opt, JsonRecords* out,
                        std::string* err);

/// The notice for a dropped partial line, "<path>:<line>: ...", or "" for none.
std::string partial_line_notice(const std::string& path, const JsonRecords& r);

}  // namespace polyaudit
