// The front end's first phase: bytes -> syntax tree. Lexer and parser errors go
// to the one Diagnostics engine, worded for people; no input crashes or hangs it
// (invalid UTF-8, binary garbage, deep nesting, huge numbers are all diagnosed).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/syntax/ast.h"
#include "compiler/syntax/diagnostics.h"

namespace ctl {

struct ParseLimits {
  int maxNesting = 64;        // '{' and '(' open at once
  size_t maxCsgTerms = 4096;  // leaves of one display expression
  size_t maxFileBytes = 64 << 20;
};

// Parses one source file. Returns the tree even when there were errors (as much
// as recovery allows); callers check diags.hasErrors().
ast::File parse(const SourceFile& file, Diagnostics& diags, const ParseLimits& limits = {});

// One word of a CSG expression that another reader has split (the DISPLAY lines of
// Appendix A model files): a primitive's name, `*`, `+`, `-`, `(` or `)`.
struct CsgWord {
  std::string text;
  SourceRange range;
};

// Parses the words as one whole CSG expression with the scripts' grammar (its rule
// csgExpression) and the scripts' limits (maxNesting levels of '(', maxCsgTerms
// leaves). A mistake is one error at its word, worded for `what` ("the DISPLAY
// expression ends with '-'"), and the result is null.
std::unique_ptr<ast::Csg> parseCsgExpression(const std::vector<CsgWord>& words,
                                             std::string_view what, Diagnostics& diags,
                                             const ParseLimits& limits = {});

}  // namespace ctl
