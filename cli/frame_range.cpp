#include "cli/frame_range.h"

#include <charconv>

namespace ctl::cli {

bool parseInt(std::string_view s, int& out) {
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}

bool parseFrameRange(const std::string& s, int& first, int& last) {
  for (size_t i = 1; i < s.size(); ++i) {
    size_t len = s.compare(i, 2, "..") == 0 ? 2 : s[i] == '-' ? 1 : 0;
    if (len && parseInt(std::string_view(s).substr(0, i), first) &&
        parseInt(std::string_view(s).substr(i + len), last))
      return true;
  }
  return false;
}

}  // namespace ctl::cli
