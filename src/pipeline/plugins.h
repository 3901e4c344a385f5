#pragma once
// Users' plugins for every command: read each library's descriptors (in a
// child), settle each function's contract (the descriptor's, overridden by
// the command line), check its signature on trivial cases and register it.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "geom/contract.h"
#include "impl/registry.h"

namespace polyaudit {

/// The command line's say on plugins. A set field overrides every
/// descriptor's convention; kind and scalar are facts of a signature, so a
/// descriptor that contradicts them is an error.
struct PluginRequest {
  std::vector<std::string> specs;  ///< "PATH[:SYMBOL][=NAME]"
  std::optional<Kind> kind;        ///< --test
  std::optional<bool> single;      ///< --scalar: float (true) or double
  std::optional<Policy> policy;
  std::optional<FillRule> fill_rule;
  std::optional<double> t_min, t_max;
  std::optional<bool> t_min_inclusive;
  bool spawn_face = false;  ///< --spawn-face: ray-mesh's spawn signature, for a plugin without a descriptor
  std::optional<std::string> domain;
  int timeout_ms = 1000;
  long memory_mb = 0;  ///< > 0: RLIMIT_AS of each plugin child, in MiB
  std::string server;  ///< the executable that serves plugin calls (this binary)
  /// Probe each function's signature on trivial cases (replay does not: it reports, never refuses)
  bool probe = true;
};

/// This process's executable (/proc/self/exe): the server of plugin calls
/// when the caller is polyaudit itself.
std::string self_executable();

/// "float" -> true, "double" -> false (a plugin's scalar), else nullopt.
std::optional<bool> parse_scalar(std::string_view s);

/// The plugins one run registered, unregistered (last first) when it is
/// destroyed: a program that audits twice registers the same plugin twice
/// without a clash of names, and no run sees another's plugins.
class PluginRegistrations {
 public:
  PluginRegistrations() = default;
  PluginRegistrations(const PluginRegistrations&) = delete;
  PluginRegistrations& operator=(const PluginRegistrations&) = delete;
  ~PluginRegistrations();
  std::vector<const Impl*> impls;  ///< in the order registered
};

/// Registers every function the specs name; false and *err (the spec, the
/// field, the problem) on the first that cannot be audited as asked. The
/// registered implementations are appended to *out; *notices (if given)
/// receives one line per function that fails a trivial case.
bool register_plugins(const PluginRequest& rq, std::vector<const Impl*>* out, std::string* err,
                      std::vector<std::string>* notices = nullptr);

}  // namespace polyaudit
