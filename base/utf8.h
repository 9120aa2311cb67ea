// UTF-8 as scripts, model files and messages use it: validation, stepping over one
// character, counting code points (columns count code points, as the lexer does), and
// cutting text without splitting a character.
#pragma once

#include <cstddef>
#include <string_view>

namespace ctl::base {

// The length of the UTF-8 sequence at s[i], 1 to 4; 0 when it is not valid UTF-8
// (a stray continuation byte, a truncated, overlong or surrogate sequence, or past
// U+10FFFF).
std::size_t utf8SequenceLength(std::string_view s, std::size_t i);
bool isValidUtf8(std::string_view s);

// A byte 10xxxxxx: the second, third or fourth byte of a character.
constexpr bool isUtf8Continuation(char c) {
  return (static_cast<unsigned char>(c) & 0xc0) == 0x80;
}

// The index after the character that starts at s[i]: i + 1, then past any continuation
// bytes (so a malformed sequence still moves forward). i < s.size().
std::size_t utf8Next(std::string_view s, std::size_t i);

// The start of the character that holds byte i (i itself unless it is a continuation
// byte): cutting s at the result never splits a character. i <= s.size().
std::size_t utf8Floor(std::string_view s, std::size_t i);

// The number of characters (bytes that are not continuation bytes).
std::size_t utf8CodePoints(std::string_view s);

}  // namespace ctl::base
