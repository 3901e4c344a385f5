// polyaudit eval FILE...: the exact truth of each case, from both oracles,
// and the answer of every built-in implementation that applies to it.
#include <fmt/format.h>

#include "commands.h"
#include "plugin_flags.h"
#include "polyaudit/cases/case_json.h"
#include "polyaudit/cases/hexfloat.h"
#include "polyaudit/check/domain.h"
#include "polyaudit/impl/registry.h"
#include "polyaudit/oracle/oracle.h"

namespace polyaudit::cli {
namespace {

std::string answer_text(const Impl& impl, Kind kind, const ImplAnswer& a) {
  if (is_point_kind(kind)) return std::string(name(a.side));
  if (is_ray_kind(kind)) {
    if (a.ray.hit == Hit::miss) return "miss";
    return fmt::format("{} t={} ({})", name(a.ray.hit), hexfloat(a.ray.t), decimal17(a.ray.t));
  }
  (void)impl;
  if (a.bary.degenerate) return "degenerate";
  return fmt::format("lambda=[{}, {}, {}]", hexfloat(a.bary.lambda[0]), hexfloat(a.bary.lambda[1]),
                     hexfloat(a.bary.lambda[2]));
}

}  // namespace

std::function<ExitCode()> setup_eval(CLI::App* sub) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto plugin = std::make_shared<PluginFlags>();
  sub->add_option("files", *files, "case files (JSON or JSON Lines)")->required();
  add_plugin_options(sub, *plugin, true);
  return [files, plugin] {
    if (!load_plugins(*plugin)) return ExitCode::usage_or_input_error;
    ExitCode rc = ExitCode::ok;
    Scratch scratch;
    for (const std::string& path : *files) {
      std::vector<LocatedCase> cases;
      std::string err;
      if (!read_case_file(path, &cases, &err)) {
        fmt::print(stderr, "polyaudit: {}\n", err);
        return ExitCode::usage_or_input_error;
      }
      for (const LocatedCase& lc : cases) {
        const Truth truth = cgal_truth(lc.value);
        const Truth second = gmp_truth(lc.value);
        fmt::print("{}:{}: {}\n", path, lc.line, case_to_json(lc.value).dump());
        for (FillRule rule : {FillRule::evenodd, FillRule::nonzero})
          fmt::print("  exact ({}): {}\n", name(rule), truth_to_json(truth, rule).dump());
        const std::string diff = truth_difference(truth, second);
        if (!diff.empty() || !truth.internal_error.empty()) {
          fmt::print(stderr, "polyaudit: ORACLE DISAGREEMENT at {}:{}: {}{}\n", path, lc.line, diff,
                     truth.internal_error);
          rc = ExitCode::internal_error;
        }
        for (const Impl& impl : registered_impls())
          if (impl.available && in_contract(impl, lc.value))
            fmt::print("  {:<38} {}\n", impl.name, answer_text(impl, lc.value.kind, run_impl(impl, lc.value, scratch)));
      }
    }
    return rc;
  };
}

}  // namespace polyaudit::cli
