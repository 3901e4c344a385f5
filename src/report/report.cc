#include "report/report.h"

#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "campaign/token.h"
#include "cases/case_json.h"
#include "cases/hexfloat.h"
#include "check/metamorphic.h"
#include "kinds/kind_module.h"
#include "polyaudit/build_info.h"
#include "report/buckets.h"
#include "report/bugs.h"
#include "report/each_target.h"
#include "report/kind_reports.h"

namespace polyaudit {
namespace {

using nlohmann::json;

json counts(const std::uint64_t* values, std::size_t n, auto name_of) {
  json j = json::object();
  for (std::size_t i = 0; i < n; ++i)
    if (values[i]) j[std::string(name_of(i))] = values[i];
  return j;
}

std::string family_name(std::size_t f) {
  return f < std::size(kTransformFamilies) ? std::string(name(kTransformFamilies[f])) : "all";
}

json family_json(const TargetStats& s) {
  json j = json::object();
  for (std::size_t f = 0; f < kFamilySlots; ++f) {
    const FamilyStats& fs = s.families[f];
    if (!fs.cases) continue;
    j[family_name(f)] = {{"cases", fs.cases},
                         {"median_ulps", fs.ulps.quantile(0.5)},
                         {"p99_ulps", fs.ulps.quantile(0.99)},
                         {"max_ulps", fs.ulps.max()},
                         {"nan_or_degenerate", fs.failed},
                         {"flips_transform_rounding", fs.flips_transform},
                         {"flips_inside_test", fs.flips_inside_test}};
  }
  return j;
}

}  // namespace

std::string crash_reason(int wait_status) {
  if (wait_status == kBrokeProtocol) return "it broke the protocol: a reply to another request than the one due";
  if (wait_status < 0) return "the plugin's process stopped answering";
  if (WIFSIGNALED(wait_status)) {
    const int sig = WTERMSIG(wait_status);
    const char* abbrev = sigabbrev_np(sig);
    return fmt::format("killed by signal {} (SIG{}: {})", sig, abbrev ? abbrev : "?", strsignal(sig));
  }
  if (WIFEXITED(wait_status)) return fmt::format("exited with status {}", WEXITSTATUS(wait_status));
  return fmt::format("wait status {}", wait_status);
}

json answer_to_json(Kind kind, const ImplAnswer& a) {
  if (a.outcome == Outcome::crashed) return {{"outcome", "crash"}, {"reason", crash_reason(a.exit_status)}};
  if (a.outcome == Outcome::timed_out) return {{"outcome", "timeout"}};
  if (a.outcome == Outcome::refused) return {{"outcome", "refused"}};
  if (a.outcome == Outcome::host_failed) return {{"outcome", "host-failed"}};
  return kind_module(kind).answer_json(a);
}

namespace kind_reports {

json side_answer_json(const ImplAnswer& a) { return {{"side", std::string(name(a.side))}}; }

json hit_answer_json(const ImplAnswer& a) {
  json j{{"hit", std::string(name(a.ray.hit))}};
  if (a.ray.hit != Hit::miss) j["t"] = hexfloat(a.ray.t), j["t_decimal"] = decimal17(a.ray.t);
  return j;
}

json mesh_hit_answer_json(const ImplAnswer& a) {
  json j = hit_answer_json(a);
  if (a.ray.hit != Hit::miss) j["face"] = a.ray.face;
  return j;
}

json box_answer_json(const ImplAnswer& a) {
  json j = hit_answer_json(a);
  if (a.ray.hit != Hit::miss) j["t_exit"] = hexfloat(a.ray.t_exit), j["t_exit_decimal"] = decimal17(a.ray.t_exit);
  return j;
}

json lambda_answer_json(const ImplAnswer& a) {
  if (a.bary.degenerate) return {{"degenerate", true}};
  json l = json::array();
  for (double v : a.bary.lambda)
    l.push_back(std::isfinite(v) ? hexfloat(v) : (std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf")));
  return {{"lambda", l}};
}

std::string side_answer_text(const ImplAnswer& a) { return std::string(name(a.side)); }

std::string hit_answer_text(const ImplAnswer& a) {
  if (a.ray.hit == Hit::miss) return "miss";
  return fmt::format("{} t={} ({})", name(a.ray.hit), hexfloat(a.ray.t), decimal17(a.ray.t));
}

std::string mesh_hit_answer_text(const ImplAnswer& a) {
  if (a.ray.hit == Hit::miss) return "miss";
  return fmt::format("{} face {} t={} ({})", name(a.ray.hit), a.ray.face, hexfloat(a.ray.t), decimal17(a.ray.t));
}

std::string box_answer_text(const ImplAnswer& a) {
  if (a.ray.hit == Hit::miss) return "miss";
  return fmt::format("{} t={} ({}) .. {} ({})", name(a.ray.hit), hexfloat(a.ray.t), decimal17(a.ray.t),
                     hexfloat(a.ray.t_exit), decimal17(a.ray.t_exit));
}

std::string lambda_answer_text(const ImplAnswer& a) {
  if (a.bary.degenerate) return "degenerate";
  return fmt::format("lambda=[{}, {}, {}]", hexfloat(a.bary.lambda[0]), hexfloat(a.bary.lambda[1]),
                     hexfloat(a.bary.lambda[2]));
}

}  // namespace kind_reports

json expected_to_json(const Impl& impl, const Truth& t) {
  json j = truth_to_json(t, impl.fill_rule);
  j["policy"] = std::string(name(impl.policy));
  j["fill_rule"] = std::string(name(impl.fill_rule));
  return j;
}

namespace {
/// The signature of a finding whose case is `case_json` (case_to_json of f.value).
std::string signature_of(const Finding& f, const Target& target, const json& case_json) {
  const std::string key = fmt::format("{}|{}|{}|{}|{}", target.impl->name, name(target.kind), f.classes,
                                      f.truth.degeneracy, case_json.dump());
  return content_hash(key);
}
}  // namespace

std::string finding_signature(const Finding& f, const Target& target) {
  return signature_of(f, target, case_to_json(f.value));
}

std::string replay_token(const Finding& f, const Target& target) {
  ReplayToken t;
  t.source = f.source, t.seed = f.seed, t.index = f.index, t.kind = target.kind;
  t.float_inputs = target.impl->lane == Lane::float32, t.uniform = f.uniform;
  return to_string(t);
}

namespace {

/// A cells finding's every cell: its claims, exact answers and answers, in cell order.
json cells_json(const Impl& impl, Kind kind, const Finding& f) {
  json expected = json::array(), got = json::array();
  for (const Truth& t : f.cell_truths) expected.push_back(expected_to_json(impl, t));
  for (const ImplAnswer& a : f.cell_answers) got.push_back(answer_to_json(kind, a));
  return {{"claims", f.claims}, {"expected", expected}, {"got", got}};
}

}  // namespace

json disagreement_record(const Disagreement& d) {
  return {{"record", "oracle-disagreement"},
          {"what", d.what},
          {"case", case_to_json(d.value)},
          {"primary", truth_to_json(d.primary, FillRule::evenodd)},
          {"secondary", truth_to_json(d.secondary, FillRule::evenodd)}};
}

json finding_record(const Finding& f, const Target& target) {
  const Impl& impl = *target.impl;
  json j;
  j["seed"] = f.seed;
  j["index"] = f.index;
  json case_json = case_to_json(f.value);
  j["token"] = replay_token(f, target);
  j["signature"] = signature_of(f, target, case_json);
  j["implementation"] = impl.name;
  j["lane"] = std::string(name(impl.lane));
  j["kind"] = std::string(name(target.kind));
  j["policy"] = std::string(name(impl.policy));
  j["fill_rule"] = std::string(name(impl.fill_rule));
  j["classes"] = mismatch_names(f.classes);
  j["degeneracy"] = degeneracy_names(f.truth.degeneracy);
  j["case_classes"] = case_class_names(f.case_classes);
  j["source"] = std::string(name(f.source));
  j["bucket"] = f.bucket;
  j["location"] = std::string(name(f.bucket_key.location));
  j["band"] = std::string(name(f.bucket_key.band));
  j["traits"] = trait_names(f.traits);
  if (f.flip_cause) j["flip_cause"] = std::string(name(*f.flip_cause));
  if (f.claims >= 0) j["cells"] = cells_json(impl, target.kind, f);
  j["case"] = std::move(case_json);
  j["expected"] = expected_to_json(impl, f.truth);
  j["got"] = answer_to_json(target.kind, f.got);
  // An inconsistency is two answers to two cases: the generated one and its rewrite
  if (f.original)
    j["original"] = {{"case", case_to_json(*f.original)}, {"got", answer_to_json(target.kind, f.original_got)}};
  if (!f.echo_of.empty()) j["echo_of"] = f.echo_of;  // the original is a finding of that bucket
  return j;
}

namespace {

/// A target's first detection of each class: the lowest case index and the earliest time.
json first_detection_json(const TargetStats& s) {
  json first = json::object();
  for (std::size_t c = 0; c < std::size(kAllMismatches); ++c)
    if (s.first_index_by_class[c] != TargetStats::kNever)
      first[std::string(name(kAllMismatches[c]))] = {{"case_index", s.first_index_by_class[c]},
                                                     {"seconds", s.first_seconds_by_class[c]}};
  return first;
}

json witnesses_json(const Target& target, const TargetStats& s) {
  json w = json::array();
  for (const Finding& f : s.witnesses) {
    json case_json = case_to_json(f.value);
    json one{{"class", mismatch_names(f.classes)},
             {"degeneracy", degeneracy_names(f.truth.degeneracy)},
             {"token", replay_token(f, target)},
             {"source", std::string(name(f.source))},
             {"minimized", f.minimized},
             {"signature", signature_of(f, target, case_json)},
             {"expected", expected_to_json(*target.impl, f.truth)},
             {"got", answer_to_json(target.kind, f.got)}};
    one["case"] = std::move(case_json);
    w.push_back(std::move(one));
  }
  for (std::size_t k = 0; k < s.witnesses.size(); ++k)
    if (s.witnesses[k].claims >= 0) w[k]["cells"] = cells_json(*target.impl, target.kind, s.witnesses[k]);
  return w;
}

/// One entry of the report's "results": a target's counts, first detections and witnesses.
json result_json(const Target& target, const TargetStats& s, const std::vector<Bug>& bugs, double seconds,
                 const Baseline* baseline) {
  const Impl& impl = *target.impl;
  json e;
  e["impl"] = impl.name;
  e["lane"] = std::string(name(impl.lane));
  e["test"] = std::string(name(target.kind));
  e["policy"] = std::string(name(impl.policy));
  e["fill_rule"] = std::string(name(impl.fill_rule));
  // Only a capture that holds output is named: an empty one is removed at exit
  if (std::error_code ec; !impl.plugin_output.empty() && std::filesystem::file_size(impl.plugin_output, ec) > 0 && !ec)
    e["plugin_output"] = impl.plugin_output;
  if (is_ray_kind(target.kind)) e["t_range"] = ray_range_json(impl.t_range);
  if (impl.spawn_face) e["spawn_face"] = true;  // told a spawn case's face
  if (!impl.domain.everything()) e["domain"] = {{"declared", impl.domain.text}, {"skipped", s.domain_skipped}};
  if (s.range_filtered) e["range_filtered"] = s.range_filtered;
  e["cases"] = s.cases;
  e["seconds"] = seconds;
  e["mismatches"] = s.mismatches;
  e["bucket_count"] = s.buckets.size();
  e["buckets"] = buckets_json(target, s, baseline);
  const BugDiff d = diff_bugs(target, s, bugs, baseline);
  e["bugs"] = bugs_json(target, bugs, d);
  if (baseline) e["bugs_absent"] = d.absent;
  const auto degeneracy_name = [](std::size_t i) { return name(kAllDegeneracies[i]); };
  e["by_class"] = counts(s.by_class, std::size(kAllMismatches), [](std::size_t i) { return name(kAllMismatches[i]); });
  e["by_degeneracy"] = counts(s.by_degeneracy, std::size(kAllDegeneracies), degeneracy_name);
  e["cases_by_degeneracy"] = counts(s.cases_by_degeneracy, std::size(kAllDegeneracies), degeneracy_name);
  e["degeneracy_sample"] = {{"every", kDegeneracySample}, {"cases", s.degeneracy_sampled}};
  e["rewrite_sample"] = {{"rule", kRewriteSample}, {"cases", s.rewrite_sampled}};
  e["cases_by_class"] =
      counts(s.cases_by_class, kCaseClassCount, [](std::size_t i) { return name(CaseClass(std::uint64_t(1) << i)); });
  if (is_transform_kind(target.kind)) e["affine"] = family_json(s);
  json cannot = json::array();
  for (Mismatch m : kAllMismatches)
    if (!class_applies(impl, target.kind, m)) cannot.push_back(std::string(name(m)));
  e["not_applicable"] = cannot;
  if (has_cells_checks(target.kind)) e["cells_checked"] = s.cells_checked, e["cells_unanswered"] = s.cells_unanswered;
  if (!impl.plugin.empty()) e["refusals"] = s.refusals;
  if (s.transformed_corners)
    e["transformed_meshes"] = {{"corners_checked", s.transformed_corners}, {"watertight", s.transformed_leaks}};
  e["first_mismatch_seconds"] = s.first_mismatch_seconds < 0 ? json(nullptr) : json(s.first_mismatch_seconds);
  e["first_detection"] = first_detection_json(s);
  e["witnesses"] = witnesses_json(target, s);
  return e;
}

}  // namespace

json ray_range_json(const RayRange& r) {
  return {{"min", hexfloat(r.min)},
          {"min_inclusive", r.min_inclusive},
          {"max", std::isfinite(r.max) ? hexfloat(r.max) : std::string("inf")}};
}

json contract_json(const Impl& impl) {
  const Kind kind = impl.kinds.front();
  json j{{"kind", std::string(name(kind))},
         {"scalar", impl.lane == Lane::float32 ? "float" : "double"},
         {"policy", std::string(name(impl.policy))}};
  if (uses_fill_rule(kind)) j["fill_rule"] = std::string(name(impl.fill_rule));
  if (is_ray_kind(kind)) j["t_range"] = ray_range_json(impl.t_range);
  if (impl.spawn_face) j["spawn_face"] = true;
  if (!impl.domain.everything()) j["domain"] = impl.domain.text;
  return j;
}

namespace {

/// Each target's entry of "results", built on every core (the bulk of a large report), in target order;
/// *bug_count and *limits count their bugs and range limits.
std::vector<json> result_entries(const std::vector<Target>& targets, const CampaignResult& r, const Baseline* baseline,
                                 std::size_t* bug_count, std::size_t* limits) {
  std::vector<json> entries(targets.size());
  std::vector<std::vector<Bug>> bugs(targets.size());
  struct None {};
  for_each_target<None>(targets.size(), [&](None&, std::size_t t) {
    bugs[t] = target_bugs(targets[t], r.stats[t]);
    entries[t] = result_json(targets[t], r.stats[t], bugs[t], r.seconds, baseline);
  });
  *bug_count = *limits = 0;
  for (const std::vector<Bug>& of_target : bugs)
    for (const Bug& b : of_target) ++*bug_count, *limits += b.range_limit;
  return entries;
}

/// The report but its "results" (an empty array), given the bugs' counts.
json report_head(const std::vector<Target>& targets, const CampaignResult& r, const CampaignOptions& opt,
                 const Baseline* baseline, std::size_t bug_count, std::size_t limits) {
  json j;
  j["tool"] = "polyaudit";
  j["version"] = build::version;
  json lanes = json::array({"float", "double"});
  if (cpu_has_fma()) lanes.push_back("double/fma");
  j["build"] = {{"compiler", build::compiler},
                {"flags", build::flags},
                {"fma_lane_flags", "-ffp-contract=fast -mfma"},
                {"lanes", lanes}};
  j["seed"] = opt.seed;
  j["cases_per_kind"] = opt.cases;  // 0: a timed run
  j["shard"] = fmt::format("{}/{}", opt.shard, opt.shards);
  j["seconds"] = r.timing.elapsed();
  j["timing"] = {{"start_up", r.timing.start_up},
                 {"campaign", r.timing.campaign},
                 {"minimize", r.timing.minimize},
                 {"log", r.timing.log},
                 {"outputs", r.timing.outputs}};
  if (r.timing.budget > 0) j["timing"]["budget"] = r.timing.budget;
  if (r.timing.maps_not_drawn) j["timing"]["maps_not_drawn"] = r.timing.maps_not_drawn;
  j["interrupted"] = r.interrupted;
  j["oracle_disagreements"] = r.oracle_disagreements;
  if (!r.disagreements.empty()) {
    json cases = json::array();
    for (const Disagreement& d : r.disagreements) cases.push_back(disagreement_record(d));
    j["oracle_disagreement_cases"] = cases;
  }
  if (!opt.report_range.text.empty()) j["range"] = opt.report_range.text;
  j["max_ulps"] = opt.compare.max_ulps;
  j["max_t_ulps"] = opt.compare.max_t_ulps;
  std::size_t buckets = 0;
  for (const TargetStats& s : r.stats) buckets += s.buckets.size();
  j["buckets"] = {{"distinct", buckets}};
  if (baseline) j["buckets"].update({{"baseline", baseline->path}, {"new", new_bucket_count(targets, r, baseline)}});
  j["bugs"] = {{"distinct", bug_count}, {"range_limits", limits}};
  if (baseline) j["bugs"].update({{"baseline", baseline->path}, {"new", new_bug_count(targets, r, baseline)}});
  j["results"] = json::array();
  const auto summary = [](const WitnessSummary& m) {
    return json{{"enabled", m.enabled},        {"witnesses", m.witnesses},     {"verified", m.verified},
                {"unverified", m.unverified},  {"not_reached", m.not_reached}, {"median_vertices", m.median_vertices},
                {"median_bits", m.median_bits}};
  };
  j["minimize"] = summary(r.minimized);
  j["minimize"]["buckets"] = summary(r.minimized_buckets);
  j["minimize"]["bugs"] = summary(r.minimized_bugs);
  return j;
}

}  // namespace

json report_json(const std::vector<Target>& targets, const CampaignResult& r, const CampaignOptions& opt,
                 const Baseline* baseline) {
  std::size_t bug_count = 0, limits = 0;
  std::vector<json> entries = result_entries(targets, r, baseline, &bug_count, &limits);
  json j = report_head(targets, r, opt, baseline, bug_count, limits);
  for (json& e : entries) j["results"].push_back(std::move(e));
  return j;
}

std::string report_json_text(const std::vector<Target>& targets, const CampaignResult& r, const CampaignOptions& opt,
                             const Baseline* baseline) {
  // Each entry built, written and freed on every core (its DOM never held with the others'), indented as
  // report_json(...).dump(1) indents it, two levels deep
  std::vector<std::string> texts(targets.size());
  std::vector<std::size_t> bugs(targets.size()), limits(targets.size());
  struct None {};
  for_each_target<None>(targets.size(), [&](None&, std::size_t t) {
    const std::vector<Bug> of_target = target_bugs(targets[t], r.stats[t]);
    bugs[t] = of_target.size();
    limits[t] =
        std::size_t(std::count_if(of_target.begin(), of_target.end(), [](const Bug& b) { return b.range_limit; }));
    const std::string one = result_json(targets[t], r.stats[t], of_target, r.seconds, baseline).dump(1);
    std::string& out = texts[t];
    out.reserve(one.size() + one.size() / 8);
    out += "  ";
    for (char c : one) {
      out += c;
      if (c == '\n') out += "  ";  // a JSON string holds no raw newline: every one is the layout's
    }
  });
  std::size_t bug_count = 0, limit_count = 0, size = 0;
  for (std::size_t t = 0; t < targets.size(); ++t)
    bug_count += bugs[t], limit_count += limits[t], size += texts[t].size();
  const std::string head = report_head(targets, r, opt, baseline, bug_count, limit_count).dump(1);
  const std::string empty = "\"results\": []";
  const std::size_t at = head.find(empty);
  std::string out;
  out.reserve(head.size() + size + 4 * texts.size() + 16);
  out.append(head, 0, at).append("\"results\": [");
  for (std::size_t t = 0; t < texts.size(); ++t) out.append(t ? ",\n" : "\n").append(texts[t]);
  out.append(texts.empty() ? "]" : "\n ]").append(head, at + empty.size()).append("\n");
  return out;
}

std::string report_table(const std::vector<Target>& targets, const CampaignResult& r) {
  static constexpr const char* kShort[] = {"miscl", "f-bnd", "b-pol",  "part",  "water", "incon", "a-flip",
                                           "bary",  "inval", "crash",  "tmout", "t-err", "refus", "f-miss",
                                           "f-hit", "leak",  "w-face", "self",  "skip"};
  static_assert(std::size(kShort) == std::size(kAllMismatches));
  std::string out = fmt::format("{:<38} {:<23} {:>8} {:>7}", "implementation", "test", "cases", "mism");
  for (const char* c : kShort) out += fmt::format(" {:>6}", c);
  out += fmt::format(" {:>8}  {}\n", "first(s)", "mismatching degeneracies");
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const TargetStats& s = r.stats[t];
    out +=
        fmt::format("{:<38} {:<23} {:>8} {:>7}", targets[t].impl->name, name(targets[t].kind), s.cases, s.mismatches);
    for (std::size_t c = 0; c < std::size(kAllMismatches); ++c)
      out += class_applies(*targets[t].impl, targets[t].kind, kAllMismatches[c]) ? fmt::format(" {:>6}", s.by_class[c])
                                                                                 : fmt::format(" {:>6}", "–");
    out +=
        s.first_mismatch_seconds < 0 ? fmt::format(" {:>8}", "-") : fmt::format(" {:>8.3f}", s.first_mismatch_seconds);
    std::string degs;
    for (std::size_t d = 0; d < std::size(kAllDegeneracies); ++d)
      if (s.by_degeneracy[d])
        degs += fmt::format("{}{}={}", degs.empty() ? "  " : " ", name(kAllDegeneracies[d]), s.by_degeneracy[d]);
    out += degs + "\n";
  }
  out += fmt::format(
      "classes: miscl=misclassified f-bnd=false-boundary b-pol=boundary-policy part=partition "
      "water=watertight incon=inconsistent a-flip=affine-flip bary=barycentric-error "
      "inval=invalid-answer tmout=timeout t-err=t-error refus=refused f-miss=false-miss f-hit=false-hit (a "
      "conservative test's cost, not among mism) leak=leak w-face=wrong-face self=self-hit skip=skipped-surface; – = "
      "cannot arise for this implementation "
      "and test\n");
  out += fmt::format("oracle disagreements: {} (must be 0)\n", r.oracle_disagreements);
  return out;
}

std::string affine_table(const std::vector<Target>& targets, const CampaignResult& r) {
  std::string out;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    if (!is_transform_kind(targets[t].kind)) continue;
    if (out.empty())
      out = fmt::format("\n{:<34} {:<21} {:>7} {:>10} {:>10} {:>12} {:>8} {:>10} {:>11}\n", "affine pipeline",
                        "transform family", "cases", "median ulp", "p99 ulp", "max ulp", "nan/deg", "flips:xf",
                        "flips:test");
    for (std::size_t f = 0; f < kFamilySlots; ++f) {
      const FamilyStats& fs = r.stats[t].families[f];
      if (!fs.cases) continue;
      out += fmt::format("{:<34} {:<21} {:>7} {:>10.3g} {:>10.3g} {:>12.3g} {:>8} {:>10} {:>11}\n",
                         targets[t].impl->name, family_name(f), fs.cases, fs.ulps.quantile(0.5), fs.ulps.quantile(0.99),
                         fs.ulps.max(), fs.failed, fs.flips_transform, fs.flips_inside_test);
    }
  }
  std::string meshes;
  for (std::size_t t = 0; t < targets.size(); ++t)
    if (r.stats[t].transformed_corners)
      meshes += fmt::format("{:<38} {:>8} {:>10}\n", targets[t].impl->name, r.stats[t].transformed_corners,
                            r.stats[t].transformed_leaks);
  if (!meshes.empty())
    out += fmt::format("\n{:<38} {:>8} {:>10}\n", "transformed meshes: ray test", "corners", "watertight") + meshes;
  if (out.find("affine pipeline") != std::string::npos)
    out +=
        "flips:xf = the transform's rounding moved the point across an edge; flips:test = the inside test failed on "
        "its input\n";
  return out;
}

}  // namespace polyaudit
