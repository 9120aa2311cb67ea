// An in-memory file for OpenImageIO's writers (an IOProxy), so an image is encoded whole
// before base/atomic_write puts it on disk. OpenImageIO's own IOVecOutput cannot be read
// back, and libtiff reads its directory back while writing it: a TIFF encoded into one
// had no ImageLength. This one reads, writes and seeks like a file.
#pragma once

#include <OpenImageIO/filesystem.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace ctl::runtime {

class MemoryFile final : public OIIO::Filesystem::IOProxy {
 public:
  MemoryFile() : IOProxy("", IOProxy::Write) {}
  const char* proxytype() const override { return "ctl-memory"; }
  std::size_t read(void* buf, std::size_t size) override;
  std::size_t write(const void* buf, std::size_t size) override;
  std::size_t pread(void* buf, std::size_t size, std::int64_t offset) override;
  std::size_t pwrite(const void* buf, std::size_t size, std::int64_t offset) override;
  std::size_t size() const override { return bytes_.size(); }

  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

}  // namespace ctl::runtime
