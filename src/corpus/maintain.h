#pragma once
// Keeping the regression corpus: adding findings (minimized first), re-recording
// entries after a deliberate change, and writing fuzzer seeds from it.
#include <string>
#include <vector>

#include "corpus/corpus.h"
#include "corpus/finding_input.h"

namespace polyaudit {

/// How a corpus operation failed: bad input (exit 2) or a write (exit 3).
enum class CorpusStatus { ok, input_error, write_error };

struct EntryOptions {
  bool minimize = true;
  double minimize_seconds = 2;                           ///< bound per finding
  ReportWitnesses from_reports = ReportWitnesses::bugs;  ///< which witnesses of a JSON report are added
};

/// The entry for a finding: minimized (when it names an implementation and
/// shows a mismatch) and confirmed by the second oracle. A plain case is
/// recorded as it is.
CorpusStatus entry_for_finding(const RecordedFinding& in, const EntryOptions& opt, CorpusEntry* out, std::string* err);

/// What `add` did: the files written, and the findings already present.
struct AddResult {
  std::vector<std::string> added;
  int known = 0;
};

/// Adds every finding of `files` to the corpus at `dir`; notices (partial
/// log lines) go to *notices.
CorpusStatus add_findings(const std::string& dir, const std::vector<std::string>& files, const EntryOptions& opt,
                          AddResult* out, std::vector<std::string>* notices, std::string* err);

/// One entry re-recorded by `update`, with what changed.
struct UpdatedEntry {
  std::string path;
  std::vector<Difference> changes;
};

/// Re-records every entry under `dir` whose replay differs; *files counts them all.
CorpusStatus update_corpus(const std::string& dir, std::vector<UpdatedEntry>* out, std::size_t* files,
                           std::string* err);

/// Writes one fuzzer seed per entry into out_dir/fuzz_<kind>/ (the byte
/// encoding) and out_dir/fuzz_case_parser/ (the case JSON); *written counts them.
CorpusStatus write_fuzz_seeds(const std::string& dir, const std::string& out_dir, int* written, std::string* err);

}  // namespace polyaudit
