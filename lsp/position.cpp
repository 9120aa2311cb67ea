#include "lsp/position.h"

#include <fmt/format.h>

#include <filesystem>

#include "base/utf8.h"

namespace ctl::lsp {

int utf16Column(std::string_view line, int col) {
  int units = 0, cp = 1;
  for (size_t i = 0; i < line.size() && cp < col; ++cp) {
    size_t n = base::utf8SequenceLength(line, i);
    units += n == 4 ? 2 : 1;  // past the BMP: a surrogate pair
    i = base::utf8Next(line, i);
  }
  return units + (col - cp > 0 ? col - cp : 0);  // past the line's end: one unit a column
}

int codePointColumn(std::string_view line, int character) {
  int units = 0, col = 1;
  size_t i = 0;
  while (i < line.size() && units < character) {
    units += base::utf8SequenceLength(line, i) == 4 ? 2 : 1;
    i = base::utf8Next(line, i);
    ++col;
  }
  return col + (character > units ? character - units : 0);
}

Json toLspPosition(const SourceFile* file, int line, int col) {
  if (line < 1) return {{"line", 0}, {"character", 0}};
  int character = file ? utf16Column(file->line(line), col) : col - 1;
  return {{"line", line - 1}, {"character", character}};
}

Json toLspRange(const SourceRange& r) {
  if (!r.valid())
    return {{"start", toLspPosition(nullptr, 0, 0)}, {"end", toLspPosition(nullptr, 0, 0)}};
  int endLine = r.endLine > 0 ? r.endLine : r.line;
  int endCol = r.endLine > 0 ? r.endCol : r.col + 1;
  return {{"start", toLspPosition(r.file, r.line, r.col)},
          {"end", toLspPosition(r.file, endLine, endCol)}};
}

Position positionFrom(const Json& p) {
  Position out;
  if (p.is_object()) {
    out.line = p.value("line", 0);
    out.character = p.value("character", 0);
  }
  return out;
}

void toSourcePosition(const SourceFile& file, Position p, int& line, int& col) {
  line = p.line + 1;
  col = codePointColumn(file.line(line), p.character);
}

bool contains(const SourceRange& r, int line, int col) {
  if (!r.valid()) return false;
  int endLine = r.endLine > 0 ? r.endLine : r.line;
  int endCol = r.endLine > 0 ? r.endCol : r.col + 1;
  auto before = [](int l1, int c1, int l2, int c2) { return l1 < l2 || (l1 == l2 && c1 <= c2); };
  return before(r.line, r.col, line, col) && before(line, col, endLine, endCol);
}

std::string uriToPath(std::string_view uri) {
  constexpr std::string_view scheme = "file://";
  if (uri.substr(0, scheme.size()) != scheme) return std::string(uri);
  uri.remove_prefix(scheme.size());
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    auto hex = [](char c) {
      return c >= '0' && c <= '9'   ? c - '0'
             : c >= 'a' && c <= 'f' ? c - 'a' + 10
             : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                    : -1;
    };
    if (uri[i] == '%' && i + 2 < uri.size() && hex(uri[i + 1]) >= 0 && hex(uri[i + 2]) >= 0) {
      out += static_cast<char>(hex(uri[i + 1]) * 16 + hex(uri[i + 2]));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

std::string pathToUri(std::string_view path) {
  std::string abs = std::filesystem::path(path).is_absolute()
                        ? std::string(path)
                        : std::filesystem::absolute(path).lexically_normal().string();
  std::string out = "file://";
  for (unsigned char c : abs) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~')
      out += static_cast<char>(c);
    else
      out += fmt::format("%{:02X}", c);
  }
  return out;
}

}  // namespace ctl::lsp
