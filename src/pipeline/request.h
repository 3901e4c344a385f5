#pragma once
// An audit as users ask for it, turned into the run: the command line's
// flags and the C++ API's AuditRequest (<polyaudit/audit.h>) hold the same
// fields, and this one conversion checks and reads them for both, so that
// `polyaudit audit` and polyaudit::audit() refuse and mean the same things.
#include <optional>
#include <string>

#include "pipeline/run.h"
#include "polyaudit/audit.h"

namespace polyaudit {

/// How an error names a field: as the command line's flag (`--policy`) or
/// as the API's member (`AuditRequest::policy`).
enum class FieldNames { flags, members };

/// The plugin part of a request: the specs, and the conventions that
/// override their descriptors (refused without a plugin to describe), for
/// kind `kind` (none: as each descriptor says). The executable that serves
/// plugin calls is a.executable, or this process's when it is empty.
bool plugin_request_of(const AuditRequest& a, std::optional<Kind> kind, FieldNames names, PluginRequest* rq,
                       std::string* err);

/// The whole run of `a`; false and *err naming the first wrong field. The
/// caller sets what only it knows: a stop flag, a checkpoint, whether a
/// baseline's seed and case count stand in for ones not given.
bool run_request_of(const AuditRequest& a, FieldNames names, RunRequest* rq, std::string* err);

}  // namespace polyaudit
