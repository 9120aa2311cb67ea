#include "runtime/output/manifest.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>

#include "base/atomic_write.h"

namespace ctl::runtime {
namespace fs = std::filesystem;
namespace {

bool hex32(std::string_view s) {
  if (s.size() != 32) return false;
  for (char c : s)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  return true;
}

// The next space-separated word of `line` from `pos`.
std::string_view word(std::string_view line, size_t& pos) {
  while (pos < line.size() && line[pos] == ' ') ++pos;
  const size_t start = pos;
  while (pos < line.size() && line[pos] != ' ') ++pos;
  return line.substr(start, pos - start);
}

// The entries of a log's text; `lines` counts the entry lines read.
Manifest parse(std::string_view text, size_t& lines) {
  Manifest m;
  lines = 0;
  const size_t headerEnd = text.find('\n');
  if (headerEnd == std::string_view::npos || text.substr(0, headerEnd) != kManifestHeader) return m;
  size_t start = headerEnd + 1;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    if (end == std::string_view::npos) break;  // torn: its writer died mid-line
    const std::string_view line = text.substr(start, end - start);
    start = end + 1;
    size_t pos = 0;
    const std::string_view frame = word(line, pos), hash = word(line, pos),
                           fileHash = word(line, pos);
    while (pos < line.size() && line[pos] == ' ') ++pos;
    const std::string_view file = line.substr(pos);
    int value = 0;
    bool numeric = !frame.empty() && frame.size() <= 10;
    const size_t sign = !frame.empty() && frame[0] == '-' ? 1 : 0;
    numeric = numeric && frame.size() > sign;
    for (size_t i = sign; numeric && i < frame.size(); ++i) {
      numeric = frame[i] >= '0' && frame[i] <= '9';
      value = value * 10 + (frame[i] - '0');
    }
    if (!numeric || !hex32(hash) || !hex32(fileHash) || file.empty()) continue;
    ++lines;
    m[std::string(file)] = ManifestEntry{sign ? -value : value, std::string(hash),
                                         std::string(fileHash), std::string(file)};
  }
  return m;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// An fcntl lock on the whole of the folder's lock file; -1 and `error` when it cannot be
// had. fcntl, not flock: NFS honours fcntl locks across machines.
int lockFolder(const fs::path& dir, short type, std::string& error) {
  const fs::path path = dir / kManifestLockName;
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    error = fmt::format("cannot open the lock '{}': {}", path.string(), std::strerror(errno));
    return -1;
  }
  struct flock lk {};
  lk.l_type = type;
  lk.l_whence = SEEK_SET;
  int rc;
  while ((rc = ::fcntl(fd, F_SETLKW, &lk)) != 0 && errno == EINTR) {
  }
  if (rc != 0) {
    error = fmt::format("cannot lock '{}': {}{}", path.string(), std::strerror(errno),
                        errno == ENOLCK ? " (on NFS: is the lock daemon running, is the folder "
                                          "mounted without 'nolock'?)"
                                        : "");
    ::close(fd);
    return -1;
  }
  return fd;
}

void unlockFolder(int fd) {
  struct flock lk {};
  lk.l_type = F_UNLCK;
  lk.l_whence = SEEK_SET;
  ::fcntl(fd, F_SETLK, &lk);
  ::close(fd);
}

bool writeAll(int fd, std::string_view text, off_t at) {
  while (!text.empty()) {
    const ssize_t n = ::pwrite(fd, text.data(), text.size(), at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    text.remove_prefix(size_t(n));
    at += n;
  }
  return true;
}

// Rewrites the log with one line per file, under the exclusive lock, re-reading it there
// (it may have grown since the caller read it). A writer opens the log only while it holds
// the lock, so none is left appending to the replaced file.
void compact(const fs::path& dir) {
  std::string error;
  const int lock = lockFolder(dir, F_WRLCK, error);
  if (lock < 0) return;  // a read-only folder: read, never compacted
  size_t lines = 0;
  const Manifest m = parse(slurp(dir / kManifestName), lines);
  if (lines > m.size()) {
    std::string text = std::string(kManifestHeader) + "\n";
    for (const auto& [file, e] : m) text += manifestLine(e) + "\n";
    // A failed compaction leaves the log as it was: it is only ever shorter, never needed.
    (void)base::writeFileAtomic(dir / kManifestName, text);
  }
  unlockFolder(lock);
}

}  // namespace

std::string manifestLine(const ManifestEntry& e) {
  return fmt::format("{} {} {} {}", e.frame, e.hash, e.fileHash, e.file);
}

Manifest readManifest(const fs::path& dir) {
  // No lock to read: the log only grows (a torn last line is skipped) and a compaction
  // replaces it by a rename, so any open sees a whole log.
  size_t lines = 0;
  Manifest m = parse(slurp(dir / kManifestName), lines);
  const size_t superseded = lines - m.size();
  if (superseded > m.size() && superseded > 64) compact(dir);
  return m;
}

bool recordFrame(const fs::path& dir, const ManifestEntry& entry, std::string& error, bool sync) {
  const int lock = lockFolder(dir, F_WRLCK, error);
  if (lock < 0) return false;
  const fs::path path = dir / kManifestName;
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  bool ok = fd >= 0;
  struct stat st {};
  ok = ok && ::fstat(fd, &st) == 0;
  std::string text;
  off_t at = st.st_size;
  if (ok) {
    const std::string header = std::string(kManifestHeader) + "\n";
    std::string head(header.size(), '\0');
    char last = '\n';
    const bool ours = st.st_size >= off_t(header.size()) &&
                      ::pread(fd, head.data(), head.size(), 0) == ssize_t(head.size()) &&
                      head == header;
    if (!ours) {  // new, or not a log of ours: start one
      ok = ::ftruncate(fd, 0) == 0;
      at = 0;
      text = header;
    } else if (::pread(fd, &last, 1, st.st_size - 1) == 1 && last != '\n') {
      text = "\n";  // end a torn line so that this one reads
    }
  }
  text += manifestLine(entry) + "\n";
  ok = ok && writeAll(fd, text, at) && (!sync || ::fsync(fd) == 0);
  if (fd >= 0) ok = ::close(fd) == 0 && ok;
  if (ok && at == 0) base::syncFolder(dir);  // the new log's name, too
  if (!ok) error = fmt::format("cannot write '{}': {}", path.string(), std::strerror(errno));
  unlockFolder(lock);
  return ok;
}

bool syncManifest(const fs::path& dir, std::string& error) {
  const fs::path path = dir / kManifestName;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  const bool ok = fd >= 0 && ::fsync(fd) == 0;
  if (!ok) error = fmt::format("cannot write '{}': {}", path.string(), std::strerror(errno));
  if (fd >= 0) ::close(fd);
  return ok;
}

}  // namespace ctl::runtime
