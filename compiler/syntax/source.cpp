#include "compiler/syntax/source.h"

namespace ctl {

SourceFile::SourceFile(std::string p, std::string t) : path(std::move(p)), text(std::move(t)) {
  lineStarts.push_back(0);
  for (size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') lineStarts.push_back(i + 1);
}

std::string_view SourceFile::line(int n) const {
  if (n < 1 || n > lineCount()) return {};
  size_t b = lineStarts[n - 1];
  size_t e = n < lineCount() ? lineStarts[n] - 1 : text.size();
  if (e > b && text[e - 1] == '\r') --e;
  return std::string_view(text).substr(b, e - b);
}

SourceRange SourceRange::span(const SourceRange& a, const SourceRange& b) {
  if (!a.valid()) return b;
  if (!b.valid()) return a;
  SourceRange r = a;
  r.endLine = b.endLine;
  r.endCol = b.endCol;
  return r;
}

}  // namespace ctl
