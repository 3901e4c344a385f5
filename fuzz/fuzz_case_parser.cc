// libFuzzer target: hostile input to the case reader, the JSONL reader and the
// corpus-entry reader. Any bytes must give a case or a clear error, never a crash.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "polyaudit/cases/case_json.h"
#include "polyaudit/corpus/corpus.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<polyaudit::LocatedCase> cases;
  std::string err;
  const bool ok = polyaudit::parse_case_text(text, "fuzz", &cases, &err);
  if (!ok && err.empty()) std::abort();  // a failure always says why
  if (!ok && err.rfind("fuzz:", 0) != 0) std::abort();  // and names the file
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_discarded()) {
    polyaudit::CorpusEntry e;
    polyaudit::entry_from_json(j, &e, &err);
  }
  return 0;
}
