#include "lsp/semantic_tokens.h"

#include <algorithm>

#include "lsp/position.h"

namespace ctl::lsp {

namespace {

enum Type { kKeyword, kClass, kVariable, kEnumMember, kNumber, kString, kNamespace, kProperty };

struct Token {
  int line, character, length, type;
};

int nameType(const std::string& kind) {
  if (kind == "model") return kClass;
  if (kind == "set") return kNamespace;
  if (kind == "material") return kEnumMember;
  return kVariable;
}

struct Collect {
  const SymbolIndex& symbols;
  std::vector<Token> out;

  void add(const SourceRange& r, int type) {
    if (!r.valid() || r.endLine != r.line || r.endCol <= r.col) return;  // one line only
    std::string_view line = r.file->line(r.line);
    int a = utf16Column(line, r.col), b = utf16Column(line, r.endCol);
    out.push_back({r.line - 1, a, b - a, type});
  }

  void walk(const std::vector<ast::Stmt>& stmts) {
    for (const auto& s : stmts) {
      add(s.headRange, kKeyword);
      if (!s.binding.empty()) add(s.bindingRange, bindingType(s));
      for (const auto& v : s.values) value(v);
      if (s.block) walk(s.block->stmts);
    }
  }

  int bindingType(const ast::Stmt& s) const {
    if (const Symbol* d = symbols.definitionOf(s.binding)) return nameType(d->kind);
    return kProperty;  // a primitive's or a pose cycle's own name
  }

  void value(const ast::Value& v) {
    using K = ast::Value::Kind;
    switch (v.kind) {
      case K::Word:
        if (const Symbol* d = symbols.definitionOf(v.text))
          add(v.range, nameType(d->kind));
        else
          add(v.range, kKeyword);  // `frames`, `to`, `made_of`, `tangent`, …
        break;
      case K::Number:
      case K::Percent:
        add(v.range, kNumber);
        break;
      case K::String:
        add(v.range, kString);
        break;
      default:
        break;  // vectors, ranges, ratios, arrows: their numbers are not separate tokens
    }
  }
};

}  // namespace

const std::vector<std::string>& semanticTokenTypes() {
  static const std::vector<std::string> types = {"keyword", "class",  "variable",  "enumMember",
                                                 "number",  "string", "namespace", "property"};
  return types;
}

std::vector<int> semanticTokens(const ast::File& tree, const SymbolIndex& symbols) {
  Collect c{symbols, {}};
  c.walk(tree.stmts);
  std::sort(c.out.begin(), c.out.end(), [](const Token& a, const Token& b) {
    return a.line != b.line ? a.line < b.line : a.character < b.character;
  });
  std::vector<int> data;
  int line = 0, character = 0;
  for (const auto& t : c.out) {
    int dl = t.line - line;
    data.insert(data.end(),
                {dl, dl == 0 ? t.character - character : t.character, t.length, t.type, 0});
    line = t.line;
    character = t.character;
  }
  return data;
}

}  // namespace ctl::lsp
