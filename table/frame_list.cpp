#include "table/frame_list.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>

namespace ctl::table {
namespace {

bool number(std::string_view s, long& out) {
  if (s.empty()) return false;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && out >= -2'000'000'000 &&
         out <= 2'000'000'000;
}

// The separator of "A-B" or "A..B": a '-' or ".." after the first character (which may be
// A's own minus sign). Returns its position and length, or npos.
std::pair<size_t, size_t> separator(std::string_view item) {
  for (size_t i = 1; i < item.size(); ++i) {
    if (item.compare(i, 2, "..") == 0) return {i, 2};
    if (item[i] == '-') return {i, 1};
  }
  return {std::string_view::npos, 0};
}

}  // namespace

std::optional<std::vector<int>> parseFrameList(std::string_view spec, std::string& error) {
  std::vector<int> out;
  auto bad = [&](std::string_view item, const char* why) {
    error = fmt::format(
        "bad frame list '{}': '{}' {} (write FRAME, FIRST-LAST, FIRST..LAST or FIRST-LASTxSTEP, "
        "separated by commas: 1-420x2,500)",
        spec, item, why);
    return std::nullopt;
  };
  if (spec.empty()) return bad(spec, "is empty");
  size_t start = 0;
  while (start <= spec.size()) {
    size_t comma = spec.find(',', start);
    if (comma == std::string_view::npos) comma = spec.size();
    std::string_view item = spec.substr(start, comma - start);
    start = comma + 1;
    long first = 0, last = 0, step = 1;
    auto [sep, len] = separator(item);
    if (sep == std::string_view::npos) {
      if (!number(item, first)) return bad(item, "is not a frame number");
      last = first;
    } else {
      std::string_view rest = item.substr(sep + len);
      size_t x = rest.find('x');
      if (!number(item.substr(0, sep), first) ||
          !number(rest.substr(0, x == std::string_view::npos ? rest.size() : x), last))
        return bad(item, "is not a range");
      if (x != std::string_view::npos && !number(rest.substr(x + 1), step))
        return bad(item, "has a bad step");
      if (step < 1) return bad(item, "has a step below 1");
      if (last < first) return bad(item, "ends before it starts");
    }
    // Counted before a frame is stored: "1-2000000000" is refused, not allocated.
    if ((last - first) / step + 1 + long(out.size()) > long(kMaxListedFrames))
      return bad(item, fmt::format("holds more than {} frames", kMaxListedFrames).c_str());
    for (long f = first; f <= last; f += step) out.push_back(int(f));
    if (comma == spec.size()) break;
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace ctl::table
