// JSON-RPC 2.0 framing as the Language Server Protocol sends it over a stream:
// each message is `Content-Length: N\r\n` (other headers allowed), a blank line,
// then N bytes of JSON (nlohmann_json reads and writes it).
#pragma once

#include <cstddef>
#include <deque>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace ctl::lsp {

using Json = nlohmann::json;

// A message's bytes on the wire: its header and body.
std::string encodeMessage(const Json& message);

// Bytes in, whole messages out: feed() what the stream gave, in pieces of any size;
// next() returns each complete message in order. A message whose header has no
// Content-Length, or whose body is not JSON, is not returned: it becomes an error
// (what went wrong, for the server's reply or log) and the decoder carries on with
// the next message.
class FrameDecoder {
 public:
  // Bodies larger than this are refused (the header's length is not trusted).
  static constexpr size_t kMaxBody = 64 << 20;

  void feed(std::string_view bytes);
  // The next complete message, if one has arrived. Errors found on the way go to errors().
  bool next(Json& message);
  std::deque<std::string>& errors() { return errors_; }

 private:
  std::string buffer_;
  size_t start_ = 0;  // first byte not yet consumed
  std::deque<std::string> errors_;
};

}  // namespace ctl::lsp
