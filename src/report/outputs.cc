#include "polyaudit/report/outputs.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <functional>

#include <fmt/format.h>

#include "polyaudit/io/text_file.h"
#include "polyaudit/report/formats.h"
#include "polyaudit/report/html.h"
#include "polyaudit/report/report.h"

namespace polyaudit {

bool check_output_paths(const std::vector<std::pair<std::string, std::string>>& flag_and_path, std::string* err) {
  for (const auto& [flag, path] : flag_and_path) {
    if (path.empty()) continue;
    const std::filesystem::path p(path);
    const std::filesystem::path dir = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
    std::error_code ec;
    const char* why = nullptr;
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

bool write_outputs(const OutputPaths& paths, const std::vector<Target>& targets, const CampaignResult& r,
                   const CampaignOptions& opt, const Baseline* baseline, std::string* err) {
  const std::pair<const std::string*, std::function<std::string()>> outputs[] = {
      {&paths.report, [&] { return report_json(targets, r, opt, baseline).dump(1) + "\n"; }},
      {&paths.markdown, [&] { return report_markdown(targets, r, baseline); }},
      {&paths.sarif, [&] { return report_sarif(targets, r, baseline).dump(1) + "\n"; }},
      {&paths.junit, [&] { return report_junit(targets, r, baseline); }},
      {&paths.html, [&] { return report_html(targets, r, baseline); }},
  };
  for (const auto& [path, text] : outputs)
    if (!path->empty() && !write_file_atomically(*path, text(), err)) return false;
  return true;
}

}  // namespace polyaudit
