#include "lsp/symbol_index.h"

#include <map>

#include "lsp/position.h"

namespace ctl::lsp {

std::string definedKind(const std::string& head) {
  static const std::map<std::string, std::string> kinds = {
      {"material", "material"}, {"model", "model"}, {"set", "set"},     {"camera", "camera"},
      {"cast", "cast member"},  {"track", "track"}, {"light", "light"},
  };
  auto it = kinds.find(head);
  return it == kinds.end() ? "" : it->second;
}

namespace {

// `material NAME {…}`, `model NAME`, `set NAME`, `camera NAME` give the name first
// (forms' kNameFirst); `cast NAME = …`, `track NAME = …`, `light NAME = …` bind it.
bool nameOf(const ast::Stmt& s, std::string& name, SourceRange& at) {
  if (s.head == "cast" || s.head == "track" || s.head == "light") {
    if (s.binding.empty()) return false;
    name = s.binding;
    at = s.bindingRange;
    return true;
  }
  if (s.values.empty() || s.values[0].kind != ast::Value::Kind::Word) return false;
  name = s.values[0].text;
  at = s.values[0].range;
  return true;
}

void collectDefinitions(const std::vector<ast::Stmt>& stmts, bool topLevel,
                        std::vector<Symbol>& out) {
  for (const auto& s : stmts) {
    // Lights are defined at the top level and in a set's block (§4.5: the set's lights).
    std::string kind = definedKind(s.head);
    if (!kind.empty() && (topLevel || s.head == "light")) {
      Symbol sym;
      sym.kind = kind;
      sym.stmt = &s;
      if (nameOf(s, sym.name, sym.nameRange)) out.push_back(sym);
    }
    if (topLevel && s.head == "set" && s.block) collectDefinitions(s.block->stmts, false, out);
  }
}

struct ReferenceWalk {
  const std::map<std::string, const Symbol*>& byName;
  std::vector<Reference>& out;

  void use(const std::string& text, const SourceRange& at) {
    auto it = byName.find(text);
    if (it == byName.end() || !at.valid()) return;
    const SourceRange& def = it->second->nameRange;
    bool isDefinition = def.file == at.file && def.line == at.line && def.col == at.col;
    out.push_back({text, at, isDefinition});
  }

  void walk(const std::vector<ast::Stmt>& stmts) {
    for (const auto& s : stmts) {
      // A binding names the entity a definition makes, or what a `scheme A = B` replaces;
      // `primitive P = …` and `cycle C = …` name things local to their block.
      if (!s.binding.empty() && s.head != "primitive" && s.head != "cycle")
        use(s.binding, s.bindingRange);
      for (const auto& v : s.values)
        if (v.kind == ast::Value::Kind::Word) use(v.text, v.range);
      if (s.block) walk(s.block->stmts);
    }
  }
};

void innermost(const std::vector<ast::Stmt>& stmts, int line, int col,
               std::vector<const ast::Stmt*>& chain) {
  for (const auto& s : stmts) {
    if (!contains(s.range, line, col)) continue;
    chain.push_back(&s);
    if (s.block) innermost(s.block->stmts, line, col, chain);
    return;
  }
}

}  // namespace

SymbolIndex indexSymbols(const SourceSet& sources) {
  SymbolIndex index;
  for (const auto& tree : sources.trees) collectDefinitions(tree->stmts, true, index.definitions);
  std::map<std::string, const Symbol*> byName;
  for (const auto& d : index.definitions) byName.emplace(d.name, &d);  // the first wins
  ReferenceWalk walk{byName, index.references};
  for (const auto& tree : sources.trees) walk.walk(tree->stmts);
  return index;
}

const Symbol* SymbolIndex::definitionOf(const std::string& name) const {
  for (const auto& d : definitions)
    if (d.name == name) return &d;
  return nullptr;
}

const Reference* SymbolIndex::referenceAt(const SourceFile* file, int line, int col) const {
  for (const auto& r : references)
    if (r.range.file == file && contains(r.range, line, col)) return &r;
  return nullptr;
}

std::vector<const ast::Stmt*> statementsAt(const ast::File& tree, int line, int col) {
  std::vector<const ast::Stmt*> chain;
  innermost(tree.stmts, line, col, chain);
  return chain;
}

}  // namespace ctl::lsp
