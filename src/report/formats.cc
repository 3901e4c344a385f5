#include "report/formats.h"

#include <ctime>
#include <set>

#include <fmt/format.h>

#include "cases/case_json.h"
#include "check/cells.h"
#include "polyaudit/build_info.h"
#include "report/buckets.h"
#include "report/bugs.h"
#include "report/report.h"

namespace polyaudit {
namespace {

std::string witness_text(const Finding& w, const Target& t) {
  return fmt::format("{} on {} ({}): exact {}, got {}; replay {}; case {}", fmt::join(mismatch_names(w.classes), ","),
                     name(t.kind), t.impl->name, location_name(w.truth, t.impl->fill_rule),
                     answer_to_json(t.kind, w.got).dump(), replay_token(w, t), case_to_json(w.value).dump());
}

/// A SARIF rule for a bug: its classes and its place.
std::string rule_name(const Bug& b) { return fmt::format("{}/{}", fmt::join(mismatch_names(b.classes), "+"), b.place); }
std::string rule_name(const nlohmann::json& bug) {
  if (!bug.contains("classes") || !bug.contains("place")) return "unknown";
  return fmt::format("{}/{}", fmt::join(bug["classes"].get<std::vector<std::string>>(), "+"),
                     bug["place"].get<std::string>());
}

std::string utc_timestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

/// The suite's properties: the implementation's contract.
std::string suite_properties(const Target& t) {
  std::string out = "    <properties>\n";
  const auto property = [&](const char* key, std::string_view value) {
    out += fmt::format(R"(      <property name="{}" value="{}"/>)", key, xml_escape(std::string(value))) + "\n";
  };
  property("implementation", t.impl->name);
  property("lane", name(t.impl->lane));
  property("kind", name(t.kind));
  property("policy", name(t.impl->policy));
  return out + "    </properties>\n";
}

/// At most this many bug rows in Markdown (a pull-request comment stays short).
constexpr std::size_t kMarkdownBugs = 50;

}  // namespace

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // XML 1.0 has no control characters but tab, newline and return: they are written as text
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r')
          out += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
        else
          out += c;
    }
  }
  return out;
}

std::string implementation_source(const Impl& impl) {
  if (!impl.plugin.empty()) return impl.plugin;  // the library's path
  const std::string& a = impl.algorithm;
  auto starts = [&](const char* p) { return a.rfind(p, 0) == 0; };
  if (starts("ray-plane+")) return "src/impl/ray_plane.h";
  if (starts("winding")) return "src/impl/winding_number.h";
  if (starts("crossing")) return "src/impl/crossing_number.h";
  if (starts("halfspace")) return "src/impl/halfspace_convex.h";
  if (starts("barycentric")) return "src/impl/barycentric.h";
  if (starts("moller")) return "src/impl/moller_trumbore.h";
  if (starts("woop")) return "src/impl/woop_watertight.h";
  if (starts("affine")) return "src/geom/affine.h";
  return impl.name;  // registered by a custom audit binary: its own name
}

std::string report_markdown(const std::vector<Target>& targets, const CampaignResult& r, const Baseline* baseline) {
  std::size_t distinct = 0, buckets = 0;
  std::vector<std::vector<Bug>> bugs(targets.size());
  for (std::size_t t = 0; t < targets.size(); ++t) {
    bugs[t] = target_bugs(targets[t], r.stats[t]);
    distinct += bugs[t].size(), buckets += r.stats[t].buckets.size();
  }
  std::string md = "## polyaudit\n\n";
  if (baseline)
    md += fmt::format("**{} new bugs since baseline** ({} distinct bugs in all, {} buckets)\n\n",
                      new_bug_count(targets, r, baseline), distinct, buckets);
  else
    md += fmt::format("**{} distinct bugs** ({} buckets)\n\n", distinct, buckets);
  md += "| implementation | test | bug | count | label | witness |" +
        std::string(baseline ? " baseline |\n|---|---|---|---:|---|---|---|\n" : "\n|---|---|---|---:|---|---|\n");
  std::size_t rows = 0, more = 0;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const BugDiff d = diff_bugs(targets[t], r.stats[t], bugs[t], baseline);
    for (const Bug& b : bugs[t]) {
      if (rows++ >= kMarkdownBugs) {
        ++more;
        continue;
      }
      md += fmt::format("| {} | {} | `{}` | {} | {} | `{}` |{}\n", targets[t].impl->name, name(targets[t].kind), b.id,
                        b.count, b.label(), replay_token(b.witness->witness, targets[t]),
                        baseline ? fmt::format(" {} |", bug_state(d, b)) : "");
    }
    for (const nlohmann::json& gone : d.absent)
      md += fmt::format("| {} | {} | `{}` | 0 | {} | – | fixed |\n", targets[t].impl->name, name(targets[t].kind),
                        gone["id"].get<std::string>(), gone.value("label", ""));
  }
  if (more) md += fmt::format("\n{} more bugs in the JSON report.\n", more);
  md +=
      "\n### Classes\n\n| implementation | test | policy | cases | mismatches | buckets | classes | first mismatch (s) "
      "|\n"
      "|---|---|---|---:|---:|---:|---|---:|\n";
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const TargetStats& s = r.stats[t];
    std::string classes;
    for (std::size_t c = 0; c < std::size(kAllMismatches); ++c)
      if (s.by_class[c] || cells_class(targets[t].kind) == Mismatches(kAllMismatches[c]))  // a cells check shows its 0
        classes += fmt::format("{}{} {}", classes.empty() ? "" : ", ", name(kAllMismatches[c]), s.by_class[c]);
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", targets[t].impl->name, name(targets[t].kind),
                      name(targets[t].impl->policy), s.cases, s.mismatches, s.buckets.size(),
                      classes.empty() ? "–" : classes,
                      s.first_mismatch_seconds < 0 ? "–" : fmt::format("{:.3f}", s.first_mismatch_seconds));
  }
  md += fmt::format("\nOracle disagreements: {} (must be 0).\n\n### Witnesses\n\n", r.oracle_disagreements);
  for (std::size_t t = 0; t < targets.size(); ++t)
    for (const Finding& w : r.stats[t].witnesses) md += "- `" + witness_text(w, targets[t]) + "`\n";
  return md;
}

nlohmann::json report_sarif(const std::vector<Target>& targets, const CampaignResult& r, const Baseline* baseline) {
  using nlohmann::json;
  json rules = json::array(), results = json::array();
  std::set<std::string> rule_ids;
  const auto location = [](const Target& t) {
    return json{{"physicalLocation",
                 {{"artifactLocation", {{"uri", implementation_source(*t.impl)}}}, {"region", {{"startLine", 1}}}}}};
  };
  const auto add_result = [&](const Target& t, const std::string& rule, const std::string& text, const std::string& id,
                              std::string_view state, json related) {
    if (rule_ids.insert(rule).second)
      rules.push_back({{"id", rule}, {"shortDescription", {{"text", "floating-point inside test: " + rule}}}});
    json res{{"ruleId", rule},
             {"level", state == "absent" ? "none" : "error"},
             {"message", {{"text", text}}},
             {"locations", json::array({location(t)})},
             {"partialFingerprints", {{"polyauditBug/v1", id}}}};
    if (!related.empty()) res["relatedLocations"] = std::move(related);
    if (state == "absent") res["kind"] = "pass";
    if (baseline) res["baselineState"] = std::string(state);
    results.push_back(res);
  };
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const std::vector<Bug> bugs = target_bugs(targets[t], r.stats[t]);
    const BugDiff d = diff_bugs(targets[t], r.stats[t], bugs, baseline);
    for (const Bug& b : bugs) {
      // Its buckets (and the inconsistencies folded into it) as related locations, each with its own witness
      json related = json::array();
      for (const auto* list : {&b.buckets, &b.echoes})
        for (const Bucket* bucket : *list) {
          json loc = location(targets[t]);
          loc["id"] = related.size();
          loc["message"] = {{"text", fmt::format("bucket {} x{}: {}{}; witness {}", bucket->id, bucket->count,
                                                 bucket->label(), list == &b.echoes ? " (its rewrites)" : "",
                                                 replay_token(bucket->witness, targets[t]))}};
          related.push_back(std::move(loc));
        }
      add_result(targets[t], rule_name(b),
                 fmt::format("{} findings of bug {} ({}) in {} buckets; witness: {}", b.count, b.id, b.label(),
                             b.buckets.size(), witness_text(b.witness->witness, targets[t])),
                 b.id, bug_state(d, b), std::move(related));
    }
    for (const json& gone : d.absent)
      add_result(targets[t], rule_name(gone),
                 fmt::format("bug {} ({}) is no longer found", gone["id"].get<std::string>(), gone.value("label", "")),
                 gone["id"].get<std::string>(), "absent", json::array());
  }
  return {{"$schema", "https://json.schemastore.org/sarif-2.1.0.json"},
          {"version", "2.1.0"},
          {"runs",
           json::array({{{"tool", {{"driver", {{"name", "polyaudit"}, {"version", build::version}, {"rules", rules}}}}},
                         {"results", results}}})}};
}

std::string report_junit(const std::vector<Target>& targets, const CampaignResult& r, const Baseline* baseline) {
  std::string body;
  std::size_t tests = 0, failures = 0;
  const std::string timestamp = utc_timestamp();
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const std::string suite = fmt::format("{} {}", targets[t].impl->name, name(targets[t].kind));
    const TargetStats& s = r.stats[t];
    std::string cases;
    std::size_t suite_tests = 0, suite_failures = 0, suite_skipped = 0;
    const auto testcase = [&](const std::string& case_name, const std::string& inner) {
      ++suite_tests;
      cases += fmt::format(R"(    <testcase classname="{}" name="{}" time="0">{}</testcase>)", xml_escape(suite),
                           xml_escape(case_name), inner) +
               "\n";
    };
    for (std::size_t c = 0; c < std::size(kAllMismatches); ++c) {
      const Mismatch m = kAllMismatches[c];
      if (!class_applies(*targets[t].impl, targets[t].kind, m)) {
        ++suite_skipped;
        testcase(std::string(name(m)), R"(<skipped message="cannot arise for this implementation and test"/>)");
      } else if (s.by_class[c] && !baseline) {
        ++suite_failures;
        std::string witness;
        for (const Finding& w : s.witnesses)
          if (has(w.classes, m)) witness = witness_text(w, targets[t]);
        testcase(std::string(name(m)), fmt::format(R"(<failure message="{} {} mismatches" type="{}">{}</failure>)",
                                                   s.by_class[c], name(m), name(m), xml_escape(witness)));
      } else {
        testcase(std::string(name(m)), "");  // with a baseline, the buckets below decide
      }
    }
    // A bug fails unless the baseline knows it; a fixed one passes
    const std::vector<Bug> bugs = target_bugs(targets[t], s);
    const BugDiff d = diff_bugs(targets[t], s, bugs, baseline);
    for (const Bug& b : bugs) {
      const std::string case_name = fmt::format("bug {} {}", b.id, b.label());
      if (bug_state(d, b) == "unchanged") {
        testcase(case_name, fmt::format("<system-out>{} findings, known in the baseline</system-out>", b.count));
        continue;
      }
      ++suite_failures;
      testcase(case_name,
               fmt::format(R"(<failure message="{} findings of a new bug in {} buckets" type="{}">{}</failure>)",
                           b.count, b.buckets.size(), fmt::join(mismatch_names(b.classes), "+"),
                           xml_escape(witness_text(b.witness->witness, targets[t]))));
    }
    for (const nlohmann::json& gone : d.absent)
      testcase(fmt::format("bug {} {}", gone["id"].get<std::string>(), gone.value("label", "")),
               "<system-out>fixed since the baseline</system-out>");
    tests += suite_tests, failures += suite_failures;
    body +=
        fmt::format(
            R"(  <testsuite name="{}" tests="{}" failures="{}" errors="0" skipped="{}" time="{:.3f}" timestamp="{}" hostname="localhost" id="{}" package="polyaudit">)",
            xml_escape(suite), suite_tests, suite_failures, suite_skipped, r.seconds, timestamp, t) +
        "\n" + suite_properties(targets[t]) + cases + "    <system-out/>\n    <system-err/>\n  </testsuite>\n";
  }
  return fmt::format(R"(<?xml version="1.0" encoding="UTF-8"?>)") + "\n" +
         fmt::format(R"(<testsuites name="polyaudit" tests="{}" failures="{}" errors="0" time="{:.3f}">)", tests,
                     failures, r.seconds) +
         "\n" + body + "</testsuites>\n";
}

}  // namespace polyaudit
