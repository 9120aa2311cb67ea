// Completion (textDocument/completion) from the text before the cursor and the last
// analysis that parsed: statement words valid in the enclosing block (lsp/keyword_docs.h),
// names in scope (the script's and its imports'), models, materials and sets the stdlib
// defines (with the import they need), unit words, and import paths after `import "`.
#pragma once

#include <string>
#include <vector>

#include "lsp/analysis.h"
#include "lsp/keyword_docs.h"

namespace ctl::lsp {

struct CompletionItem {
  std::string label;
  int kind = 1;        // the protocol's CompletionItemKind
  std::string detail;  // "track", "stdlib/cast/robot.ctl", …
};

// Every model, material and set of the stdlib's files, with the import that defines it.
struct StdlibNames {
  std::vector<std::pair<Symbol, std::string>> names;  // the symbol and its file's import name
  std::vector<std::string> files;                     // "stdlib/cast/robot.ctl", …
};
StdlibNames readStdlibNames(const std::string& stdlibRoot);

// `linePrefix` is the cursor's line up to the cursor; (line, col) the cursor, 1-based.
std::vector<CompletionItem> completions(const Analysis* analysis,
                                        const std::vector<KeywordDoc>& keywords,
                                        const StdlibNames& stdlib, const std::string& documentPath,
                                        const std::string& linePrefix, int line, int col);

}  // namespace ctl::lsp
