#pragma once
// Private to src/plugin_host: one child process serving one plugin (a small
// fork server, restarted after a crash, as libFuzzer's -fork does).
#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

#include "impl/registry.h"
#include "wire.h"

namespace polyaudit::plugin_wire {

class Child {
 public:
  ~Child() { stop(); }

  /// Starts `<server> serve-plugin ARGS...` in a session of its own, its
  /// stdout and stderr appended to `capture` (none: /dev/null), and reads its
  /// handshake within timeout_ms. False and *err (the child's own words) on
  /// failure; *message is the handshake's message. `input`, if given, is written
  /// to the child and its pipe closed before the handshake (the loop mode).
  bool start(const std::string& server, const std::vector<std::string>& args, const std::string& capture,
             int timeout_ms, std::string* message, std::string* err, const std::vector<char>* input = nullptr);
  /// The last start() failed because the library did not load in time.
  bool load_timed_out() const { return load_timed_out_; }

  bool running() const { return pid_ > 0; }
  /// The wait status of the last child that crashed (-1: unknown).
  int exit_status() const { return exit_status_; }
  /// The last failure was a reply to another request than the one due (a
  /// process plugin breaking the protocol: it is stopped, never believed).
  bool broke_protocol() const { return broke_protocol_; }

  /// Sends one case; the outcome says whether it answered within timeout_ms.
  Outcome ask(const Case& c, int timeout_ms, Reply* reply);

  /// Sends several requests in writes of at most half the request pipe's
  /// capacity (kBatchBytes at most), so a write cannot block on a hung child,
  /// and no more requests than half the reply pipe holds replies of, so the
  /// child cannot block on its replies while polyaudit writes; then reads
  /// the replies one by one, each within the timeout. Returns the outcomes of
  /// a prefix of the cases, up to and including the first that did not answer
  /// (the child answers in order, so that one crashed or hung on it). Past
  /// `deadline` it stops asking, and stops the child so no reply is left over.
  std::vector<Outcome> ask_batch(const std::vector<Case>& cases, int timeout_ms,
                                 std::chrono::steady_clock::time_point deadline, std::vector<Reply>* replies);

  void stop();

 private:
  static constexpr std::size_t kBatchBytes = 32 * 1024;
  Outcome receive(Reply* reply, int timeout_ms, std::size_t expected = 0);
  bool read_handshake(int timeout_ms, std::string* message, std::string* err);
  Outcome died();

  std::uint32_t sent_ = 0, answered_ = 0;  ///< requests sent and replies taken since start(): the next seq
  pid_t pid_ = -1;
  int exit_status_ = -1;
  bool load_timed_out_ = false;
  bool broke_protocol_ = false;
  int in_ = -1, out_ = -1;
  std::size_t batch_bytes_ = kBatchBytes, batch_cases_ = kBatchBytes / 32;  ///< from the pipes' capacities
  std::vector<char> rx_;                                                    ///< received bytes not yet taken as a reply
};

}  // namespace polyaudit::plugin_wire
