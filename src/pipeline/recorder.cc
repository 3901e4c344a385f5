#include "pipeline/recorder.h"

#include <unistd.h>

#include <bit>
#include <utility>

#include <fmt/format.h>

#include "cases/case_json.h"
#include "io/text_file.h"
#include "report/report.h"

namespace polyaudit {
namespace {

/// What a bucket's count record says besides the count: its target, and
/// the label of its key (classes, location, band).
nlohmann::json count_header(std::string implementation, std::string lane, std::string kind,
                            std::vector<std::string> label) {
  return {{"implementation", std::move(implementation)},
          {"lane", std::move(lane)},
          {"kind", std::move(kind)},
          {"bucket_label", fmt::format("{}", fmt::join(label, " "))}};
}

/// The header from the bucket's first finding.
nlohmann::json header_of(const Finding& f, const Target& t) {
  std::vector<std::string> label = mismatch_names(f.classes);
  label.emplace_back(name(f.bucket_key.location));
  label.emplace_back(name(f.bucket_key.band));
  return count_header(t.impl->name, std::string(name(t.impl->lane)), std::string(name(t.kind)), std::move(label));
}

/// The same, from a finding record of a resumed log (written from those fields).
nlohmann::json header_of_record(const nlohmann::json& record) {
  std::vector<std::string> label = record.value("classes", std::vector<std::string>{});
  label.push_back(record.value("location", "?"));
  label.push_back(record.value("band", "?"));
  return count_header(record.value("implementation", ""), record.value("lane", ""), record.value("kind", ""),
                      std::move(label));
}

}  // namespace

Recorder::Recorder(const RunRequest& rq, const CampaignOptions& opt, nlohmann::json definition,
                   const CheckpointState& resumed)
    : rq_(rq),
      opt_(opt),
      definition_(std::move(definition)),
      checkpointed_(resumed.blocks),
      known_committed_(resumed.blocks) {
  for (const auto& [id, count] : resumed.bucket_counts) buckets_[id].seen = buckets_[id].committed = count;
}

Recorder::~Recorder() {
  if (log_lock_ >= 0) ::close(log_lock_);
  if (checkpoint_lock_ >= 0) ::unlink((rq_.checkpoint + ".lock").c_str()), ::close(checkpoint_lock_);
}

bool Recorder::open(const RunEvents& ev, std::string* err) {
  // One run per log and per checkpoint (a checkpoint is replaced by renames: its lock is a file beside it)
  if (!rq_.checkpoint.empty() && (checkpoint_lock_ = lock_file(rq_.checkpoint + ".lock", err)) < 0) return false;
  if (rq_.log.empty()) return true;
  const bool log_existed = ::access(rq_.log.c_str(), F_OK) == 0;
  if ((log_lock_ = lock_file(rq_.log, err)) < 0) return false;
  if (rq_.resume && log_existed) {
    JsonRecords log;
    if (!read_jsonl(rq_.log, &log, err)) return false;
    for (const JsonRecord& r : log.records) {
      if (is_summary_record(r.value)) continue;
      if (!r.value.contains("signature") || !r.value["signature"].is_string()) {
        *err = fmt::format("{}:{}: field 'signature': missing or not a string", rq_.log, r.line);
        return false;
      }
      signatures_.insert(r.value["signature"].get<std::string>());
      ++resumed_records_;
      // What the bucket already keeps (a record of a log written before buckets has none)
      if (!r.value.contains("bucket") || !r.value["bucket"].is_string()) continue;
      Logged& b = buckets_[r.value["bucket"].get<std::string>()];
      ++b.examples;
      if (b.header.is_null()) b.header = header_of_record(r.value);
      Case c;
      std::string why;
      if (r.value.contains("case") && case_from_json(r.value["case"], &c, &why))
        b.smallest = std::min(b.smallest, measure_case(c).weight());
    }
    // A checkpoint's bucket has its first finding in the log: one that claims findings the log lacks is refused
    for (const auto& [id, b] : buckets_)
      if (b.committed > 0 && b.examples == 0) {
        *err = fmt::format(
            "{}: field 'bucket_counts.{}': {} findings, and the log {} holds none of them (the "
            "checkpoint belongs to another log, or was tampered with)",
            rq_.checkpoint, id, b.committed, rq_.log);
        return false;
      }
    if (log.partial_bytes && ev.on_notice)
      ev.on_notice(partial_line_notice(rq_.log, log) + "; its finding is found again");
    if (!drop_partial_line(rq_.log, log, err) || !drop_trailing_summaries(rq_.log, log, err)) return false;
  }
  return log_.open(rq_.log, !rq_.resume, err);
}

bool Recorder::keeps(const Logged& b, const Finding& f) const {
  if (rq_.log_all) return true;
  if (b.examples >= rq_.log_examples) return false;
  // The first; a much smaller one (at most half the vertices, or a quarter of the bits);
  // and a sample thinning out as the bucket grows (its 256th, 65536th, ... finding)
  if (b.examples == 0 || (std::has_single_bit(b.seen) && std::countr_zero(b.seen) % 8 == 0)) return true;
  const auto [vertices, bits] = measure_case(f.value).weight();
  return 2 * vertices <= b.smallest.first || (vertices <= b.smallest.first && 4 * bits <= b.smallest.second);
}

std::uint64_t Recorder::local_block(const Finding& f) const {
  const std::uint64_t shards = std::max<std::uint32_t>(1, opt_.shards);
  return (f.index / kBlockSize) / shards;  // block = local * shards + shard
}

void Recorder::forget_counts() {
  std::lock_guard<std::mutex> lock(mu_);
  for (auto& [id, b] : buckets_) b.seen = b.committed = 0;
  pending_.clear();
  checkpointed_ = known_committed_ = 0;
}

void Recorder::on_finding(const Finding& f, const Target& t, const RunEvents& ev) {
  std::lock_guard<std::mutex> lock(mu_);
  if (failed_) return;  // stopping: nothing after the failure is recorded
  Logged& b = buckets_[f.bucket];
  if (b.seen++ == 0) bucket_count_ = buckets_.size();
  if (b.header.is_null()) b.header = header_of(f, t);
  pending_[local_block(f)].push_back(f.bucket);
  if (ev.on_finding) ev.on_finding(f, t);
  if (!log_.is_open() || !keeps(b, f)) return;
  const std::string signature = finding_signature(f, t);
  // A resumed run re-finds what its log holds: never the same record twice
  if ((rq_.log_each_signature_once || rq_.resume) && signatures_.count(signature)) return;
  if (!log_.write(finding_record(f, t))) return fail(rq_.log, log_.error());
  signatures_.insert(signature);
  ++b.examples;
  b.smallest = std::min(b.smallest, measure_case(f.value).weight());
}

void Recorder::fold_pending(std::uint64_t committed_blocks) {
  while (!pending_.empty() && pending_.begin()->first < committed_blocks) {
    for (const std::string& id : pending_.begin()->second) ++buckets_[id].committed;
    pending_.erase(pending_.begin());
  }
}

void Recorder::on_progress(const Progress& p) {
  std::lock_guard<std::mutex> lock(mu_);
  if (failed_) return;
  known_committed_ = std::max(known_committed_, p.blocks_committed);
  fold_pending(known_committed_);
  if (rq_.checkpoint.empty() || p.blocks_committed <= checkpointed_ || p.seconds - checkpointed_at_ < 0.5) return;
  write_checkpoint_at(p.blocks_committed);
  checkpointed_at_ = p.seconds;
}

void Recorder::write_checkpoint_at(std::uint64_t blocks) {
  fold_pending(blocks);
  CheckpointState state{blocks, {}};
  for (const auto& [id, b] : buckets_)
    if (b.committed) state.bucket_counts[id] = b.committed;
  std::string err;
  if (!write_checkpoint(rq_.checkpoint, definition_, opt_, state, &err)) return fail(rq_.checkpoint, err);
  checkpointed_ = blocks;
}

void Recorder::finish(std::uint64_t blocks_done, const std::vector<Disagreement>& disagreements) {
  std::lock_guard<std::mutex> lock(mu_);
  if (failed_) return;
  if (!rq_.checkpoint.empty())
    write_checkpoint_at(blocks_done);
  else
    fold_pending(~std::uint64_t(0));  // nothing resumes an audit: every finding counts
  if (failed_ || !log_.is_open()) return;
  for (const auto& [id, b] : buckets_) {
    if (!b.committed || b.header.is_null()) continue;
    nlohmann::json r = b.header;
    r["record"] = "bucket-count";
    r["bucket"] = id;
    r["count"] = b.committed;
    r["examples"] = b.examples;
    if (!log_.write(r)) return fail(rq_.log, log_.error());
  }
  for (const Disagreement& d : disagreements)
    if (!log_.write(disagreement_record(d))) return fail(rq_.log, log_.error());
}

void Recorder::fail(const std::string& file, const std::string& why) {
  if (failed_.exchange(true)) return;
  std::string safe;
  if (!rq_.log.empty()) safe += fmt::format("{} holds {} complete records", rq_.log, resumed_records_ + log_.records());
  if (!rq_.checkpoint.empty()) {
    if (!safe.empty()) safe += "; ";
    safe += checkpointed_ ? fmt::format("{} covers {} blocks per group, every finding of them in the log",
                                        rq_.checkpoint, checkpointed_)
                          : fmt::format("{} was not written yet (a resume starts from the beginning)", rq_.checkpoint);
  }
  const std::string next = rq_.checkpoint.empty()
                               ? "free space (or raise the file-size limit) and run the command again"
                               : "free space (or raise the file-size limit), then run the same command with --resume";
  error_ = fmt::format("{}: write failed: {}; stopped at once. Safe: {}. To go on: {}", file, why,
                       safe.empty() ? "nothing was written" : safe, next);
}

}  // namespace polyaudit
