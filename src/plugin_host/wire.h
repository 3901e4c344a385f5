#pragma once
// Private to src/plugin_host: the wire between polyaudit and a plugin's child
// process. One request, one reply, native byte order (same machine), on
// descriptors of their own (3: requests, 4: replies), so that whatever a
// plugin does with 0, 1 and 2 never touches the protocol.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cases/case.h"

namespace polyaudit::plugin_wire {

inline constexpr int kRequestFd = 3;
inline constexpr int kReplyFd = 4;
/// The longest handshake message (a library's descriptors as JSON).
inline constexpr std::int32_t kMaxMessage = 1 << 20;

/// A request is a header {vertex count, number of doubles, sequence number},
/// then the doubles of case_coordinates (the order of the signature) and,
/// for a multipolygon, its ring_start (rings + 1 integers, exact as doubles),
/// for a mesh its faces (3 integers each) and, for a spawn case, its spawn
/// face; the reply is (docs/protocol.md, which process plugins speak too):
struct Reply {
  std::int32_t ret;
  std::uint32_t seq;  ///< the request's sequence number: a reply to another request breaks the protocol
  double values[3];   ///< t for rays, lambda for barycentric
};
static_assert(sizeof(Reply) == 32);

bool write_all(int fd, const void* data, std::size_t n);
bool read_all(int fd, void* data, std::size_t n);

/// Appends a case's request (header with sequence number `seq`, and doubles) to *out.
void append_request(const Case& c, std::uint32_t seq, std::vector<char>* out);

/// The child's first words: status 0 and a message (the descriptors, when
/// describing), or nonzero and what went wrong.
void handshake(std::int32_t status, const std::string& msg);

}  // namespace polyaudit::plugin_wire
