#include "report/bugs.h"

#include <algorithm>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "check/bucket.h"
#include "io/text_file.h"
#include "report/buckets.h"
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

/// The classes that judge a value, not a decision: where the point lies is not their cause.
constexpr Mismatches kValueClasses = Mismatches(Mismatch::t_error) | Mismatches(Mismatch::barycentric_error);

bool value_only(Mismatches classes) { return (classes & ~kValueClasses) == 0; }

/// Where a bucket's fault lies, for grouping (bugs.h).
std::string place_of(Mismatches classes, LocationClass l) {
  if (value_only(classes)) return "anywhere";
  if (l == LocationClass::near_edge || l == LocationClass::near_vertex) return "near-boundary";
  return std::string(name(l));
}

std::string bug_id(const Target& t, Mismatches classes, const std::string& place, bool range_limit) {
  return content_hash(fmt::format("bug|{}|{}|{}|{}|{}{}", t.impl->name, name(t.impl->lane), name(t.kind),
                                  fmt::join(mismatch_names(classes), ","), place, range_limit ? "|range" : ""));
}

/// What the label says after the classes and bands ("; always: ...; mostly:
/// ..."): what its findings share, over its normal-band buckets (a range
/// limit's: all), as a bucket's label says it.
std::string trigger(const Bug& bug) {
  Shared always;
  Prevalence prevalence;
  bool first = true;
  for (const Bucket* b : bug.buckets) {
    if (!bug.range_limit && b->key.band != MagnitudeBand::normal) continue;
    always = first ? b->always : common(always, b->always);
    prevalence.add(b->prevalence);
    first = false;
  }
  if (first) return "";
  // The key's location and band are not named: a bug spans several
  const BucketKey key{bug.classes, bug.buckets.front()->key.location, MagnitudeBand::normal};
  return shared_label(key, always, prevalence.at_least(kMostlyShare));
}

template <class Key>
std::string counts_text(const std::map<Key, std::uint64_t>& counts) {
  std::string out;
  for (const auto& [key, n] : counts) out += fmt::format("{}{} x{}", out.empty() ? "" : ", ", name(key), n);
  return out;
}

}  // namespace

std::string Bug::label() const {
  std::string out = fmt::format("{} {} ({})", fmt::join(mismatch_names(classes), " "), place, counts_text(bands));
  if (locations.size() > 1) out += " at " + counts_text(locations);
  if (range_limit) {
    std::vector<std::string> where;
    for (const auto& entry : bands) where.emplace_back(band_extent(entry.first));
    out = fmt::format("range limit: {}, only where {}", out, fmt::join(where, " or "));
  }
  if (echo_count)
    out += fmt::format(", and {} inconsistenc{} of its rewrites", echo_count, echo_count == 1 ? "y" : "ies");
  return out + trigger(*this);
}

namespace {

/// The buckets of one classes and location class (a wrong value's: of any
/// location class, under strict): a bug, or part of its place's.
using LocationKey = std::pair<Mismatches, LocationClass>;
LocationKey location_key(const Bucket& b) {
  return {b.key.classes, value_only(b.key.classes) ? LocationClass::strict : b.key.location};
}
struct LocationGroup {
  std::vector<const Bucket*> buckets, echoes;
  bool normal = false;  ///< a finding in the normal band
};

/// The group an inconsistent-only bucket echoes: the one that most of its
/// findings' echoes (Finding::echo_of) fall in, if that is at least half of
/// them and of other classes (nullopt: none, or another inconsistent-only group).
std::optional<LocationKey> echoed(const Bucket& b, const std::map<std::string, LocationKey>& group_of) {
  std::map<LocationKey, std::uint64_t> votes;
  for (const auto& [id, n] : b.echo_of)
    if (const auto it = group_of.find(id); it != group_of.end()) votes[it->second] += n;
  const auto most =
      std::max_element(votes.begin(), votes.end(), [](const auto& x, const auto& y) { return x.second < y.second; });
  if (most == votes.end() || 2 * most->second < b.count || most->first.first == b.key.classes) return std::nullopt;
  return most->first;
}

void add_buckets(Bug& bug, const LocationGroup& g) {
  for (const Bucket* b : g.buckets) {
    bug.buckets.push_back(b);
    bug.bands[b->key.band] += b->count;
    bug.locations[b->key.location] += b->count;
    bug.count += b->count;
    bug.first_index = std::min(bug.first_index, b->first_index);
    if (bug.first_seconds < 0 || (b->first_seconds >= 0 && b->first_seconds < bug.first_seconds))
      bug.first_seconds = b->first_seconds;
  }
  for (const Bucket* b : g.echoes) bug.echoes.push_back(b), bug.echo_count += b->count;
}

}  // namespace

std::vector<Bug> target_bugs(const Target& t, const TargetStats& s) {
  // Buckets by classes and location class; then each inconsistent-only one
  // into the group its echoes point to, or a group of its own
  std::map<LocationKey, LocationGroup> groups;
  std::map<std::string, LocationKey> group_of;
  std::vector<const Bucket*> inconsistent;
  for (const Bucket* b : buckets_by_count(s.buckets)) {
    if (inconsistent_only(*b)) {
      inconsistent.push_back(b);
      continue;
    }
    const LocationKey key = location_key(*b);
    groups[key].buckets.push_back(b);
    group_of[b->id] = key;
  }
  for (const Bucket* b : inconsistent) {
    if (const std::optional<LocationKey> of = echoed(*b, group_of))
      groups.at(*of).echoes.push_back(b);
    else
      groups[location_key(*b)].buckets.push_back(b);
  }
  // Then the groups with a normal-band finding by place; the others are range limits of their own
  std::map<std::tuple<Mismatches, std::string, bool>, Bug> bugs_by_key;
  for (auto& [key, g] : groups) {
    for (const Bucket* b : g.buckets) g.normal |= b->key.band == MagnitudeBand::normal;
    const bool limit = !g.normal;
    const std::string place =
        limit && !value_only(key.first) ? std::string(name(key.second)) : place_of(key.first, key.second);
    Bug& bug = bugs_by_key[{key.first, place, limit}];
    bug.classes = key.first, bug.place = place, bug.range_limit = limit;
    add_buckets(bug, g);
  }
  std::vector<Bug> bugs;
  for (auto& [key, bug] : bugs_by_key) {
    bug.id = bug_id(t, bug.classes, bug.place, bug.range_limit);
    std::stable_sort(bug.buckets.begin(), bug.buckets.end(),
                     [](const Bucket* a, const Bucket* b) { return a->count > b->count; });
    for (MagnitudeBand band : kRealism) {
      for (const Bucket* b : bug.buckets)  // largest first: the first of the band
        if (b->key.band == band) {
          bug.witness = b;
          break;
        }
      if (bug.witness) break;
    }
    bugs.push_back(std::move(bug));
  }
  const auto normal = [](const Bug& b) {
    return b.bands.contains(MagnitudeBand::normal) ? b.bands.at(MagnitudeBand::normal) : 0;
  };
  std::sort(bugs.begin(), bugs.end(), [&](const Bug& a, const Bug& b) {
    if (a.range_limit != b.range_limit) return !a.range_limit;
    if (normal(a) != normal(b)) return normal(a) > normal(b);
    if (a.count != b.count) return a.count > b.count;
    if (a.first_index != b.first_index) return a.first_index < b.first_index;
    return a.id < b.id;
  });
  return bugs;
}

BugDiff diff_bugs(const Target& t, const TargetStats& s, const std::vector<Bug>& bugs, const Baseline* baseline) {
  BugDiff d;
  const std::map<std::string, json>* listed = nullptr;  // the baseline's bugs of this target, if it lists bugs
  if (baseline)
    if (const auto it = baseline->bugs.find(target_key(t)); it != baseline->bugs.end()) listed = &it->second;
  const BucketDiff buckets = diff_buckets(t, s, baseline);
  const std::set<const Bucket*> known_buckets(buckets.unchanged.begin(), buckets.unchanged.end());
  for (const Bug& bug : bugs) {
    // A baseline without bugs: a bug is known when each of its buckets is
    const bool known = listed ? listed->contains(bug.id)
                              : baseline && std::all_of(bug.buckets.begin(), bug.buckets.end(),
                                                        [&](const Bucket* b) { return known_buckets.contains(b); });
    (known ? d.unchanged : d.fresh).push_back(&bug);
  }
  if (listed)
    for (const auto& known : *listed)  // (clang 14 cannot capture a structured binding)
      if (std::none_of(bugs.begin(), bugs.end(), [&](const Bug& b) { return b.id == known.first; }))
        d.absent.push_back(known.second);
  return d;
}

std::string_view bug_state(const BugDiff& d, const Bug& b) {
  return std::find(d.unchanged.begin(), d.unchanged.end(), &b) != d.unchanged.end() ? "unchanged" : "new";
}

std::size_t new_bug_count(const std::vector<Target>& targets, const CampaignResult& r, const Baseline* baseline) {
  std::size_t n = 0;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const std::vector<Bug> bugs = target_bugs(targets[t], r.stats[t]);
    n += diff_bugs(targets[t], r.stats[t], bugs, baseline).fresh.size();
  }
  return n;
}

json bugs_json(const Target& t, const std::vector<Bug>& bugs, const BugDiff& d) {
  json out = json::array();
  for (const Bug& bug : bugs) {
    json bands = json::object(), locations = json::object(), buckets = json::array(), echoes = json::array();
    for (const auto& [band, n] : bug.bands) bands[std::string(name(band))] = n;
    for (const auto& [location, n] : bug.locations) locations[std::string(name(location))] = n;
    for (const Bucket* b : bug.buckets) buckets.push_back(b->id);
    for (const Bucket* b : bug.echoes) echoes.push_back(b->id);
    const Finding& w = bug.witness->witness;
    const CaseMeasure m = measure_case(w.value);
    out.push_back({{"id", bug.id},
                   {"label", bug.label()},
                   {"classes", mismatch_names(bug.classes)},
                   {"place", bug.place},
                   {"locations", locations},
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
                     {"bits", m.max_bits}}},
                   {"baseline", std::string(bug_state(d, bug))}});
  }
  return out;
}

namespace {

/// Up to this many targets are listed bug by bug, with the class table.
constexpr std::size_t kTargetsListed = 6;
/// With more, the largest normal-band bugs over all targets.
constexpr std::size_t kLargestBugs = 10;

std::string bug_line(const Target& t, const Bug& b, std::string_view mark) {
  const Finding& w = b.witness->witness;
  return fmt::format("  {}{} x{}  {}\n      witness {}{}\n", b.id, mark, b.count, b.label(), replay_token(w, t),
                     w.minimized ? "" : " (as found)");
}

}  // namespace

std::string bugs_text(const std::vector<Target>& targets, const CampaignResult& r, const Baseline* baseline,
                      std::size_t per_target) {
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
      const BugDiff d = diff_bugs(targets[t], r.stats[t], bugs[t], baseline);
      out += fmt::format("{} {} ({} cases): {} bug{}", targets[t].impl->name, name(targets[t].kind), r.stats[t].cases,
                         bugs[t].size(), bugs[t].size() == 1 ? "" : "s");
      if (baseline)
        out += fmt::format(" ({} new, {} unchanged, {} fixed since baseline)", d.fresh.size(), d.unchanged.size(),
                           d.absent.size());
      out += "\n";
      for (std::size_t k = 0; k < bugs[t].size() && k < per_target; ++k) {
        const std::string_view mark = !baseline ? "" : bug_state(d, bugs[t][k]) == "new" ? " NEW" : "    ";
        out += bug_line(targets[t], bugs[t][k], mark);
      }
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
