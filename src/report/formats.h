#pragma once
// Report formats for CI and code review: Markdown for a pull-request comment,
// SARIF 2.1.0 for code scanning, JUnit XML for test dashboards.
#include <string>

#include <nlohmann/json.hpp>

#include "campaign/campaign.h"

namespace polyaudit {

struct Baseline;

/// Leads with "N distinct bugs" (with a baseline: "N new bugs since
/// baseline"), a row per bug (report/bugs.h), then a row per implementation
/// and kind, then the witnesses.
std::string report_markdown(const std::vector<Target>& targets, const CampaignResult& r,
                            const Baseline* baseline = nullptr);

/// SARIF 2.1.0: one result per bug; ruleId "<classes>/<place>";
/// partialFingerprints carries the bug id ("polyauditBug/v1"); its buckets
/// are relatedLocations; with a baseline, baselineState is new or unchanged,
/// and a result of kind "pass" is absent for every baseline bug no longer
/// found. The location is the plugin or the built-in's source header.
nlohmann::json report_sarif(const std::vector<Target>& targets, const CampaignResult& r,
                            const Baseline* baseline = nullptr);

/// JUnit XML (the attributes of Jenkins xUnit's junit-10.xsd): a testsuite
/// per implementation and kind, with a testcase per mismatch class (skipped
/// where it cannot arise; without a baseline, failed where found) and one per
/// bug (failed unless the baseline knows it; a fixed one passes).
std::string report_junit(const std::vector<Target>& targets, const CampaignResult& r,
                         const Baseline* baseline = nullptr);

/// Text escaped for XML, SVG and HTML attributes and text (& < > " '), the one
/// escape of those media; control characters XML cannot hold become "\xNN".
std::string xml_escape(const std::string& s);

/// The source file a built-in's algorithm lives in (or the plugin library).
std::string implementation_source(const Impl& impl);

}  // namespace polyaudit
