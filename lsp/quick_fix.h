// Quick fixes (textDocument/codeAction) for what the checker's messages already say:
// "did you mean 'X'?" replaces the misspelt word with X, and a note "add `import "F"`"
// (an unknown model, material or set the stdlib defines) inserts that import.
#pragma once

#include <string>
#include <vector>

#include "compiler/syntax/ast.h"
#include "compiler/syntax/diagnostics.h"

namespace ctl::lsp {

struct TextEdit {
  SourceRange range;  // an empty range (end = start) inserts
  std::string newText;
};

struct QuickFix {
  std::string title;
  const Diagnostic* fixes = nullptr;
  TextEdit edit;
};

// The fixes for one diagnostic of `file` (whose tree is `tree`, for where imports go).
std::vector<QuickFix> quickFixes(const Diagnostic& d, const SourceFile& file,
                                 const ast::File& tree);

}  // namespace ctl::lsp
