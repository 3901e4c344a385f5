#pragma once
// The subcommand table. Only src/cli prints or exits.
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "corpus/finding_input.h"

namespace polyaudit::cli {

/// The process exit status, the only one main() returns.
enum class ExitCode : int { ok = 0, mismatches_found = 1, usage_or_input_error = 2, internal_error = 3 };

/// A subcommand: registers its options on `sub`, returns the function to run.
struct Command {
  const char* name;
  const char* help;
  std::function<std::function<ExitCode()>(CLI::App* sub)> setup;
};

std::function<ExitCode()> setup_list(CLI::App* sub);
std::function<ExitCode()> setup_eval(CLI::App* sub);
std::function<ExitCode()> setup_audit(CLI::App* sub);
std::function<ExitCode()> setup_fuzz(CLI::App* sub);
std::function<ExitCode()> setup_minimize(CLI::App* sub);
std::function<ExitCode()> setup_corpus(CLI::App* sub);
std::function<ExitCode()> setup_replay(CLI::App* sub);
std::function<ExitCode()> setup_show(CLI::App* sub);
std::function<ExitCode()> setup_serve_plugin(CLI::App* sub);
std::function<ExitCode()> setup_grid(CLI::App* sub);
std::function<ExitCode()> setup_merge(CLI::App* sub);

/// Reads the findings of a file for a command, printing its error or its
/// notice (a dropped partial line) on stderr; false on bad input.
bool load_findings(const std::string& path, std::vector<RecordedFinding>* out);

/// The whole command line: what main() runs (and a custom audit binary too).
int run(int argc, char** argv);

}  // namespace polyaudit::cli
