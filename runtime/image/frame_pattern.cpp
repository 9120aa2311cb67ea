#include "runtime/image/frame_pattern.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "base/integer.h"

namespace ctl::runtime {
namespace {

struct Field {
  size_t start = 0, length = 0;  // the field's characters in the pattern (length 0: none)
  int width = 0;                 // the number's zero-padded width
};

// The last run of '#' ("####": width 4), or the last printf field ("%04d": width 4, "%d":
// width 1), whichever comes later.
Field field(std::string_view p) {
  Field hashes;
  if (const size_t end = p.find_last_of('#'); end != std::string_view::npos) {
    size_t start = end;
    while (start > 0 && p[start - 1] == '#') --start;
    hashes = {start, end + 1 - start, int(end + 1 - start)};
  }
  Field printf;
  for (size_t i = p.find('%'); i != std::string_view::npos; i = p.find('%', i + 1)) {
    size_t j = i + 1;
    int width = 0;
    if (j < p.size() && p[j] == '0') {
      ++j;
      while (j < p.size() && p[j] >= '0' && p[j] <= '9' && width < 100)
        width = width * 10 + (p[j++] - '0');
    }
    if (j < p.size() && p[j] == 'd' && (p[i + 1] == 'd' || width > 0))
      printf = {i, j + 1 - i, std::max(width, 1)};
  }
  if (printf.length && (!hashes.length || printf.start > hashes.start)) return printf;
  return hashes;
}

}  // namespace

bool hasFrameField(std::string_view pattern) {
  return field(pattern).length > 0;
}

std::string framePath(std::string_view pattern, int frame) {
  const Field f = field(pattern);
  if (f.length == 0) return std::string(pattern);
  const std::string number = frame < 0 ? fmt::format("-{:0{}}", -(long long)frame, f.width - 1)
                                       : fmt::format("{:0{}}", frame, f.width);
  return std::string(pattern.substr(0, f.start)) + number +
         std::string(pattern.substr(f.start + f.length));
}

std::vector<int> existingFrames(const std::string& pattern) {
  namespace fs = std::filesystem;
  std::vector<int> frames;
  if (field(pattern).length == 0) return frames;
  const fs::path full(pattern);
  const fs::path dir = full.has_parent_path() ? full.parent_path() : fs::path(".");
  const std::string name = full.filename().string();
  const Field nf = field(name);
  if (nf.length == 0) return frames;  // the field is in a folder name: not supported
  const std::string prefix = name.substr(0, nf.start), suffix = name.substr(nf.start + nf.length);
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
