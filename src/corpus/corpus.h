#pragma once
// The regression corpus: tests/corpus/<kind>/<signature>.json, each a
// minimized case with its recorded exact answer and the answer of every
// built-in implementation that applies to it.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cases/case.h"

namespace polyaudit {

/// One corpus file.
struct CorpusEntry {
  std::string signature;
  Case value;
  nlohmann::json found_by;  ///< implementation, classes, token of the finding (or {})
  nlohmann::json expected;  ///< {"evenodd": truth, "nonzero": truth} as truth_to_json
  nlohmann::json answers;   ///< {implementation name: answer_to_json}
  /// {plugin name: contract_json}: a plugin is recorded by its name and its
  /// contract, never by a path; replay finds it among the --plugin ones
  nlohmann::json contracts = nlohmann::json::object();
};

/// The exact truth of c under both fill rules, as recorded in the corpus.
nlohmann::json record_expected(const Case& c);
/// The answer of every available implementation (built-in or plugin) whose
/// contract covers c, and the contracts of the plugins among them.
void record_answers(const Case& c, nlohmann::json* answers, nlohmann::json* contracts);

/// A fresh entry for c: expected and answers recorded now. An empty
/// signature is replaced by a hash of the case alone.
CorpusEntry make_entry(const Case& c, nlohmann::json found_by, std::string signature);

nlohmann::json entry_to_json(const CorpusEntry& e);
/// Parses an entry; *err names the field ("field 'answers': ...").
bool entry_from_json(const nlohmann::json& j, CorpusEntry* out, std::string* err);

/// Reads a corpus file; errors read "<path>:<line>: field '<f>': <problem>".
bool read_entry_file(const std::string& path, CorpusEntry* out, std::string* err);
/// The path of an entry in the corpus at dir: <dir>/<kind>/<signature>.json.
std::string entry_path(const std::string& dir, const CorpusEntry& e);
/// Writes <dir>/<kind>/<signature>.json atomically; returns the path via *path.
bool write_entry(const std::string& dir, const CorpusEntry& e, std::string* path, std::string* err);

/// Every .json file under `path` (a file is returned alone), sorted.
std::vector<std::string> corpus_files(const std::string& path);

/// One recorded value that the current build answers differently.
struct Difference {
  std::string field;  ///< "expected.evenodd" or "answers.<implementation>"
  std::string recorded;
  std::string received;
  /// A built-in's answer in an entry recorded for plugins: shown, never a
  /// failure (a polyaudit upgrade must not fail a user's CI for our reasons)
  bool informative = false;
};

/// Re-runs the oracles and every recorded implementation. An implementation
/// that no longer exists (a plugin not given with --plugin), or a plugin
/// whose contract changed, is a difference; one unavailable on this CPU (the
/// FMA lane without FMA) is skipped. In an entry with plugins' answers only
/// those are required; the built-ins' differences are informative.
std::vector<Difference> replay_entry(const CorpusEntry& e);

}  // namespace polyaudit
