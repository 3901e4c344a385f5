#pragma once
// Report formats for CI and code review: Markdown for a pull-request comment,
// SARIF 2.1.0 for code scanning, JUnit XML for test dashboards.
#include <string>

#include <nlohmann/json.hpp>

#include "polyaudit/campaign/campaign.h"

namespace polyaudit {

/// A summary table, one row per implementation and kind, then the witnesses.
std::string report_markdown(const std::vector<Target>& targets, const CampaignResult& r);

/// SARIF 2.1.0: one result per witness signature; ruleId "<class>/<degeneracy>";
/// partialFingerprints carries the signature; the location is the plugin or
/// the built-in's source header.
nlohmann::json report_sarif(const std::vector<Target>& targets, const CampaignResult& r);

/// JUnit XML: a testsuite per implementation and kind, a testcase per mismatch class.
std::string report_junit(const std::vector<Target>& targets, const CampaignResult& r);

/// The source file a built-in's algorithm lives in (or the plugin library).
std::string implementation_source(const Impl& impl);

}  // namespace polyaudit
