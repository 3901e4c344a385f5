// The child's side of plugin isolation: load the library, describe its
// entries, or answer requests on descriptor 3 with replies on 4 until the
// parent closes the pipe.
#include <dlfcn.h>
#include <linux/capability.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cases/hexfloat.h"
#include "kinds/kind_module.h"
#include "plugin_host/batch_calls.h"
#include "plugin_host/kind_calls.h"
#include "plugin_host/plugin_host.h"
#include "polyaudit/plugin.h"
#include "wire.h"

namespace polyaudit {
namespace {

using namespace plugin_wire;
using nlohmann::json;

constexpr const char* kTable = "polyaudit_plugins";
constexpr std::size_t kMaxTableEntries = 1024;
/// The most a plugin's captured output grows to (RLIMIT_FSIZE in the child;
/// writes past it fail, they do not kill the child).
constexpr rlim_t kCaptureBytes = rlim_t(1) << 20;

/// "polyaudit_plugins[K]" -> K; -1 for a plain symbol.
long table_index(const std::string& entry) {
  const std::string prefix = std::string(kTable) + "[";
  if (entry.rfind(prefix, 0) != 0 || entry.back() != ']') return -1;
  return std::strtol(entry.c_str() + prefix.size(), nullptr, 10);
}

/// The size of a version 2 descriptor: the fields before spawn_face (a
/// table's stride, when its entries are of version 2).
constexpr std::size_t kVersion2Size = (offsetof(polyaudit_info, spawn_face) + alignof(polyaudit_info) - 1) /
                                      alignof(polyaudit_info) * alignof(polyaudit_info);

/// Entry k of a table whose entries have the first's version.
const polyaudit_info& entry_at(const polyaudit_info* table, std::size_t k) {
  const std::size_t stride = table[0].abi_version >= 3 ? sizeof(polyaudit_info) : kVersion2Size;
  return *reinterpret_cast<const polyaudit_info*>(reinterpret_cast<const char*>(table) + k * stride);
}

json bound_json(double v) { return std::isfinite(v) ? json(hexfloat(v)) : json(v > 0 ? "inf" : "nan"); }

/// A descriptor as JSON, fields that are NULL left out.
json info_json(const polyaudit_info& info) {
  json j{{"abi_version", info.abi_version}};
  auto text = [&](const char* key, const char* value) {
    if (value) j[key] = value;
  };
  text("name", info.name);
  text("kind", info.kind);
  text("scalar", info.scalar);
  text("policy", info.policy);
  text("fill_rule", info.fill_rule);
  text("domain", info.domain);
  j["t_min"] = bound_json(info.t_min);
  j["t_min_inclusive"] = info.t_min_inclusive != 0;
  j["t_max"] = bound_json(info.t_max);
  if (info.abi_version >= 3) j["spawn_face"] = info.spawn_face != 0;  // a version 2 descriptor ends before it
  return j;
}

/// The library's table and its length (0 and *err empty: no table; *err: a broken one).
const polyaudit_info* table_of(void* lib, const std::string& path, std::size_t* size, std::string* err) {
  *size = 0;
  const auto* table = static_cast<const polyaudit_info*>(::dlsym(lib, kTable));
  if (!table) return nullptr;
  for (std::size_t k = 0; entry_at(table, k).name; ++k) {
    const polyaudit_info& e = entry_at(table, k);
    if (k == kMaxTableEntries) {
      *err = fmt::format("{}: table '{}' has more than {} entries (is it ended by an entry whose name is NULL?)", path,
                         kTable, kMaxTableEntries);
      return nullptr;
    }
    if (!e.fn) {
      *err = fmt::format("{}: {}[{}] ('{}') has no fn", path, kTable, k, e.name);
      return nullptr;
    }
    if (e.abi_version != table[0].abi_version) {
      *err = fmt::format("{}: {}[{}] ('{}') has abi_version {}, its first entry {}: a table's entries share one", path,
                         kTable, k, e.name, e.abi_version, table[0].abi_version);
      return nullptr;
    }
    *size = k + 1;
  }
  return table;
}

json table_entry(const polyaudit_info* table, std::size_t k) {
  return {{"entry", fmt::format("{}[{}]", kTable, k)}, {"descriptor", info_json(entry_at(table, k))}};
}

/// The table entry `name` picks: "polyaudit_plugins[K]", a descriptor's
/// name, or a function the table holds (-1: none).
long pick_entry(void* lib, const polyaudit_info* table, std::size_t size, const std::string& name) {
  if (const long k = table_index(name); k >= 0) return std::size_t(k) < size ? k : -1;
  for (std::size_t k = 0; k < size; ++k)
    if (name == entry_at(table, k).name) return long(k);
  const void* fn = ::dlsym(lib, name.c_str());
  for (std::size_t k = 0; fn && k < size; ++k)
    if (reinterpret_cast<const void*>(entry_at(table, k).fn) == fn) return long(k);
  return -1;
}

/// The library's entries: the one `symbol` names (a symbol with its
/// `_polyaudit` descriptor, else a table entry by index, by descriptor name
/// or by function), or every entry of its table.
bool describe(void* lib, const std::string& path, const std::string& symbol, json* out, std::string* err) {
  *out = json::array();
  std::size_t size = 0;
  const polyaudit_info* table = table_of(lib, path, &size, err);
  if (!err->empty()) return false;
  if (symbol.empty()) {
    if (!table) {
      *err = fmt::format("{} has no table '{}': name a function, as {}:SYMBOL", path, kTable, path);
      return false;
    }
    for (std::size_t k = 0; k < size; ++k) out->push_back(table_entry(table, k));
    return true;
  }
  const void* own = ::dlsym(lib, (symbol + "_polyaudit").c_str());
  const long k = own || !table ? -1 : pick_entry(lib, table, size, symbol);
  if (k >= 0) return out->push_back(table_entry(table, std::size_t(k))), true;
  if (table_index(symbol) >= 0 || !::dlsym(lib, symbol.c_str())) {
    std::string names;
    for (std::size_t j = 0; j < size; ++j) names += fmt::format("{}{}", j ? ", " : "", entry_at(table, j).name);
    *err = fmt::format("no symbol or table entry '{}' in {}{}", symbol, path,
                       names.empty() ? "" : fmt::format(" (its table has: {})", names));
    return false;
  }
  json e{{"entry", symbol}};
  if (own) e["descriptor"] = info_json(*static_cast<const polyaudit_info*>(own));
  out->push_back(e);
  return true;
}

/// Buffered reads of the requests: a batch in a few system calls. (Replies
/// are written one by one, so that a hang or a crash is always attributed to
/// the case being answered.)
class InputBuffer {
 public:
  bool read(void* data, std::size_t n) {
    char* p = static_cast<char*>(data);
    while (n > 0) {
      if (pos_ == end_) {
        ssize_t r;
        do r = ::read(kRequestFd, buf_, sizeof buf_);
        while (r < 0 && errno == EINTR);
        if (r <= 0) return false;
        pos_ = 0, end_ = std::size_t(r);
      }
      const std::size_t k = std::min(n, end_ - pos_);
      std::memcpy(p, buf_ + pos_, k);
      p += k, n -= k, pos_ += k;
    }
    return true;
  }
  /// Nothing read and not yet taken: the next read() waits for the parent.
  bool drained() const { return pos_ == end_; }

 private:
  char buf_[64 * 1024];
  std::size_t pos_ = 0, end_ = 0;
};

/// How the child calls the function: its kind's signature, double or float.
struct Signature {
  decltype(KindModule::call_double) call_double;
  decltype(KindModule::call_float) call_float;
};

/// One call of a double signature.
Reply call_double(void* fn, const Signature& s, std::vector<double>& d, std::size_t n) {
  Reply r{};
  r.ret = s.call_double(fn, d, n, r.values);
  return r;
}

/// One call of a float signature: the cases are float-exact, so the
/// conversion is exact; the float answers convert back exactly.
Reply call_float(void* fn, const Signature& s, const std::vector<double>& d, std::vector<float>& f, std::size_t n) {
  f.assign(d.begin(), d.end());
  Reply r{};
  float v[3] = {0, 0, 0};
  r.ret = s.call_float(fn, f, d, n, v);
  for (int k = 0; k < 3; ++k) r.values[k] = v[k];
  return r;
}

/// Answers requests until the parent closes the pipe. Replies are kept and
/// written together once every request read so far is answered (before a
/// read that would wait), or 10 ms after the first kept one: a crash loses
/// the kept ones, and the host asks the case it blames again, alone.
int serve(void* fn, const Signature& signature, bool single) {
  std::vector<double> d;
  std::vector<float> f;
  std::vector<Reply> kept;
  using Clock = std::chrono::steady_clock;
  Clock::time_point since;
  InputBuffer in;
  const auto flush = [&] {
    const bool ok = kept.empty() || write_all(kReplyFd, kept.data(), kept.size() * sizeof(Reply));
    kept.clear();
    return ok;
  };
  for (;;) {
    if (in.drained() && !flush()) return 0;
    std::uint32_t header[3];
    if (!in.read(header, sizeof header)) return 0;  // the parent closed the pipe
    d.resize(header[1]);
    if (!in.read(d.data(), d.size() * sizeof(double))) return 0;
    if (kept.empty()) since = Clock::now();
    kept.push_back(single ? call_float(fn, signature, d, f, header[0]) : call_double(fn, signature, d, header[0]));
    kept.back().seq = header[2];
    if (Clock::now() - since > std::chrono::milliseconds(10) && !flush()) return 0;
  }
}

/// Answers requests by a batch form (plugin.h) until the parent closes the
/// pipe: every request read so far (at least one), cut into runs of one
/// layout, each run one call; the replies written together.
int serve_batches(const BatchForm& b) {
  InputBuffer in;
  std::vector<Request> requests;
  std::vector<Reply> replies;
  for (;;) {
    std::size_t count = 0;
    do {
      if (count == requests.size()) requests.emplace_back();
      Request& r = requests[count];
      std::uint32_t header[3];
      if (!in.read(header, sizeof header)) return 0;  // the parent closed the pipe
      r.n = header[0], r.seq = header[2];
      r.d.resize(header[1]);
      if (!in.read(r.d.data(), r.d.size() * sizeof(double))) return 0;
      ++count;
    } while (!in.drained());
    replies.clear();
    for (std::size_t first = 0, last = 0; first < count; first = last) {
      for (last = first + 1;
           last < count && requests[last].n == requests[first].n && requests[last].d.size() == requests[first].d.size();
           ++last) {
      }
      answer_batch(b, requests, first, last, &replies);
    }
    if (!write_all(kReplyFd, replies.data(), replies.size() * sizeof(Reply))) return 0;
  }
}

/// The loop mode (docs/protocol.md): the requests read to their end and
/// kept, then the function called on them, as serve() calls it but without
/// the wire, for POLYAUDIT_LOOP_SECONDS (default 2); the handshake's message
/// says {"cases": calls, "seconds": elapsed}. `make bench` sets it against
/// the audit's rate over the wire.
int loop(void* fn, const Signature& signature, bool single) {
  struct Request {
    std::uint32_t n;
    std::vector<double> d;
  };
  std::vector<Request> all;
  InputBuffer in;
  for (std::uint32_t header[3]; in.read(header, sizeof header);) {
    all.push_back({header[0], std::vector<double>(header[1])});
    if (!in.read(all.back().d.data(), all.back().d.size() * sizeof(double))) break;
  }
  const char* given = std::getenv("POLYAUDIT_LOOP_SECONDS");
  const double seconds = given ? std::strtod(given, nullptr) : 2.0;
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  std::uint64_t calls = 0;
  std::vector<double> d;
  std::vector<float> f;
  while (!all.empty() && (calls == 0 || elapsed() < seconds))
    for (const Request& r : all) {
      d = r.d;  // as serve() reads each request into its buffer
      const Reply reply = single ? call_float(fn, signature, d, f, r.n) : call_double(fn, signature, d, r.n);
      asm volatile("" : : "r"(reply.ret) : "memory");
      ++calls;
    }
  handshake(0, json{{"cases", calls}, {"seconds", elapsed()}}.dump());
  return 0;
}

/// Takes CAP_SYS_RESOURCE from the child for good (bounding, effective,
/// permitted and inheritable sets): without it even root cannot raise a hard
/// limit again. Each step may fail for an unprivileged user, who has no
/// such capability to lose.
void drop_resource_capability() {
  ::prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0);
  ::prctl(PR_CAPBSET_DROP, CAP_SYS_RESOURCE, 0, 0, 0);
  __user_cap_header_struct header{_LINUX_CAPABILITY_VERSION_3, 0};
  __user_cap_data_struct data[2] = {};
  if (::syscall(SYS_capget, &header, data) != 0) return;
  const unsigned word = CAP_SYS_RESOURCE / 32, bit = 1u << (CAP_SYS_RESOURCE % 32);
  data[word].effective &= ~bit, data[word].permitted &= ~bit, data[word].inheritable &= ~bit;
  ::syscall(SYS_capset, &header, data);
}

/// Bounds the child: its captured output, and its address space when asked,
/// as hard limits it cannot raise (its resource capability dropped first).
void limit_child(long memory_mb) {
  drop_resource_capability();
  // Past the output limit a write fails with EFBIG instead of raising SIGXFSZ
  ::signal(SIGXFSZ, SIG_IGN);
  const rlimit capture{kCaptureBytes, kCaptureBytes};
  ::setrlimit(RLIMIT_FSIZE, &capture);
  if (memory_mb > 0) {
    const rlim_t bytes = rlim_t(memory_mb) << 20;
    const rlimit as{bytes, bytes};
    ::setrlimit(RLIMIT_AS, &as);
  }
}

}  // namespace

/// A process plugin (docs/protocol.md): `exec MODE MEMORY_MB ENTRY KIND
/// SCALAR SIGNATURE -- CMD ARGS...` runs CMD in place of this process, its
/// protocol descriptors (3, 4) and captured output inherited, told what to do
/// by the environment, under the memory limit when serving.
int exec_plugin(const std::vector<std::string>& args) {
  const std::string& mode = args[1];
  if (mode == "serve") limit_child(std::strtol(args[2].c_str(), nullptr, 10));
  ::setenv("POLYAUDIT_PROTOCOL", "1", 1);
  ::setenv("POLYAUDIT_MODE", mode.c_str(), 1);
  for (auto [var, k] :
       {std::pair{"POLYAUDIT_ENTRY", 3}, {"POLYAUDIT_KIND", 4}, {"POLYAUDIT_SCALAR", 5}, {"POLYAUDIT_SIGNATURE", 6}})
    if (args[std::size_t(k)] != "-") ::setenv(var, args[std::size_t(k)].c_str(), 1);
  std::vector<char*> argv;
  for (std::size_t k = 8; k < args.size(); ++k) argv.push_back(const_cast<char*>(args[k].c_str()));
  argv.push_back(nullptr);
  ::execvp(argv[0], argv.data());
  handshake(1, fmt::format("cannot run '{}': {}", args[8], std::strerror(errno)));
  return 2;
}

int serve_plugin(const std::vector<std::string>& args) {
  if (args.size() >= 9 && args[0] == "exec" && args[7] == "--") return exec_plugin(args);
  const bool describing = args.size() == 3 && args[0] == "describe";
  if (!describing && !(args.size() == 7 && (args[0] == "serve" || args[0] == "loop"))) {
    handshake(1,
              "serve-plugin: expected 'describe PATH SYMBOL' or '{serve|loop} PATH ENTRY KIND SCALAR MEMORY_MB "
              "SIGNATURE'");
    return 2;
  }
  const std::string& path = args[1];
  if (!describing) limit_child(std::strtol(args[5].c_str(), nullptr, 10));
  void* lib = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!lib) {
    handshake(1, fmt::format("cannot load library: {}", ::dlerror()));
    return 2;
  }
  std::string err;
  if (describing) {
    json entries;
    if (!describe(lib, path, args[2] == "-" ? "" : args[2], &entries, &err)) {
      handshake(1, err);
      return 2;
    }
    handshake(0, entries.dump());
    return 0;
  }
  const std::string& entry = args[2];
  const auto kind = parse_kind(args[3]);
  const long index = table_index(entry);
  void* fn = nullptr;
  if (index >= 0) {
    const auto* table = static_cast<const polyaudit_info*>(::dlsym(lib, kTable));
    if (table) fn = reinterpret_cast<void*>(entry_at(table, std::size_t(index)).fn);
  } else {
    fn = ::dlsym(lib, entry.c_str());
  }
  if (!fn || !kind) {
    handshake(1, fmt::format("no function '{}' in {}", entry, path));
    return 2;
  }
  // The kind's signature, or ray-mesh's spawn signature (told the spawn face: the host allows it for ray-mesh only)
  const KindModule& m = kind_module(*kind);
  const bool spawn = args[6] == "spawn";
  const Signature signature = spawn ? Signature{kind_calls::ray_mesh_spawn_double, kind_calls::ray_mesh_spawn_float}
                                    : Signature{m.call_double, m.call_float};
  // A batch form beside a symbol (plugin.h), for the point and ray images, plain signature
  BatchForm batch;
  const bool point_image = *kind == Kind::point_in_polygon, ray_image = *kind == Kind::ray_triangle;
  if (index < 0 && !spawn && (point_image || ray_image))
    batch = {::dlsym(lib, (entry + "_batch").c_str()), ray_image, args[4] == "float"};
  if (args[0] == "loop") return loop(fn, signature, args[4] == "float");
  handshake(0, "");
  return batch.fn ? serve_batches(batch) : serve(fn, signature, args[4] == "float");
}

}  // namespace polyaudit
