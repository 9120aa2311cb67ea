#include "base/integer.h"

#include <charconv>

namespace ctl::base {

bool parseInt(std::string_view s, int& out) {
  if (s.empty()) return false;
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return false;
  out = v;
  return true;
}

bool parseUnsignedInt(std::string_view s, int& out) {
  return !s.empty() && s[0] != '-' && parseInt(s, out);
}

}  // namespace ctl::base
