#pragma once
// Bugs: a target's buckets grouped by root cause, the level reports lead
// with (README, "Bugs"). A bug is
//  - the buckets of one target with the same classes and the same place,
//    whatever their magnitude band: one fault seen at several scales, its
//    bands listed with their counts. The place is the location class on the
//    boundary (on-edge, on-vertex, on-face: a convention's rule for each)
//    and far from it (strict: no rounding of a boundary test explains it);
//    near-edge and near-vertex are one place, "near-boundary" (a rounding
//    fault misjudges points near an edge and near a vertex alike); a wrong
//    value alone (t-error, barycentric-error) has one place, "anywhere";
//  - with, as its metamorphic evidence, each inconsistent-only bucket most
//    of whose findings' original cases are findings of one of its buckets
//    (Finding::echo_of): the same fault seen twice, once on the case and
//    once as the rewrite's disagreement with it;
//  - a range limit when a location class has findings in extreme bands only
//    (subnormal, tiny, huge, overflowing): that location's buckets are a bug
//    of their own, not folded into their place's.
// Its id is a hash of the target, the classes and the place (a range
// limit's: its location class), not of the bands, so it stays while a
// longer run adds bands to it. Bugs are ranked: normal-band bugs first,
// range limits last, each by its findings in the normal band, then by
// count, then first detection, then id.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "campaign/campaign.h"

namespace polyaudit {

struct Bug {
  std::string id;  ///< 16 hex digits
  Mismatches classes = 0;
  std::string place;                                 ///< "off-boundary", "anywhere", or a location class's name
  std::map<LocationClass, std::uint64_t> locations;  ///< its own buckets' findings per location class
  std::map<MagnitudeBand, std::uint64_t> bands;      ///< its own buckets' findings per band
  bool range_limit = false;
  std::vector<const Bucket*> buckets;  ///< its own, largest first
  std::vector<const Bucket*> echoes;   ///< the inconsistent-only buckets folded into it
  std::uint64_t count = 0;             ///< its own buckets' findings
  std::uint64_t echo_count = 0;        ///< the folded buckets' findings
  std::uint64_t first_index = ~std::uint64_t(0);
  double first_seconds = -1;
  /// The bucket whose witness is the bug's: of the most realistic band it
  /// has (normal, then huge, tiny, subnormal, overflowing), the largest (a
  /// count, unlike a witness's size, does not change as witnesses are
  /// minimized: the minimizer and the report pick the same one).
  const Bucket* witness = nullptr;
  std::string label() const;
};

/// The bugs of a target's buckets, ranked.
std::vector<Bug> target_bugs(const Target& t, const TargetStats& s);

struct Baseline;

/// A target's bugs against a baseline (none: every bug is new). A bug is
/// known when the baseline lists its id, or, for a baseline written before
/// bugs existed, when it knows each of its buckets.
struct BugDiff {
  std::vector<const Bug*> fresh, unchanged;  ///< in rank order
  std::vector<nlohmann::json> absent;        ///< {id, label} of the baseline's bugs not found now
};
BugDiff diff_bugs(const Target& t, const TargetStats& s, const std::vector<Bug>& bugs, const Baseline* baseline);
/// "new" or "unchanged", as SARIF's baselineState says it.
std::string_view bug_state(const BugDiff& d, const Bug& b);
/// How many bugs are new over every target.
std::size_t new_bug_count(const std::vector<Target>& targets, const CampaignResult& r, const Baseline* baseline);

/// A target's bugs in the JSON report (results[].bugs[], each with its
/// baseline state; results[].bugs_absent: the baseline's bugs not found).
nlohmann::json bugs_json(const Target& t, const std::vector<Bug>& bugs, const BugDiff& d);

}  // namespace polyaudit

namespace polyaudit {

/// The console's default (at most about 45 lines): with few targets, each
/// one's bugs (up to `per_target`, then "... N more") and the class table;
/// with many, a line per kind and the largest normal-band bugs over all
/// targets. Then the oracle disagreements (must be 0).
/// With a baseline, each target's line says how many bugs are new, unchanged
/// and fixed, and a new bug is marked NEW.
std::string bugs_text(const std::vector<Target>& targets, const CampaignResult& r, const Baseline* baseline,
                      std::size_t per_target = 5);

}  // namespace polyaudit
