#include "live/file_watch.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace ctl::live {
namespace fs = std::filesystem;

namespace {

constexpr uint32_t kEvents =
    IN_CLOSE_WRITE | IN_MOVED_TO | IN_MOVED_FROM | IN_CREATE | IN_DELETE | IN_ATTRIB;

fs::path absoluteNormal(const fs::path& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  return (ec ? p : a).lexically_normal();
}

}  // namespace

FileWatch::FileWatch() {
  fd_ = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (fd_ < 0) error_ = std::string("inotify: ") + std::strerror(errno);
  wake_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (wake_ < 0 && error_.empty()) error_ = std::string("eventfd: ") + std::strerror(errno);
}

FileWatch::~FileWatch() {
  if (fd_ >= 0) ::close(fd_);
  if (wake_ >= 0) ::close(wake_);
}

void FileWatch::watch(const std::vector<fs::path>& files) {
  if (!ok()) return;
  for (const auto& [wd, folder] : folders_) ::inotify_rm_watch(fd_, wd);
  folders_.clear();
  files_.clear();
  std::set<fs::path> folders;
  for (const auto& f : files) {
    const fs::path a = absoluteNormal(f);
    files_.insert(a);
    folders.insert(a.parent_path());
  }
  for (const auto& folder : folders) {
    const int wd = ::inotify_add_watch(fd_, folder.c_str(), kEvents);
    if (wd >= 0) folders_[wd] = folder;  // a folder that is missing has no file to change
  }
  drain();  // events from before this call belong to the build that just read the files
}

bool FileWatch::drain() {
  bool changed = false;
  alignas(inotify_event) char buffer[16384];
  for (;;) {
    const ssize_t n = ::read(fd_, buffer, sizeof buffer);
    if (n <= 0) break;
    for (ssize_t at = 0; at < n;) {
      const auto* e = reinterpret_cast<const inotify_event*>(buffer + at);
      at += ssize_t(sizeof(inotify_event) + e->len);
      auto folder = folders_.find(e->wd);
      if (folder == folders_.end() || e->len == 0) continue;
      if (files_.count(folder->second / e->name)) changed = true;
    }
  }
  return changed;
}

bool FileWatch::wait(std::chrono::milliseconds timeout, std::chrono::milliseconds settle) {
  if (!ok()) return false;
  using Clock = std::chrono::steady_clock;
  const auto end = Clock::now() + timeout;
  bool changed = false;
  for (;;) {
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - Clock::now());
    if (changed) left = settle;  // the burst is over when `settle` passes without an event
    if (left.count() < 0) left = std::chrono::milliseconds(0);
    pollfd fds[2] = {{fd_, POLLIN, 0}, {wake_, POLLIN, 0}};
    const int r = ::poll(fds, 2, int(left.count()));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return changed;  // timed out (or settled)
    if (fds[1].revents & POLLIN) {
      uint64_t v;
      [[maybe_unused]] ssize_t n = ::read(wake_, &v, sizeof v);
      return changed;
    }
    if (drain())
      changed = true;
    else if (!changed && Clock::now() >= end)
      return false;
  }
}

void FileWatch::interrupt() {
  if (wake_ < 0) return;
  const uint64_t one = 1;
  [[maybe_unused]] ssize_t n = ::write(wake_, &one, sizeof one);
}

}  // namespace ctl::live
