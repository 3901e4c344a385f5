#pragma once
// Every output file of a campaign, written in one place: the JSON report,
// Markdown, SARIF and JUnit, each atomically.
#include <string>
#include <vector>

#include "campaign/campaign.h"

namespace polyaudit {

/// Where each output goes; an empty path is not written.
struct OutputPaths {
  std::string report;    ///< the JSON report (docs/schema/report.schema.json)
  std::string markdown;  ///< a summary for a pull-request comment
  std::string sarif;     ///< SARIF 2.1.0 for code scanning
  std::string junit;     ///< JUnit XML for test dashboards
  std::string html;      ///< one self-contained HTML page
};

/// Checks, before a campaign starts, that every output path can be written
/// (its folder exists and is writable, and so is the file if it exists):
/// false and *err ("--report: <path>: ...") for the first that cannot.
bool check_output_paths(const std::vector<std::pair<std::string, std::string>>& flag_and_path, std::string* err);

/// Checks that no two of these files (outputs and inputs, by flag) are one
/// file: existing files compared by device and inode (a hard link, a
/// symlink or another spelling is the same file), new ones by their
/// canonical path. False and *err ("--log and --report name one file: x").
bool check_one_role_per_file(const std::vector<std::pair<std::string, std::string>>& flag_and_path, std::string* err);

/// Writes every requested output of a finished campaign, the JSON report
/// last, and keeps r.timing.outputs up to date as it goes (so the report
/// says what the others took). The HTML draws danger maps only until
/// r.timing.deadline. False and *err (naming the file) at the first that
/// cannot be written; those before it are complete.
struct Baseline;
bool write_outputs(const OutputPaths& paths, const std::vector<Target>& targets, CampaignResult& r,
                   const CampaignOptions& opt, const Baseline* baseline, std::string* err);

}  // namespace polyaudit
