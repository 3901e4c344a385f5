#include "cases/json_text.h"

#include <algorithm>
#include <set>

#include <fmt/format.h>

namespace polyaudit {
namespace {

using nlohmann::json;

/// Parses one JSON value, refusing duplicated keys (JSON allows them; a
/// case with two "kind"s is ambiguous). Throws parse_error on bad JSON;
/// *duplicate names the first duplicated key.
json parse_strict(const std::string& text, std::string* duplicate) {
  std::vector<std::set<std::string>> keys;
  json::parser_callback_t cb = [&](int, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::object_start)
      keys.emplace_back();
    else if (event == json::parse_event_t::object_end && !keys.empty())
      keys.pop_back();
    else if (event == json::parse_event_t::key && !keys.empty() &&
             !keys.back().insert(parsed.get<std::string>()).second && duplicate->empty())
      *duplicate = parsed.get<std::string>();
    return true;
  };
  return json::parse(text, cb);
}

bool is_blank(const std::string& s) { return s.find_first_not_of(" \t\r\n") == std::string::npos; }

/// The line of byte `byte` of text (1-based).
int line_of(const std::string& text, std::size_t byte) {
  return 1 + int(std::count(text.begin(), text.begin() + std::min(byte, text.size()), '\n'));
}

/// The line a document starts on: its first non-blank character.
int first_line(const std::string& text) {
  const std::size_t at = text.find_first_not_of(" \t\r\n");
  return at == std::string::npos ? 1 : line_of(text, at);
}

/// One line of JSON Lines: a value, or the reason it is not one.
bool parse_line(const std::string& row, const JsonReadOptions& opt, json* out, std::string* why) {
  if (opt.objects_only) {
    const bool ok = parse_line(row, JsonReadOptions{.strict_keys = opt.strict_keys}, out, why) && out->is_object();
    if (!ok) *why = "not a JSON object";
    return ok;
  }
  if (!opt.strict_keys) {
    *out = json::parse(row, nullptr, false);
    if (out->is_discarded()) *why = "invalid JSON";
    return !out->is_discarded();
  }
  try {
    std::string dup;
    *out = parse_strict(row, &dup);
    if (!dup.empty()) *why = fmt::format("field '{}': duplicated key", dup);
    return dup.empty();
  } catch (const json::exception& e) {
    *why = fmt::format("invalid JSON: {}", e.what());
    return false;
  }
}

bool parse_lines(const std::string& text, const std::string& path, const JsonReadOptions& opt, JsonRecords* out,
                 std::string* err) {
  out->layout = JsonLayout::lines;
  std::size_t pos = 0;
  for (int line = 1; pos < text.size(); ++line) {
    const std::size_t nl = text.find('\n', pos);
    const bool terminated = nl != std::string::npos;
    const std::size_t next = terminated ? nl + 1 : text.size();
    const std::string row = text.substr(pos, (terminated ? nl : text.size()) - pos);
    pos = next;
    if (is_blank(row)) {
      out->complete_bytes = next;
      continue;
    }
    if (row.size() > kMaxRecordBytes) {
      *err = fmt::format("{}:{}: line longer than {} MiB", path, line, kMaxRecordBytes >> 20);
      return false;
    }
    json value;
    std::string why;
    if (!parse_line(row, opt, &value, &why)) {
      if (!terminated && opt.allow_partial_last_line) {
        out->partial_bytes = row.size(), out->partial_line = line;
        return true;
      }
      *err = fmt::format(
          "{}:{}: {}{}", path, line, why,
          opt.allow_partial_last_line ? " (a corrupt record; only a last, unterminated line may be partial)" : "");
      return false;
    }
    out->records.push_back({line, std::move(value)});
    out->complete_bytes = next;
  }
  return true;
}

/// How one document parsed: a duplicated key is well-formed JSON, so it is
/// never a reason to try JSON Lines instead.
enum class DocumentParse { ok, invalid, duplicate_key };

DocumentParse parse_document(const std::string& text, const std::string& path, json* out, std::string* err) {
  if (text.size() > kMaxFileBytes) {
    *err = fmt::format("{}:1: file larger than {} MiB", path, kMaxFileBytes >> 20);
    return DocumentParse::invalid;
  }
  if (is_blank(text)) {
    *err = fmt::format("{}:1: no case in file", path);
    return DocumentParse::invalid;
  }
  std::string duplicate;
  try {
    *out = parse_strict(text, &duplicate);
  } catch (const json::parse_error& e) {
    *err = fmt::format("{}:{}: invalid JSON: {}", path, line_of(text, e.byte == 0 ? 0 : e.byte - 1), e.what());
    return DocumentParse::invalid;
  } catch (const json::exception& e) {  // e.g. a number that overflows a double
    *err = fmt::format("{}:1: invalid JSON: {}", path, e.what());
    return DocumentParse::invalid;
  }
  if (!duplicate.empty()) {
    *err = fmt::format("{}:1: field '{}': duplicated key", path, duplicate);
    return DocumentParse::duplicate_key;
  }
  return DocumentParse::ok;
}

}  // namespace

bool parse_json_document(const std::string& text, const std::string& path, json* out, std::string* err) {
  return parse_document(text, path, out, err) == DocumentParse::ok;
}

bool parse_json_records(const std::string& text, const std::string& path, const JsonReadOptions& opt, JsonRecords* out,
                        std::string* err) {
  *out = JsonRecords{};
  if (opt.limit_file_size && text.size() > kMaxFileBytes) {
    *err = fmt::format("{}:1: file larger than {} MiB", path, kMaxFileBytes >> 20);
    return false;
  }
  if (opt.lines_only || is_blank(text)) return parse_lines(text, path, opt, out, err);
  // One document of any layout first; if that fails and the first record is
  // complete on its own line, JSON Lines.
  json whole;
  std::string document_error;
  const DocumentParse parsed = parse_document(text, path, &whole, &document_error);
  if (parsed == DocumentParse::ok) {
    out->records.push_back({first_line(text), std::move(whole)});
    out->complete_bytes = text.size();
    return true;
  }
  const std::size_t first_nl = text.find('\n');
  bool first_line_complete = false;
  try {
    first_line_complete = first_nl != std::string::npos && json::accept(text.substr(0, first_nl));
  } catch (const json::exception&) {
  }
  if (!first_line_complete || parsed == DocumentParse::duplicate_key) {
    *err = document_error;
    return false;
  }
  return parse_lines(text, path, opt, out, err);
}

bool is_bucket_count_record(const nlohmann::json& record) {
  return is_summary_record(record) && record["record"] == "bucket-count";
}

bool is_summary_record(const nlohmann::json& record) { return record.is_object() && record.contains("record"); }

std::string partial_line_notice(const std::string& path, const JsonRecords& r) {
  if (r.partial_bytes == 0) return "";
  return fmt::format("{}:{}: dropped a partial last record ({} bytes, no newline: its writer was killed mid-record)",
                     path, r.partial_line, r.partial_bytes);
}

}  // namespace polyaudit
