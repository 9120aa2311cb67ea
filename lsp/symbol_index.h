// The names a script and its imports define and use, read from the compiler's own
// syntax trees (no second parser): for go to definition, find references, document
// symbols, hover and completion. The language has one namespace for every named
// entity (compiler/sema/forms.h), so a name is found by its text alone.
#pragma once

#include <string>
#include <vector>

#include "compiler/sema/check.h"
#include "compiler/syntax/ast.h"

namespace ctl::lsp {

struct Symbol {
  std::string name;
  std::string kind;       // "material", "model", "set", "camera", "cast member", "track", "light"
  SourceRange nameRange;  // where the name is written in its definition
  const ast::Stmt* stmt = nullptr;  // the defining statement (owned by the SourceSet)
};

struct Reference {
  std::string name;
  SourceRange range;
  bool definition = false;  // the name as written in its own definition
};

struct SymbolIndex {
  std::vector<Symbol> definitions;    // in the order the files were read
  std::vector<Reference> references;  // every use of a defined name, definitions included

  const Symbol* definitionOf(const std::string& name) const;
  // The reference under 1-based (line, col) of `file`, or null.
  const Reference* referenceAt(const SourceFile* file, int line, int col) const;
};

// Every definition and reference in the trees the check loaded.
SymbolIndex indexSymbols(const SourceSet& sources);

// The kind of entity a top-level head word defines ("cast" -> "cast member"), or "".
std::string definedKind(const std::string& head);

// The innermost statement of `tree` whose range holds (line, col), and the chain of
// statements around it (outermost first); empty when the position is between statements.
std::vector<const ast::Stmt*> statementsAt(const ast::File& tree, int line, int col);

}  // namespace ctl::lsp
