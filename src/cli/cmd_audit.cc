// polyaudit audit: placeholder until the campaign stage lands.
#include "commands.h"

namespace polyaudit::cli {
std::function<ExitCode()> setup_audit(CLI::App*) {
  return [] { return ExitCode::ok; };
}
}  // namespace polyaudit::cli
