#include "polyaudit/plugin_host/plugin_host.h"

#include <dlfcn.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>
#include <unordered_map>
#include <vector>

#include <fmt/format.h>

#include "polyaudit/geom/affine.h"
#include "polyaudit/geom/project.h"
#include "polyaudit/plugin.h"

namespace polyaudit {
namespace {

std::string g_server;
int g_timeout_ms = 1000;

// The child's requests and replies travel on descriptors of their own, so
// that whatever a plugin does with 0, 1 and 2 (prints, raw writes, closing
// them) never touches the protocol. Its stdout and stderr go to its capture
// file, never parsed; stdin is /dev/null.
constexpr int kRequestFd = 3;
constexpr int kReplyFd = 4;
/// The most a plugin's captured output grows to (RLIMIT_FSIZE in the child;
/// writes past it fail, they do not kill the child).
constexpr rlim_t kCaptureBytes = rlim_t(1) << 20;

// --- the wire: one request, one reply, native byte order (same machine) -----

struct Reply {
  std::int32_t ret;
  double values[3];
};

bool write_all(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w, n -= std::size_t(w);
  }
  return true;
}

bool read_all(int fd, void* data, std::size_t n) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t r = ::read(fd, p, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r, n -= std::size_t(r);
  }
  return true;
}

/// The request for a case: vertex count, then every double the signature takes.
std::vector<double> encode(const Case& c) {
  std::vector<double> d;
  if (is_ray_kind(c.kind)) {
    for (Point3 p : c.polygon3) d.insert(d.end(), {p.x, p.y, p.z});
    d.insert(d.end(),
             {c.ray.origin.x, c.ray.origin.y, c.ray.origin.z, c.ray.direction.x, c.ray.direction.y, c.ray.direction.z});
  } else {
    for (Point2 p : c.polygon2) d.insert(d.end(), {p.x, p.y});
    d.insert(d.end(), {c.query2.x, c.query2.y});
  }
  return d;
}

std::size_t vertices(const Case& c) { return is_ray_kind(c.kind) ? c.polygon3.size() : c.polygon2.size(); }

Side side_of(int r) {
  switch (r) {
    case 0: return Side::outside;
    case 1: return Side::inside;
    case 2: return Side::boundary;
  }
  return static_cast<Side>(100 + r);  // outside the answer set: invalid-answer
}

Hit hit_of(int r) {
  switch (r) {
    case 0: return Hit::miss;
    case 1: return Hit::hit;
    case 2: return Hit::boundary;
  }
  return static_cast<Hit>(100 + r);
}

/// fd moved above the protocol's descriptors, so that dup2 onto 3 and 4 in
/// the child never overwrites the other pipe end.
int above_protocol_fds(int fd) {
  if (fd > kReplyFd) return fd;
  const int moved = ::fcntl(fd, F_DUPFD_CLOEXEC, kReplyFd + 1);
  ::close(fd);
  return moved;
}

/// One child process serving one plugin.
class Child {
 public:
  ~Child() { stop(); }

  /// Starts the server; false and *err (the child's own words) on failure.
  bool start(const std::string& spec, Kind kind, const std::string& capture, std::string* err) {
    int to_child[2], from_child[2];
    if (::pipe2(to_child, O_CLOEXEC) != 0 || ::pipe2(from_child, O_CLOEXEC) != 0) {
      *err = fmt::format("pipe: {}", std::strerror(errno));
      return false;
    }
    for (int* fd : {&to_child[0], &to_child[1], &from_child[0], &from_child[1]}) *fd = above_protocol_fds(*fd);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, to_child[0], kRequestFd);
    posix_spawn_file_actions_adddup2(&fa, from_child[1], kReplyFd);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 1, capture.empty() ? "/dev/null" : capture.c_str(),
                                     O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    const std::string k(name(kind));
    std::vector<std::string> args{g_server, "serve-plugin", spec, k};
    std::vector<char*> argv;
    argv.reserve(args.size() + 1);
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int rc = ::posix_spawn(&pid_, g_server.c_str(), &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    ::close(to_child[0]);
    ::close(from_child[1]);
    in_ = to_child[1], out_ = from_child[0];
    if (rc != 0) {
      *err = fmt::format("cannot start {}: {}", g_server, std::strerror(rc));
      stop();
      return false;
    }
    // Handshake: status, then a message
    std::int32_t status = -1, len = 0;
    if (!read_all(out_, &status, sizeof status) || !read_all(out_, &len, sizeof len) || len < 0 || len > 4096) {
      *err = "the plugin server died while loading the plugin";
      stop();
      return false;
    }
    std::string msg(std::size_t(len), '\0');
    read_all(out_, msg.data(), msg.size());
    if (status != 0) {
      *err = msg;
      stop();
      return false;
    }
    return true;
  }

  bool running() const { return pid_ > 0; }
  /// The wait status of the last child that crashed (-1: unknown).
  int exit_status() const { return exit_status_; }

  /// Sends one case; the outcome says whether it answered.
  Outcome ask(const Case& c, Reply* reply) {
    std::vector<char> request;
    append_request(c, &request);
    if (!write_all(in_, request.data(), request.size())) return died();
    return receive(reply);
  }

  /// Sends several requests in one write (at most kBatchBytes, less than a
  /// pipe's capacity, so the write cannot block on a hung child), then reads
  /// the replies one by one, each within the timeout. Returns the outcomes of
  /// a prefix of the cases, up to and including the first that did not answer:
  /// the child answers in order, so that one crashed or hung on it.
  std::vector<Outcome> ask_batch(const std::vector<Case>& cases, std::vector<Reply>* replies) {
    std::vector<Outcome> out;
    std::vector<char> request;
    for (std::size_t first = 0; first < cases.size();) {
      request.clear();
      std::size_t last = first;
      while (last < cases.size()) {
        const std::size_t before = request.size();
        append_request(cases[last], &request);
        if (request.size() > kBatchBytes) {
          request.resize(before);
          break;
        }
        ++last;
      }
      // A case too big for a batch, or a child already gone: call() asks on its own
      if (last == first || !write_all(in_, request.data(), request.size())) return out;
      for (std::size_t k = first; k < last; ++k) {
        replies->emplace_back();
        out.push_back(receive(&replies->back(), last - k - 1));
        if (out.back() != Outcome::answered) return out;
      }
      first = last;
    }
    return out;
  }

 private:
  static constexpr std::size_t kBatchBytes = 32 * 1024;

  static void append_request(const Case& c, std::vector<char>* out) {
    const std::vector<double> data = encode(c);
    const std::uint32_t header[2] = {std::uint32_t(vertices(c)), std::uint32_t(data.size())};
    const char* h = reinterpret_cast<const char*>(header);
    const char* d = reinterpret_cast<const char*>(data.data());
    out->insert(out->end(), h, h + sizeof header);
    out->insert(out->end(), d, d + data.size() * sizeof(double));
  }

  /// The next reply, within the timeout. `expected` more replies are on
  /// their way, so one read may take them all (they are kept in rx_).
  Outcome receive(Reply* reply, std::size_t expected = 0) {
    const std::size_t want = sizeof *reply * (1 + expected);
    while (rx_.size() < sizeof *reply) {
      pollfd p{out_, POLLIN, 0};
      int ready;
      do ready = ::poll(&p, 1, g_timeout_ms);
      while (ready < 0 && errno == EINTR);
      if (ready == 0) {
        ::kill(pid_, SIGKILL);
        stop();
        return Outcome::timed_out;
      }
      char buf[64 * sizeof(Reply)];
      ssize_t r;
      do r = ::read(out_, buf, std::min(sizeof buf, want - rx_.size()));
      while (r < 0 && errno == EINTR);
      if (r <= 0) return died();
      rx_.insert(rx_.end(), buf, buf + r);
    }
    std::memcpy(reply, rx_.data(), sizeof *reply);
    rx_.erase(rx_.begin(), rx_.begin() + sizeof *reply);
    return Outcome::answered;
  }

  /// The child stopped answering: its wait status, once it has exited (a
  /// child that closed its pipe but lives on is killed after 200 ms).
  Outcome died() {
    exit_status_ = -1;
    for (int waited_ms = 0; pid_ > 0 && waited_ms < 200; waited_ms += 5) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        exit_status_ = status;
        pid_ = -1;
        break;
      }
      ::usleep(5000);
    }
    stop();
    return Outcome::crashed;
  }
  void stop() {
    if (in_ >= 0) ::close(in_);
    if (out_ >= 0) ::close(out_);
    in_ = out_ = -1;
    rx_.clear();
    if (pid_ > 0) {
      int status = 0;
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, &status, 0);
    }
    pid_ = -1;
  }
  pid_t pid_ = -1;
  int exit_status_ = -1;
  int in_ = -1, out_ = -1;
  std::vector<char> rx_;  ///< received bytes not yet taken as a reply
};

/// The transform stage polyaudit runs for a barycentric plugin under affine
/// maps: f(p) rounded in double, each row left to right.
Point3 transform_in_double(const Affine3& f, Point3 p) { return apply_affine(f, p); }

/// An affine-barycentric case as the plugin's 2D barycentric call: the image
/// in double, projected along the dominant axis of its normal (barycentric
/// coordinates survive that projection, an affine bijection of the plane).
Case as_barycentric_call(const Case& c) {
  Polygon3 img;
  for (Point3 v : c.polygon3) img.push_back(transform_in_double(c.transform, v));
  const Point3 q = transform_in_double(c.transform, c.query3);
  const int axis = triangle_axis(img[0], img[1], img[2]);
  Case b;
  b.kind = Kind::barycentric;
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
  if (is_point_kind(kind)) {
    a.side = side_of(r.ret);
  } else if (is_ray_kind(kind)) {
    a.ray.hit = hit_of(r.ret);
    a.ray.t = r.values[0];
  } else {
    a.bary.degenerate = r.ret != 0;
    a.bary.lambda = {r.values[0], r.values[1], r.values[2]};
  }
  return a;
}

/// A 64-bit FNV-1a hash of a case's bits, for the prefetched answers.
std::uint64_t case_hash(const Case& c) {
  std::uint64_t h = 0xcbf29ce484222325ull ^ std::uint64_t(c.kind);
  auto mix = [&h](double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    for (int i = 0; i < 8; ++i) h = (h ^ ((bits >> (8 * i)) & 0xff)) * 0x100000001b3ull;
  };
  for (const double v : encode(c)) mix(v);
  return h;
}

/// A Scratch's connection to plugins: one child per plugin, restarted after a
/// crash, with the answers of the last prefetched batch.
class ProcessCaller : public ExternalCaller {
 public:
  ImplAnswer call(const Impl& impl, const Case& given) override {
    // Under affine maps a barycentric plugin answers the transformed, projected triangle
    const Case c = given.kind == Kind::affine_barycentric ? as_barycentric_call(given) : given;
    Plugin& p = plugins_[impl.name];
    const auto range = p.prefetched.equal_range(case_hash(c));
    for (auto it = range.first; it != range.second; ++it)
      if (bitwise_equal(it->second.first, c)) return it->second.second;
    Reply r{};
    Outcome o = Outcome::crashed;
    if (start(impl, p, c.kind)) o = p.child.ask(c, &r);
    return answer_of(c.kind, o, r, p.child.exit_status());
  }

  void prefetch(const Impl& impl, const std::vector<Case>& given) override {
    Plugin& p = plugins_[impl.name];
    p.prefetched.clear();
    if (given.empty()) return;
    std::vector<Case> cases;
    cases.reserve(given.size());
    for (const Case& g : given) cases.push_back(g.kind == Kind::affine_barycentric ? as_barycentric_call(g) : g);
    if (!start(impl, p, cases[0].kind)) return;  // each call() reports the crash itself
    std::vector<Reply> replies;
    const std::vector<Outcome> outcomes = p.child.ask_batch(cases, &replies);
    for (std::size_t k = 0; k < outcomes.size(); ++k)
      p.prefetched.emplace(case_hash(cases[k]), std::make_pair(cases[k], answer_of(cases[k].kind, outcomes[k],
                                                                                   replies[k], p.child.exit_status())));
  }

 private:
  struct Plugin {
    Child child;
    std::unordered_multimap<std::uint64_t, std::pair<Case, ImplAnswer>> prefetched;
  };
  static bool start(const Impl& impl, Plugin& p, Kind kind) {
    std::string err;
    return p.child.running() || p.child.start(impl.plugin, kind, impl.plugin_output, &err);
  }
  std::map<std::string, Plugin> plugins_;
};

std::unique_ptr<ExternalCaller> make_caller() { return std::make_unique<ProcessCaller>(); }

std::pair<std::string, std::string> split_spec(const std::string& spec) {
  const std::size_t colon = spec.rfind(':');
  if (colon == std::string::npos) return {spec, ""};
  return {spec.substr(0, colon), spec.substr(colon + 1)};
}

/// Buffered reads of stdin for the plugin server: a batch of requests in a
/// few system calls. (Replies are written one by one, so that a hang or a
/// crash is always attributed to the case being answered.)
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

 private:
  char buf_[64 * 1024];
  std::size_t pos_ = 0, end_ = 0;
};

void handshake(std::int32_t status, const std::string& msg) {
  const std::int32_t len = std::int32_t(msg.size());
  write_all(kReplyFd, &status, sizeof status);
  write_all(kReplyFd, &len, sizeof len);
  write_all(kReplyFd, msg.data(), msg.size());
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

}  // namespace

bool plugin_kind_supported(Kind k) {
  return is_point_kind(k) || is_ray_kind(k) || k == Kind::barycentric || k == Kind::affine_barycentric;
}

Impl make_plugin_impl(const std::string& spec, Kind kind, Policy policy, FillRule fill) {
  Impl i;
  i.name = "plugin:" + split_spec(spec).second;
  i.algorithm = i.name;
  i.summary = "user plugin " + spec;
  i.kinds = {kind};
  i.policy = policy;
  i.fill_rule = fill;
  i.lane = Lane::float64;
  i.plugin = spec;
  i.plugin_output = output_capture_path(i.name);
  if (kind == Kind::affine_barycentric) i.affine_transform = transform_in_double;  // for flip provenance
  return i;
}

bool probe_plugin(const std::string& spec, Kind kind, std::string* err) {
  Child c;
  return c.start(spec, kind == Kind::affine_barycentric ? Kind::barycentric : kind, "", err);
}

void enable_plugins(const std::string& server, int timeout_ms) {
  // A child that dies while a request is being written must give EPIPE, not kill polyaudit
  ::signal(SIGPIPE, SIG_IGN);
  g_server = server;
  g_timeout_ms = timeout_ms;
  set_external_caller_factory(make_caller);
}

int serve_plugin(const std::string& spec, Kind kind) {
  // The captured output is bounded: past the limit a write fails with EFBIG
  // instead of raising SIGXFSZ
  ::signal(SIGXFSZ, SIG_IGN);
  const rlimit capture{kCaptureBytes, kCaptureBytes};
  ::setrlimit(RLIMIT_FSIZE, &capture);
  const auto [path, symbol] = split_spec(spec);
  if (symbol.empty()) {
    handshake(1, fmt::format("'{}': expected PATH.so:SYMBOL", spec));
    return 2;
  }
  void* lib = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!lib) {
    handshake(1, fmt::format("cannot load library: {}", ::dlerror()));
    return 2;
  }
  void* fn = ::dlsym(lib, symbol.c_str());
  if (!fn) {
    handshake(1, fmt::format("no symbol '{}' in {}", symbol, path));
    return 2;
  }
  handshake(0, "");
  std::vector<double> d;
  InputBuffer in;
  for (;;) {
    std::uint32_t header[2];
    if (!in.read(header, sizeof header)) return 0;  // the parent closed the pipe
    d.resize(header[1]);
    if (!in.read(d.data(), d.size() * sizeof(double))) return 0;
    const std::size_t n = header[0];
    Reply r{};
    if (is_point_kind(kind)) {
      r.ret = reinterpret_cast<polyaudit_point_fn>(fn)(d.data(), n, d[2 * n], d[2 * n + 1]);
    } else if (is_ray_kind(kind)) {
      r.ret = reinterpret_cast<polyaudit_ray_fn>(fn)(d.data(), n, &d[3 * n], &d[3 * n + 3], &r.values[0]);
    } else {
      r.ret = reinterpret_cast<polyaudit_barycentric_fn>(fn)(d.data(), d[6], d[7], r.values);
    }
    if (!write_all(kReplyFd, &r, sizeof r)) return 0;
  }
}

}  // namespace polyaudit
