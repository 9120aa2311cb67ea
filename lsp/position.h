// Where things are, in the protocol's terms and the compiler's: LSP positions are
// 0-based lines and UTF-16 code units (the protocol's default encoding); SourceRange
// lines and columns are 1-based and count code points (compiler/syntax/source.h).
#pragma once

#include <string>
#include <string_view>

#include "compiler/syntax/source.h"
#include "lsp/json_rpc.h"

namespace ctl::lsp {

struct Position {
  int line = 0;       // 0-based
  int character = 0;  // UTF-16 code units into the line
};

// The UTF-16 offset of 1-based code-point column `col` in `line`.
int utf16Column(std::string_view line, int col);
// The 1-based code-point column of UTF-16 offset `character` in `line` (one past the
// line's end at most; a half of a surrogate pair counts as its character).
int codePointColumn(std::string_view line, int character);

// {"start": …, "end": …} of a valid range; a range without a place (a file that
// cannot be read) is the file's first character.
Json toLspRange(const SourceRange& r);
Json toLspPosition(const SourceFile* file, int line, int col);
Position positionFrom(const Json& p);

// The 1-based line and code-point column of a protocol position in `file`.
void toSourcePosition(const SourceFile& file, Position p, int& line, int& col);

// Whether 1-based (line, col) lies inside r (its end is inclusive, so a cursor just
// after a word still finds it).
bool contains(const SourceRange& r, int line, int col);

// file:///a/b%20c.ctl <-> /a/b c.ctl. A URI of another scheme keeps its text as the path.
std::string uriToPath(std::string_view uri);
std::string pathToUri(std::string_view path);

}  // namespace ctl::lsp
