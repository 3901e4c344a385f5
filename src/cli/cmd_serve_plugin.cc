// polyaudit serve-plugin ARGS...: the child side of plugin isolation (internal).
#include "commands.h"
#include "plugin_host/plugin_host.h"

namespace polyaudit::cli {

std::function<ExitCode()> setup_serve_plugin(CLI::App* sub) {
  auto args = std::make_shared<std::vector<std::string>>();
  sub->add_option("args", *args)->required();
  sub->group("");  // internal: not in the help
  return [args] { return static_cast<ExitCode>(serve_plugin(*args)); };
}

}  // namespace polyaudit::cli
