#include "minimize/witnesses.h"

#include <algorithm>
#include <atomic>
#include <thread>

#include "check/cells.h"
#include "oracle/oracle.h"

namespace polyaudit {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

/// The figures of the minimized witnesses among `work`.
WitnessSummary summarize(const std::vector<std::pair<std::size_t, Finding*>>& work, std::size_t unverified) {
  std::vector<double> vertices, bits;
  for (const auto& [t, f] : work) {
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
  std::vector<std::pair<std::size_t, Finding*>> work;
  for (std::size_t t = 0; t < result.stats.size(); ++t)
    for (Finding& f : result.stats[t].witnesses) work.push_back({t, &f});
  // Single cases first: a cells witness costs a truth per cell per step, so a
  // short deadline reaches the many cheap ones before the few dear ones
  std::stable_sort(work.begin(), work.end(), [](const auto& a, const auto& b) {
    return !is_cells_case(a.second->value) && is_cells_case(b.second->value);
  });
  // Then every bucket's witness, the largest buckets first, each kept in its bucket
  const std::size_t class_witnesses = work.size();
  std::vector<std::pair<std::size_t, Finding*>> buckets;
  for (std::size_t t = 0; t < result.stats.size(); ++t)
    for (auto& [id, b] : result.stats[t].buckets) buckets.push_back({t, &b.witness});
  std::stable_sort(buckets.begin(), buckets.end(), [&](const auto& a, const auto& b) {
    return result.stats[a.first].buckets.at(a.second->bucket).count >
           result.stats[b.first].buckets.at(b.second->bucket).count;
  });
  work.insert(work.end(), buckets.begin(), buckets.end());
  std::atomic<std::size_t> next{0}, unverified_classes{0}, unverified_buckets{0};
  auto worker = [&] {
    Scratch s;
    for (std::size_t k = next++; k < work.size() && std::chrono::steady_clock::now() < opt.deadline; k = next++) {
      Finding& f = *work[k].second;
      const Impl& impl = *targets[work[k].first].impl;
      MinimizeOptions bounded = opt;
      if (k >= class_witnesses)
        bounded.keep = [&impl, &f](const Case& c, const Truth& t) {
          return bucket_key(impl, c, t, f.classes) == f.bucket_key;
        };
      const Minimized m = minimize(impl, f.value, f.classes, bounded);
      if (!m.verified) {
        ++(k < class_witnesses ? unverified_classes : unverified_buckets);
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
  result.minimized = summarize({work.begin(), work.begin() + std::ptrdiff_t(class_witnesses)}, unverified_classes);
  result.minimized_buckets =
      summarize({work.begin() + std::ptrdiff_t(class_witnesses), work.end()}, unverified_buckets);
}

}  // namespace polyaudit
