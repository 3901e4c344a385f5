#pragma once
// The buckets of a campaign in every report: as JSON, as the console's lead,
// and against a baseline (the JSON report of an earlier run), which says
// which buckets are new, which unchanged, and which are gone.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "campaign/campaign.h"

namespace polyaudit {

/// The buckets of an earlier JSON report, per target ("<impl>|<lane>|<test>").
struct Baseline {
  std::string path;
  std::optional<std::uint64_t> seed;  ///< the campaign's seed, as the report says
  std::uint64_t cases_per_kind = 0;   ///< a --cases run's count; 0: a timed run (not reproducible)
  std::map<std::string, std::map<std::string, nlohmann::json>> buckets;  ///< target -> id -> its entry
  /// target -> id -> its bugs[] entry; a target is absent when its report listed no bugs (one
  /// written before bugs existed: a bug is then known when each of its buckets is)
  std::map<std::string, std::map<std::string, nlohmann::json>> bugs;
};

/// The largest baseline read (a report of `audit --report` is a few MiB at most).
inline constexpr std::size_t kMaxBaselineBytes = std::size_t(64) << 20;

/// Reads the buckets of a JSON report written by `audit --report`, before
/// the run; false and *err ("<path>:1: field 'results[3].buckets[0]': ...",
/// or the parse error with its line) for a file that is not one, or one
/// larger than kMaxBaselineBytes.
bool read_baseline(const std::string& path, Baseline* out, std::string* err);

/// The key a baseline files a target's buckets under.
std::string target_key(const Target& t);

/// A target's buckets against a baseline (none: every bucket is new).
struct BucketDiff {
  std::vector<const Bucket*> fresh, unchanged;  ///< largest first
  std::vector<nlohmann::json> absent;           ///< in the baseline, not found now: fixed, or not reached
};
BucketDiff diff_buckets(const Target& t, const TargetStats& s, const Baseline* baseline);

/// How many buckets are new over every target.
std::size_t new_bucket_count(const std::vector<Target>& targets, const CampaignResult& r, const Baseline* baseline);

/// "new", "unchanged" (or "absent"), as SARIF's baselineState says it.
std::string_view baseline_state(const Baseline* baseline, const BucketDiff& d, const Bucket* b);

/// One bucket in a report: id, label, key, count, first index and time, the
/// witness record and example records (finding_record), baseline state.
nlohmann::json bucket_json(const Target& t, const Bucket& b, std::string_view state);

/// A target's buckets, largest first, with the absent ones of the baseline.
nlohmann::json buckets_json(const Target& t, const TargetStats& s, const Baseline* baseline);

/// The console's lead: per target with findings, "N distinct buckets" and
/// the largest few with their counts and witnesses.
std::string buckets_text(const std::vector<Target>& targets, const CampaignResult& r, const Baseline* baseline,
                         std::size_t per_target);

}  // namespace polyaudit
