#include "base/utf8.h"

namespace ctl::base {

std::size_t utf8SequenceLength(std::string_view text, std::size_t i) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  const unsigned char c = s[i];
  const std::size_t len = c < 0x80           ? 1
                          : (c >> 5) == 0x6  ? 2
                          : (c >> 4) == 0xe  ? 3
                          : (c >> 3) == 0x1e ? 4
                                             : 0;
  bool ok = len > 0 && i + len <= n;
  for (std::size_t k = 1; ok && k < len; ++k) ok = (s[i + k] & 0xc0) == 0x80;
  if (ok && len == 2) ok = c >= 0xc2;  // overlong
  if (ok && len == 3) ok = !(c == 0xe0 && s[i + 1] < 0xa0) && !(c == 0xed && s[i + 1] >= 0xa0);
  if (ok && len == 4)
    ok = c <= 0xf4 && !(c == 0xf0 && s[i + 1] < 0x90) && !(c == 0xf4 && s[i + 1] >= 0x90);
  return ok ? len : 0;
}

bool isValidUtf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t len = utf8SequenceLength(s, i);
    if (len == 0) return false;
    i += len;
  }
  return true;
}

std::size_t utf8Next(std::string_view s, std::size_t i) {
  ++i;
  while (i < s.size() && isUtf8Continuation(s[i])) ++i;
  return i;
}

std::size_t utf8Floor(std::string_view s, std::size_t i) {
  while (i > 0 && i < s.size() && isUtf8Continuation(s[i])) --i;
  return i;
}

std::size_t utf8CodePoints(std::string_view s) {
  std::size_t n = 0;
  for (char c : s) n += !isUtf8Continuation(c);
  return n;
}

}  // namespace ctl::base
