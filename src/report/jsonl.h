#pragma once
// The JSONL mismatch log: written one flushed record at a time, and read back
// with the one damage a killed writer can leave, a partial last line,
// detected and reported rather than parsed.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cases/json_text.h"

namespace polyaudit {

/// An append-only JSONL file, each record written to the OS whole. A failed
/// write (a full disk, a file-size limit) is cut off again, so the file
/// always ends with a complete record; the log then refuses further writes.
class JsonlLog {
 public:
  JsonlLog() = default;
  JsonlLog(const JsonlLog&) = delete;
  JsonlLog& operator=(const JsonlLog&) = delete;
  ~JsonlLog();
  /// Opens `path` for appending (or truncated); false and *err on failure.
  bool open(const std::string& path, bool truncate, std::string* err);
  bool is_open() const { return fd_ >= 0; }
  /// Writes one line; false on a write error (then error() says why).
  bool write(const nlohmann::json& record);
  /// Records this log has written in this run.
  std::uint64_t records() const { return records_; }
  const std::string& error() const { return error_; }

 private:
  int fd_ = -1;
  std::uint64_t records_ = 0;
  std::string error_;
};

/// Reads a log: JSON Lines of objects, blank lines skipped. Every record
/// ends in a newline, because each is written whole and then flushed; so an
/// unterminated last line that does not parse is what a writer killed
/// mid-record leaves, and it is dropped (out->partial_bytes), not an error.
/// False and *err ("path:line: ...") on a file that cannot be read or a
/// complete line that is not a JSON object.
bool read_jsonl(const std::string& path, JsonRecords* out, std::string* err);
/// The same on text already read; `path` names it in errors.
bool parse_jsonl(const std::string& text, const std::string& path, JsonRecords* out, std::string* err);

/// The 'signature' field of every finding record (not the bucket counts), in order; false and *err naming the
/// line of a record without one.
bool record_signatures(const std::string& path, const JsonRecords& c, std::vector<std::string>* out, std::string* err);

/// Cuts the partial last line off the file so that appending stays valid.
bool drop_partial_line(const std::string& path, const JsonRecords& c, std::string* err);

/// Cuts the log at `path` (read as `c`, its partial line already dropped)
/// before its trailing summary records (bucket counts, oracle disagreements):
/// a resumed run writes them anew at its end, so a log holds one set.
bool drop_trailing_summaries(const std::string& path, const JsonRecords& c, std::string* err);

}  // namespace polyaudit
