#include "report/jsonl.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "io/text_file.h"

namespace polyaudit {

JsonlLog::~JsonlLog() {
  if (fd_ >= 0) ::close(fd_);
}

bool JsonlLog::open(const std::string& path, bool truncate, std::string* err) {
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC | (truncate ? O_TRUNC : 0), 0644);
  if (fd_ < 0) {
    *err = fmt::format("{}: cannot open for writing: {}", path, std::strerror(errno));
    return false;
  }
  // A last line without its newline (written by hand) must not swallow the next record
  char last = '\n';
  const off_t size = ::lseek(fd_, 0, SEEK_END);
  if (size > 0 && ::pread(fd_, &last, 1, size - 1) == 1 && last != '\n' && ::write(fd_, "\n", 1) != 1) {
    *err = fmt::format("{}: cannot write: {}", path, std::strerror(errno));
    return false;
  }
  return true;
}

bool JsonlLog::write(const nlohmann::json& record) {
  if (fd_ < 0 || !error_.empty()) return false;
  const std::string line = record.dump() + "\n";
  const off_t before = ::lseek(fd_, 0, SEEK_END);
  for (std::size_t done = 0; done < line.size();) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error_ = std::strerror(n < 0 ? errno : ENOSPC);
      // A part of a record is cut off: the file keeps only whole records
      if (before >= 0 && ::ftruncate(fd_, before) != 0) error_ += "; its last record is partial";
      return false;
    }
    done += std::size_t(n);
  }
  ++records_;
  return true;
}

bool read_jsonl(const std::string& path, JsonRecords* out, std::string* err) {
  std::string text;
  return read_text_file(path, &text, err) && parse_jsonl(text, path, out, err);
}

bool parse_jsonl(const std::string& text, const std::string& path, JsonRecords* out, std::string* err) {
  const JsonReadOptions opt{.allow_partial_last_line = true,
                            .lines_only = true,
                            .limit_file_size = false,
                            .strict_keys = false,
                            .objects_only = true};
  return parse_json_records(text, path, opt, out, err);
}

bool record_signatures(const std::string& path, const JsonRecords& c, std::vector<std::string>* out, std::string* err) {
  for (const JsonRecord& r : c.records) {
    if (is_summary_record(r.value)) continue;
    if (!r.value.contains("signature") || !r.value["signature"].is_string()) {
      *err = fmt::format("{}:{}: field 'signature': missing or not a string", path, r.line);
      return false;
    }
    out->push_back(r.value["signature"].get<std::string>());
  }
  return true;
}

bool drop_trailing_summaries(const std::string& path, const JsonRecords& c, std::string* err) {
  std::size_t k = c.records.size();
  while (k > 0 && is_summary_record(c.records[k - 1].value)) --k;
  if (k == c.records.size()) return true;
  // The byte where the first trailing summary's line starts
  std::string text;
  if (!read_text_file(path, &text, err)) return false;
  const int line = c.records[k].line;
  std::size_t offset = 0;
  for (int l = 1; l < line && offset != std::string::npos; ++l) {
    offset = text.find('\n', offset);
    if (offset != std::string::npos) ++offset;
  }
  if (offset == std::string::npos || ::truncate(path.c_str(), off_t(offset)) != 0) {
    *err = fmt::format("{}: cannot cut the last run's count records: {}", path, std::strerror(errno));
    return false;
  }
  return true;
}

bool drop_partial_line(const std::string& path, const JsonRecords& c, std::string* err) {
  if (c.partial_bytes == 0) return true;
  if (::truncate(path.c_str(), off_t(c.complete_bytes)) == 0) return true;
  *err = fmt::format("{}: cannot cut the partial last record: {}", path, std::strerror(errno));
  return false;
}

}  // namespace polyaudit
