#include "cli/frame_range.h"

#include <charconv>

namespace ctl::cli {

bool parseInt(std::string_view s, int& out) {
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}

}  // namespace ctl::cli
