#include "pipeline/plugins.h"

#include <unistd.h>

#include <cmath>

#include <fmt/format.h>

#include "plugin_host/plugin_host.h"

namespace polyaudit {
namespace {

/// A declared value against the command line's: the command line wins for
/// conventions; *err when the declared text does not parse.
template <class T, class Parse>
bool settle(const std::optional<T>& flag, const std::string& declared, T fallback, Parse parse, const char* field,
            T* out, std::string* err) {
  if (flag) return *out = *flag, true;
  if (declared.empty()) return *out = fallback, true;
  const auto v = parse(declared);
  if (!v) {
    *err = fmt::format("descriptor field '{}': unknown value '{}'", field, printable(declared));
    return false;
  }
  *out = *v;
  return true;
}

/// Kind and scalar: the descriptor's facts, which --test and --scalar may only repeat.
bool settle_signature(const PluginRequest& rq, const PluginEntry& e, PluginContract* c, std::string* err) {
  std::optional<Kind> kind;
  if (!e.kind.empty() && !(kind = parse_kind(e.kind)))
    return *err = fmt::format("descriptor field 'kind': unknown kind '{}'", printable(e.kind)), false;
  if (kind && rq.kind && *kind != *rq.kind)
    return *err = fmt::format("its descriptor says kind '{}', --test says '{}'", e.kind, name(*rq.kind)), false;
  if (!kind && !(kind = rq.kind)) return *err = "no descriptor gives its kind: say it with --test KIND", false;
  c->kind = *kind;
  std::optional<bool> single;
  if (!e.scalar.empty() && !(single = parse_scalar(e.scalar)))
    return *err = fmt::format("descriptor field 'scalar': expected float or double, got '{}'", printable(e.scalar)),
           false;
  if (single && rq.single && *single != *rq.single)
    return *err = fmt::format("its descriptor says scalar '{}', --scalar says '{}'", e.scalar,
                              *rq.single ? "float" : "double"),
           false;
  c->single = single.value_or(rq.single.value_or(false));
  c->spawn_face = e.spawn_face || rq.spawn_face;
  if (c->spawn_face && c->kind != Kind::ray_mesh)
    return *err = fmt::format("the spawn signature (spawn_face) is ray-mesh's, not '{}'", name(c->kind)), false;
  return true;
}

/// The t range: a descriptor's t_max of 0 means no upper bound.
bool settle_t_range(const PluginRequest& rq, const PluginEntry& e, PluginContract* c, std::string* err) {
  const bool declared = e.has_descriptor && (e.t_min.value_or(0) != 0 || e.t_max.value_or(0) != 0 || e.t_min_inclusive);
  const bool flagged = rq.t_min || rq.t_max || rq.t_min_inclusive;
  if ((declared || flagged) && !is_ray_kind(c->kind))
    return *err = fmt::format("a t range applies to ray kinds only, not to '{}'", name(c->kind)), false;
  RayRange& r = c->t_range;
  r.min = rq.t_min.value_or(e.t_min.value_or(0));
  const double max = rq.t_max.value_or(e.t_max.value_or(0));
  r.max = max == 0 && !rq.t_max ? INFINITY : max;
  r.min_inclusive = rq.t_min_inclusive.value_or(e.t_min_inclusive);
  if (!std::isfinite(r.min) || r.min < 0)
    return *err = fmt::format("t_min must be finite and >= 0, got {}", r.min), false;
  if (std::isnan(r.max) || r.max <= r.min)
    return *err = fmt::format("t_max must be above t_min ({}), got {}", r.min, r.max), false;
  return true;
}

/// The whole contract of one entry.
bool settle_contract(const PluginRequest& rq, const PluginEntry& e, PluginContract* c, std::string* err) {
  if (e.has_descriptor && e.abi_version != 2 && e.abi_version != 3)
    return *err = fmt::format("descriptor field 'abi_version': this polyaudit reads versions 2 and 3, got {}",
                              e.abi_version),
           false;
  if (!settle_signature(rq, e, c, err) ||
      !settle(rq.policy, e.policy, Policy::closed, parse_policy, "policy", &c->policy, err) ||
      !settle(rq.fill_rule, e.fill_rule, FillRule::evenodd, parse_fill_rule, "fill_rule", &c->fill_rule, err) ||
      !settle_t_range(rq, e, c, err))
    return false;
  if ((rq.fill_rule || !e.fill_rule.empty()) && !uses_fill_rule(c->kind))
    return *err = fmt::format("a fill rule applies to point-in-polygon and ray-polygon, not to '{}'", name(c->kind)),
           false;
  // The kind's row says which policies its answers are judged under
  const PolicySet judged = kind_row(c->kind).policies;
  if (!(judged & policy_bit(c->policy))) {
    std::string allowed;
    for (Policy p : kAllPolicies)
      if (judged & policy_bit(p)) allowed += fmt::format("{}{}", allowed.empty() ? "" : ", ", name(p));
    return *err = fmt::format("policy '{}' is not judged for '{}': say {}", name(c->policy), name(c->kind), allowed),
           false;
  }
  std::string why;
  const auto domain = parse_domain(rq.domain.value_or(e.domain), &why);
  if (!domain) return *err = printable(why), false;
  c->domain = *domain;
  return true;
}

/// The entry's name: =NAME, else the descriptor's, else its symbol.
std::string entry_name(const PluginSpec& spec, const PluginEntry& e) {
  if (!spec.name.empty()) return spec.name;
  return e.name.empty() ? e.entry : e.name;
}

}  // namespace

std::string self_executable() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  return n > 0 ? std::string(buf, std::size_t(n)) : std::string("polyaudit");
}

std::optional<bool> parse_scalar(std::string_view s) {
  if (s == "float") return true;
  if (s == "double") return false;
  return std::nullopt;
}

PluginRegistrations::~PluginRegistrations() {
  for (auto it = impls.rbegin(); it != impls.rend(); ++it) unregister_implementation(**it);
}

bool register_plugins(const PluginRequest& rq, std::vector<const Impl*>* out, std::string* err,
                      std::vector<std::string>* notices) {
  if (rq.specs.empty()) return true;
  if (rq.timeout_ms <= 0) return *err = "--timeout-ms must be positive", false;
  if (rq.memory_mb < 0) return *err = "--plugin-memory must be positive", false;
  enable_plugins(rq.server, rq.timeout_ms, rq.memory_mb);
  for (const std::string& spec_text : rq.specs) {
    // How the user gave it, for its errors: --plugin PATH..., or --plugin-exec 'CMD' (a process plugin)
    const std::string flag = spec_text.rfind(kExecPrefix, 0) == 0
                                 ? fmt::format("--plugin-exec '{}'", spec_text.substr(kExecPrefix.size()))
                                 : "--plugin " + spec_text;
    PluginSpec spec;
    std::vector<PluginEntry> entries;
    std::string why;
    if (!parse_plugin_spec(spec_text, &spec, err)) return false;
    if (!describe_plugin(spec, &entries, &why)) return *err = fmt::format("{}: {}", flag, why), false;
    if (!spec.name.empty() && entries.size() > 1)
      return *err = fmt::format("{}: =NAME names one function; the table has {}", flag, entries.size()), false;
    for (const PluginEntry& e : entries) {
      PluginContract contract;
      const std::string label = fmt::format("{} ({})", flag, e.entry);
      if (!settle_contract(rq, e, &contract, &why)) return *err = fmt::format("{}: {}", label, why), false;
      const std::string name = entry_name(spec, e);
      if (!valid_plugin_name(name))
        return *err = fmt::format(
                   "{}: descriptor field 'name': '{}' must be 1 to {} of the letters, digits, '.', "
                   "'_', '+' and '-'",
                   printable(label), printable(name), kMaxPluginName),
               false;
      const Impl impl = make_plugin_impl(e, name, contract);
      if (find_impl(impl.name)) return *err = fmt::format("{}: the name '{}' is taken", label, impl.name), false;
      if (rq.probe) {
        const SignatureCheck probe = check_signature(impl);
        if (!probe.refusal.empty()) return *err = fmt::format("{}: {}", label, probe.refusal), false;
        if (!probe.trivial_failure.empty() && notices) notices->push_back(probe.trivial_failure);
      }
      out->push_back(&register_implementation(impl));
    }
  }
  return true;
}

}  // namespace polyaudit
