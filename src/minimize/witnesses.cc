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

/// One witness to minimize, and where it stands in the order.
struct Work {
  std::size_t target;
  Finding* finding;
  bool in_bucket;  ///< a bucket's witness: it stays in its bucket
};
struct WorkOrder {
  std::vector<Work> work;
  std::size_t bug_witnesses = 0, class_witnesses = 0;  ///< the ends of the first two runs of `work`
};

/// The deadline's priority (witnesses.h): every bug's witness, each
/// target's first bug before any second; the class witnesses, single cases
/// first; the other buckets' witnesses, the largest first.
WorkOrder work_order(const std::vector<Target>& targets, CampaignResult& result) {
  WorkOrder o;
  std::vector<std::vector<Bug>> bugs(result.stats.size());
  std::size_t most = 0;
  for (std::size_t t = 0; t < result.stats.size(); ++t)
    most = std::max(most, (bugs[t] = target_bugs(targets[t], result.stats[t])).size());
  std::set<const Bucket*> leads;
  for (std::size_t rank = 0; rank < most; ++rank)
    for (std::size_t t = 0; t < result.stats.size(); ++t)
      if (rank < bugs[t].size() && leads.insert(bugs[t][rank].witness).second)
        o.work.push_back({t, &result.stats[t].buckets.at(bugs[t][rank].witness->id).witness, true});
  o.bug_witnesses = o.work.size();
  const auto first = o.work.end() - o.work.begin();
  for (std::size_t t = 0; t < result.stats.size(); ++t)
    for (Finding& f : result.stats[t].witnesses) o.work.push_back({t, &f, false});
  // A cells witness costs a truth per cell per step, so a short deadline reaches the many cheap ones first
  std::stable_sort(o.work.begin() + first, o.work.end(), [](const Work& a, const Work& b) {
    return !is_cells_case(a.finding->value) && is_cells_case(b.finding->value);
  });
  o.class_witnesses = o.work.size();
  std::vector<Work> rest;
  for (std::size_t t = 0; t < result.stats.size(); ++t)
    for (auto& [id, b] : result.stats[t].buckets)
      if (!leads.contains(&b)) rest.push_back({t, &b.witness, true});
  std::stable_sort(rest.begin(), rest.end(), [&](const Work& a, const Work& b) {
    return result.stats[a.target].buckets.at(a.finding->bucket).count >
           result.stats[b.target].buckets.at(b.finding->bucket).count;
  });
  o.work.insert(o.work.end(), rest.begin(), rest.end());
  return o;
}

/// Minimizes one witness in place; false when the second oracle does not confirm the result (kept as found).
bool minimize_one(const Impl& impl, Finding& f, bool in_bucket, const MinimizeOptions& opt, Scratch& s) {
  MinimizeOptions bounded = opt;
  if (in_bucket)
    bounded.keep = [&impl, &f](const Case& c, const Truth& t) {
      return bucket_key(impl, c, t, f.classes) == f.bucket_key;
    };
  const Minimized m = minimize(impl, f.value, f.classes, bounded, nullptr, &s);
  if (!m.verified) return false;
  f.value = m.value;
  f.truth = m.truth;
  f.minimized = true;
  if (!is_cells_case(m.value)) {
    f.got = run_impl(impl, m.value, s);
    return true;
  }
  // A cells witness: every cell's answer and truth again, on the minimized cells
  const CellsTruth ct = cells_truth(m.value, CellsOracles::both);
  const CellsVerdict v = check_cells(impl, m.value, ct, s);
  const std::size_t first = first_touched_cell(ct.cells);
  f.cell_truths = ct.cells, f.cell_answers = v.answers, f.claims = v.claims;
  f.truth = ct.cells[first];
  if (first < v.answers.size()) f.got = v.answers[first];
  return true;
}

}  // namespace

void minimize_witnesses(const std::vector<Target>& targets, CampaignResult& result, const MinimizeOptions& opt,
                        int jobs) {
  const WorkOrder o = work_order(targets, result);
  std::vector<char> unconfirmed(o.work.size(), 0);
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    Scratch s;
    for (std::size_t k = next++; k < o.work.size() && std::chrono::steady_clock::now() < opt.deadline; k = next++)
      unconfirmed[k] = !minimize_one(*targets[o.work[k].target].impl, *o.work[k].finding, o.work[k].in_bucket, opt, s);
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, jobs); ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  const auto summary = [&](std::size_t from, std::size_t to, bool buckets) {
    std::vector<const Finding*> findings;
    std::size_t n = 0;
    for (std::size_t k = 0; k < o.work.size(); ++k)
      if ((k >= from && k < to) || (buckets && o.work[k].in_bucket))
        findings.push_back(o.work[k].finding), n += unconfirmed[k];
    return summarize(findings, n);
  };
  result.minimized_bugs = summary(0, o.bug_witnesses, false);
  result.minimized = summary(o.bug_witnesses, o.class_witnesses, false);
  result.minimized_buckets = summary(0, 0, true);  // the bugs' witnesses and every other bucket's
}

}  // namespace polyaudit
