#pragma once
// The --plugin options, the same on every command that runs implementations
// (audit, fuzz, eval, show, minimize, corpus, replay, grid).
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "pipeline/request.h"

namespace polyaudit::cli {

struct PluginFlags {
  std::vector<std::string> specs;
  std::vector<std::string> commands;  ///< --plugin-exec: process plugins (docs/protocol.md)
  /// Every plugin: the libraries, then the commands as "exec:CMD" specs
  std::vector<std::string> all() const {
    std::vector<std::string> out = specs;
    for (const std::string& c : commands) out.push_back("exec:" + c);
    return out;
  }
  std::string test;  ///< --test, on the commands that are not campaigns (those have their own)
  std::string scalar, policy, fill_rule, t_min, t_max, domain;
  bool t_min_inclusive = false, t_min_exclusive = false, spawn_face = false;
  int timeout_ms = 1000;
  long memory_mb = 0;
};

/// Registers the plugin options on `sub`, with --test for the commands that
/// have none of their own.
void add_plugin_options(CLI::App* sub, PluginFlags& f, bool with_test);

/// The plugin fields of an audit's request from the flags' text; false and
/// *err on a t bound that does not parse, or contradicting t-min flags.
bool plugin_fields(const PluginFlags& f, AuditRequest* a, std::string* err);

/// The request of parsed flags for kind `kind` (--test; none: as each
/// descriptor says); false and *err on a flag that does not parse.
bool make_plugin_request(const PluginFlags& f, std::optional<Kind> kind, PluginRequest* rq, std::string* err);

/// For the commands that are not campaigns: registers the plugins the flags
/// name. On a problem, prints it and returns false (exit 2). `probe`: check
/// each signature on trivial cases (replay does not: it reports, never refuses).
bool load_plugins(const PluginFlags& f, bool probe = true);

}  // namespace polyaudit::cli
