#include "io/text_file.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace polyaudit {

bool read_text_file(const std::string& path, std::string* text, std::string* err) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *err = fmt::format("{}: cannot open: {}", path, std::strerror(errno));
    return false;
  }
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) {
    *err = fmt::format("{}: cannot read: {}", path, std::strerror(errno));
    return false;
  }
  *text = std::move(buf).str();
  return true;
}

namespace {

/// Writes all of text to fd; false with errno set.
bool write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += std::size_t(n);
  }
  return true;
}

}  // namespace

bool writable_target(const std::string& path, std::string* err) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return true;  // not there yet: created as a regular file
  if (S_ISREG(st.st_mode)) return true;
  *err = fmt::format("{}: is not a regular file ({}): polyaudit replaces only regular files", path,
                     S_ISDIR(st.st_mode)    ? "a folder"
                     : S_ISCHR(st.st_mode)  ? "a character device"
                     : S_ISBLK(st.st_mode)  ? "a block device"
                     : S_ISFIFO(st.st_mode) ? "a FIFO"
                     : S_ISSOCK(st.st_mode) ? "a socket"
                                            : "not a file");
  return false;
}

bool write_file_atomically(const std::string& path, const std::string& text, std::string* err) {
  if (!writable_target(path, err)) return false;
  // A fresh temporary beside the target (mkstemp: O_CREAT | O_EXCL, never through a symlink), then a rename
  const std::size_t slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  std::string tmp = fmt::format("{}.{}.polyaudit-XXXXXX", dir, base);
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) {
    *err = fmt::format("{}: cannot write a temporary file beside it: {}", path, std::strerror(errno));
    return false;
  }
  // The mode a new file gets (mkstemp's is 0600), or the replaced file's
  struct stat old {};
  const mode_t umask_now = ::umask(0);
  ::umask(umask_now);
  const mode_t mode = ::stat(path.c_str(), &old) == 0 ? (old.st_mode & 07777) : (0666 & ~umask_now);
  const bool written = write_all(fd, text) && ::fchmod(fd, mode) == 0;
  const int write_errno = errno;
  const bool closed = ::close(fd) == 0;
  if (!written || !closed || std::rename(tmp.c_str(), path.c_str()) != 0) {
    *err = fmt::format("{}: cannot write: {}", path, std::strerror(written && closed ? errno : write_errno));
    ::unlink(tmp.c_str());
    return false;
  }
  return true;
}

int lock_file(const std::string& path, std::string* err) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    *err = fmt::format("{}: cannot open to lock it: {}", path, std::strerror(errno));
    return -1;
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return fd;
  *err = errno == EWOULDBLOCK ? fmt::format("{}: in use by another polyaudit run (it holds the lock)", path)
                              : fmt::format("{}: cannot lock: {}", path, std::strerror(errno));
  ::close(fd);
  return -1;
}

std::string content_hash(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ull;
  return fmt::format("{:016x}", h);
}

}  // namespace polyaudit
