// A small file system of a test's own, mounted over a fresh folder, for the failures a
// plain folder cannot show when the tests run as root (root writes through permissions):
// a full disk (tmpfs of a few pages) and a read-only folder (the tmpfs remounted read-only).
// Mounting needs CAP_SYS_ADMIN; without it mounted() is false and why() says so, and the
// test skips with that message or uses a stand-in.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace ctl::test_support {

class ScratchMount {
 public:
  // A tmpfs of `bytes` (rounded up to pages by the kernel) at `dir`, which is created.
  ScratchMount(std::filesystem::path dir, std::size_t bytes);
  ~ScratchMount();  // unmounts (lazily, so a file left open cannot keep it)
  ScratchMount(const ScratchMount&) = delete;
  ScratchMount& operator=(const ScratchMount&) = delete;

  bool mounted() const { return mounted_; }
  const std::string& why() const { return why_; }
  const std::filesystem::path& dir() const { return dir_; }

  // Remounts it read-only: every write below it fails with EROFS, for root too.
  bool makeReadOnly();
  // Fills the free space with a file named `name`, so that the next write fails with
  // ENOSPC; false when the disk did not fill.
  bool fill(const std::string& name = ".filler");

 private:
  std::filesystem::path dir_;
  bool mounted_ = false;
  std::string why_;
};

}  // namespace ctl::test_support
