#pragma once
// The logs of several machines or shards as one (`polyaudit merge`). Each
// finding signature is kept once; a bucket keeps at most a given number of
// findings; bucket counts add up over the logs (within one log, the last
// count record of a bucket is its count: a resumed run writes cumulative
// ones). The same record in two logs means the logs overlap (one log given
// twice, or a copy), whose counts would add up twice: refused.
#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

namespace polyaudit {

class LogMerge {
 public:
  explicit LogMerge(std::size_t examples_per_bucket = 8) : examples_(examples_per_bucket) {}

  /// Adds the log at `path`; false and *err ("path:line: what") on a record
  /// that is not a log's, or one another log holds too. *notice receives a
  /// line when the log ends in a partial record (a killed run), which is dropped.
  bool add(const std::string& path, std::string* err, std::string* notice);

  /// The merged log: the kept findings and summary records, then one count
  /// record per bucket whose count is known.
  std::string text() const;
  /// The merged buckets, largest first; a bucket seen only in a killed log
  /// (findings, no count record) has "count_known": false.
  nlohmann::json summary() const;

  std::size_t records() const { return records_; }         ///< finding records read
  std::size_t signatures() const { return seen_.size(); }  ///< distinct among them
  std::size_t kept() const { return kept_; }               ///< written to the merged log
  std::size_t buckets() const { return buckets_.size(); }

 private:
  struct Bucket {
    nlohmann::json header;  ///< the count record's implementation, lane, kind, label
    std::uint64_t count = 0;
    std::size_t examples = 0;
  };
  std::size_t examples_;
  std::set<std::string> seen_;
  std::map<std::string, std::string> record_logs_;  ///< "token signature" of each finding record -> its log
  std::map<std::string, Bucket> buckets_;
  std::string findings_;  ///< the kept records, in order
  std::size_t records_ = 0, kept_ = 0;
};

}  // namespace polyaudit
