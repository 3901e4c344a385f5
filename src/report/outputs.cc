#include "polyaudit/report/outputs.h"

#include <functional>

#include "polyaudit/io/text_file.h"
#include "polyaudit/report/formats.h"
#include "polyaudit/report/report.h"

namespace polyaudit {

bool write_outputs(const OutputPaths& paths, const std::vector<Target>& targets, const CampaignResult& r,
                   const CampaignOptions& opt, std::string* err) {
  const std::pair<const std::string*, std::function<std::string()>> outputs[] = {
      {&paths.report, [&] { return report_json(targets, r, opt).dump(1) + "\n"; }},
      {&paths.markdown, [&] { return report_markdown(targets, r); }},
      {&paths.sarif, [&] { return report_sarif(targets, r).dump(1) + "\n"; }},
      {&paths.junit, [&] { return report_junit(targets, r); }},
  };
  for (const auto& [path, text] : outputs)
    if (!path->empty() && !write_file_atomically(*path, text(), err)) return false;
  return true;
}

}  // namespace polyaudit
