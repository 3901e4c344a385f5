#include "plugin_flags.h"

#include <fmt/format.h>

#include "campaign_cli.h"
#include "cases/hexfloat.h"

namespace polyaudit::cli {
namespace {

/// A flag's text as the parsed value, or nullopt when the flag was not given.
template <class T, class Parse>
bool parse_flag(const std::string& text, const char* flag, Parse parse, std::optional<T>* out, std::string* err) {
  if (text.empty()) return true;
  *out = parse(text);
  if (!*out) *err = fmt::format("{}: cannot read '{}'", flag, text);
  return err->empty();
}

std::optional<double> number(const std::string& s) {
  if (s == "inf") return INFINITY;
  double v = 0;
  std::string why;
  return parse_double(s, &v, &why) ? std::optional(v) : std::nullopt;
}

}  // namespace

void add_plugin_options(CLI::App* sub, PluginFlags& f, bool with_test) {
  sub->add_option("--plugin", f.specs,
                  "audit your own function: PATH.so[:SYMBOL][=NAME] (no SYMBOL: every entry of the library's "
                  "polyaudit_plugins table; repeatable)")
      ->allow_extra_args(false);  // one value per --plugin: a positional after it is not a plugin
  sub->add_option("--plugin-exec", f.commands,
                  "audit code in any language: a command (\"python3 mine.py\") that speaks polyaudit's process "
                  "protocol (docs/protocol.md; adapters in bindings/); every entry it describes; repeatable")
      ->allow_extra_args(false);
  if (with_test) sub->add_option("--test", f.test, "the kind of a plugin without a descriptor");
  sub->add_option("--scalar", f.scalar, "a plugin's signature without a descriptor: double (default) or float");
  sub->add_option("--policy", f.policy,
                  "a plugin's boundary convention (overrides its descriptor): closed, open, half-open, "
                  "reports-boundary, any; ray-box also conservative (false hits allowed, counted as cost)");
  sub->add_option("--fill-rule", f.fill_rule,
                  "a plugin's fill rule (point-in-polygon, ray-polygon; overrides its descriptor): evenodd, nonzero");
  sub->add_option("--t-min", f.t_min, "a ray plugin's smallest t (overrides its descriptor; default 0)");
  sub->add_flag("--t-min-inclusive", f.t_min_inclusive, "a ray plugin counts t = t-min as a hit");
  sub->add_flag("--t-min-exclusive", f.t_min_exclusive, "a ray plugin rejects t = t-min (the default)");
  sub->add_option("--t-max", f.t_max, "a ray plugin's largest t (overrides its descriptor; default inf)");
  sub->add_flag("--spawn-face", f.spawn_face,
                "a ray-mesh plugin without a descriptor has the spawn signature: it is told the face a secondary ray "
                "leaves (plugin.h)");
  sub->add_option("--domain", f.domain,
                  "the inputs a plugin is documented for, e.g. simple,finite,magnitude=2^-60..2^60 (any: every "
                  "input; overrides its descriptor)");
  sub->add_option("--timeout-ms", f.timeout_ms, "a plugin call slower than this is a `timeout`");
  sub->add_option("--plugin-memory", f.memory_mb,
                  "limit each plugin child's address space to MB MiB (RLIMIT_AS); going over it is a crash");
}

bool plugin_fields(const PluginFlags& f, AuditRequest* a, std::string* err) {
  a->plugins = f.all();
  a->scalar = f.scalar, a->policy = f.policy, a->fill_rule = f.fill_rule, a->domain = f.domain;
  a->timeout_ms = f.timeout_ms;
  a->spawn_face = f.spawn_face;
  a->plugin_memory_mb = f.memory_mb;
  if (f.t_min_inclusive && f.t_min_exclusive) *err = "--t-min-inclusive and --t-min-exclusive contradict";
  if (f.t_min_inclusive || f.t_min_exclusive) a->t_min_inclusive = f.t_min_inclusive;
  return err->empty() && parse_flag(f.t_min, "--t-min", number, &a->t_min, err) &&
         parse_flag(f.t_max, "--t-max", number, &a->t_max, err);
}

bool make_plugin_request(const PluginFlags& f, std::optional<Kind> kind, PluginRequest* rq, std::string* err) {
  AuditRequest a;
  return plugin_fields(f, &a, err) && plugin_request_of(a, kind, FieldNames::flags, rq, err);
}

bool load_plugins(const PluginFlags& f, bool probe) {
  PluginRequest rq;
  std::string err;
  std::optional<Kind> kind;
  if (!f.test.empty() && !(kind = parse_kind(f.test))) err = fmt::format("--test: unknown kind '{}'", f.test);
  std::vector<const Impl*> loaded;
  std::vector<std::string> notices;
  if (err.empty() && make_plugin_request(f, kind, &rq, &err)) {
    rq.probe = probe;
    register_plugins(rq, &loaded, &err, &notices);
  }
  for (const std::string& n : notices) fmt::print(stderr, "polyaudit: {}\n", n);
  if (!err.empty()) {
    fmt::print(stderr, "polyaudit: {}\n", err);
    return false;
  }
  return true;
}

}  // namespace polyaudit::cli
