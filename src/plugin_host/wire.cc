#include "wire.h"

#include <unistd.h>

#include <cerrno>

namespace polyaudit::plugin_wire {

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

void append_request(const Case& c, std::uint32_t seq, std::vector<char>* out) {
  thread_local std::vector<double> data;  // reused: no allocation per request
  data.clear();
  append_coordinates(c, data);
  for (std::size_t s : c.ring_start) data.push_back(double(s));  // a multipolygon's rings, after its query
  for (const Face& f : c.faces)                                  // a mesh's faces, likewise
    for (unsigned v : f) data.push_back(double(v));
  if (c.spawn_face >= 0) data.push_back(double(c.spawn_face));  // a spawn case's face, after them (3 m + 1 values)
  const std::uint32_t header[3] = {std::uint32_t(vertex_count(c)), std::uint32_t(data.size()), seq};
  const char* h = reinterpret_cast<const char*>(header);
  const char* d = reinterpret_cast<const char*>(data.data());
  out->insert(out->end(), h, h + sizeof header);
  out->insert(out->end(), d, d + data.size() * sizeof(double));
}

void handshake(std::int32_t status, const std::string& msg) {
  const std::int32_t len = std::int32_t(msg.size());
  write_all(kReplyFd, &status, sizeof status);
  write_all(kReplyFd, &len, sizeof len);
  write_all(kReplyFd, msg.data(), msg.size());
}

}  // namespace polyaudit::plugin_wire
