#include "report/outputs.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <functional>

#include <fmt/format.h>

#include "io/text_file.h"
#include "report/formats.h"
#include "report/html.h"
#include "report/report.h"

namespace polyaudit {

bool check_output_paths(const std::vector<std::pair<std::string, std::string>>& flag_and_path, std::string* err) {
  for (const auto& [flag, path] : flag_and_path) {
    if (path.empty()) continue;
    const std::filesystem::path p(path);
    const std::filesystem::path dir = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
    std::error_code ec;
    const char* why = nullptr;
    std::string not_regular;
    if (!writable_target(path, &not_regular)) {
      *err = fmt::format("{}: {}", flag, not_regular);
      return false;
    }
    if (!std::filesystem::is_directory(dir, ec))
      why = "its folder does not exist";
    else if (std::filesystem::is_directory(p, ec))
      why = "is a folder";
    else if (std::filesystem::exists(p, ec) ? ::access(path.c_str(), W_OK) != 0
                                            : ::access(dir.c_str(), W_OK | X_OK) != 0)
      why = std::strerror(errno);
    if (why) {
      *err = fmt::format("{}: {}: cannot be written: {}", flag, path, why);
      return false;
    }
  }
  return true;
}

namespace {

/// What makes two paths one file: device and inode when it exists, else its canonical spelling.
std::string file_identity(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) return fmt::format("inode {}:{}", st.st_dev, st.st_ino);
  std::error_code ec;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, ec);
  return "path " + (ec ? path : canonical.string());
}

}  // namespace

bool check_one_role_per_file(const std::vector<std::pair<std::string, std::string>>& flag_and_path, std::string* err) {
  std::vector<std::pair<std::string, std::string>> seen;  // identity, flag
  for (const auto& [flag, path] : flag_and_path) {
    if (path.empty()) continue;
    const std::string id = file_identity(path);
    for (const auto& [other_id, other_flag] : seen)
      if (other_id == id) {
        *err = fmt::format("{} and {} name one file ({}): each file has one role", other_flag, flag, path);
        return false;
      }
    seen.emplace_back(id, flag);
  }
  return true;
}

bool write_outputs(const OutputPaths& paths, const std::vector<Target>& targets, CampaignResult& r,
                   const CampaignOptions& opt, const Baseline* baseline, std::string* err) {
  // The JSON report last: its timing then covers every other output
  const std::pair<const std::string*, std::function<std::string()>> outputs[] = {
      {&paths.markdown, [&] { return report_markdown(targets, r, baseline); }},
      {&paths.sarif, [&] { return report_sarif(targets, r, baseline).dump(1) + "\n"; }},
      {&paths.junit, [&] { return report_junit(targets, r, baseline); }},
      {&paths.html, [&] { return report_html(targets, r, baseline, &r.timing.maps_not_drawn); }},
      {&paths.report, [&] { return report_json_text(targets, r, opt, baseline); }},
  };
  const auto start = std::chrono::steady_clock::now();
  for (const auto& [path, text] : outputs) {
    r.timing.outputs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!path->empty() && !write_file_atomically(*path, text(), err)) return false;
  }
  r.timing.outputs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}

}  // namespace polyaudit
