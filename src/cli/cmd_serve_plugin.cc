// polyaudit serve-plugin SPEC KIND: the child side of plugin isolation (internal).
#include "commands.h"
#include "polyaudit/plugin_host/plugin_host.h"

namespace polyaudit::cli {

std::function<ExitCode()> setup_serve_plugin(CLI::App* sub) {
  auto spec = std::make_shared<std::string>();
  auto kind = std::make_shared<std::string>();
  sub->add_option("spec", *spec)->required();
  sub->add_option("kind", *kind)->required();
  sub->group("");  // internal: not in the help
  return [spec, kind] {
    const auto k = parse_kind(*kind);
    if (!k) return ExitCode::usage_or_input_error;
    return static_cast<ExitCode>(serve_plugin(*spec, *k));
  };
}

}  // namespace polyaudit::cli
