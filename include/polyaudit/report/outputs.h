#pragma once
// Every output file of a campaign, written in one place: the JSON report,
// Markdown, SARIF and JUnit, each atomically.
#include <string>
#include <vector>

#include "polyaudit/campaign/campaign.h"

namespace polyaudit {

/// Where each output goes; an empty path is not written.
struct OutputPaths {
  std::string report;    ///< the JSON report (docs/schema/report.schema.json)
  std::string markdown;  ///< a summary for a pull-request comment
  std::string sarif;     ///< SARIF 2.1.0 for code scanning
  std::string junit;     ///< JUnit XML for test dashboards
};

/// Writes every requested output of a finished campaign. False and *err
/// (naming the file) at the first that cannot be written; those before it
/// are complete.
bool write_outputs(const OutputPaths& paths, const std::vector<Target>& targets, const CampaignResult& r,
                   const CampaignOptions& opt, std::string* err);

}  // namespace polyaudit
