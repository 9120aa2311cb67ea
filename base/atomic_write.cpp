#include "base/atomic_write.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

#include "base/integer.h"

namespace ctl::base {
namespace fs = std::filesystem;
namespace {

// 0, or the errno of a folder's fsync; a folder that cannot be opened (no read
// permission) still holds its files, and some file systems cannot sync one (EINVAL).
int fsyncFolder(const fs::path& dir) {
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd < 0) return 0;
  const int rc = ::fsync(dfd);
  const int err = errno;
  ::close(dfd);
  return rc != 0 && err != EINVAL ? err : 0;
}

std::uint64_t randomBits() {
  std::uint64_t v = 0;
  if (::getrandom(&v, sizeof v, 0) != sizeof v) {
    // No entropy source: the clock and the address of a local still make collisions
    // unlikely, and O_EXCL makes them harmless.
    v = std::uint64_t(::getpid()) * 0x9e3779b97f4a7c15ull ^ std::uint64_t(uintptr_t(&v)) ^
        std::uint64_t(::time(nullptr));
  }
  return v;
}

// .STEM.tmp-PID-RANDOM.EXT: hidden, the same extension, and the PID that
// removeStaleTemporaries reads back.
fs::path temporaryName(const fs::path& target) {
  return target.parent_path() / fmt::format(".{}.tmp-{}-{:016x}{}", target.stem().string(),
                                            long(::getpid()), randomBits(),
                                            target.extension().string());
}

const char* refusedType(mode_t mode) {
  if (S_ISDIR(mode)) return "it is a directory";
  if (S_ISBLK(mode)) return "it is a block device, not a file";
  if (S_ISSOCK(mode)) return "it is a socket, not a file";
  return nullptr;
}

}  // namespace

AtomicFile::AtomicFile(fs::path path) : path_(std::move(path)) {}

AtomicFile::~AtomicFile() {
  discard();
}

void AtomicFile::discard() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
  temporary_.clear();
}

WriteResult AtomicFile::failWith(std::string why) {
  discard();
  return {false, fmt::format("cannot write '{}': {}", path_.string(), why)};
}

WriteResult AtomicFile::fail(int err) {
  std::string why = std::strerror(err);
  if (err == ENOSPC && !direct_)
    why += existed_ ? "; the previous file is unchanged" : "; nothing was written";
  return failWith(std::move(why));
}

WriteResult AtomicFile::open() {
  // Follow symlinks by hand (at most 40, as the kernel does) to the file to replace.
  target_ = path_;
  struct stat st {};
  for (int hops = 0;; ++hops) {
    if (::lstat(target_.c_str(), &st) != 0) {
      if (errno != ENOENT) return fail(errno);
      existed_ = false;
      break;
    }
    existed_ = true;
    if (!S_ISLNK(st.st_mode)) break;
    if (hops == 40) return fail(ELOOP);
    std::error_code ec;
    const fs::path next = fs::read_symlink(target_, ec);
    if (ec) return fail(ec.value());
    target_ = next.is_absolute() ? next : target_.parent_path() / next;
  }
  if (existed_) {
    if (const char* why = refusedType(st.st_mode)) return failWith(why);
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
      // A device or a FIFO is the destination itself: replacing it with a regular file
      // would break it (root can replace /dev/null). A FIFO blocks here until read.
      direct_ = true;
      fd_ = ::open(target_.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
      return fd_ < 0 ? fail(errno) : WriteResult{};
    }
  }
  for (int attempt = 0; attempt < 100; ++attempt) {
    const fs::path name = temporaryName(target_);
    // O_EXCL: a name that exists (a planted symlink too) is never opened, only skipped.
    fd_ = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd_ >= 0) {
      temporary_ = name;
      break;
    }
    if (errno != EEXIST) return fail(errno);
  }
  if (fd_ < 0) return fail(EEXIST);
  if (existed_ && ::fchmod(fd_, st.st_mode & 07777) != 0) return fail(errno);
  return {};
}

WriteResult AtomicFile::write(std::string_view bytes) {
  if (fd_ < 0) return failWith("the file is not open");
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return fail(errno);
    if (n == 0) return fail(EIO);
    bytes.remove_prefix(std::size_t(n));
  }
  synced_ = false;
  return {};
}

WriteResult AtomicFile::sync() {
  if (fd_ < 0) return failWith("the file is not open");
  if (!direct_ && !synced_) {
    if (::fsync(fd_) != 0) return fail(errno);
    synced_ = true;
  }
  return {};
}

fs::path AtomicFile::folder() const {
  return target_.parent_path().empty() ? fs::path(".") : target_.parent_path();
}

WriteResult AtomicFile::commit(bool syncTheFolder) {
  if (fd_ < 0) return failWith("the file is not open");
  if (direct_) {
    const int fd = fd_;
    fd_ = -1;
    return ::close(fd) != 0 ? fail(errno) : WriteResult{};
  }
  // fsync before rename: after a crash the name holds the old bytes or the new, whole.
  if (WriteResult r = sync(); !r) return r;
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) return fail(errno);
  if (::rename(temporary_.c_str(), target_.c_str()) != 0) return fail(errno);
  temporary_.clear();
  if (!syncTheFolder) return {};
  // The rename itself made durable.
  if (const int err = fsyncFolder(folder()); err != 0) return fail(err);
  return {};
}

WriteResult syncFolder(const fs::path& dir) {
  if (const int err = fsyncFolder(dir); err != 0)
    return {false,
            fmt::format("cannot write the folder '{}': {}", dir.string(), std::strerror(err))};
  return {};
}

WriteResult writeFileAtomic(const fs::path& path, std::string_view bytes) {
  AtomicFile file(path);
  if (WriteResult r = file.open(); !r) return r;
  if (WriteResult r = file.write(bytes); !r) return r;
  return file.commit();
}

void removeStaleTemporaries(const fs::path& path) {
  const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  const std::string prefix = "." + path.stem().string() + ".tmp-";
  const std::string ext = path.extension().string();
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0 || name.size() < prefix.size() + ext.size() ||
        name.compare(name.size() - ext.size(), ext.size(), ext) != 0)
      continue;
    const std::string_view rest = std::string_view(name).substr(prefix.size());
    int pid = 0;
    if (parseUnsignedInt(rest.substr(0, rest.find('-')), pid) && pid > 0 &&
        ::kill(pid_t(pid), 0) != 0 && errno == ESRCH)
      fs::remove(e.path(), ec);
  }
}

}  // namespace ctl::base
