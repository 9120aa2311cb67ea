// Semantic tokens (textDocument/semanticTokens/full) from the syntax tree: statement
// words, names by the kind of what they name, other words, numbers and strings, in
// the protocol's relative encoding (5 integers a token).
#pragma once

#include <string>
#include <vector>

#include "lsp/symbol_index.h"

namespace ctl::lsp {

// The legend's token types, in the order the encoding's type index counts them.
const std::vector<std::string>& semanticTokenTypes();

std::vector<int> semanticTokens(const ast::File& tree, const SymbolIndex& symbols);

}  // namespace ctl::lsp
