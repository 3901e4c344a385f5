#pragma once
// Users' implementations through the C ABI of polyaudit/plugin.h, run in
// isolated child processes (a small fork server, restarted after a crash, as
// libFuzzer's -fork does): a crash becomes `crash`, a hang `timeout`.
// polyaudit itself never loads a plugin library: even its descriptors are
// read by a child.
#include <atomic>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "impl/registry.h"

namespace polyaudit {

/// The longest plugin name.
inline constexpr std::size_t kMaxPluginName = 64;
/// True for a plugin's name (=NAME, a descriptor's `name`, a symbol): 1 to 64
/// of [A-Za-z0-9._+-]. Names reach reports, HTML, SVG, XML and terminals.
bool valid_plugin_name(std::string_view n);
/// s with control characters, bytes above 0x7e and backslashes as \xNN: safe on a terminal.
std::string printable(std::string_view s);

/// A `--plugin PATH[:SYMBOL][=NAME]` argument.
struct PluginSpec {
  std::string path;    ///< the shared library (a process plugin: its command line, as given)
  std::string symbol;  ///< empty: every entry of its `polyaudit_plugins` table
  std::string name;    ///< empty: the descriptor's name, else the symbol
  /// A process plugin ("exec:CMD ARGS...", --plugin-exec): the command's argv, split at
  /// blanks outside quotes (docs/protocol.md); empty for a library
  std::vector<std::string> command;
};
/// The prefix of a process plugin's spec: "exec:CMD ARGS..." (what --plugin-exec CMD adds).
inline constexpr std::string_view kExecPrefix = "exec:";
/// Parses a --plugin argument (or "exec:CMD"); false and *err when PATH,
/// NAME or the command is malformed.
bool parse_plugin_spec(const std::string& text, PluginSpec* out, std::string* err);

/// What a library says about one of its functions: a descriptor's fields as
/// declared (empty or nullopt: not declared, or no descriptor at all).
struct PluginEntry {
  std::string path;
  std::string entry;                 ///< the symbol, or "polyaudit_plugins[K]" (a process plugin's: the name it gave)
  std::vector<std::string> command;  ///< a process plugin's argv (PluginSpec::command)
  bool has_descriptor = false;
  int abi_version = 0;
  std::string name, kind, scalar, policy, fill_rule, domain;
  std::optional<double> t_min, t_max;
  bool t_min_inclusive = false;
  bool spawn_face = false;  ///< ray-mesh's spawn signature (ABI version 3)
};

/// Reads the entries of a plugin in a child process (a missing library or
/// symbol, a bad table: false and *err).
bool describe_plugin(const PluginSpec& spec, std::vector<PluginEntry>* out, std::string* err);

/// The contract an entry is audited under, after the command line's overrides.
struct PluginContract {
  Kind kind = Kind::point_in_polygon;
  bool single = false;  ///< the float signature
  Policy policy = Policy::closed;
  FillRule fill_rule = FillRule::evenodd;
  RayRange t_range;
  bool spawn_face = false;  ///< ray-mesh: the spawn signature, told a spawn case's face
  Domain domain;
};

/// An Impl named "plugin:NAME" answering through `entry` under `contract`.
Impl make_plugin_impl(const PluginEntry& entry, const std::string& name, const PluginContract& contract);

/// What the signature probe found on a few trivial cases of the Impl's kind
/// (a ray's hit inside its declared t range).
struct SignatureCheck {
  /// Proof of a wrong ABI: an answer outside the kind's answer set, or a
  /// crash or hang on every trivial case. Empty: the function can be audited.
  std::string refusal;
  /// A valid but wrong answer on a trivial case: a finding, not a refusal.
  std::string trivial_failure;
};
/// Checks the signature, not the code: only what proves a wrong ABI refuses.
SignatureCheck check_signature(const Impl& impl);

/// Set when polyaudit itself could not run a plugin call (out of descriptors
/// or processes): the campaign stops, and the run ends with an internal error
/// saying so (plugin_host_failure()), never with invented plugin crashes.
const std::atomic<bool>& plugin_host_failed();
std::string plugin_host_failure();

/// Makes every Scratch able to run plugins. `server` is the executable that
/// serves plugin calls (`<server> serve-plugin ...`, normally this binary);
/// memory_mb > 0 limits each child's address space (RLIMIT_AS).
void enable_plugins(const std::string& server, int timeout_ms, long memory_mb);

/// The child's side (`serve-plugin describe PATH SYMBOL` or `serve-plugin
/// serve PATH ENTRY KIND SCALAR MEMORY_MB`). Returns the exit status.
int serve_plugin(const std::vector<std::string>& args);

/// The calls per second of a plugin's function alone on `cases` (one kind),
/// for about `seconds`: its child in the loop mode (docs/protocol.md), which
/// decodes every case first and then calls the function without the wire.
/// make bench sets it against the audit's rate. nullopt and *err if it fails.
std::optional<double> plugin_alone_rate(const Impl& impl, const std::vector<Case>& cases, double seconds,
                                        std::string* err);
/// The cases per second that a plugin's child answers over the protocol, the
/// same `cases` asked in batches again and again for about `seconds`: the
/// wire's and the adapter's cost next to plugin_alone_rate, without the
/// campaign's (generators, oracles, judge).
std::optional<double> plugin_served_rate(const Impl& impl, const std::vector<Case>& cases, double seconds,
                                         std::string* err);

}  // namespace polyaudit
