// Source files and locations. Every AST node and every diagnostic carries a
// SourceRange, so any later stage can point back at the script (pbrt's FileLoc).
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "base/utf8.h"

namespace ctl {

// Scripts are UTF-8 (base/utf8.h checks it).
using base::isValidUtf8;
using base::utf8SequenceLength;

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
