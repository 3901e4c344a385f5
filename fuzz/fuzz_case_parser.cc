// libFuzzer target: hostile input to the case reader, the JSONL reader and the
// corpus-entry reader. Any bytes must give a case or a clear error, never a crash.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "cases/case_json.h"
#include "corpus/corpus.h"
#include "kinds/builtin.h"
#include "report/jsonl.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  polyaudit::register_builtin_kinds();
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<polyaudit::LocatedCase> cases;
  std::string err;
  const bool ok = polyaudit::parse_case_text(text, "fuzz", &cases, &err);
  if (!ok && err.empty()) std::abort();                 // a failure always says why
  if (!ok && err.rfind("fuzz:", 0) != 0) std::abort();  // and names the file
  // The log reader: whole records, then at most one partial line, within the text
  polyaudit::JsonRecords log;
  if (polyaudit::parse_jsonl(text, "fuzz", &log, &err)) {
    if (log.complete_bytes + log.partial_bytes > size) std::abort();
    for (std::size_t r = 1; r < log.records.size(); ++r)
      if (log.records[r].line <= log.records[r - 1].line) std::abort();
  } else if (err.rfind("fuzz:", 0) != 0) {
    std::abort();
  }
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_discarded()) {
    polyaudit::CorpusEntry e;
    polyaudit::entry_from_json(j, &e, &err);
  }
  return 0;
}
