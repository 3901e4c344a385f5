// polyaudit list: the implementation table, kinds, policies and lanes; with
// --plugin, each entry of the plugins with the conventions it is audited under.
#include <fmt/format.h>

#include "commands.h"
#include "impl/registry.h"
#include "plugin_flags.h"

namespace polyaudit::cli {
namespace {

/// A plugin's conventions beyond the table's columns: t range, domain, entry.
std::string plugin_conventions(const Impl& i) {
  if (i.plugin.empty()) return "";
  std::string out;
  if (is_ray_kind(i.kinds.front())) out += "  " + describe(i.t_range);
  if (!i.domain.everything()) out += "  domain " + i.domain.text;
  return out + fmt::format("  ({}:{})", i.plugin, i.plugin_entry);
}

}  // namespace

std::function<ExitCode()> setup_list(CLI::App* sub) {
  auto plugin = std::make_shared<PluginFlags>();
  add_plugin_options(sub, *plugin, true);
  return [plugin] {
    // Listing describes; it never refuses a plugin on its answers
    if (!load_plugins(*plugin, false)) return ExitCode::usage_or_input_error;
    fmt::print("{:<38} {:<10} {:<16} {:<8} {}\n", "implementation", "lane", "policy", "fill", "kinds");
    for (const Impl& i : registered_impls()) {
      if (!plugin->all().empty() && i.plugin.empty()) continue;
      std::string kinds;
      for (Kind k : i.kinds) {
        if (!kinds.empty()) kinds += ',';
        kinds += name(k);
      }
      fmt::print("{:<38} {:<10} {:<16} {:<8} {}{}{}\n", i.name, name(i.lane), name(i.policy), name(i.fill_rule), kinds,
                 plugin_conventions(i), i.available ? "" : "  (unavailable: no FMA on this CPU)");
    }
    if (!plugin->all().empty()) return ExitCode::ok;
    fmt::print("\nkinds:");
    for (Kind k : all_kinds()) fmt::print(" {}", name(k));
    fmt::print("\npolicies:");
    for (Policy p : kAllPolicies) fmt::print(" {}", name(p));
    fmt::print("\nfill rules: evenodd nonzero\nlanes: float double double/fma (FMA {})\n",
               cpu_has_fma() ? "available" : "not available on this CPU");
    return ExitCode::ok;
  };
}

}  // namespace polyaudit::cli
