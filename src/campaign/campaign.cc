#include "campaign/campaign.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <mutex>
#include <set>
#include <span>
#include <thread>

#include "check/cells.h"
#include "check/domain.h"
#include "check/judge.h"
#include "check/metamorphic.h"
#include "generate/generators.h"
#include "generate/trivial.h"
#include "oracle/lazy_truth.h"
#include "oracle/oracle.h"

namespace polyaudit {
namespace {

using Clock = std::chrono::steady_clock;

/// The cases of one kind, in double or in float inputs, and who answers them.
struct Group {
  Kind kind;
  bool float_inputs;
  std::vector<std::size_t> targets;
};

/// One wrong answer, before the second oracle has confirmed it.
struct Observation {
  std::size_t target = 0;
  std::uint64_t index = 0;
  FindingSource source = FindingSource::generated_case;
  CaseClasses case_classes = 0;
  const Case* value = nullptr;
  const Truth* truth = nullptr;
  ImplAnswer got;
  Mismatches classes = 0;
  std::optional<FlipCause> flip_cause;
  const CellsVerdict* cells = nullptr;       ///< cells cases only: every cell's answer
  const CellsTruth* cells_truth = nullptr;   ///< ... and exact truth (both oracles agreed)
  const Case* original = nullptr;            ///< an inconsistency: the case before the rewrite
  const ImplAnswer* original_got = nullptr;  ///< ... and its answer
  std::string echo_of = {};                  ///< ... and its bucket, when it is a finding itself
};

/// Everything one worker thread owns, on cache lines of its own: a worker
/// writes its case and truth every few hundred nanoseconds, and a neighbour
/// sharing a line would make it bounce between cores.
struct alignas(64) Worker {
  Scratch scratch;
  Generated generated;                   ///< the case at hand, its storage reused from case to case
  CaseRewrites rewrites;                 ///< its rewrites, likewise (built when the case is asked them)
  std::vector<Case> block_cases, asked;  ///< a block's cases for the plugins (reused, elements too)
  /// The block's generated cases as prefetch_plugins made them, so run_case need not generate them again
  std::vector<Generated> block_generated;
  std::uint64_t block_first = ~std::uint64_t(0);  ///< the index of block_generated[0] (none: all ones)
  /// ... and its cells cases, of every eighth index (checks_cells), so check_cells_case need not either
  std::vector<GeneratedCells> block_cells;
  LazyTruth truth;  ///< its truth, likewise
  std::vector<TargetStats> stats;
  std::uint64_t disagreements = 0;
  std::vector<Disagreement> disagreement_cases;  ///< the first kDisagreementsKept
  std::uint64_t cases_since_progress = 0;        ///< target-cases not yet added to the shared count
};

class Campaign {
 public:
  Campaign(const std::vector<Target>& targets, const CampaignOptions& opt, const FindingSink& sink)
      : targets_(targets), opt_(opt), sink_(sink), start_(Clock::now()) {
    for (Kind k : all_kinds())
      for (bool f : {false, true}) {
        Group g{k, f, {}};
        for (std::size_t t = 0; t < targets.size(); ++t)
          if (targets[t].kind == k && (targets[t].impl->lane == Lane::float32) == f) g.targets.push_back(t);
        if (!g.targets.empty()) groups_.push_back(std::move(g));
      }
  }

  CampaignResult run(const ProgressSink& progress) {
    CampaignResult result;
    result.stats.assign(targets_.size(), {});
    if (groups_.empty()) return result;
    std::vector<Worker> workers(std::max(1, opt_.jobs));
    for (Worker& w : workers) w.stats.assign(targets_.size(), {});
    ask_trivial_cases(workers.front());
    std::vector<std::thread> threads;
    threads.reserve(workers.size());
    for (Worker& w : workers) threads.emplace_back([&] { work(w); });
    while (running_ > 0 || !started_all(workers.size())) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      if (progress && ++ticks_ % 4 == 0) progress(Progress{cases_done_, mismatches_, elapsed(), blocks_committed()});
    }
    for (auto& t : threads) t.join();
    for (Worker& w : workers) merge(w, result);
    // until the last worker finished, not until the polling loop noticed
    result.seconds = std::chrono::duration<double>(last_finish_ - start_).count();
    result.interrupted = opt_.stop && opt_.stop->load();
    result.blocks_done = blocks_committed();
    return result;
  }

 private:
  bool started_all(std::size_t n) const { return started_ == n; }

  /// Tickets go round-robin over groups, and finish out of order across
  /// threads: every group has done the blocks below the contiguous prefix.
  std::uint64_t blocks_committed() {
    std::lock_guard<std::mutex> lock(ticket_mu_);
    return opt_.first_block + tickets_contiguous_ / groups_.size();
  }

  void finish_ticket(std::uint64_t ticket) {
    std::lock_guard<std::mutex> lock(ticket_mu_);
    tickets_ahead_.insert(ticket);
    while (!tickets_ahead_.empty() && *tickets_ahead_.begin() == tickets_contiguous_) {
      tickets_ahead_.erase(tickets_ahead_.begin());
      ++tickets_contiguous_;
    }
    assert(tickets_contiguous_ <= next_ticket_);  // only a handed-out ticket finishes
  }
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  bool out_of_budget() const {
    if ((opt_.stop && opt_.stop->load()) || (opt_.abort && opt_.abort->load()) ||
        (opt_.host_failed && opt_.host_failed->load()) || (opt_.budget_spent && opt_.budget_spent->load()))
      return true;
    return opt_.cases == 0 && elapsed() >= opt_.seconds;
  }

  void work(Worker& w) {
    ++running_;
    ++started_;
    const std::uint64_t shards = std::max<std::uint32_t>(1, opt_.shards);
    while (!out_of_budget()) {
      const std::uint64_t ticket = next_ticket_++;
      const Group& g = groups_[ticket % groups_.size()];
      const std::uint64_t local = opt_.first_block + ticket / groups_.size();
      const std::uint64_t block = local * shards + opt_.shard;
      if (opt_.cases != 0 && block * kBlockSize >= opt_.cases) break;
      prefetch_plugins(w, g, block);
      // A timed run stops within a case of its budget (a slow plugin's block
      // would overrun it); a block cut short is not committed, so --resume redoes it
      bool whole = true;
      for (std::uint64_t i = block * kBlockSize; i < (block + 1) * kBlockSize && whole; ++i) {
        if (opt_.cases != 0 && i >= opt_.cases) break;
        // the clock every 16 built-in cases: reading it per case cost a few percent
        if (opt_.cases == 0 && (i % 16 == 0 || w.scratch.external) && out_of_budget()) whole = false;
        if (whole) run_case(w, g, i);
      }
      if (whole) finish_ticket(ticket);
      // Shared counters once per block: a per-case atomic would bounce its cache line between threads
      cases_done_ += w.cases_since_progress;
      w.cases_since_progress = 0;
    }
    {
      std::lock_guard<std::mutex> lock(ticket_mu_);
      last_finish_ = std::max(last_finish_, Clock::now());
    }
    --running_;
  }

  /// Each plugin's trivial cases, once per campaign (not on a resume, and in
  /// shard 0 only): a wrong answer there is its smallest, first witness.
  void ask_trivial_cases(Worker& w) {
    if (opt_.first_block != 0 || opt_.shard != 0) return;
    for (std::size_t t = 0; t < targets_.size(); ++t) {
      const Impl& impl = *targets_[t].impl;
      if (impl.plugin.empty()) continue;
      const std::vector<Case> trivial = trivial_cases(targets_[t].kind, impl.t_range);
      for (std::size_t k = 0; k < trivial.size(); ++k) {
        const Case& c = trivial[k];
        if (!in_contract(impl, c)) continue;
        const ImplAnswer got = run_impl(impl, c, w.scratch);
        const Truth truth = cgal_truth(c);  // not counted among the cases: those are the generated ones
        LazyTruth lazy;
        lazy.reset(c, &truth);
        if (const Mismatches m = judge_outcome(impl, c, lazy, got, opt_.compare).value_or(0) & ~kCostClasses)
          report(w, Observation{t, k, FindingSource::probe, 0, &c, &truth, got, m, std::nullopt});
      }
    }
  }

  /// Every eighth index also gives a cells case (fan, subdivision, mesh corner).
  static constexpr std::uint64_t kCellsEvery = 8;
  static_assert(kBlockSize % kCellsEvery == 0, "a block's cells cases are every eighth of its indices");
  static bool checks_cells(std::uint64_t i) { return i % kCellsEvery == 0; }
  /// The cells case of index i kept by prefetch_plugins, or nullptr when its block was not prefetched.
  static const GeneratedCells* kept_cells(const Worker& w, std::uint64_t i) {
    const bool kept = w.block_first != ~std::uint64_t(0) && i - w.block_first < w.block_generated.size();
    return kept ? &w.block_cells[(i - w.block_first) / kCellsEvery] : nullptr;
  }

  /// Out-of-process targets answer a whole block (its cases and their
  /// rewrites) in a few round trips instead of one per case.
  void prefetch_plugins(Worker& w, const Group& g, std::uint64_t block) {
    if (!w.scratch.external) return;
    // The block's cases into the worker's buffers: their vectors keep their storage from block to block
    std::size_t n = 0;
    auto keep = [&](const Case& c) {
      if (n == w.block_cases.size()) w.block_cases.emplace_back();
      w.block_cases[n++] = c;
    };
    bool generated = false;
    w.block_first = ~std::uint64_t(0);
    for (std::size_t t : g.targets) {
      const Impl& impl = *targets_[t].impl;
      if (impl.plugin.empty()) continue;
      if (!generated) {
        w.block_first = block * kBlockSize;
        w.block_generated.resize(kBlockSize), w.block_cells.resize(kBlockSize / kCellsEvery);
      }
      for (std::uint64_t i = block * kBlockSize; !generated && i < (block + 1) * kBlockSize; ++i) {
        if (opt_.cases != 0 && i >= opt_.cases) break;
        Generated& kept = w.block_generated[i - block * kBlockSize];
        generate(g.kind, opt_.seed, i, GenOptions{g.float_inputs, opt_.uniform_inputs}, &kept);
        const Case& c = kept.value;
        keep(c);
        if (asks_rewrites(c, i)) {
          w.rewrites.build(c, i);
          for (std::size_t k = 0; k < std::size(kAllRewrites); ++k)
            if (w.rewrites.built[k]) keep(w.rewrites.value[k]);
        }
        if (checks_cells(i) && !opt_.uniform_inputs && has_cells_checks(g.kind)) {
          GeneratedCells& cells = w.block_cells[(i - w.block_first) / kCellsEvery];
          cells = generate_cells(g.kind, opt_.seed, i, g.float_inputs);
          for (std::size_t k = 0; k < cells.value.cells.size(); ++k) keep(cell_case(cells.value, k));
        }
      }
      generated = true;
      // Outside its contract a case is never sent: a plugin's preconditions may crash it
      const std::span<const Case> cases(w.block_cases.data(), n);
      if (std::all_of(cases.begin(), cases.end(), [&](const Case& c) { return in_contract(impl, c); })) {
        w.scratch.external->prefetch(impl, cases, deadline());
        continue;
      }
      std::size_t m = 0;
      for (const Case& c : cases) {
        if (!in_contract(impl, c)) continue;
        if (m == w.asked.size()) w.asked.emplace_back();
        w.asked[m++] = c;
      }
      w.asked.resize(m);
      w.scratch.external->prefetch(impl, w.asked, deadline());
    }
  }

  /// When a timed run's budget ends (never, for a run to a case count).
  Clock::time_point deadline() const {
    if (opt_.cases != 0) return Clock::time_point::max();
    return start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(opt_.seconds));
  }

  /// Counts a disagreement of the exact truths on c, and keeps the first ones
  /// with both truths (the GMP oracle's unless `secondary` is given).
  static void disagree(Worker& w, const char* what, const Case& c, const Truth& primary,
                       const Truth* secondary = nullptr) {
    ++w.disagreements;
    if (w.disagreement_cases.size() < kDisagreementsKept)
      w.disagreement_cases.push_back({what, c, primary, secondary ? *secondary : gmp_truth(c)});
  }

  /// The full truth of the worker's case, or nullptr (counted) when the
  /// primary oracle's own cross-check failed on it.
  static const Truth* usable_full(Worker& w) {
    const Truth& full = w.truth.full();
    if (full.internal_error.empty()) return &full;
    disagree(w, "primary cross-check", w.truth.value(), full);
    return nullptr;
  }

  void run_case(Worker& w, const Group& g, std::uint64_t i) {
    // A block prefetched for plugins was generated then: its cases are kept
    const bool kept = w.block_first != ~std::uint64_t(0) && i - w.block_first < w.block_generated.size();
    Generated& gen = kept ? w.block_generated[i - w.block_first] : w.generated;
    if (!kept) generate(g.kind, opt_.seed, i, GenOptions{g.float_inputs, opt_.uniform_inputs}, &gen);
    LazyTruth& truth = w.truth;
    truth.reset(gen.value);
    // The degeneracy table counts a sample of the cases: the lazy truth has no classes
    const bool sampled = i % kDegeneracySample == 0;
    if (sampled && !usable_full(w)) return;
    int verified = -1;  // the second oracle's verdict on this case, once for all targets
    const bool rewrites = asks_rewrites(gen.value, i);  // metamorphic.h's sample
    if (rewrites) w.rewrites.build(gen.value, i);
    for (std::size_t t : g.targets) {
      const Impl& impl = *targets_[t].impl;
      TargetStats& st = w.stats[t];
      if (!in_contract(impl, gen.value)) {
        ++st.domain_skipped;
        continue;
      }
      ++st.cases;
      ++w.cases_since_progress;
      if (sampled) {
        ++st.degeneracy_sampled;
        for (std::size_t d = 0; d < std::size(kAllDegeneracies); ++d)
          if (has(truth.full().degeneracy, kAllDegeneracies[d])) ++st.cases_by_degeneracy[d];
      }
      for (std::uint64_t set = gen.classes; set != 0; set &= set - 1)  // its classes' bits alone
        ++st.cases_by_class[__builtin_ctzll(set)];
      const ImplAnswer got = run_impl(impl, gen.value, w.scratch);
      if (got.outcome == Outcome::refused) ++st.refusals;
      const std::optional<Mismatches> m = judge_outcome(impl, gen.value, truth, got, opt_.compare);
      if (!m) {
        usable_full(w);  // counts the primary oracle's failed cross-check
        return;
      }
      std::optional<FlipCause> cause;
      // Only answers enter the drift tables and the rewrites' comparisons
      if (is_transform_kind(g.kind) && answered(got) && !record_drift(st, impl, gen, w, got, *m, &cause)) return;
      std::string bucket;  // the finding's, if the case is one: its rewrites' inconsistencies echo it
      if (const Mismatches found = count_costs(st, *m, i)) {
        const Truth* full = usable_full(w);
        if (!full) return;
        report(w, Observation{t, i, FindingSource::generated_case, gen.classes, &gen.value, full, got, found, cause},
               &verified, &bucket);
      }
      if (rewrites && answered(got)) ++st.rewrite_sampled, check_rewrites(w, t, i, gen, got, bucket);
    }
    if (checks_cells(i) && !opt_.uniform_inputs && has_cells_checks(g.kind)) check_cells_case(w, g, i);
  }

  /// Adds one affine case to its families' drift and flip tables and sets
  /// the flip's cause; false when the full truth it needed was unusable.
  static bool record_drift(TargetStats& st, const Impl& impl, const Generated& gen, Worker& w, const ImplAnswer& got,
                           Mismatches m, std::optional<FlipCause>* cause_out) {
    const QuickTruth* quick = w.truth.quick();
    std::optional<double> err;
    if (quick) {
      if (quick->location.triangle_degenerate || quick->location.image_degenerate) return true;
      err = quick_barycentric_error_ulps(*quick, got.bary, impl.lane);
      if (!err) err = error_alike_in_tables(st, gen, *quick, got, impl.lane);
    }
    const bool flip = has(m, Mismatch::affine_flip);
    const Truth* full = nullptr;
    if (!err || flip) {
      full = usable_full(w);
      if (!full) return false;
      if (full->triangle_degenerate || full->image_degenerate) return true;
      if (!err) err = barycentric_error_ulps(*full, got.bary, impl.lane);
    }
    const FlipCause cause = flip ? flip_cause(impl, gen.value, *full) : FlipCause::inside_test;
    for (std::size_t f = 0; f < kFamilySlots; ++f) {
      if (!in_family(gen, f)) continue;
      FamilyStats& fs = st.families[f];
      ++fs.cases;
      if (std::isfinite(*err))
        fs.ulps.add(*err);
      else
        ++fs.failed;
      if (flip) ++(cause == FlipCause::transform_rounding ? fs.flips_transform : fs.flips_inside_test);
    }
    if (flip) *cause_out = cause;
    return true;
  }

  /// Whether an affine case counts in family slot f (the last slot: every case).
  static bool in_family(const Generated& gen, std::size_t f) {
    return f >= std::size(kTransformFamilies) || has(gen.classes, kTransformFamilies[f]);
  }

  /// An error the drift tables of every family of the case would add alike
  /// (one bin, below the maximum) anywhere within the lazy truth's bounds:
  /// they are then exactly what the full truth's error would make them.
  static std::optional<double> error_alike_in_tables(const TargetStats& st, const Generated& gen,
                                                     const QuickTruth& quick, const ImplAnswer& got, Lane lane) {
    const auto bounds = quick_barycentric_error_bounds(quick, got.bary, lane);
    if (!bounds || !std::isfinite(bounds->second)) return std::nullopt;
    for (std::size_t f = 0; f < kFamilySlots; ++f)
      if (in_family(gen, f) && !st.families[f].ulps.adds_alike(bounds->first, bounds->second)) return std::nullopt;
    return bounds->first;
  }

  void check_rewrites(Worker& w, std::size_t t, std::uint64_t i, const Generated& gen, const ImplAnswer& got,
                      const std::string& original_bucket) {
    std::vector<Inconsistency> broken;
    for (const Inconsistency& x :
         find_inconsistencies(*targets_[t].impl, w.rewrites, w.truth, got, w.scratch, &broken)) {
      Observation o{t,
                    i,
                    source_of(x.rewrite),
                    gen.classes,
                    &x.value,
                    &x.truth,
                    x.got,
                    Mismatches(Mismatch::inconsistent),
                    std::nullopt};
      o.original = &gen.value, o.original_got = &got, o.echo_of = original_bucket;
      // The original answered right: the rewrite's answer is the wrong one, a finding of its own bucket
      if (o.echo_of.empty())
        if (const Mismatches wrong = compare(*targets_[t].impl, x.value, x.truth, x.got, opt_.compare) & ~kCostClasses)
          o.echo_of =
              bucket_id(*targets_[t].impl, targets_[t].kind, bucket_key(*targets_[t].impl, x.value, x.truth, wrong));
      report(w, o);
    }
    for (const Inconsistency& x : broken) disagree(w, "rewrite", x.value, w.truth.full(), &x.truth);
  }

  /// One cells case, judged for every target under its own policy. The
  /// premise is decided on the cells' exact locations (the lazy truth's for
  /// point cells); a finding is reported only once both oracles' full
  /// truths give the same premise, and with those truths.
  void check_cells_case(Worker& w, const Group& g, std::uint64_t i) {
    GeneratedCells fresh;
    const GeneratedCells* kept = kept_cells(w, i);
    if (!kept) fresh = generate_cells(g.kind, opt_.seed, i, g.float_inputs);
    const GeneratedCells& gen = kept ? *kept : fresh;
    std::optional<CellsTruth> truth, confirmed;
    for (std::size_t t : g.targets) {
      const Impl& impl = *targets_[t].impl;
      if (!in_contract(impl, gen.value)) continue;
      if (!truth) truth = cells_truth(gen.value, CellsOracles::lazy);
      if (truth->premise == Premise::oracles_disagree) {
        disagree_on_cells(w, gen.value, *truth);
        return;
      }
      const CellsVerdict v = check_cells(impl, gen.value, *truth, w.scratch);
      TargetStats& st = w.stats[t];
      if (v.unanswered) ++st.cells_unanswered;
      if (!v.judged) continue;
      ++st.cells_checked;
      if (gen.transformed) ++st.transformed_corners;
      if (!v.mismatch) continue;
      if (!confirmed) {
        confirmed = cells_truth(gen.value, CellsOracles::both);
        if (confirmed->premise != Premise::holds) disagree_on_cells(w, gen.value, *confirmed);
      }
      if (confirmed->premise != Premise::holds) continue;
      if (gen.transformed) ++st.transformed_leaks;
      const std::size_t k = first_touched_cell(confirmed->cells);
      Observation o{t,
                    i,
                    gen.transformed ? FindingSource::transformed_mesh : FindingSource::cells,
                    gen.classes,
                    &gen.value,
                    &confirmed->cells[k],
                    v.answers[k],
                    v.mismatch,
                    std::nullopt};
      o.cells = &v;
      o.cells_truth = &*confirmed;
      report(w, o);
    }
  }

  /// A cells case whose premise the exact truths do not confirm: the whole
  /// case, with both truths of its last cell examined (where they stopped agreeing).
  static void disagree_on_cells(Worker& w, const Case& c, const CellsTruth& t) {
    const std::size_t k = t.cells.empty() ? 0 : t.cells.size() - 1;
    const Case cell = cell_case(c, k);
    const Truth primary = cgal_truth(cell), secondary = gmp_truth(cell);
    disagree(w, "cells premise", c, primary, &secondary);
  }

  /// Reports an observation once the second oracle confirms it. *verified
  /// caches that oracle's verdict on the case for the other targets (-1: not asked yet).
  /// Records a finding once the second oracle agrees; *bucket (if given) gets its bucket.
  void report(Worker& w, const Observation& o, int* verified = nullptr, std::string* bucket = nullptr) {
    // No false reports: the second oracle must agree before anything is said
    // (a cells case's premise was already checked by both)
    if (!o.cells) {
      int local = -1;
      int& v = verified ? *verified : local;
      if (v < 0) v = truth_difference(*o.truth, gmp_truth(*o.value)).empty();
      if (!v) {
        disagree(w, "second oracle", *o.value, *o.truth);
        return;
      }
    }
    const std::size_t t = o.target;
    const std::uint64_t i = o.index;
    const Mismatches m = o.classes;
    const Truth& truth = *o.truth;
    Finding f;
    f.target = t, f.seed = opt_.seed, f.index = i, f.source = o.source, f.uniform = opt_.uniform_inputs;
    f.value = *o.value, f.truth = truth, f.got = o.got, f.classes = m, f.case_classes = o.case_classes;
    if (o.cells) {
      f.cell_answers = o.cells->answers;
      f.cell_truths = o.cells_truth->cells;
      f.claims = o.cells->claims;
    }
    f.flip_cause = o.flip_cause;
    if (o.original) f.original = *o.original, f.original_got = *o.original_got, f.echo_of = o.echo_of;
    f.seconds = elapsed();
    const Target& target = targets_[t];
    f.bucket_key = bucket_key(*target.impl, f.value, truth, m);
    f.bucket = bucket_id(*target.impl, target.kind, f.bucket_key);
    if (bucket) *bucket = f.bucket;
    f.traits = case_traits(f.value, truth);
    TargetStats& st = w.stats[t];
    if (!in_report_range(f.value)) {  // judged, counted, not reported
      ++st.range_filtered;
      return;
    }
    ++st.mismatches;
    ++mismatches_;
    for (std::size_t c = 0; c < std::size(kAllMismatches); ++c)
      if (has(m, kAllMismatches[c])) {
        ++st.by_class[c];
        note_first(st, c, i, f.seconds);
      }
    for (std::size_t d = 0; d < std::size(kAllDegeneracies); ++d)
      if (has(truth.degeneracy, kAllDegeneracies[d])) ++st.by_degeneracy[d];
    if (st.first_mismatch_seconds < 0 || f.seconds < st.first_mismatch_seconds) st.first_mismatch_seconds = f.seconds;
    keep_witness(st, f);
    add_to_bucket(st.buckets[f.bucket], f);
    if (sink_) {
      std::lock_guard<std::mutex> lock(mu_);
      sink_(f, targets_[t]);
    }
  }

  /// Every non-zero coordinate within --range (true without one).
  bool in_report_range(const Case& c) const {
    const CampaignOptions::ReportRange& r = opt_.report_range;
    if (r.text.empty()) return true;
    for (double v : case_coordinates(c))
      if (v != 0 && !(std::fabs(v) >= r.min && std::fabs(v) <= r.max)) return false;
    return true;
  }

  /// Counts the cost classes of m (a conservative test's false hits) for
  /// case i; returns the rest, the findings. The clock is read only for a
  /// cost (this runs per target-case).
  Mismatches count_costs(TargetStats& st, Mismatches m, std::uint64_t i) const {
    if ((m & kCostClasses) == 0) return m;
    const double seconds = elapsed();
    for (std::size_t c = 0; c < std::size(kAllMismatches); ++c)
      if (has(m & kCostClasses, kAllMismatches[c])) {
        ++st.by_class[c];
        note_first(st, c, i, seconds);
      }
    return m & ~kCostClasses;
  }

  static void note_first(TargetStats& st, std::size_t c, std::uint64_t index, double seconds) {
    st.first_index_by_class[c] = std::min(st.first_index_by_class[c], index);
    if (st.first_seconds_by_class[c] < 0 || seconds < st.first_seconds_by_class[c])
      st.first_seconds_by_class[c] = seconds;
  }

  /// Keeps, per class, the earliest finding (a trivial case's, else the lowest index).
  static void keep_witness(TargetStats& st, const Finding& f) {
    for (Finding& w : st.witnesses)
      if (w.classes == f.classes) {
        if (earlier(f, w)) w = f;
        return;
      }
    st.witnesses.push_back(f);
  }

  /// Adds a finished worker's counts to r; its buckets are moved (the worker is spent).
  void merge(Worker& w, CampaignResult& r) {
    r.oracle_disagreements += w.disagreements;
    for (const Disagreement& d : w.disagreement_cases)
      if (r.disagreements.size() < kDisagreementsKept) r.disagreements.push_back(d);
    for (std::size_t t = 0; t < targets_.size(); ++t) {
      TargetStats& a = w.stats[t];
      TargetStats& b = r.stats[t];
      b.cases += a.cases, b.mismatches += a.mismatches, b.domain_skipped += a.domain_skipped;
      b.range_filtered += a.range_filtered;
      for (std::size_t c = 0; c < std::size(kAllMismatches); ++c) {
        b.by_class[c] += a.by_class[c];
        if (a.first_index_by_class[c] != TargetStats::kNever)
          note_first(b, c, a.first_index_by_class[c], a.first_seconds_by_class[c]);
      }
      for (std::size_t d = 0; d < std::size(kAllDegeneracies); ++d) {
        b.by_degeneracy[d] += a.by_degeneracy[d];
        b.cases_by_degeneracy[d] += a.cases_by_degeneracy[d];
      }
      for (int c = 0; c < kCaseClassCount; ++c) b.cases_by_class[c] += a.cases_by_class[c];
      b.degeneracy_sampled += a.degeneracy_sampled, b.rewrite_sampled += a.rewrite_sampled;
      if (a.first_mismatch_seconds >= 0 &&
          (b.first_mismatch_seconds < 0 || a.first_mismatch_seconds < b.first_mismatch_seconds))
        b.first_mismatch_seconds = a.first_mismatch_seconds;
      for (const Finding& f : a.witnesses) keep_witness(b, f);
      for (auto& [id, bucket] : a.buckets) {
        Bucket& into = b.buckets[id];
        if (into.count == 0)
          into = std::move(bucket);  // merge_bucket's copy, without copying the findings
        else
          merge_bucket(into, bucket);
      }
      b.cells_checked += a.cells_checked, b.cells_unanswered += a.cells_unanswered, b.refusals += a.refusals;
      b.transformed_corners += a.transformed_corners, b.transformed_leaks += a.transformed_leaks;
      for (std::size_t k = 0; k < kFamilySlots; ++k) {
        const FamilyStats& x = a.families[k];
        FamilyStats& y = b.families[k];
        y.cases += x.cases, y.flips_transform += x.flips_transform, y.flips_inside_test += x.flips_inside_test;
        y.failed += x.failed;
        y.ulps.merge(x.ulps);
      }
    }
  }

  const std::vector<Target>& targets_;
  const CampaignOptions& opt_;
  const FindingSink& sink_;
  const Clock::time_point start_;
  std::vector<Group> groups_;
  std::atomic<std::uint64_t> next_ticket_{0}, cases_done_{0}, mismatches_{0};
  std::mutex ticket_mu_;
  std::set<std::uint64_t> tickets_ahead_;  ///< finished, above the contiguous prefix
  std::uint64_t tickets_contiguous_ = 0;
  Clock::time_point last_finish_ = start_;
  std::atomic<int> running_{0};
  std::atomic<std::size_t> started_{0};
  std::uint64_t ticks_ = 0;
  std::mutex mu_;
};

}  // namespace

std::string_view name(FindingSource s) {
  switch (s) {
    case FindingSource::generated_case: return "case";
    case FindingSource::rotate: return "rotate";
    case FindingSource::reverse: return "reverse";
    case FindingSource::scale: return "scale";
    case FindingSource::cells: return "cells";
    case FindingSource::transformed_mesh: return "transformed-mesh";
    case FindingSource::probe: return "probe";
    case FindingSource::repeat: return "repeat";
  }
  return "?";
}

FindingSource source_of(Rewrite r) {
  switch (r) {
    case Rewrite::rotate: return FindingSource::rotate;
    case Rewrite::reverse: return FindingSource::reverse;
    case Rewrite::scale: return FindingSource::scale;
    case Rewrite::repeat: return FindingSource::repeat;
  }
  return FindingSource::rotate;
}

std::vector<Target> select_targets(const std::vector<std::string>& impl_globs, const std::vector<Kind>& kinds) {
  std::vector<Target> out;
  for (const Impl& impl : registered_impls()) {
    if (!impl.available) continue;
    bool selected = impl_globs.empty();
    for (const std::string& g : impl_globs) selected |= impl_matches(impl, g);
    if (!selected) continue;
    for (Kind k : impl.kinds) {
      bool wanted = kinds.empty();
      for (Kind w : kinds) wanted |= w == k;
      if (wanted) out.push_back({&impl, k});
    }
  }
  return out;
}

CampaignResult run_campaign(const std::vector<Target>& targets, const CampaignOptions& opt,
                            const FindingSink& on_finding, const ProgressSink& on_progress) {
  Campaign c(targets, opt, on_finding);
  return c.run(on_progress);
}

}  // namespace polyaudit
