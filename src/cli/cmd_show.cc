// polyaudit show CASE --svg FILE: a picture of a case and the doubles around it.
#include <fmt/format.h>

#include "commands.h"
#include "corpus/finding_input.h"
#include "io/text_file.h"
#include "plugin_flags.h"
#include "report/report.h"
#include "report/svg.h"

namespace polyaudit::cli {

std::function<ExitCode()> setup_show(CLI::App* sub) {
  struct Flags {
    std::string file, svg, impl;
    int half_width = 8;
    int index = 0;
    PluginFlags plugin;
  };
  auto f = std::make_shared<Flags>();
  sub->add_option("file", f->file, "a case file, corpus entry or log")->required();
  sub->add_option("--svg", f->svg, "write the picture to FILE")->required();
  sub->add_option("--impl", f->impl, "ring the doubles this implementation answers wrongly (default: the finding's)");
  sub->add_option("--ulps", f->half_width, "inset half-width in ulps");
  sub->add_option("--record", f->index, "which record of a log (0-based)");
  add_plugin_options(sub, f->plugin, true);
  return [f] {
    if (!load_plugins(f->plugin)) return ExitCode::usage_or_input_error;
    std::vector<RecordedFinding> input;
    std::string err;
    if (!load_findings(f->file, &input)) return ExitCode::usage_or_input_error;
    if (f->index < 0 || std::size_t(f->index) >= input.size() || f->half_width < 1 || f->half_width > 64) {
      fmt::print(stderr, "polyaudit: --record {} / --ulps {}: out of range ({} records; ulps 1..64)\n", f->index,
                 f->half_width, input.size());
      return ExitCode::usage_or_input_error;
    }
    const RecordedFinding& in = input[f->index];
    SvgOptions opt;
    opt.half_width = f->half_width;
    const std::string impl = f->impl.empty() ? in.impl : f->impl;
    if (!impl.empty() && !(opt.impl = find_impl(impl))) {
      fmt::print(stderr, "polyaudit: --impl: no implementation '{}'\n", impl);
      return ExitCode::usage_or_input_error;
    }
    if (!write_file_atomically(f->svg, case_svg(in.value, opt), &err)) {
      fmt::print(stderr, "polyaudit: {}\n", err);
      return ExitCode::internal_error;
    }
    fmt::print("show: wrote {}\n", f->svg);
    return ExitCode::ok;
  };
}

}  // namespace polyaudit::cli
