#include "report/bugs.h"

#include <algorithm>
#include <optional>

#include <fmt/format.h>

#include "check/bucket.h"
#include "io/text_file.h"
#include "report/report.h"

namespace polyaudit {

using nlohmann::json;

namespace {

/// Bands from the most realistic to the least: the witness's preference.
constexpr MagnitudeBand kRealism[] = {MagnitudeBand::normal, MagnitudeBand::huge, MagnitudeBand::tiny,
                                      MagnitudeBand::subnormal, MagnitudeBand::overflowing};

/// Where each extreme band starts, for a range limit's label (check/bucket.h).
std::string_view band_extent(MagnitudeBand b) {
  switch (b) {
    case MagnitudeBand::subnormal: return "a coordinate is subnormal";
    case MagnitudeBand::tiny: return "every coordinate is below 2^-500 (float 2^-60)";
    case MagnitudeBand::huge: return "a coordinate is 2^40 or more (float 2^20)";
    case MagnitudeBand::overflowing: return "a coordinate is 2^510 or more (float 2^62)";
    case MagnitudeBand::normal: break;
  }
  return "";
}

bool inconsistent_only(const Bucket& b) { return b.key.classes == Mismatches(Mismatch::inconsistent); }

std::string bug_id(const Target& t, Mismatches classes, LocationClass location) {
  return content_hash(fmt::format("bug|{}|{}|{}|{}|{}", t.impl->name, name(t.impl->lane), name(t.kind),
                                  fmt::join(mismatch_names(classes), ","), name(location)));
}

/// What the label says after the classes and bands: the witness bucket's trigger ("always: ...").
std::string trigger(const Bucket& b) {
  const std::string label = b.label();
  const std::size_t cut = label.find(';');
  return cut == std::string::npos ? "" : label.substr(cut);
}

}  // namespace

std::string Bug::label() const {
  std::string bands_text;
  for (const auto& [band, n] : bands)
    bands_text += fmt::format("{}{} x{}", bands_text.empty() ? "" : ", ", name(band), n);
  std::string out = fmt::format("{} {} ({})", fmt::join(mismatch_names(classes), " "), name(location), bands_text);
  if (range_limit) {
    std::vector<std::string> where;
    for (const auto& entry : bands) where.emplace_back(band_extent(entry.first));
    out = fmt::format("range limit: {}, only where {}", out, fmt::join(where, " or "));
  }
  if (echo_count)
    out += fmt::format(", and {} inconsistenc{} of its rewrites", echo_count, echo_count == 1 ? "y" : "ies");
  return witness ? out + trigger(*witness) : out;
}

namespace {

using GroupKey = std::pair<Mismatches, LocationClass>;

/// The group an inconsistent-only bucket echoes: the one that most of its
/// findings' echoes (Finding::echo_of) fall in, in any band, if that is at
/// least half of them (nullopt: none, or another inconsistent-only group).
std::optional<GroupKey> echoed(const Target& t, const Bucket& b, const std::map<GroupKey, Bug>& groups) {
  std::map<GroupKey, std::uint64_t> votes;
  for (const auto& [id, n] : b.echo_of)
    for (const auto& entry : groups)
      for (MagnitudeBand band : kRealism)
        if (bucket_id(*t.impl, t.kind, BucketKey{entry.first.first, entry.first.second, band}) == id)
          votes[entry.first] += n;
  const auto most =
      std::max_element(votes.begin(), votes.end(), [](const auto& x, const auto& y) { return x.second < y.second; });
  if (most == votes.end() || 2 * most->second < b.count || most->first.first == b.key.classes) return std::nullopt;
  return most->first;
}

}  // namespace

std::vector<Bug> target_bugs(const Target& t, const TargetStats& s) {
  std::map<GroupKey, Bug> groups;
  std::vector<const Bucket*> inconsistent;  // the inconsistent-only buckets, grouped last
  const auto add = [&](const Bucket* b, GroupKey key) {
    Bug& bug = groups[key];
    bug.classes = key.first, bug.location = key.second;
    bug.buckets.push_back(b);
    bug.bands[b->key.band] += b->count;
    bug.count += b->count;
    bug.first_index = std::min(bug.first_index, b->first_index);
    if (bug.first_seconds < 0 || (b->first_seconds >= 0 && b->first_seconds < bug.first_seconds))
      bug.first_seconds = b->first_seconds;
  };
  for (const Bucket* b : buckets_by_count(s.buckets)) {
    if (inconsistent_only(*b))
      inconsistent.push_back(b);
    else
      add(b, {b->key.classes, b->key.location});
  }
  for (const Bucket* b : inconsistent) {
    if (const std::optional<GroupKey> of = echoed(t, *b, groups)) {
      Bug& bug = groups.at(*of);
      bug.echoes.push_back(b);
      bug.echo_count += b->count;
    } else {
      add(b, {b->key.classes, b->key.location});
    }
  }
  std::vector<Bug> bugs;
  for (auto& [key, bug] : groups) {
    bug.id = bug_id(t, bug.classes, bug.location);
    bug.range_limit = !bug.bands.contains(MagnitudeBand::normal);
    for (MagnitudeBand band : kRealism) {
      for (const Bucket* b : bug.buckets)
        if (b->key.band == band && (!bug.witness || measure_case(b->witness.value).weight() <
                                                        measure_case(bug.witness->witness.value).weight()))
          bug.witness = b;
      if (bug.witness) break;
    }
    bugs.push_back(std::move(bug));
  }
  std::sort(bugs.begin(), bugs.end(), [](const Bug& a, const Bug& b) {
    if (a.range_limit != b.range_limit) return !a.range_limit;
    if (a.count != b.count) return a.count > b.count;
    if (a.first_index != b.first_index) return a.first_index < b.first_index;
    return a.id < b.id;
  });
  return bugs;
}

json bugs_json(const Target& t, const std::vector<Bug>& bugs) {
  json out = json::array();
  for (const Bug& bug : bugs) {
    json bands = json::object(), buckets = json::array(), echoes = json::array();
    for (const auto& [band, n] : bug.bands) bands[std::string(name(band))] = n;
    for (const Bucket* b : bug.buckets) buckets.push_back(b->id);
    for (const Bucket* b : bug.echoes) echoes.push_back(b->id);
    const Finding& w = bug.witness->witness;
    const CaseMeasure m = measure_case(w.value);
    out.push_back({{"id", bug.id},
                   {"label", bug.label()},
                   {"classes", mismatch_names(bug.classes)},
                   {"location", std::string(name(bug.location))},
                   {"bands", bands},
                   {"range_limit", bug.range_limit},
                   {"buckets", buckets},
                   {"echoes", echoes},
                   {"count", bug.count},
                   {"echo_count", bug.echo_count},
                   {"first_index", bug.first_index},
                   {"first_seconds", bug.first_seconds},
                   {"witness",
                    {{"bucket", bug.witness->id},
                     {"token", replay_token(w, t)},
                     {"minimized", w.minimized},
                     {"vertices", m.vertices},
                     {"bits", m.max_bits}}}});
  }
  return out;
}

namespace {

/// Up to this many targets are listed bug by bug, with the class table.
constexpr std::size_t kTargetsListed = 6;
/// With more, the largest normal-band bugs over all targets.
constexpr std::size_t kLargestBugs = 10;

std::string bug_line(const Target& t, const Bug& b) {
  const Finding& w = b.witness->witness;
  return fmt::format("  {} x{}  {}\n      witness {}{}\n", b.id, b.count, b.label(), replay_token(w, t),
                     w.minimized ? "" : " (as found)");
}

}  // namespace

std::string bugs_text(const std::vector<Target>& targets, const CampaignResult& r, std::size_t per_target) {
  std::vector<std::vector<Bug>> bugs(targets.size());
  std::size_t with_findings = 0, total = 0, limits = 0;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    bugs[t] = target_bugs(targets[t], r.stats[t]);
    with_findings += !bugs[t].empty();
    total += bugs[t].size();
    for (const Bug& b : bugs[t]) limits += b.range_limit;
  }
  std::string out = fmt::format("bugs: {} over {} targets ({} range limits), {} targets without findings\n", total,
                                targets.size(), limits, targets.size() - with_findings);
  if (targets.size() <= kTargetsListed) {
    for (std::size_t t = 0; t < targets.size(); ++t) {
      out += fmt::format("{} {} ({} cases): {} bug{}\n", targets[t].impl->name, name(targets[t].kind), r.stats[t].cases,
                         bugs[t].size(), bugs[t].size() == 1 ? "" : "s");
      for (std::size_t k = 0; k < bugs[t].size() && k < per_target; ++k) out += bug_line(targets[t], bugs[t][k]);
      if (bugs[t].size() > per_target) out += fmt::format("  ... {} more in the report\n", bugs[t].size() - per_target);
    }
  } else {
    // A line per kind: its targets, their bugs, and the implementation with most normal-band bugs
    std::map<Kind, std::vector<std::size_t>> by_kind;
    for (std::size_t t = 0; t < targets.size(); ++t) by_kind[targets[t].kind].push_back(t);
    for (const auto& [kind, ts] : by_kind) {
      std::size_t n = 0, normal = 0, most = ts.front(), most_normal = 0;
      for (std::size_t t : ts) {
        const auto normal_bugs =
            std::size_t(std::count_if(bugs[t].begin(), bugs[t].end(), [](const Bug& b) { return !b.range_limit; }));
        n += bugs[t].size(), normal += normal_bugs;
        if (normal_bugs > most_normal) most = t, most_normal = normal_bugs;
      }
      out += fmt::format("  {:<24} {:>3} targets {:>5} bugs ({} in the normal band); most: {} ({})\n", name(kind),
                         ts.size(), n, normal, targets[most].impl->name, most_normal);
    }
    std::vector<std::pair<std::size_t, const Bug*>> largest;
    for (std::size_t t = 0; t < targets.size(); ++t)
      for (const Bug& b : bugs[t])
        if (!b.range_limit) largest.emplace_back(t, &b);
    std::stable_sort(largest.begin(), largest.end(),
                     [](const auto& a, const auto& b) { return a.second->count > b.second->count; });
    out += fmt::format("the {} largest normal-band bugs:\n", std::min(kLargestBugs, largest.size()));
    for (std::size_t k = 0; k < largest.size() && k < kLargestBugs; ++k) {
      const auto [t, b] = largest[k];
      out += fmt::format("  {} {} x{}  {}\n", targets[t].impl->name, name(targets[t].kind), b->count, b->label());
    }
  }
  // Few targets: their class table too (it ends with the oracle disagreements)
  if (targets.size() <= kTargetsListed) return out + report_table(targets, r) + affine_table(targets, r);
  out += fmt::format("oracle disagreements: {} (must be 0)\n", r.oracle_disagreements);
  return out;
}

}  // namespace polyaudit
