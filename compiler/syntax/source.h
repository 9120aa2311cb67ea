// Source files and locations. Every AST node and every diagnostic carries a
// SourceRange, so any later stage can point back at the script (pbrt's FileLoc).
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace ctl {

// The length of the UTF-8 sequence at s[i], 1 to 4; 0 when it is not valid UTF-8
// (a stray continuation byte, a truncated, overlong or surrogate sequence, or past
// U+10FFFF).
size_t utf8SequenceLength(std::string_view s, size_t i);
bool isValidUtf8(std::string_view s);

struct SourceFile {
  std::string path;                // as the user named it, for messages
  std::string text;                // raw bytes
  std::vector<size_t> lineStarts;  // byte offset of each line's first byte

  SourceFile(std::string path, std::string text);
  std::string_view line(int line) const;  // 1-based, without its newline
  int lineCount() const { return static_cast<int>(lineStarts.size()); }
};

// Line and column are 1-based; columns count code points, as the lexer does.
struct SourceRange {
  const SourceFile* file = nullptr;
  int line = 0, col = 0;        // first character
  int endLine = 0, endCol = 0;  // one past the last character (same line for tokens)

  bool valid() const { return file != nullptr && line > 0; }
  static SourceRange span(const SourceRange& a, const SourceRange& b);
};

}  // namespace ctl
