#include "plugin_host/plugin_host.h"
#include "kinds/kind_module.h"

#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <optional>
#include <unordered_map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cases/hexfloat.h"
#include "child.h"
#include "generate/trivial.h"
#include "geom/affine.h"
#include "geom/project.h"
#include "io/text_file.h"
#include "polyaudit/plugin.h"

namespace polyaudit {
namespace {

using namespace plugin_wire;
using nlohmann::json;

std::string g_server;
int g_timeout_ms = 1000;
long g_memory_mb = 0;
/// Loading a library has the call's timeout, but at least this: starting the
/// server process (this binary) is not the plugin's time, and a busy or
/// sanitized machine takes a while for it.
constexpr int kMinLoadMs = 5000;
int load_timeout_ms() { return std::max(g_timeout_ms, kMinLoadMs); }

std::atomic<bool> g_host_failed{false};
std::mutex g_host_failure_mu;
std::string g_host_failure;  ///< the first host-side failure, under g_host_failure_mu

void note_host_failure(const std::string& why) {
  std::lock_guard<std::mutex> lock(g_host_failure_mu);
  if (g_host_failure.empty()) g_host_failure = why;
  g_host_failed = true;
}

/// Forgets the host failure noted so far (a refused signature's, or an earlier run's).
void forget_host_failure() {
  std::lock_guard<std::mutex> lock(g_host_failure_mu);
  g_host_failure.clear(), g_host_failed = false;
}

/// The transform stage polyaudit runs for a barycentric plugin under affine
/// maps: f(p) rounded in the plugin's scalar, each row left to right.
Point3 transform_in_double(const Affine3& f, Point3 p) { return apply_affine(f, p); }
Point3 transform_in_float(const Affine3& f, Point3 p) {
  const Vec3<float> r = apply_affine(f, Vec3<float>{float(p.x), float(p.y), float(p.z)});
  return {r.x, r.y, r.z};
}

/// An affine-barycentric case as the plugin's 2D barycentric call: the image
/// in the plugin's scalar, projected along the dominant axis of its normal
/// (barycentric coordinates survive that projection, an affine bijection of
/// the plane). A float plugin's image is float-exact: nothing is rounded on
/// the way to it.
Case as_barycentric_call(const Impl& impl, const Case& c) {
  Polygon3 img;
  for (Point3 v : c.polygon3) img.push_back(impl.affine_transform(c.transform, v));
  const Point3 q = impl.affine_transform(c.transform, c.query3);
  const int axis = triangle_axis(img[0], img[1], img[2]);
  Case b;
  b.kind = kind_row(c.kind).image;
  project_polygon<double>(img, axis, b.polygon2);
  b.query2 = drop_axis(q, axis);
  return b;
}

/// The answer of a reply, for a case of `kind`.
ImplAnswer answer_of(Kind kind, Outcome outcome, const Reply& r, int exit_status) {
  ImplAnswer a;
  a.outcome = outcome;
  if (outcome == Outcome::crashed) a.exit_status = exit_status;
  if (outcome != Outcome::answered) return a;
  if (r.ret == POLYAUDIT_REFUSED) return a.outcome = Outcome::refused, a;
  kind_module(kind).answer_of_reply(r.ret, r.values, a);
  return a;
}

/// A 64-bit hash of a case's bits, for the prefetched answers: FNV-1a over
/// whole 64-bit words, then a final avalanche (no allocation: called per case).
std::uint64_t case_hash(const Case& c) {
  std::uint64_t h = 0xcbf29ce484222325ull ^ std::uint64_t(c.kind);
  auto mix = [&h](double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    h = (h ^ bits) * 0x100000001b3ull;
    h ^= h >> 29;
  };
  for (Point2 p : c.polygon2) mix(p.x), mix(p.y);
  for (Point3 p : c.polygon3) mix(p.x), mix(p.y), mix(p.z);
  for (double v : {c.query2.x, c.query2.y, c.query3.x, c.query3.y, c.query3.z, c.ray.origin.x, c.ray.origin.y,
                   c.ray.origin.z, c.ray.direction.x, c.ray.direction.y, c.ray.direction.z, double(c.spawn_face)})
    mix(v);
  return h ^ (h >> 32);
}

/// The serve-plugin arguments that run a process plugin's command in a mode
/// (docs/protocol.md), with its memory limit, after polyaudit's own.
std::vector<std::string> exec_args(const std::vector<std::string>& command, const char* mode, long memory_mb,
                                   std::string entry, std::string kind, std::string scalar, std::string signature) {
  std::vector<std::string> args{"exec",
                                mode,
                                std::to_string(memory_mb),
                                std::move(entry),
                                std::move(kind),
                                std::move(scalar),
                                std::move(signature),
                                "--"};
  args.insert(args.end(), command.begin(), command.end());
  return args;
}

/// Why a process plugin's description is not one ("" if it is): an array of
/// {"entry": string, "descriptor": {...}} whose fields have their types.
std::string description_problem(const json& entries) {
  if (!entries.is_array()) return "expected a JSON array of entries";
  if (entries.empty()) return "no entry";
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const json& e = entries[k];
    const auto where = [k](const char* field) { return fmt::format("field '[{}].{}'", k, field); };
    if (!e.is_object() || !e.contains("entry") || !e["entry"].is_string() || e["entry"].get<std::string>().empty())
      return where("entry") + ": expected a name";
    if (!e.contains("descriptor") || !e["descriptor"].is_object()) return where("descriptor") + ": expected an object";
    const json& d = e["descriptor"];
    for (const char* text : {"name", "kind", "scalar", "policy", "fill_rule", "domain", "t_min", "t_max"})
      if (d.contains(text) && !d[text].is_string())
        return fmt::format("field '[{}].descriptor.{}': expected a string", k, text);
    for (const char* flag : {"t_min_inclusive", "spawn_face"})
      if (d.contains(flag) && !d[flag].is_boolean())
        return fmt::format("field '[{}].descriptor.{}': expected true or false", k, flag);
    if (!d.contains("abi_version") || !d["abi_version"].is_number_integer())
      return fmt::format("field '[{}].descriptor.abi_version': expected an integer", k);
    if (!d.contains("kind")) return fmt::format("field '[{}].descriptor.kind': missing", k);
  }
  return "";
}

/// The child's arguments for serving an Impl.
std::vector<std::string> serve_args(const Impl& impl, Kind kind, const char* mode = "serve") {
  if (!impl.plugin_command.empty())
    return exec_args(impl.plugin_command, mode, g_memory_mb, impl.plugin_entry, std::string(name(kind_row(kind).image)),
                     impl.lane == Lane::float32 ? "float" : "double", impl.spawn_face ? "spawn" : "plain");
  return {mode,
          impl.plugin,
          impl.plugin_entry,
          std::string(name(kind_row(kind).image)),
          impl.lane == Lane::float32 ? "float" : "double",
          std::to_string(g_memory_mb),
          impl.spawn_face ? "spawn" : "plain"};
}

/// A Scratch's connection to plugins: one child per plugin, restarted after a
/// crash, with the answers of the last prefetched batch.
class ProcessCaller : public ExternalCaller {
 public:
  ImplAnswer call(const Impl& impl, const Case& given) override {
    // Under affine maps a barycentric plugin answers the transformed, projected triangle
    Case projected;
    const bool affine = is_transform_kind(given.kind);
    if (affine) projected = as_barycentric_call(impl, given);
    const Case& c = affine ? projected : given;
    Plugin& p = plugin(impl);
    if (const std::optional<std::size_t> k = p.find(c)) {
      p.used[*k] = true;  // each prefetched answer is used once: a case asked again gets its own
      return p.answers[*k];
    }
    Reply r{};
    Outcome o = Outcome::crashed;
    if (start(impl, p, c.kind))
      o = p.child.ask(c, g_timeout_ms, &r);
    else if (p.child.load_timed_out())
      o = Outcome::timed_out;  // a constructor that hangs: a timeout, within the budget
    else
      o = Outcome::host_failed;  // a library that loaded before cannot now: the host's limits, never a plugin crash
    return answer_of(c.kind, o, r, p.child.broke_protocol() ? kBrokeProtocol : p.child.exit_status());
  }

  void prefetch(const Impl& impl, std::span<const Case> given,
                std::chrono::steady_clock::time_point deadline) override {
    Plugin& p = plugin(impl);
    p.prefetched.clear();  // the containers keep their storage from block to block
    p.indexed = false, p.next = 0;
    if (given.empty()) return;
    p.cases.resize(given.size());
    for (std::size_t k = 0; k < given.size(); ++k)
      p.cases[k] = is_transform_kind(given[k].kind) ? as_barycentric_call(impl, given[k]) : given[k];
    p.answers.clear(), p.replies.clear();
    p.used.assign(given.size(), false);
    if (!start(impl, p, p.cases[0].kind)) return;  // each call() reports the crash itself
    const std::vector<Outcome> outcomes = p.child.ask_batch(p.cases, g_timeout_ms, deadline, &p.replies);
    for (std::size_t k = 0; k < outcomes.size(); ++k) {
      // A child writes its replies a batch at a time (docs/protocol.md): a fault names the first
      // unanswered case, which need not be the one at fault. That case is asked again alone (call()).
      if (outcomes[k] != Outcome::answered) break;
      p.answers.push_back(answer_of(p.cases[k].kind, outcomes[k], p.replies[k],
                                    p.child.broke_protocol() ? kBrokeProtocol : p.child.exit_status()));
    }
  }

 private:
  struct Plugin {
    Child child;
    std::vector<Case> cases;  ///< the last prefetched batch and its answers
    std::vector<Reply> replies;
    std::vector<ImplAnswer> answers;
    std::vector<bool> used;  ///< answers already returned
    /// The campaign asks a block's cases in the order it prefetched them: the
    /// next unused answer is looked at first, and the index by hash is built
    /// only when a case is asked out of that order.
    std::size_t next = 0;
    bool indexed = false;
    std::unordered_multimap<std::uint64_t, std::size_t> prefetched;

    /// The unused prefetched answer to a case bitwise equal to c, if any.
    std::optional<std::size_t> find(const Case& c) {
      if (next < answers.size() && !used[next] && bitwise_equal(cases[next], c)) return next++;
      if (!indexed) {
        for (std::size_t k = 0; k < answers.size(); ++k) prefetched.emplace(case_hash(cases[k]), k);
        indexed = true;
      }
      const auto range = prefetched.equal_range(case_hash(c));
      for (auto it = range.first; it != range.second; ++it)
        if (!used[it->second] && bitwise_equal(cases[it->second], c)) return next = it->second + 1, it->second;
      return std::nullopt;
    }
  };
  /// impl's child and batch; the last one asked is remembered (one lookup per block, not per case).
  Plugin& plugin(const Impl& impl) {
    if (last_impl_ != &impl) last_impl_ = &impl, last_ = &plugins_[impl.name];
    return *last_;
  }
  static bool start(const Impl& impl, Plugin& p, Kind kind) {
    std::string err;
    if (p.child.running() ||
        p.child.start(g_server, serve_args(impl, kind), impl.plugin_output, load_timeout_ms(), nullptr, &err))
      return true;
    // The library was described and probed before: a start failing now (but for a load timeout) is the
    // host's (descriptors, processes, memory), an internal error
    if (!p.child.load_timed_out()) note_host_failure(fmt::format("{}: {}", impl.name, err));
    return false;
  }
  std::map<std::string, Plugin> plugins_;  ///< nodes: pointers to them stay valid
  const Impl* last_impl_ = nullptr;
  Plugin* last_ = nullptr;
};

std::unique_ptr<ExternalCaller> make_caller() { return std::make_unique<ProcessCaller>(); }

/// The loop mode's rate, from its handshake's message.
std::optional<double> loop_rate(const std::string& message, std::string* err) {
  const json j = json::parse(message, nullptr, false);
  if (!j.is_object() || !j.value("cases", json()).is_number() || !j.value("seconds", json()).is_number() ||
      j["seconds"].get<double>() <= 0) {
    *err = fmt::format("the loop's answer is not {{\"cases\": N, \"seconds\": S}}: {}", printable(message));
    return std::nullopt;
  }
  return j["cases"].get<double>() / j["seconds"].get<double>();
}

/// A plugin's rate can be measured on `cases`: it is a plugin, and there are cases (else *err says which).
bool measurable(const Impl& impl, const std::vector<Case>& cases, std::string* err) {
  if (!cases.empty() && (!impl.plugin.empty() || !impl.plugin_command.empty())) return true;
  *err = "not a plugin, or no case";
  return false;
}

}  // namespace

std::optional<double> plugin_alone_rate(const Impl& impl, const std::vector<Case>& cases, double seconds,
                                        std::string* err) {
  if (!measurable(impl, cases, err)) return std::nullopt;
  std::vector<char> requests;
  for (std::size_t k = 0; k < cases.size(); ++k) append_request(cases[k], std::uint32_t(k), &requests);
  ::setenv("POLYAUDIT_LOOP_SECONDS", fmt::format("{}", seconds).c_str(), 1);
  Child child;
  std::string message;
  const int timeout_ms = load_timeout_ms() + int(seconds * 1000) * 3;
  if (!child.start(g_server, serve_args(impl, cases.front().kind, "loop"), impl.plugin_output, timeout_ms, &message,
                   err, &requests))
    return std::nullopt;
  child.stop();
  return loop_rate(message, err);
}

std::optional<double> plugin_served_rate(const Impl& impl, const std::vector<Case>& cases, double seconds,
                                         std::string* err) {
  if (!measurable(impl, cases, err)) return std::nullopt;
  Child child;
  if (!child.start(g_server, serve_args(impl, cases.front().kind), impl.plugin_output, load_timeout_ms(), nullptr, err))
    return std::nullopt;
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now(),
             end = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  std::uint64_t answered = 0;
  std::vector<Reply> replies;
  while (Clock::now() < end) {
    replies.clear();
    const std::vector<Outcome> outcomes = child.ask_batch(cases, g_timeout_ms, Clock::time_point::max(), &replies);
    if (outcomes.size() != cases.size() || outcomes.back() != Outcome::answered) {
      *err = "the plugin did not answer every case";
      return std::nullopt;
    }
    answered += outcomes.size();
  }
  return double(answered) / std::chrono::duration<double>(Clock::now() - start).count();
}

namespace {

/// Every capture file of this run, for the clean-up at exit.
std::vector<std::string>& capture_files() {
  static std::vector<std::string> files;
  return files;
}

/// At exit: a capture file that holds nothing is removed (one per plugin and
/// run piled up in $TMPDIR otherwise); one with output stays, for the user.
void remove_empty_captures() {
  for (const std::string& path : capture_files()) {
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && st.st_size == 0) ::unlink(path.c_str());
  }
}

/// Where a plugin's stdout and stderr go: $POLYAUDIT_PLUGIN_OUTPUT_DIR, else
/// $TMPDIR, else /tmp; one file per plugin and run.
std::string output_capture_path(const std::string& impl_name) {
  const char* dir = std::getenv("POLYAUDIT_PLUGIN_OUTPUT_DIR");
  if (!dir || !*dir) dir = std::getenv("TMPDIR");
  if (!dir || !*dir) dir = "/tmp";
  std::string stem = impl_name;
  for (char& c : stem)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  return fmt::format("{}/polyaudit-{}-{}.out", dir, ::getpid(), stem);
}

/// A descriptor's t bound: a hexfloat, "inf", or "nan" (rejected later).
std::optional<double> bound_of(const json& j) {
  if (!j.is_string()) return std::nullopt;
  const std::string s = j.get<std::string>();
  if (s == "inf") return INFINITY;
  if (s == "nan") return NAN;
  double v = 0;
  std::string err;
  return parse_double(s, &v, &err) ? std::optional(v) : std::nullopt;
}

PluginEntry entry_of(const std::string& path, const json& e) {
  PluginEntry out;
  out.path = path;
  out.entry = e.value("entry", "");
  if (!e.contains("descriptor")) return out;
  const json& d = e["descriptor"];
  out.has_descriptor = true;
  out.abi_version = d.value("abi_version", 0);
  for (auto [key, field] : {std::pair{"name", &out.name},
                            {"kind", &out.kind},
                            {"scalar", &out.scalar},
                            {"policy", &out.policy},
                            {"fill_rule", &out.fill_rule},
                            {"domain", &out.domain}})
    *field = d.value(key, "");
  out.t_min = bound_of(d.value("t_min", json()));
  out.t_max = bound_of(d.value("t_max", json()));
  out.t_min_inclusive = d.value("t_min_inclusive", false);
  out.spawn_face = d.value("spawn_face", false);
  return out;
}

/// Why an answer cannot come from the kind's signature ("" if it can): a
/// return code outside the kind's answer set (the refusal code is in it).
std::string out_of_range(Kind kind, const ImplAnswer& a) {
  return answered(a) ? kind_module(kind).out_of_range(a) : "";
}

/// How a valid answer on a trivial case is wrong ("" if it is right, up to
/// a rounding no trivial case can have).
std::string wrong_on_trivial(Kind kind, bool inside, double t, const ImplAnswer& a) {
  return answered(a) ? kind_module(kind).wrong_on_trivial(inside, t, a) : "";
}

}  // namespace

bool valid_plugin_name(std::string_view n) {
  if (n.empty() || n.size() > kMaxPluginName) return false;
  for (const char c : n) {
    const bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (!letter && c != '.' && c != '_' && c != '+' && c != '-') return false;
  }
  return true;
}

std::string printable(std::string_view s) {
  std::string out;
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x7f || c == '\\')
      out += fmt::format("\\x{:02x}", u);
    else
      out += c;
  }
  return out;
}

namespace {

/// A command line split at blanks outside single or double quotes (no other shell syntax).
bool split_command(std::string_view line, std::vector<std::string>* argv, std::string* err) {
  std::string word;
  bool in_word = false;
  char quote = 0;
  for (const char c : line) {
    if (quote) {
      if (c == quote)
        quote = 0;
      else
        word += c;
    } else if (c == '\'' || c == '"') {
      quote = c, in_word = true;
    } else if (c == ' ' || c == '\t') {
      if (in_word) argv->push_back(word), word.clear(), in_word = false;
    } else {
      word += c, in_word = true;
    }
  }
  if (quote) return *err = fmt::format("an unclosed {} quote", quote), false;
  if (in_word) argv->push_back(word);
  if (argv->empty()) return *err = "no command", false;
  return true;
}

}  // namespace

bool parse_plugin_spec(const std::string& text, PluginSpec* out, std::string* err) {
  if (text.rfind(kExecPrefix, 0) == 0) {
    out->path = text.substr(kExecPrefix.size());
    std::string why;
    if (!split_command(out->path, &out->command, &why))
      return *err = fmt::format("--plugin-exec '{}': {}", printable(out->path), why), false;
    return true;
  }
  std::string rest = text;
  const std::size_t slash = rest.rfind('/');
  const std::size_t tail = slash == std::string::npos ? 0 : slash + 1;
  if (const std::size_t eq = rest.find('=', tail); eq != std::string::npos) {
    out->name = rest.substr(eq + 1);
    rest.resize(eq);
    if (!valid_plugin_name(out->name)) {
      *err = fmt::format("--plugin {}: NAME '{}' must be 1 to 64 of the letters, digits, '.', '_', '+' and '-'",
                         printable(text), printable(out->name));
      return false;
    }
  }
  if (const std::size_t colon = rest.find(':', tail); colon != std::string::npos) {
    out->symbol = rest.substr(colon + 1);
    rest.resize(colon);
  }
  out->path = rest;
  if (out->path.empty()) *err = fmt::format("--plugin {}: expected PATH[:SYMBOL][=NAME]", text);
  return err->empty();
}

bool describe_plugin(const PluginSpec& spec, std::vector<PluginEntry>* out, std::string* err) {
  Child c;
  std::string message;
  const std::vector<std::string> args =
      spec.command.empty() ? std::vector<std::string>{"describe", spec.path, spec.symbol.empty() ? "-" : spec.symbol}
                           : exec_args(spec.command, "describe", 0, "-", "-", "-", "-");
  // A process plugin's output while describing is kept, so that a failure can say why (a traceback)
  const std::string capture = spec.command.empty() ? "" : output_capture_path("describe");
  const bool started = c.start(g_server, args, capture, load_timeout_ms(), &message, err);
  if (!capture.empty()) {
    std::string said;
    std::string ignored;
    if (!started && read_text_file(capture, &said, &ignored) && !said.empty())
      *err += fmt::format("; its output ends: {}", printable(said.substr(said.size() > 600 ? said.size() - 600 : 0)));
    std::remove(capture.c_str());
  }
  if (!started) return false;
  const json entries = json::parse(message, nullptr, false);
  if (!spec.command.empty()) {
    // A process plugin's own words: checked field by field (docs/schema/protocol-describe.schema.json)
    if (const std::string why = description_problem(entries); !why.empty())
      return *err = fmt::format("its handshake: {}", why), false;
  } else if (!entries.is_array()) {
    *err = "the plugin server's description is not JSON";  // an internal error, never the user's
    return false;
  }
  for (const json& e : entries) {
    out->push_back(entry_of(spec.path, e));
    out->back().command = spec.command;
  }
  return true;
}

Impl make_plugin_impl(const PluginEntry& entry, const std::string& name, const PluginContract& contract) {
  Impl i;
  i.name = "plugin:" + name;
  i.algorithm = i.name;
  i.summary = fmt::format("user plugin {}:{}", entry.path, entry.entry);
  i.kinds = {contract.kind};
  i.policy = contract.policy;
  i.fill_rule = contract.fill_rule;
  i.t_range = contract.t_range;
  i.spawn_face = contract.spawn_face;
  i.domain = contract.domain;
  i.lane = contract.single ? Lane::float32 : Lane::float64;
  i.plugin = entry.path;
  i.plugin_entry = entry.entry;
  i.plugin_command = entry.command;
  i.plugin_output = output_capture_path(i.name);
  if (capture_files().empty()) std::atexit(remove_empty_captures);
  capture_files().push_back(i.plugin_output);
  // The first stage of an affine pipeline, for a barycentric plugin (and for flip provenance)
  if (is_transform_kind(contract.kind)) i.affine_transform = contract.single ? transform_in_float : transform_in_double;
  return i;
}

SignatureCheck check_signature(const Impl& impl) {
  SignatureCheck out;
  ProcessCaller caller;
  const Kind kind = impl.kinds.front();
  // The trivial cases are simple, convex, valid and finite, with coordinates of magnitude 1 to 9: only
  // a declared magnitude range can exclude them
  if (!(impl.domain.min_magnitude <= 1 && impl.domain.max_magnitude >= 9)) return out;
  const double t = trivial_t(impl.t_range);
  // A process plugin's "signature" is the protocol's layout for the kind, and its output says more
  const std::string signature =
      impl.plugin_command.empty() ? fmt::format("the {} signature of include/polyaudit/plugin.h ({})", name(kind),
                                                impl.lane == Lane::float32 ? "float" : "double")
                                  : fmt::format("the arguments and answers docs/protocol.md gives {} (its output: {})",
                                                name(kind), impl.plugin_output);
  bool inside = true;
  int non_answers = 0, cases = 0;
  for (const Case& c : trivial_cases(kind, impl.t_range)) {
    const ImplAnswer a = caller.call(impl, c);
    ++cases;
    // Not even started: the function cannot be served at all (a clear exit 2, not a failure of the host)
    if (a.outcome == Outcome::host_failed) {
      out.refusal = fmt::format("{} ({}:{}): cannot be served: {}", impl.name, impl.plugin, impl.plugin_entry,
                                plugin_host_failure());
      forget_host_failure();
      return out;
    }
    if (const std::string why = out_of_range(kind, a); !why.empty()) {
      out.refusal =
          fmt::format("{} ({}:{}): on a trivial {} case {}, outside the answer set. Does the function have {}?",
                      impl.name, impl.plugin, impl.plugin_entry, name(kind), why, signature);
      return out;
    }
    non_answers += a.outcome == Outcome::crashed || a.outcome == Outcome::timed_out;
    if (const std::string why = wrong_on_trivial(kind, inside, t, a); !why.empty() && out.trivial_failure.empty())
      out.trivial_failure = fmt::format("{} fails a trivial case: on {}, {}", impl.name, describe_trivial(c), why);
    inside = false;
  }
  if (non_answers == cases)
    out.refusal = fmt::format("{} ({}:{}): it crashed or hung on every trivial {} case. Does the function have {}?",
                              impl.name, impl.plugin, impl.plugin_entry, name(kind), signature);
  return out;
}

const std::atomic<bool>& plugin_host_failed() { return g_host_failed; }

std::string plugin_host_failure() {
  std::lock_guard<std::mutex> lock(g_host_failure_mu);
  return g_host_failure;
}

void enable_plugins(const std::string& server, int timeout_ms, long memory_mb) {
  // A child that dies while a request is being written must give EPIPE, not kill polyaudit
  ::signal(SIGPIPE, SIG_IGN);
  // Every descriptor the host may have: four per child, a child per plugin and thread
  rlimit files{};
  if (::getrlimit(RLIMIT_NOFILE, &files) == 0 && files.rlim_cur < files.rlim_max) {
    files.rlim_cur = files.rlim_max;
    ::setrlimit(RLIMIT_NOFILE, &files);
  }
  forget_host_failure();  // a new run's plugins start with no failure of an earlier run's
  g_server = server;
  g_timeout_ms = timeout_ms;
  g_memory_mb = memory_mb;
  set_external_caller_factory(make_caller);
}

}  // namespace polyaudit
