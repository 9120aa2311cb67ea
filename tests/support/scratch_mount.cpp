#include "tests/support/scratch_mount.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

namespace ctl::test_support {

ScratchMount::ScratchMount(std::filesystem::path dir, std::size_t bytes) : dir_(std::move(dir)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (::geteuid() != 0) {
    why_ = "not root: a tmpfs mount needs CAP_SYS_ADMIN";
    return;
  }
  const std::string options = fmt::format("size={},mode=0755", bytes);
  if (::mount("tmpfs", dir_.c_str(), "tmpfs", MS_NOSUID | MS_NODEV, options.c_str()) != 0) {
    why_ = fmt::format("cannot mount a tmpfs at '{}': {}", dir_.string(), std::strerror(errno));
    return;
  }
  mounted_ = true;
}

ScratchMount::~ScratchMount() {
  if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
}

bool ScratchMount::makeReadOnly() {
  return mounted_ && ::mount(nullptr, dir_.c_str(), nullptr,
                             MS_REMOUNT | MS_RDONLY | MS_NOSUID | MS_NODEV, nullptr) == 0;
}

bool ScratchMount::fill(const std::string& name) {
  const std::filesystem::path filler = dir_ / name;
  const int fd = ::open(filler.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return false;
  const std::vector<char> block(4096, 'f');
  bool full = false;
  for (int i = 0; i < 1 << 20 && !full; ++i) {
    std::size_t size = block.size();
    // Down to single bytes, so that not even a partial page is left.
    while (size > 0) {
      const ssize_t n = ::write(fd, block.data(), size);
      if (n > 0) break;
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && errno != ENOSPC) {
        ::close(fd);
        return false;
      }
      size /= 2;
    }
    full = size == 0;
  }
  ::close(fd);
  return full;
}

}  // namespace ctl::test_support
