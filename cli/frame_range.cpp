#include "cli/frame_range.h"

namespace ctl::cli {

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
