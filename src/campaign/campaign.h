#pragma once
// A campaign: generated cases -> implementations + exact oracle -> comparator,
// over threads, until a case count or a deadline. Every finding is re-checked
// by the second oracle before it is reported.
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "campaign/ulp_histogram.h"
#include "check/bucket.h"
#include "check/compare.h"
#include "check/metamorphic.h"
#include "generate/case_class.h"
#include "generate/generators.h"

namespace polyaudit {

/// One implementation audited on one kind.
struct Target {
  const Impl* impl = nullptr;
  Kind kind = Kind::point_in_polygon;
};

/// What a finding was answered on.
enum class FindingSource {
  generated_case,  ///< the generated case itself ("case")
  rotate,          ///< its rotation, reversal or scale (`inconsistent`)
  reverse,
  scale,
  cells,             ///< a cells case: a fan, subdivision or mesh corner (partition, watertight)
  transformed_mesh,  ///< a cells case of a transformed closed mesh (watertight)
  probe,             ///< a trivial case of the kind (generate/trivial.h), asked of every plugin first
  repeat,            ///< the same case asked again, answered otherwise (`inconsistent`: not deterministic)
};
inline constexpr FindingSource kAllFindingSources[] = {
    FindingSource::generated_case, FindingSource::rotate,           FindingSource::reverse, FindingSource::scale,
    FindingSource::cells,          FindingSource::transformed_mesh, FindingSource::probe,   FindingSource::repeat};
/// The name in JSON: "case", "rotate", "reverse", "scale", "cells", "transformed-mesh", "probe", "repeat".
std::string_view name(FindingSource s);
/// The source a rewrite's inconsistency is found on.
FindingSource source_of(Rewrite r);

/// A verified mismatch.
struct Finding {
  std::size_t target = 0;  ///< index into the campaign's targets
  std::uint64_t seed = 0, index = 0;
  FindingSource source = FindingSource::generated_case;
  bool uniform = false;  ///< found by the baseline generator (CampaignOptions::uniform_inputs)
  Case value;            ///< the case that was answered wrongly
  Truth truth;
  ImplAnswer got;
  Mismatches classes = 0;
  CaseClasses case_classes = 0;
  /// A cells case (partition, watertight): every cell's answer and exact
  /// truth; then `truth` and `got` are those of the first cell the point
  /// touches, and claims counts the cells that claimed it.
  std::vector<ImplAnswer> cell_answers;
  std::vector<Truth> cell_truths;
  int claims = -1;
  /// An inconsistency: the generated case and its answer, before the rewrite
  /// (value and got are the rewritten case's).
  std::optional<Case> original;
  ImplAnswer original_got;
  /// An inconsistency whose original case is itself a finding: that
  /// finding's bucket; else, when the rewrite's answer is wrong, the bucket
  /// that answer would be in. The inconsistency echoes that bug (report/bugs.h).
  std::string echo_of;
  BucketKey bucket_key;
  std::string bucket;                   ///< bucket_id of bucket_key
  Traits traits = 0;                    ///< of value
  double seconds = 0;                   ///< since the campaign started
  bool minimized = false;               ///< value is the minimizer's output, not the generated case
  std::optional<FlipCause> flip_cause;  ///< affine-flip only
};

/// An affine pipeline's drift and flips for one transform family.
struct FamilyStats {
  std::uint64_t cases = 0;
  std::uint64_t flips_transform = 0, flips_inside_test = 0;  ///< affine-flips by cause
  std::uint64_t failed = 0;                                  ///< NaN or "degenerate" for a non-singular map
  UlpHistogram ulps;                                         ///< the lambda error of every answered case, in ulps
};
/// kTransformFamilies, then every case of the target.
inline constexpr std::size_t kFamilySlots = std::size(kTransformFamilies) + 1;

/// A bucket's findings: how many, when first, and a few examples.
struct Bucket {
  std::string id;
  BucketKey key;
  Shared always;          ///< what every finding of it had
  Prevalence prevalence;  ///< how many had each class and trait
  std::string label() const { return bucket_label(key, always, prevalence.at_least(kMostlyShare)); }
  std::uint64_t count = 0, first_index = ~std::uint64_t(0);
  double first_seconds = -1;
  Finding witness;                ///< the smallest finding (CaseMeasure::weight, then index), minimized later
  std::vector<Finding> examples;  ///< the lowest-index ones, up to kBucketExamples
  /// Its inconsistencies whose original case was a finding: per bucket of
  /// those originals, how many (Finding::echo_of).
  std::map<std::string, std::uint64_t> echo_of;
};
inline constexpr std::size_t kBucketExamples = 3;
/// Adds one finding to its bucket (or several buckets' findings, merged);
/// deterministic whatever the order.
/// The order findings are kept in (examples, witnesses): the trivial cases
/// first, then by case index, then by what was answered. Deterministic across threads.
bool earlier(const Finding& a, const Finding& b);
void add_to_bucket(Bucket& b, const Finding& f);
void merge_bucket(Bucket& into, const Bucket& from);
/// What a finding shares with its bucket's others: degeneracy, traits, case classes.
Shared shared_of(const Finding& f);
/// The buckets of a target, largest first (then by id).
std::vector<const Bucket*> buckets_by_count(const std::map<std::string, Bucket>& buckets);

/// Counts for one target.
/// Every how many case indices the full truth is taken for the degeneracy table.
inline constexpr std::uint64_t kDegeneracySample = 256;

struct TargetStats {
  std::uint64_t cases = 0, mismatches = 0;
  std::uint64_t domain_skipped = 0;  ///< generated cases outside the implementation's declared domain
  std::uint64_t range_filtered = 0;  ///< findings outside --range: counted here alone
  std::uint64_t by_class[std::size(kAllMismatches)] = {};
  std::uint64_t by_degeneracy[std::size(kAllDegeneracies)] = {};  ///< of mismatching cases
  /// Degeneracy classes of a sample of the cases: every kDegeneracySample-th
  /// index (the lazy truth does not compute them); degeneracy_sampled counts it.
  std::uint64_t cases_by_degeneracy[std::size(kAllDegeneracies)] = {};
  std::uint64_t degeneracy_sampled = 0;
  /// Cases asked under their metamorphic rewrites (check/metamorphic.h's sample, kRewriteSample).
  std::uint64_t rewrite_sampled = 0;
  std::uint64_t cases_by_class[kCaseClassCount] = {};
  double first_mismatch_seconds = -1;
  /// Time to first detection of each class: the lowest case index that shows
  /// it (deterministic), and the earliest time it was seen (-1: never).
  std::uint64_t first_index_by_class[std::size(kAllMismatches)];
  double first_seconds_by_class[std::size(kAllMismatches)];
  TargetStats() {
    std::fill(std::begin(first_index_by_class), std::end(first_index_by_class), kNever);
    std::fill(std::begin(first_seconds_by_class), std::end(first_seconds_by_class), -1.0);
  }
  static constexpr std::uint64_t kNever = ~std::uint64_t(0);
  std::vector<Finding> witnesses;                  ///< the first finding of each class
  std::map<std::string, Bucket> buckets;           ///< by id
  std::array<FamilyStats, kFamilySlots> families;  ///< affine-barycentric targets only
  std::uint64_t cells_checked = 0;  ///< cells cases the policy promised something on (partition, watertight)
  /// cells cases not judged: a cell got no answer (a crash, timeout or refusal, each its own finding)
  std::uint64_t cells_unanswered = 0;
  std::uint64_t refusals = 0;  ///< cases the implementation refused (findings only inside a declared domain)
  std::uint64_t transformed_corners = 0, transformed_leaks = 0;  ///< ray tests on transformed meshes
};

struct CampaignOptions {
  std::uint64_t seed = 1;
  double seconds = 30;      ///< wall-clock budget, when cases == 0
  std::uint64_t cases = 0;  ///< cases per (kind, lane input) group; 0 = by time
  int jobs = 1;
  std::uint32_t shard = 0, shards = 1;  ///< this shard of the index space, K/N
  std::uint64_t first_block = 0;        ///< resume: blocks already done per group
  bool uniform_inputs = false;          ///< the baseline generator (no fans or mesh corners)
  /// --range: findings with a non-zero coordinate outside min <= |x| <= max are counted
  /// (TargetStats::range_filtered), not bucketed, logged or reported; text empty: none filtered
  struct ReportRange {
    std::string text;
    double min = 0, max = std::numeric_limits<double>::infinity();
  } report_range;
  CompareOptions compare;
  const std::atomic<bool>* stop = nullptr;   ///< set by Ctrl-C
  const std::atomic<bool>* abort = nullptr;  ///< set on a failed write: stop at once
  /// set when the rest of a timed run's budget is needed to write its outputs: stop as at the deadline
  const std::atomic<bool>* budget_spent = nullptr;
  /// set when polyaudit itself could not run a plugin call (descriptors, processes): stop at once
  const std::atomic<bool>* host_failed = nullptr;
};

/// Called for every verified finding, serialized (one at a time).
using FindingSink = std::function<void(const Finding&, const Target&)>;
/// Where a running campaign stands.
struct Progress {
  std::uint64_t cases = 0, mismatches = 0;
  double seconds = 0;
  /// Blocks per group whose findings have all reached the sink: a checkpoint
  /// of this value never skips a finding on --resume.
  std::uint64_t blocks_committed = 0;
};
/// Called about every 0.2 s from the thread that called run_campaign.
using ProgressSink = std::function<void(const Progress&)>;

/// Quality figures of the minimized witnesses (filled by the minimizing stage).
struct WitnessSummary {
  bool enabled = false;  ///< false: witnesses kept as found
  std::size_t witnesses = 0, verified = 0, unverified = 0;
  std::size_t not_reached = 0;  ///< not minimized before the run's deadline: kept as found
  double median_vertices = 0, median_bits = 0;
};

/// A case the exact truths disagree on: an internal error, kept with both
/// truths so that it can be investigated (the log and the report hold them).
struct Disagreement {
  std::string what;  ///< which check: "second oracle", "primary cross-check", "cells premise", "rewrite"
  Case value;
  Truth primary;    ///< the primary (CGAL) oracle's truth; for "rewrite", the original case's
  Truth secondary;  ///< the GMP oracle's truth; for "rewrite", the rewritten case's
};
/// How many disagreements a campaign keeps (all are counted).
inline constexpr std::size_t kDisagreementsKept = 16;

struct CampaignResult {
  std::vector<TargetStats> stats;    ///< parallel to the targets
  WitnessSummary minimized;          ///< the first witness of each class
  WitnessSummary minimized_buckets;  ///< every bucket's witness
  WitnessSummary minimized_bugs;     ///< every bug's witness (report/bugs.h): a bucket's, counted in both
  std::uint64_t oracle_disagreements = 0;
  std::vector<Disagreement> disagreements;  ///< the first kDisagreementsKept, in case order per worker
  std::uint64_t blocks_done = 0;            ///< per group, for --resume
  double seconds = 0;                       ///< the campaign's
  bool interrupted = false;
  /// The whole command's time and its parts, filled in by the pipeline (pipeline/run.h) as it goes.
  struct Timing {
    double start_up = 0;  ///< before the campaign: reading the request, loading and probing plugins
    double campaign = 0;  ///< the campaign's wall time, its workers' merge included (seconds: without it)
    double minimize = 0;
    double log = 0;                  ///< the log's and checkpoint's last records
    double outputs = 0;              ///< the outputs written so far
    double budget = 0;               ///< --seconds of a timed run (0: a run to a case count)
    std::size_t maps_not_drawn = 0;  ///< implementations whose HTML danger maps the budget left out
    std::chrono::steady_clock::time_point command_start = std::chrono::steady_clock::now();
    /// Where a timed run's danger maps stop: --seconds, less the time the JSON report will take
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
    double elapsed() const {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - command_start).count();
    }
  } timing;
};

/// The targets of every available registered implementation (built-in or
/// plugin) on each of its kinds, filtered by name globs and kinds.
std::vector<Target> select_targets(const std::vector<std::string>& impl_globs, const std::vector<Kind>& kinds);

/// Runs the campaign. Deterministic in its findings for a given case count.
CampaignResult run_campaign(const std::vector<Target>& targets, const CampaignOptions& opt,
                            const FindingSink& on_finding, const ProgressSink& on_progress);

/// Indices in one block; shard K/N takes blocks b with b % N == K.
inline constexpr std::uint64_t kBlockSize = 64;

}  // namespace polyaudit
