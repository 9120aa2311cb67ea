#include "runtime/image/frame_pattern.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "base/integer.h"

namespace ctl::runtime {
namespace {

// The last run of '#': its start and length (length 0: none).
std::pair<size_t, size_t> field(std::string_view p) {
  const size_t end = p.find_last_of('#');
  if (end == std::string_view::npos) return {0, 0};
  size_t start = end;
  while (start > 0 && p[start - 1] == '#') --start;
  return {start, end + 1 - start};
}

}  // namespace

bool hasFrameField(std::string_view pattern) {
  return field(pattern).second > 0;
}

std::string framePath(std::string_view pattern, int frame) {
  const auto [start, len] = field(pattern);
  if (len == 0) return std::string(pattern);
  const std::string number = frame < 0 ? fmt::format("-{:0{}}", -(long long)frame, len - 1)
                                       : fmt::format("{:0{}}", frame, len);
  return std::string(pattern.substr(0, start)) + number + std::string(pattern.substr(start + len));
}

std::vector<int> existingFrames(const std::string& pattern) {
  namespace fs = std::filesystem;
  std::vector<int> frames;
  const auto [start, len] = field(pattern);
  if (len == 0) return frames;
  const fs::path full(pattern);
  const fs::path dir = full.has_parent_path() ? full.parent_path() : fs::path(".");
  const std::string name = full.filename().string();
  const auto [nstart, nlen] = field(name);
  if (nlen == 0) return frames;  // the '#'s are in a folder name: not supported
  const std::string prefix = name.substr(0, nstart), suffix = name.substr(nstart + nlen);
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string f = it->path().filename().string();
    if (f.size() <= prefix.size() + suffix.size() || f.compare(0, prefix.size(), prefix) != 0 ||
        f.compare(f.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    const std::string mid = f.substr(prefix.size(), f.size() - prefix.size() - suffix.size());
    int frame = 0;
    if (!base::parseInt(mid, frame)) continue;
    if (framePath(name, frame) != f) continue;
    frames.push_back(frame);
  }
  std::sort(frames.begin(), frames.end());
  return frames;
}

}  // namespace ctl::runtime
