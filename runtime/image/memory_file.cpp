#include "runtime/image/memory_file.h"

#include <algorithm>
#include <cstring>

namespace ctl::runtime {

std::size_t MemoryFile::read(void* buf, std::size_t size) {
  const std::size_t n = pread(buf, size, m_pos);
  m_pos += std::int64_t(n);
  return n;
}

std::size_t MemoryFile::write(const void* buf, std::size_t size) {
  const std::size_t n = pwrite(buf, size, m_pos);
  m_pos += std::int64_t(n);
  return n;
}

std::size_t MemoryFile::pread(void* buf, std::size_t size, std::int64_t offset) {
  if (offset < 0 || std::size_t(offset) >= bytes_.size()) return 0;
  size = std::min(size, bytes_.size() - std::size_t(offset));
  std::memcpy(buf, bytes_.data() + offset, size);
  return size;
}

std::size_t MemoryFile::pwrite(const void* buf, std::size_t size, std::int64_t offset) {
  if (offset < 0) return 0;
  if (std::size_t(offset) + size > bytes_.size()) bytes_.resize(std::size_t(offset) + size);
  std::memcpy(bytes_.data() + offset, buf, size);
  return size;
}

}  // namespace ctl::runtime
