#include "corpus/maintain.h"

#include <filesystem>

#include <fmt/format.h>

#include "cases/case_json.h"
#include "check/judge.h"
#include "generate/byte_decoder.h"
#include "io/text_file.h"
#include "minimize/minimize.h"
#include "oracle/oracle.h"
#include "report/report.h"

namespace polyaudit {
namespace {

namespace fs = std::filesystem;

/// The fuzz target a kind's seeds belong to: fuzz_point_in_polygon, ...
std::string fuzz_target(Kind k) {
  std::string target(name(k));
  for (char& c : target)
    if (c == '-') c = '_';
  return "fuzz_" + target;
}

}  // namespace

CorpusStatus entry_for_finding(const RecordedFinding& in, const EntryOptions& opt, CorpusEntry* out, std::string* err) {
  if (in.impl.empty()) {
    *out = make_entry(in.value, nlohmann::json::object(), "");
    return CorpusStatus::ok;
  }
  const Impl* impl = find_impl(in.impl);
  if (!impl || !applies(*impl, in.value.kind)) {
    *err = fmt::format("{}: field 'implementation': no implementation '{}' for kind '{}'{}", in.where, in.impl,
                       name(in.value.kind), in.impl.rfind("plugin:", 0) == 0 ? " (give the plugin with --plugin)" : "");
    return CorpusStatus::input_error;
  }
  Finding f;
  f.value = in.value;
  Scratch s;
  MinimizeOptions mo;
  mo.seconds = opt.minimize_seconds;
  f.classes = in.classes ? in.classes : judge_case(*impl, in.value, mo.compare, s, &f.truth);
  if (opt.minimize && f.classes) {
    const Minimized m = minimize(*impl, in.value, f.classes, mo, nullptr, &s);
    if (!m.verified) {
      *err = fmt::format("{}: the second oracle disagrees on the minimized case (internal error)", in.where);
      return CorpusStatus::input_error;
    }
    f.value = m.value, f.truth = m.truth, f.minimized = true;
  } else {
    f.truth = cgal_truth(f.value);
  }
  const nlohmann::json found_by{{"implementation", impl->name},
                                {"classes", mismatch_names(f.classes)},
                                {"token", in.token},
                                {"minimized", f.minimized}};
  *out = make_entry(f.value, found_by, finding_signature(f, Target{impl, in.value.kind}));
  return CorpusStatus::ok;
}

CorpusStatus add_findings(const std::string& dir, const std::vector<std::string>& files, const EntryOptions& opt,
                          AddResult* out, std::vector<std::string>* notices, std::string* err) {
  for (const std::string& file : files) {
    std::vector<RecordedFinding> input;
    std::string notice;
    if (!read_findings(file, &input, &notice, err, opt.from_reports)) return CorpusStatus::input_error;
    if (!notice.empty()) notices->push_back(notice);
    for (const RecordedFinding& in : input) {
      CorpusEntry e;
      if (const CorpusStatus st = entry_for_finding(in, opt, &e, err); st != CorpusStatus::ok) return st;
      if (fs::exists(entry_path(dir, e))) {
        ++out->known;
        continue;
      }
      std::string written;
      if (!write_entry(dir, e, &written, err)) return CorpusStatus::write_error;
      out->added.push_back(written);
    }
  }
  return CorpusStatus::ok;
}

CorpusStatus update_corpus(const std::string& dir, std::vector<UpdatedEntry>* out, std::size_t* files,
                           std::string* err) {
  const std::vector<std::string> paths = corpus_files(dir);
  *files = paths.size();
  for (const std::string& path : paths) {
    CorpusEntry e;
    if (!read_entry_file(path, &e, err)) return CorpusStatus::input_error;
    std::vector<Difference> diff = replay_entry(e);
    if (diff.empty()) continue;
    // Re-recording without a recorded plugin would drop its answers silently
    for (auto it = e.answers.begin(); it != e.answers.end(); ++it)
      if (!find_impl(it.key())) {
        *err = fmt::format("{}: field 'answers.{}': no such implementation{}; nothing was re-recorded from here on",
                           path, it.key(), it.key().rfind("plugin:", 0) == 0 ? " (give the plugin with --plugin)" : "");
        return CorpusStatus::input_error;
      }
    e.expected = record_expected(e.value);
    record_answers(e.value, &e.answers, &e.contracts);
    if (!write_file_atomically(path, entry_to_json(e).dump(1) + "\n", err)) return CorpusStatus::write_error;
    out->push_back({path, std::move(diff)});
  }
  return CorpusStatus::ok;
}

CorpusStatus write_fuzz_seeds(const std::string& dir, const std::string& out_dir, int* written, std::string* err) {
  const fs::path parser_dir = fs::path(out_dir) / "fuzz_case_parser";
  for (const std::string& path : corpus_files(dir)) {
    CorpusEntry e;
    if (!read_entry_file(path, &e, err)) return CorpusStatus::input_error;
    const fs::path kind_dir = fs::path(out_dir) / fuzz_target(e.value.kind);
    std::error_code ec;
    fs::create_directories(kind_dir, ec);
    fs::create_directories(parser_dir, ec);
    if (!write_file_atomically((parser_dir / e.signature).string(), case_to_json(e.value).dump(), err))
      return CorpusStatus::write_error;
    // The kind's target takes one case: a cells case gives one seed per cell
    const std::size_t seeds = is_cells_case(e.value) ? e.value.cells.size() : 1;
    for (std::size_t k = 0; k < seeds; ++k) {
      const auto bytes = encode_case(is_cells_case(e.value) ? cell_case(e.value, k) : e.value);
      const std::string file = is_cells_case(e.value) ? fmt::format("{}-cell{}", e.signature, k) : e.signature;
      if (!write_file_atomically((kind_dir / file).string(), std::string(bytes.begin(), bytes.end()), err))
        return CorpusStatus::write_error;
    }
    ++*written;
  }
  return CorpusStatus::ok;
}

}  // namespace polyaudit
