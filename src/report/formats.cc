#include "polyaudit/report/formats.h"

#include <set>

#include <fmt/format.h>

#include "polyaudit/build_info.h"
#include "polyaudit/cases/case_json.h"
#include "polyaudit/check/cells.h"
#include "polyaudit/report/report.h"

namespace polyaudit {
namespace {

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

/// The degeneracy part of a rule: the location class when there is one.
std::string rule_degeneracy(Degeneracies d) {
  for (Degeneracy x : {Degeneracy::on_vertex, Degeneracy::on_edge, Degeneracy::ray_through_vertex,
                       Degeneracy::origin_on_plane, Degeneracy::ray_parallel, Degeneracy::degenerate_polygon,
                       Degeneracy::self_intersecting, Degeneracy::zero_length_edge, Degeneracy::collinear_edges})
    if (has(d, x)) return std::string(name(x));
  return "generic";
}

std::string witness_text(const Finding& w, const Target& t) {
  return fmt::format("{} on {} ({}): exact {}, got {}; replay {}; case {}", fmt::join(mismatch_names(w.classes), ","),
                     name(t.kind), t.impl->name, location_name(w.truth, t.impl->fill_rule),
                     answer_to_json(t.kind, w.got).dump(), replay_token(w, t), case_to_json(w.value).dump());
}

}  // namespace

std::string implementation_source(const Impl& impl) {
  if (!impl.plugin.empty()) return impl.plugin;  // the library's path
  const std::string& a = impl.algorithm;
  auto starts = [&](const char* p) { return a.rfind(p, 0) == 0; };
  if (starts("ray-plane+")) return "include/polyaudit/impl/ray_plane.h";
  if (starts("winding")) return "include/polyaudit/impl/winding_number.h";
  if (starts("crossing")) return "include/polyaudit/impl/crossing_number.h";
  if (starts("halfspace")) return "include/polyaudit/impl/halfspace_convex.h";
  if (starts("barycentric")) return "include/polyaudit/impl/barycentric.h";
  if (starts("moller")) return "include/polyaudit/impl/moller_trumbore.h";
  if (starts("woop")) return "include/polyaudit/impl/woop_watertight.h";
  if (starts("affine")) return "include/polyaudit/geom/affine.h";
  return impl.name;  // registered by a custom audit binary: its own name
}

std::string report_markdown(const std::vector<Target>& targets, const CampaignResult& r) {
  std::string md =
      "## polyaudit\n\n| implementation | test | policy | cases | mismatches | classes | first mismatch (s) |\n"
      "|---|---|---|---:|---:|---|---:|\n";
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const TargetStats& s = r.stats[t];
    std::string classes;
    for (std::size_t c = 0; c < std::size(kAllMismatches); ++c)
      if (s.by_class[c] || cells_class(targets[t].kind) == Mismatches(kAllMismatches[c]))  // a cells check shows its 0
        classes += fmt::format("{}{} {}", classes.empty() ? "" : ", ", name(kAllMismatches[c]), s.by_class[c]);
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", targets[t].impl->name, name(targets[t].kind),
                      name(targets[t].impl->policy), s.cases, s.mismatches, classes.empty() ? "–" : classes,
                      s.first_mismatch_seconds < 0 ? "–" : fmt::format("{:.3f}", s.first_mismatch_seconds));
  }
  md += fmt::format("\nOracle disagreements: {} (must be 0).\n\n### Witnesses\n\n", r.oracle_disagreements);
  for (std::size_t t = 0; t < targets.size(); ++t)
    for (const Finding& w : r.stats[t].witnesses) md += "- `" + witness_text(w, targets[t]) + "`\n";
  return md;
}

nlohmann::json report_sarif(const std::vector<Target>& targets, const CampaignResult& r) {
  using nlohmann::json;
  json rules = json::array(), results = json::array();
  std::set<std::string> rule_ids, signatures;
  for (std::size_t t = 0; t < targets.size(); ++t)
    for (const Finding& w : r.stats[t].witnesses) {
      const std::string sig = finding_signature(w, targets[t]);
      if (!signatures.insert(sig).second) continue;
      const std::string rule =
          fmt::format("{}/{}", fmt::join(mismatch_names(w.classes), "+"), rule_degeneracy(w.truth.degeneracy));
      if (rule_ids.insert(rule).second)
        rules.push_back({{"id", rule}, {"shortDescription", {{"text", "floating-point inside test: " + rule}}}});
      results.push_back(
          {{"ruleId", rule},
           {"level", "error"},
           {"message", {{"text", witness_text(w, targets[t])}}},
           {"locations", json::array({{{"physicalLocation",
                                        {{"artifactLocation", {{"uri", implementation_source(*targets[t].impl)}}},
                                         {"region", {{"startLine", 1}}}}}}})},
           {"partialFingerprints", {{"polyauditSignature/v1", sig}}}});
    }
  return {{"$schema", "https://json.schemastore.org/sarif-2.1.0.json"},
          {"version", "2.1.0"},
          {"runs",
           json::array({{{"tool", {{"driver", {{"name", "polyaudit"}, {"version", build::version}, {"rules", rules}}}}},
                         {"results", results}}})}};
}

std::string report_junit(const std::vector<Target>& targets, const CampaignResult& r) {
  std::string body;
  std::size_t tests = 0, failures = 0;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const std::string suite = fmt::format("{} {}", targets[t].impl->name, name(targets[t].kind));
    std::string cases;
    std::size_t suite_failures = 0, suite_skipped = 0;
    for (std::size_t c = 0; c < std::size(kAllMismatches); ++c) {
      const Mismatch m = kAllMismatches[c];
      cases += fmt::format(R"(    <testcase classname="{}" name="{}">)", xml_escape(suite), name(m));
      if (!class_applies(*targets[t].impl, targets[t].kind, m))
        cases += R"(<skipped message="cannot arise for this implementation and test"/>)", ++suite_skipped;
      else if (r.stats[t].by_class[c]) {
        ++suite_failures;
        std::string witness;
        for (const Finding& w : r.stats[t].witnesses)
          if (has(w.classes, m)) witness = witness_text(w, targets[t]);
        cases += fmt::format(R"(<failure message="{} {} mismatches">{}</failure>)", r.stats[t].by_class[c], name(m),
                             xml_escape(witness));
      }
      cases += "</testcase>\n";
    }
    tests += std::size(kAllMismatches), failures += suite_failures;
    body += fmt::format(R"(  <testsuite name="{}" tests="{}" failures="{}" skipped="{}">)", xml_escape(suite),
                        std::size(kAllMismatches), suite_failures, suite_skipped) +
            "\n" + cases + "  </testsuite>\n";
  }
  return fmt::format(R"(<?xml version="1.0" encoding="UTF-8"?>)") + "\n" +
         fmt::format(R"(<testsuites name="polyaudit" tests="{}" failures="{}">)", tests, failures) + "\n" + body +
         "</testsuites>\n";
}

}  // namespace polyaudit
