#include "minimize/witnesses.h"

#include <algorithm>
#include <atomic>
#include <set>
#include <thread>

#include "check/cells.h"
#include "oracle/oracle.h"
#include "report/bugs.h"

namespace polyaudit {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

/// The figures of the minimized witnesses among `work`.
WitnessSummary summarize(const std::vector<const Finding*>& work, std::size_t unverified) {
  std::vector<double> vertices, bits;
  for (const Finding* f : work) {
    if (!f->minimized) continue;
    const CaseSize s = case_size(f->value, f->truth.degeneracy);
    vertices.push_back(double(s.vertices));
    bits.push_back(double(s.max_bits));
  }
  WitnessSummary sum;
  sum.enabled = true;
  sum.witnesses = work.size();
  sum.unverified = unverified;
  sum.verified = vertices.size();
  sum.not_reached = sum.witnesses - sum.verified - sum.unverified;
  sum.median_vertices = median(vertices);
  sum.median_bits = median(bits);
  return sum;
}

}  // namespace

void minimize_witnesses(const std::vector<Target>& targets, CampaignResult& result, const MinimizeOptions& opt,
                        int jobs) {
  struct Work {
    std::size_t target;
    Finding* finding;
    bool in_bucket;  ///< a bucket's witness: it stays in its bucket
  };
  std::vector<Work> work;
  for (std::size_t t = 0; t < result.stats.size(); ++t)
    for (Finding& f : result.stats[t].witnesses) work.push_back({t, &f, false});
  // Single cases first: a cells witness costs a truth per cell per step, so a
  // short deadline reaches the many cheap ones before the few dear ones
  std::stable_sort(work.begin(), work.end(), [](const Work& a, const Work& b) {
    return !is_cells_case(a.finding->value) && is_cells_case(b.finding->value);
  });
  const std::size_t class_witnesses = work.size();
  // Then every bug's witness (report/bugs.h), each target's first bug before
  // any target's second, so that a short deadline reaches every target's leads
  std::vector<std::vector<Bug>> bugs(result.stats.size());
  std::size_t most = 0;
  for (std::size_t t = 0; t < result.stats.size(); ++t)
    most = std::max(most, (bugs[t] = target_bugs(targets[t], result.stats[t])).size());
  std::set<const Bucket*> leads;
  for (std::size_t rank = 0; rank < most; ++rank)
    for (std::size_t t = 0; t < result.stats.size(); ++t)
      if (rank < bugs[t].size() && leads.insert(bugs[t][rank].witness).second)
        work.push_back({t, &result.stats[t].buckets.at(bugs[t][rank].witness->id).witness, true});
  const std::size_t bug_witnesses = work.size();
  // Then every other bucket's witness, the largest buckets first
  std::vector<Work> rest;
  for (std::size_t t = 0; t < result.stats.size(); ++t)
    for (auto& [id, b] : result.stats[t].buckets)
      if (!leads.contains(&b)) rest.push_back({t, &b.witness, true});
  std::stable_sort(rest.begin(), rest.end(), [&](const Work& a, const Work& b) {
    return result.stats[a.target].buckets.at(a.finding->bucket).count >
           result.stats[b.target].buckets.at(b.finding->bucket).count;
  });
  work.insert(work.end(), rest.begin(), rest.end());
  std::vector<char> unconfirmed(work.size(), 0);
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    Scratch s;
    for (std::size_t k = next++; k < work.size() && std::chrono::steady_clock::now() < opt.deadline; k = next++) {
      Finding& f = *work[k].finding;
      const Impl& impl = *targets[work[k].target].impl;
      MinimizeOptions bounded = opt;
      if (work[k].in_bucket)
        bounded.keep = [&impl, &f](const Case& c, const Truth& t) {
          return bucket_key(impl, c, t, f.classes) == f.bucket_key;
        };
      const Minimized m = minimize(impl, f.value, f.classes, bounded, nullptr, &s);
      if (!m.verified) {
        unconfirmed[k] = 1;
        continue;
      }
      f.value = m.value;
      f.truth = m.truth;
      f.minimized = true;
      if (!is_cells_case(m.value)) {
        f.got = run_impl(impl, m.value, s);
        continue;
      }
      // A cells witness: every cell's answer and truth again, on the minimized cells
      const CellsTruth ct = cells_truth(m.value, CellsOracles::both);
      const CellsVerdict v = check_cells(impl, m.value, ct, s);
      const std::size_t first = first_touched_cell(ct.cells);
      f.cell_truths = ct.cells, f.cell_answers = v.answers, f.claims = v.claims;
      f.truth = ct.cells[first];
      if (first < v.answers.size()) f.got = v.answers[first];
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, jobs); ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  const auto summary = [&](std::size_t from, std::size_t to) {
    std::vector<const Finding*> findings;
    std::size_t n = 0;
    for (std::size_t k = from; k < to; ++k) findings.push_back(work[k].finding), n += unconfirmed[k];
    return summarize(findings, n);
  };
  result.minimized = summary(0, class_witnesses);
  result.minimized_bugs = summary(class_witnesses, bug_witnesses);
  result.minimized_buckets = summary(class_witnesses, work.size());
}

}  // namespace polyaudit
