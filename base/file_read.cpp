#include "base/file_read.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace ctl::base {
namespace {

const char* typeName(mode_t mode) {
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "not a regular file";
}

std::string cannotRead(const std::filesystem::path& path, std::string_view why) {
  return fmt::format("cannot read '{}': {}", path.string(), why);
}

// An open descriptor on a regular file, or -1 and `error`. O_NONBLOCK: opening a FIFO
// with no writer must not wait; it is cleared again for the read.
int openRegular(const std::filesystem::path& path, std::string& error, struct stat& st) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) {
    error = cannotRead(path, std::strerror(errno));
    return -1;
  }
  if (::fstat(fd, &st) != 0) {
    error = cannotRead(path, std::strerror(errno));
    ::close(fd);
    return -1;
  }
  if (!S_ISREG(st.st_mode)) {
    error = cannotRead(path, fmt::format("it is {}, not a file", typeName(st.st_mode)));
    ::close(fd);
    return -1;
  }
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  return fd;
}

}  // namespace

std::string fileTypeName(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return "nothing";
  return typeName(st.st_mode);
}

std::optional<std::string> readFile(const std::filesystem::path& path, std::string& error,
                                    std::size_t maxBytes) {
  struct stat st {};
  const int fd = openRegular(path, error, st);
  if (fd < 0) return std::nullopt;
  if (std::size_t(st.st_size) > maxBytes) {
    error = cannotRead(path, fmt::format("it is {} bytes, more than the limit of {}",
                                         std::size_t(st.st_size), maxBytes));
    ::close(fd);
    return std::nullopt;
  }
  std::string out;
  out.reserve(std::size_t(st.st_size));
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      error = cannotRead(path, std::strerror(errno));
      ::close(fd);
      return std::nullopt;
    }
    if (n == 0) break;
    out.append(buf, std::size_t(n));
    if (out.size() > maxBytes) {  // it grew while being read
      error = cannotRead(path, fmt::format("it is more than the limit of {} bytes", maxBytes));
      ::close(fd);
      return std::nullopt;
    }
  }
  ::close(fd);
  return out;
}

std::optional<std::string> notReadableFile(const std::filesystem::path& path) {
  std::string error;
  struct stat st {};
  const int fd = openRegular(path, error, st);
  if (fd < 0) return error;
  ::close(fd);
  return std::nullopt;
}

}  // namespace ctl::base
