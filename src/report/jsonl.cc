#include "polyaudit/report/jsonl.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "polyaudit/io/text_file.h"

namespace polyaudit {

JsonlLog::~JsonlLog() {
  if (file_) std::fclose(file_);
}

bool JsonlLog::open(const std::string& path, bool truncate, std::string* err) {
  file_ = std::fopen(path.c_str(), truncate ? "w" : "a+");
  if (!file_) {
    *err = fmt::format("{}: cannot open for writing: {}", path, std::strerror(errno));
    return false;
  }
  // A last line without its newline (written by hand) must not swallow the next record
  if (!truncate && std::fseek(file_, -1, SEEK_END) == 0 && std::fgetc(file_) != '\n') std::fputc('\n', file_);
  return std::fflush(file_) == 0;
}

bool JsonlLog::write(const nlohmann::json& record) {
  const std::string line = record.dump() + "\n";
  return std::fwrite(line.data(), 1, line.size(), file_) == line.size() && std::fflush(file_) == 0;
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
    if (!r.value.contains("signature") || !r.value["signature"].is_string()) {
      *err = fmt::format("{}:{}: field 'signature': missing or not a string", path, r.line);
      return false;
    }
    out->push_back(r.value["signature"].get<std::string>());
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
