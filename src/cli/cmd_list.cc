// polyaudit list: the implementation table, kinds, policies and lanes.
#include <fmt/format.h>

#include "commands.h"
#include "polyaudit/impl/registry.h"

namespace polyaudit::cli {

std::function<ExitCode()> setup_list(CLI::App* sub) {
  (void)sub;
  return [] {
    fmt::print("{:<38} {:<10} {:<16} {:<8} {}\n", "implementation", "lane", "policy", "fill", "kinds");
    for (const Impl& i : registered_impls()) {
      std::string kinds;
      for (Kind k : i.kinds) {
        if (!kinds.empty()) kinds += ',';
        kinds += name(k);
      }
      fmt::print("{:<38} {:<10} {:<16} {:<8} {}{}\n", i.name, name(i.lane), name(i.policy), name(i.fill_rule), kinds,
                 i.available ? "" : "  (unavailable: no FMA on this CPU)");
    }
    fmt::print("\nkinds:");
    for (Kind k : kAllKinds) fmt::print(" {}", name(k));
    fmt::print("\npolicies:");
    for (Policy p : kAllPolicies) fmt::print(" {}", name(p));
    fmt::print("\nfill rules: evenodd nonzero\nlanes: float double double/fma (FMA {})\n",
               cpu_has_fma() ? "available" : "not available on this CPU");
    return ExitCode::ok;
  };
}

}  // namespace polyaudit::cli
