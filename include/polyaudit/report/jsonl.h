#pragma once
// The JSONL mismatch log: written one flushed record at a time, and read back
// with the one damage a killed writer can leave, a partial last line,
// detected and reported rather than parsed.
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace polyaudit {

/// An append-only JSONL file, flushed after every record.
class JsonlLog {
 public:
  JsonlLog() = default;
  JsonlLog(const JsonlLog&) = delete;
  JsonlLog& operator=(const JsonlLog&) = delete;
  ~JsonlLog();
  /// Opens `path` for appending (or truncated); false and *err on failure.
  bool open(const std::string& path, bool truncate, std::string* err);
  bool is_open() const { return file_ != nullptr; }
  /// Writes one line and flushes it to the OS; false on a write error.
  bool write(const nlohmann::json& record);

 private:
  std::FILE* file_ = nullptr;
};

/// One complete record of a log, with its 1-based line number.
struct JsonlRecord {
  int line = 0;
  nlohmann::json value;
};

/// A log read back. Every record ends in a newline, because each is written
/// whole and then flushed; so an unterminated last line that does not parse
/// is what a writer killed mid-record leaves, and it is dropped, not an error.
struct JsonlContents {
  std::vector<JsonlRecord> records;
  std::size_t complete_bytes = 0;  ///< the file's length without the partial line
  std::size_t partial_bytes = 0;   ///< 0 when the last record is complete
  int partial_line = 0;
};

/// Reads a JSONL file; blank lines are skipped. False and *err ("path:line:
/// ...") on a file that cannot be read or a complete line that is not a JSON
/// object.
bool read_jsonl(const std::string& path, JsonlContents* out, std::string* err);
/// The same on text already read; `path` names it in errors.
bool parse_jsonl(const std::string& text, const std::string& path, JsonlContents* out, std::string* err);

/// The report of a dropped partial line, "path:line: ...", or "" for none.
std::string partial_line_notice(const std::string& path, const JsonlContents& c);

/// The 'signature' field of every record, in order; false and *err naming the
/// line of a record without one.
bool record_signatures(const std::string& path, const JsonlContents& c, std::vector<std::string>* out,
                       std::string* err);

/// Cuts the partial last line off the file so that appending stays valid.
bool drop_partial_line(const std::string& path, const JsonlContents& c, std::string* err);

}  // namespace polyaudit
