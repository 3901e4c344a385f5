#include "child.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>

#include <fmt/format.h>

namespace polyaudit::plugin_wire {
namespace {

/// fd moved above the protocol's descriptors, so that dup2 onto 3 and 4 in
/// the child never overwrites the other pipe end.
int above_protocol_fds(int fd) {
  if (fd > kReplyFd) return fd;
  const int moved = ::fcntl(fd, F_DUPFD_CLOEXEC, kReplyFd + 1);
  ::close(fd);
  return moved;
}

/// Reads n bytes from fd within timeout_ms in all; 0 read, -1 the peer closed, -2 timed out.
int read_within(int fd, void* data, std::size_t n, int timeout_ms) {
  using Clock = std::chrono::steady_clock;
  const auto end = Clock::now() + std::chrono::milliseconds(timeout_ms);
  char* p = static_cast<char*>(data);
  while (n > 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - Clock::now()).count();
    pollfd pf{fd, POLLIN, 0};
    const int ready = left <= 0 ? 0 : ::poll(&pf, 1, int(left));
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) return -2;
    const ssize_t r = ::read(fd, p, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return -1;
    p += r, n -= std::size_t(r);
  }
  return 0;
}

/// The two pipes to a child, above the protocol's descriptors; false and
/// *err (the host out of descriptors, never the plugin's doing), nothing left open.
bool open_pipes(int to_child[2], int from_child[2], std::string* err) {
  to_child[0] = to_child[1] = from_child[0] = from_child[1] = -1;
  int error = 0;
  if (::pipe2(to_child, O_CLOEXEC) != 0 || ::pipe2(from_child, O_CLOEXEC) != 0) error = errno;
  for (int* fd : {&to_child[0], &to_child[1], &from_child[0], &from_child[1]})
    if (*fd >= 0 && (*fd = above_protocol_fds(*fd)) < 0 && error == 0) error = EMFILE;
  if (error == 0) return true;
  *err = fmt::format("polyaudit cannot open pipes to a plugin child: {} (raise `ulimit -n`, or lower --jobs)",
                     std::strerror(error));
  for (int fd : {to_child[0], to_child[1], from_child[0], from_child[1]})
    if (fd >= 0) ::close(fd);
  return false;
}

/// A pipe's capacity: 64 KiB asked for (Linux's default, which a user over
/// the pipe-pages limit does not get), then what the kernel gives.
std::size_t pipe_capacity(int fd) {
  (void)::fcntl(fd, F_SETPIPE_SZ, 64 * 1024);  // refused over the limit: the size stays as it is
  const int size = ::fcntl(fd, F_GETPIPE_SZ);
  return size > 0 ? std::size_t(size) : 4096;  // unknown: one page, the least a pipe has
}

}  // namespace

bool Child::start(const std::string& server, const std::vector<std::string>& args, const std::string& capture,
                  int timeout_ms, std::string* message, std::string* err, const std::vector<char>* input) {
  load_timed_out_ = false;
  sent_ = answered_ = 0;
  int to_child[2], from_child[2];
  if (!open_pipes(to_child, from_child, err)) return false;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, to_child[0], kRequestFd);
  posix_spawn_file_actions_adddup2(&fa, from_child[1], kReplyFd);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, capture.empty() ? "/dev/null" : capture.c_str(),
                                   O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  std::vector<std::string> all{server, "serve-plugin"};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  argv.reserve(all.size() + 1);
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  // A session and process group of its own: a plugin's kill(0, ...) reaches only itself, and
  // stop() kills the whole group, the plugin's own children included
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSID);
  const int rc = ::posix_spawn(&pid_, server.c_str(), &fa, &attr, argv.data(), environ);
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&fa);
  ::close(to_child[0]);
  ::close(from_child[1]);
  in_ = to_child[1], out_ = from_child[0];
  batch_bytes_ = std::min(kBatchBytes, pipe_capacity(in_) / 2);
  batch_cases_ = std::max<std::size_t>(1, pipe_capacity(out_) / 2 / sizeof(Reply));
  if (rc != 0) {
    *err = fmt::format(
        "polyaudit cannot start a plugin child ({}): {} (raise `ulimit -u` or `ulimit -n`, or lower "
        "--jobs)",
        server, std::strerror(rc));
    pid_ = -1;
    stop();
    return false;
  }
  // The loop mode's requests, all before its handshake (their end: the pipe closed)
  if (input) {
    if (!write_all(in_, input->data(), input->size())) {
      *err = "the plugin server died while reading its requests";
      stop();
      return false;
    }
    ::close(in_);
    in_ = -1;
  }
  return read_handshake(timeout_ms, message, err);
}

/// The handshake: status, then a message, within the timeout of a call (a library constructor may hang).
bool Child::read_handshake(int timeout_ms, std::string* message, std::string* err) {
  std::int32_t status = -1, len = 0;
  std::string msg;
  int got = read_within(out_, &status, sizeof status, timeout_ms);
  if (got == 0) got = read_within(out_, &len, sizeof len, timeout_ms);
  if (got == 0 && (len < 0 || len > kMaxMessage)) got = -1;
  if (got == 0) msg.resize(std::size_t(len)), got = read_within(out_, msg.data(), msg.size(), timeout_ms);
  if (got != 0) {
    load_timed_out_ = got == -2;
    *err = load_timed_out_ ? fmt::format(
                                 "the plugin's library did not load within {} ms (a library constructor "
                                 "that hangs?)",
                                 timeout_ms)
                           : "the plugin server died while loading the plugin";
    stop();
    return false;
  }
  if (status != 0) {
    *err = msg;
    stop();
    return false;
  }
  if (message) *message = std::move(msg);
  return true;
}

Outcome Child::ask(const Case& c, int timeout_ms, Reply* reply) {
  std::vector<char> request;
  append_request(c, sent_++, &request);
  if (!write_all(in_, request.data(), request.size())) return died();
  return receive(reply, timeout_ms);
}

std::vector<Outcome> Child::ask_batch(const std::vector<Case>& cases, int timeout_ms,
                                      std::chrono::steady_clock::time_point deadline, std::vector<Reply>* replies) {
  std::vector<Outcome> out;
  std::vector<char> request;
  for (std::size_t first = 0; first < cases.size();) {
    request.clear();
    std::size_t last = first;
    while (last < cases.size()) {
      const std::size_t before = request.size();
      if (last - first == batch_cases_) break;
      append_request(cases[last], sent_++, &request);
      if (request.size() > batch_bytes_) {
        request.resize(before);
        --sent_;
        break;
      }
      ++last;
    }
    // A case too big for a batch, or a child already gone: call() asks on its own
    if (last == first || !write_all(in_, request.data(), request.size())) return out;
    for (std::size_t k = first; k < last; ++k) {
      if (std::chrono::steady_clock::now() >= deadline) {
        stop();  // replies still on their way would answer the next request
        return out;
      }
      replies->emplace_back();
      out.push_back(receive(&replies->back(), timeout_ms, last - k - 1));
      if (out.back() != Outcome::answered) return out;
    }
    first = last;
  }
  return out;
}

/// The next reply, within the timeout. `expected` more replies are on
/// their way, so one read may take them all (they are kept in rx_).
Outcome Child::receive(Reply* reply, int timeout_ms, std::size_t expected) {
  const std::size_t want = sizeof *reply * (1 + expected);
  while (rx_.size() < sizeof *reply) {
    pollfd p{out_, POLLIN, 0};
    int ready;
    do ready = ::poll(&p, 1, timeout_ms);
    while (ready < 0 && errno == EINTR);
    if (ready == 0) {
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
  if (reply->seq != answered_++) {  // an extra reply, or one skipped: no answer of it can be trusted
    stop();
    broke_protocol_ = true;
    return Outcome::crashed;
  }
  broke_protocol_ = false;
  return Outcome::answered;
}

/// The child stopped answering: its wait status, once it has exited (a
/// child that closed its pipe but lives on is killed after 200 ms).
Outcome Child::died() {
  exit_status_ = -1;
  for (int waited_ms = 0; pid_ > 0 && waited_ms < 200; waited_ms += 5) {
    // Seen exited but not reaped (WNOWAIT): its group id stays reserved while stop() kills the group
    siginfo_t info{};
    if (::waitid(P_PID, id_t(pid_), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid_) {
      ::kill(-pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
      exit_status_ = status;
      pid_ = -1;
      break;
    }
    ::usleep(5000);
  }
  stop();
  return Outcome::crashed;
}

void Child::stop() {
  if (in_ >= 0) ::close(in_);
  if (out_ >= 0) ::close(out_);
  in_ = out_ = -1;
  rx_.clear();
  if (pid_ > 0) {
    int status = 0;
    ::kill(-pid_, SIGKILL);  // the child's whole process group: what it started dies with it
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, &status, 0);
  }
  pid_ = -1;
}

}  // namespace polyaudit::plugin_wire
