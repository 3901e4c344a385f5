#pragma once
// Users' implementations through the C ABI of polyaudit/plugin.h, run in an
// isolated child process (a small fork server, restarted after a crash, as
// libFuzzer's -fork does): a crash becomes `crash`, a hang `timeout`.
#include <string>

#include "polyaudit/impl/registry.h"

namespace polyaudit {

/// True for the kinds a plugin signature exists for.
bool plugin_kind_supported(Kind k);

/// An Impl for plugin "PATH:SYMBOL" answering `kind` under the declared convention.
Impl make_plugin_impl(const std::string& spec, Kind kind, Policy policy, FillRule fill);

/// Starts the plugin once and checks that the library and symbol load.
/// On failure *err says what: a missing library, a missing symbol.
bool probe_plugin(const std::string& spec, Kind kind, std::string* err);

/// Makes every Scratch able to run plugins; `server` is the executable that
/// serves plugin calls (`<server> serve-plugin ...`), normally this binary.
void enable_plugins(const std::string& server, int timeout_ms);

/// The child's side: load the plugin and answer requests on stdin/stdout
/// until stdin closes. Returns the process exit status.
int serve_plugin(const std::string& spec, Kind kind);

}  // namespace polyaudit
