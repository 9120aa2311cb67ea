#include "lsp/json_rpc.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>

namespace ctl::lsp {

std::string encodeMessage(const Json& message) {
  // Invalid UTF-8 in a script must not make dump() throw: replace it.
  std::string body = message.dump(-1, ' ', false, Json::error_handler_t::replace);
  return fmt::format("Content-Length: {}\r\n\r\n{}", body.size(), body);
}

void FrameDecoder::feed(std::string_view bytes) {
  if (start_ > 0 && start_ == buffer_.size()) {
    buffer_.clear();
    start_ = 0;
  }
  buffer_.append(bytes);
}

namespace {

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

bool FrameDecoder::next(Json& message) {
  for (;;) {
    std::string_view rest = std::string_view(buffer_).substr(start_);
    size_t end = rest.find("\r\n\r\n");
    if (end == std::string_view::npos) return false;
    std::string_view header = rest.substr(0, end);
    std::optional<size_t> length;
    bool badLength = false;
    while (!header.empty()) {
      size_t eol = header.find("\r\n");
      std::string_view line = header.substr(0, eol);
      header = eol == std::string_view::npos ? std::string_view{} : header.substr(eol + 2);
      size_t colon = line.find(':');
      if (colon == std::string_view::npos) continue;
      if (!equalsIgnoringCase(trim(line.substr(0, colon)), "Content-Length")) continue;
      std::string_view value = trim(line.substr(colon + 1));
      size_t n = 0;
      auto [p, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
      if (ec != std::errc() || p != value.data() + value.size() || n > kMaxBody)
        badLength = true;
      else
        length = n;
    }
    if (!length || badLength) {
      // Without a length the body cannot be found: skip the header and resynchronise on
      // the next one.
      errors_.push_back(badLength ? "a message's Content-Length is not a number the server takes"
                                  : "a message header without Content-Length");
      start_ += end + 4;
      continue;
    }
    if (rest.size() < end + 4 + *length) return false;
    std::string_view body = rest.substr(end + 4, *length);
    start_ += end + 4 + *length;
    message = Json::parse(body, nullptr, false);
    if (message.is_discarded()) {
      errors_.push_back("a message body that is not JSON");
      continue;
    }
    if (start_ > (1 << 20)) {  // keep the buffer from growing without end
      buffer_.erase(0, start_);
      start_ = 0;
    }
    return true;
  }
}

}  // namespace ctl::lsp
