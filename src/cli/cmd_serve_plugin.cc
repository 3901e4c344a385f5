// polyaudit serve-plugin ARGS...: the child side of plugin isolation (internal).
#include "commands.h"
#include "plugin_host/plugin_host.h"

namespace polyaudit::cli {

std::function<ExitCode()> setup_serve_plugin(CLI::App* sub) {
  // Every argument verbatim: a process plugin's command (after "--") may hold options of its own
  sub->prefix_command();
  sub->group("");  // internal: not in the help
  return [sub] { return static_cast<ExitCode>(serve_plugin(sub->remaining())); };
}

}  // namespace polyaudit::cli
