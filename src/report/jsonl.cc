#include "polyaudit/report/jsonl.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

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

bool read_jsonl(const std::string& path, JsonlContents* out, std::string* err) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *err = fmt::format("{}: cannot open: {}", path, std::strerror(errno));
    return false;
  }
  std::ostringstream buf;
  buf << in.rdbuf();
  return parse_jsonl(buf.str(), path, out, err);
}

bool parse_jsonl(const std::string& text, const std::string& path, JsonlContents* out, std::string* err) {
  *out = JsonlContents{};
  std::size_t pos = 0;
  for (int line = 1; pos < text.size(); ++line) {
    const std::size_t nl = text.find('\n', pos);
    const bool terminated = nl != std::string::npos;
    const std::string row = text.substr(pos, terminated ? nl - pos : std::string::npos);
    const std::size_t next = terminated ? nl + 1 : text.size();
    if (row.find_first_not_of(" \t\r") != std::string::npos) {
      nlohmann::json j = nlohmann::json::parse(row, nullptr, false);
      if (!terminated && (j.is_discarded() || !j.is_object())) {
        out->partial_bytes = row.size(), out->partial_line = line;
        break;
      }
      if (j.is_discarded() || !j.is_object()) {
        *err = fmt::format("{}:{}: not a JSON object (a corrupt record; only a last, unterminated line may be partial)",
                           path, line);
        return false;
      }
      out->records.push_back({line, std::move(j)});
    }
    out->complete_bytes = next;
    pos = next;
  }
  return true;
}

std::string partial_line_notice(const std::string& path, const JsonlContents& c) {
  if (c.partial_bytes == 0) return "";
  return fmt::format("{}:{}: dropped a partial last record ({} bytes, no newline: its writer was killed mid-record)",
                     path, c.partial_line, c.partial_bytes);
}

bool record_signatures(const std::string& path, const JsonlContents& c, std::vector<std::string>* out,
                       std::string* err) {
  for (const JsonlRecord& r : c.records) {
    if (!r.value.contains("signature") || !r.value["signature"].is_string()) {
      *err = fmt::format("{}:{}: field 'signature': missing or not a string", path, r.line);
      return false;
    }
    out->push_back(r.value["signature"].get<std::string>());
  }
  return true;
}

bool drop_partial_line(const std::string& path, const JsonlContents& c, std::string* err) {
  if (c.partial_bytes == 0) return true;
  if (::truncate(path.c_str(), off_t(c.complete_bytes)) == 0) return true;
  *err = fmt::format("{}: cannot cut the partial last record: {}", path, std::strerror(errno));
  return false;
}

}  // namespace polyaudit
