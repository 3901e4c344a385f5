#pragma once
// What a running campaign leaves on disk: the bounded JSONL log (a few
// examples per bucket, every bucket's count at the end) and the checkpoint
// (blocks done, and bucket counts in them). The first failed write stops the
// run at once, with a message that says what is safe and how to resume.
#include <atomic>
#include <cstdint>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "campaign/checkpoint.h"
#include "pipeline/run.h"
#include "report/jsonl.h"

namespace polyaudit {

class Recorder {
 public:
  /// `resumed`: the checkpoint a --resume run starts from (empty otherwise).
  /// `definition`: the campaign's (campaign_definition), recorded in each checkpoint.
  Recorder(const RunRequest& rq, const CampaignOptions& opt, nlohmann::json definition, const CheckpointState& resumed);
  /// Releases the locks (and removes the checkpoint's lock file).
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Opens the log; on --resume, reads it back first (what is logged per
  /// bucket, every signature) and cuts a killed run's partial last record.
  bool open(const RunEvents& ev, std::string* err);

  /// Starts the counts again from nothing (a finished campaign run again in
  /// full), keeping what the log holds so that no record is written twice.
  void forget_counts();

  /// Counts a verified finding and logs it if its bucket keeps it (called
  /// from the campaign's threads, one at a time, while on_progress may run).
  void on_finding(const Finding& f, const Target& t, const RunEvents& ev);
  /// A checkpoint about every half second, of blocks whose findings are all recorded.
  void on_progress(const Progress& p);
  /// The final checkpoint at `blocks_done`, then a count record per bucket
  /// and a record per kept oracle disagreement (with both truths).
  void finish(std::uint64_t blocks_done, const std::vector<Disagreement>& disagreements);

  /// The distinct buckets found so far (read from any thread).
  std::size_t bucket_count() const { return bucket_count_; }

  /// Set at the first failed write: the campaign stops at once.
  const std::atomic<bool>& failed() const { return failed_; }
  /// Empty, or what failed, what is safe, and how to go on.
  const std::string& error() const { return error_; }

 private:
  struct Logged {                 ///< a bucket as the log and checkpoint see it
    std::uint64_t seen = 0;       ///< findings so far, the checkpoint's included (for sampling)
    std::uint64_t committed = 0;  ///< findings in checkpointed blocks
    std::size_t examples = 0;     ///< records in the log
    std::pair<std::size_t, long> smallest{~std::size_t(0), 0};
    nlohmann::json header;  ///< implementation, lane, kind, label
  };
  bool keeps(const Logged& b, const Finding& f) const;
  std::uint64_t local_block(const Finding& f) const;
  void fold_pending(std::uint64_t committed_blocks);
  void write_checkpoint_at(std::uint64_t blocks);
  void fail(const std::string& file, const std::string& why);

  std::mutex mu_;  ///< on_finding (a worker) against on_progress (the polling thread)
  const RunRequest& rq_;
  const CampaignOptions& opt_;
  const nlohmann::json definition_;
  JsonlLog log_;
  std::set<std::string> signatures_;  ///< logged, this run or before (--resume)
  std::map<std::string, Logged> buckets_;
  std::map<std::uint64_t, std::vector<std::string>> pending_;  ///< local block -> bucket of each finding
  std::uint64_t checkpointed_, known_committed_;
  double checkpointed_at_ = 0;
  std::uint64_t resumed_records_ = 0;
  std::atomic<bool> failed_{false};
  std::atomic<std::size_t> bucket_count_{0};
  std::string error_;
  int log_lock_ = -1, checkpoint_lock_ = -1;  ///< one run per log and per checkpoint
};

}  // namespace polyaudit
