// polyaudit minimize FILE: shrink findings to readable witnesses.
#include <fmt/format.h>

#include "cases/case_json.h"
#include "check/domain.h"
#include "commands.h"
#include "corpus/finding_input.h"
#include "minimize/minimize.h"
#include "plugin_flags.h"

namespace polyaudit::cli {

std::function<ExitCode()> setup_minimize(CLI::App* sub) {
  struct Flags {
    std::string file, impl;
    double seconds = 2;
    double max_ulps = 8, max_t_ulps = 8;
    PluginFlags plugin;
  };
  auto f = std::make_shared<Flags>();
  sub->add_option("file", f->file, "a case file, a JSONL log or a JSON report")->required();
  sub->add_option("--impl", f->impl, "implementation to minimize against (default: the record's)");
  sub->add_option("--minimize-seconds", f->seconds, "bound per finding");
  sub->add_option("--max-ulps", f->max_ulps, "barycentric-error threshold in ulps");
  sub->add_option("--max-t-ulps", f->max_t_ulps, "t-error threshold in ulps of the exact t");
  add_plugin_options(sub, f->plugin, true);
  return [f] {
    if (!load_plugins(f->plugin)) return ExitCode::usage_or_input_error;
    std::vector<RecordedFinding> input;
    std::string err;
    if (!load_findings(f->file, &input)) return ExitCode::usage_or_input_error;
    MinimizeOptions opt;
    opt.seconds = f->seconds;
    opt.compare.max_ulps = f->max_ulps;
    opt.compare.max_t_ulps = f->max_t_ulps;
    ExitCode rc = ExitCode::ok;
    Scratch s;  // one plugin child for every finding
    for (const RecordedFinding& in : input) {
      const std::string impl_name = f->impl.empty() ? in.impl : f->impl;
      const Impl* impl = find_impl(impl_name);
      if (!impl || !in_contract(*impl, in.value)) {
        fmt::print(stderr, "polyaudit: {}: {} (use --impl NAME; see `polyaudit list`)\n", in.where,
                   impl_name.empty()
                       ? "no implementation named"
                       : "no implementation '" + impl_name + "' for this case (its kind, domain or scalar)");
        return ExitCode::usage_or_input_error;
      }
      Truth t;
      const Mismatches target = in.classes ? in.classes : judge_case(*impl, in.value, opt.compare, s, &t);
      if (!target) {
        fmt::print("{}: {} shows no mismatch on this case\n", in.where, impl->name);
        continue;
      }
      fmt::print("{}: {} {}\n", in.where, impl->name, fmt::join(mismatch_names(target), ","));
      const Minimized m = minimize(
          *impl, in.value, target, opt,
          [](const MinimizeStep& st) {
            fmt::print("minimize: {} vertices={} bits={}\n", st.pass, st.vertices, st.bits);
          },
          &s);
      if (!m.verified) {
        fmt::print(stderr, "polyaudit: INTERNAL ERROR: the second oracle disagrees on the minimized case\n");
        rc = ExitCode::internal_error;
        continue;
      }
      fmt::print("minimized: {} ({} evaluations) {}\n", fmt::join(mismatch_names(m.classes), ","), m.evaluations,
                 case_to_json(m.value).dump());
      fmt::print("exact: {}\n", truth_to_json(m.truth, impl->fill_rule).dump());
    }
    return rc;  // a minimized witness is the command succeeding: exit 0
  };
}

}  // namespace polyaudit::cli
