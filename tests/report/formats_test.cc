// SARIF has the structure of 2.1.0; JUnit is well-formed XML; Markdown has a row per target.
#include <regex>
#include <set>
#include <vector>

#include <boost/test/unit_test.hpp>

#include "report/bugs.h"
#include "report/formats.h"

using namespace polyaudit;

namespace {

CampaignResult audit(const std::vector<Target>& targets) {
  CampaignOptions opt;
  opt.seed = 2;
  opt.cases = 512;
  opt.jobs = 2;
  return run_campaign(targets, opt, nullptr, nullptr);
}

/// A small well-formedness check: balanced tags, quoted attributes, known entities.
bool well_formed(const std::string& xml, std::string* why) {
  std::vector<std::string> open;
  const std::regex tag(R"(<(/?)([A-Za-z_][\w.-]*)((?:\s+[\w:.-]+="[^"<]*")*)\s*(/?)>|<\?xml[^>]*\?>)");
  std::size_t pos = 0;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), tag); it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    const std::string text = xml.substr(pos, std::size_t(m.position()) - pos);
    if (text.find('<') != std::string::npos || std::regex_search(text, std::regex(R"(&(?!(amp|lt|gt|quot|apos);))"))) {
      *why = "bad text: " + text.substr(0, 80);
      return false;
    }
    pos = std::size_t(m.position() + m.length());
    if (m[2].length() == 0) continue;  // the declaration
    if (m[1] == "/") {
      if (open.empty() || open.back() != m[2]) {
        *why = "unbalanced </" + m[2].str() + ">";
        return false;
      }
      open.pop_back();
    } else if (m[4] != "/") {
      open.push_back(m[2]);
    }
  }
  if (!open.empty()) *why = "unclosed <" + open.back() + ">";
  return open.empty();
}

}  // namespace

BOOST_AUTO_TEST_SUITE(report_formats)

BOOST_AUTO_TEST_CASE(sarif_has_the_2_1_0_structure) {
  const std::vector<Target> targets = select_targets({"crossing-parity/double", "moller-trumbore/float"}, {});
  const CampaignResult r = audit(targets);
  const nlohmann::json s = report_sarif(targets, r);
  BOOST_TEST(s["version"] == "2.1.0");
  BOOST_TEST_REQUIRE(s["runs"].is_array());
  BOOST_TEST_REQUIRE(s["runs"].size() == 1u);
  const auto& run = s["runs"][0];
  BOOST_TEST(run["tool"]["driver"]["name"] == "polyaudit");
  BOOST_TEST_REQUIRE(run["results"].is_array());
  BOOST_TEST(!run["results"].empty());
  std::set<std::string> rules;
  for (const auto& rule : run["tool"]["driver"]["rules"]) rules.insert(rule["id"].get<std::string>());
  std::set<std::string> fingerprints;
  std::size_t related = 0;
  for (const auto& res : run["results"]) {
    BOOST_TEST(res["ruleId"].is_string());
    BOOST_TEST(rules.count(res["ruleId"].get<std::string>()) == 1u);  // every result's rule is declared
    BOOST_TEST(res["message"]["text"].is_string());
    BOOST_TEST(res["level"] == "error");
    const auto& loc = res["locations"][0]["physicalLocation"];
    BOOST_TEST(loc["artifactLocation"]["uri"].is_string());
    BOOST_TEST(loc["region"]["startLine"].get<int>() >= 1);
    const std::string id = res["partialFingerprints"]["polyauditBug/v1"].get<std::string>();
    BOOST_TEST(fingerprints.insert(id).second, "one result per bug");
    BOOST_TEST(!res.contains("baselineState"));  // only against a baseline
    related += res["relatedLocations"].size();
    for (const auto& rel : res["relatedLocations"])
      BOOST_TEST(rel["message"]["text"].get<std::string>().find("bucket ") == 0u);
  }
  std::size_t bugs = 0, buckets = 0;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    bugs += target_bugs(targets[t], r.stats[t]).size();
    buckets += r.stats[t].buckets.size();
  }
  BOOST_TEST(fingerprints.size() == bugs);
  BOOST_TEST(bugs < buckets);      // bugs group buckets
  BOOST_TEST(related == buckets);  // every bucket is a related location of its bug
}

BOOST_AUTO_TEST_CASE(junit_is_well_formed_with_a_testcase_per_class_and_bug) {
  const std::vector<Target> targets = select_targets({"barycentric-cramer/double", "halfspace-convex/double"}, {});
  const CampaignResult r = audit(targets);
  const std::string xml = report_junit(targets, r);
  std::string why;
  BOOST_TEST(well_formed(xml, &why), why);
  const std::regex testcase("<testcase ");
  const std::ptrdiff_t cases =
      std::distance(std::sregex_iterator(xml.begin(), xml.end(), testcase), std::sregex_iterator());
  std::size_t bugs = 0;
  for (std::size_t t = 0; t < targets.size(); ++t) bugs += target_bugs(targets[t], r.stats[t]).size();
  BOOST_TEST(bugs > 0u);
  BOOST_TEST(cases == std::ptrdiff_t(targets.size() * std::size(kAllMismatches) + bugs));
  // junit-10.xsd requires errors on every testsuite
  const std::regex suite(R"(<testsuite name="[^"]+" tests="\d+" failures="\d+" errors="0" skipped="\d+" time=)");
  BOOST_TEST(std::distance(std::sregex_iterator(xml.begin(), xml.end(), suite), std::sregex_iterator()) ==
             std::ptrdiff_t(targets.size()));
  BOOST_TEST(xml.find("<failure message=") != std::string::npos);
  // Classes that cannot arise are skipped, not passed: a built-in cannot crash, barycentric has no partition
  const std::string cramer = R"(classname="barycentric-cramer/double barycentric" name=")";
  for (const char* c : {"partition", "watertight", "crash", "t-error"})
    BOOST_TEST(xml.find(cramer + c + R"(" time="0"><skipped )") != std::string::npos, c);
  BOOST_TEST(xml.find(cramer + R"(barycentric-error" time="0"><skipped )") == std::string::npos);
  std::string bad = "<a><b></a>";
  BOOST_TEST(!well_formed(bad, &why));  // the checker itself can fail
}

BOOST_AUTO_TEST_CASE(markdown_has_a_row_per_target) {
  const std::vector<Target> targets = select_targets({"woop-watertight/*"}, {});
  const std::string md = report_markdown(targets, audit(targets));
  for (const Target& t : targets)
    BOOST_TEST(md.find("| " + t.impl->name + " | " + std::string(name(t.kind)) + " |") != std::string::npos,
               t.impl->name);
}

BOOST_AUTO_TEST_SUITE_END()
