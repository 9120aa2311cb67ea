#include "lsp/quick_fix.h"

#include <fmt/format.h>

#include <cctype>

namespace ctl::lsp {

namespace {

// The text between `before` and the next `after` in s, or "".
std::string between(const std::string& s, const std::string& before, const std::string& after) {
  size_t b = s.find(before);
  if (b == std::string::npos) return "";
  b += before.size();
  size_t e = s.find(after, b);
  return e == std::string::npos ? "" : s.substr(b, e - b);
}

// The text a one-line range covers (columns count code points).
std::string textOf(const SourceRange& r) {
  if (!r.valid() || r.endLine != r.line || r.endCol <= r.col) return "";
  std::string_view line = r.file->line(r.line);
  size_t i = 0;
  int col = 1;
  auto advance = [&](int to) {
    while (i < line.size() && col < to) {
      ++i;
      while (i < line.size() && (static_cast<unsigned char>(line[i]) & 0xc0) == 0x80) ++i;
      ++col;
    }
  };
  advance(r.col);
  size_t start = i;
  advance(r.endCol);
  return std::string(line.substr(start, i - start));
}

bool isWord(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

}  // namespace

std::vector<QuickFix> quickFixes(const Diagnostic& d, const SourceFile& file,
                                 const ast::File& tree) {
  std::vector<QuickFix> out;
  if (d.range.file != &file) return out;
  // "…; did you mean 'robot'?": the range is the misspelt word (only then is it replaced).
  std::string hint = between(d.message, "did you mean '", "'?");
  if (isWord(hint) && isWord(textOf(d.range)))
    out.push_back({fmt::format("Change '{}' to '{}'", textOf(d.range), hint), &d, {d.range, hint}});
  for (const auto& n : d.notes) {
    std::string import = between(n.message, "add `import \"", "\"`");
    if (import.empty()) continue;
    // After the file's last import at the top, else at its first line.
    int line = 1;
    for (const auto& s : tree.stmts)
      if (s.head == "import" && s.range.valid()) line = s.range.endLine + 1;
    SourceRange at{&file, line, 1, line, 1};
    out.push_back({fmt::format("Add import \"{}\"", import),
                   &d,
                   {at, fmt::format("import \"{}\"\n", import)}});
  }
  return out;
}

}  // namespace ctl::lsp
