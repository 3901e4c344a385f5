// A target's buckets: counts, first detection and examples, merged the same
// way whatever order the findings arrive in.
#include <algorithm>

#include "campaign/campaign.h"

namespace polyaudit {

bool earlier(const Finding& a, const Finding& b) {
  const bool pa = a.source == FindingSource::probe, pb = b.source == FindingSource::probe;
  if (pa != pb) return pa;
  return a.index != b.index ? a.index < b.index : int(a.source) < int(b.source);
}

namespace {

/// The order the witness is chosen by: smaller case, then earlier.
bool smaller(const Finding& a, const Finding& b) {
  const auto wa = measure_case(a.value).weight(), wb = measure_case(b.value).weight();
  return wa != wb ? wa < wb : earlier(a, b);
}

void keep_example(std::vector<Finding>& examples, const Finding& f) {
  if (examples.size() == kBucketExamples && !earlier(f, examples.back())) return;
  examples.insert(std::upper_bound(examples.begin(), examples.end(), f, earlier), f);
  if (examples.size() > kBucketExamples) examples.pop_back();
}

}  // namespace

Shared shared_of(const Finding& f) { return {f.truth.degeneracy, f.traits, f.case_classes}; }

void add_to_bucket(Bucket& b, const Finding& f) {
  if (b.count == 0) b.id = f.bucket, b.key = f.bucket_key, b.witness = f, b.always = shared_of(f);
  b.always = common(b.always, shared_of(f));
  b.prevalence.add(shared_of(f));
  ++b.count;
  b.first_index = std::min(b.first_index, f.index);
  if (b.first_seconds < 0 || f.seconds < b.first_seconds) b.first_seconds = f.seconds;
  if (smaller(f, b.witness)) b.witness = f;
  keep_example(b.examples, f);
  if (!f.echo_of.empty()) ++b.echo_of[f.echo_of];
}

void merge_bucket(Bucket& into, const Bucket& from) {
  if (from.count == 0) return;
  if (into.count == 0) {
    into = from;
    return;
  }
  into.always = common(into.always, from.always);
  into.prevalence.add(from.prevalence);
  into.count += from.count;
  into.first_index = std::min(into.first_index, from.first_index);
  if (into.first_seconds < 0 || (from.first_seconds >= 0 && from.first_seconds < into.first_seconds))
    into.first_seconds = from.first_seconds;
  if (smaller(from.witness, into.witness)) into.witness = from.witness;
  for (const Finding& f : from.examples) keep_example(into.examples, f);
  for (const auto& [id, n] : from.echo_of) into.echo_of[id] += n;
}

std::vector<const Bucket*> buckets_by_count(const std::map<std::string, Bucket>& buckets) {
  std::vector<const Bucket*> out;
  out.reserve(buckets.size());
  for (const auto& [id, b] : buckets) out.push_back(&b);
  std::stable_sort(out.begin(), out.end(), [](const Bucket* a, const Bucket* b) { return a->count > b->count; });
  return out;
}

}  // namespace polyaudit
