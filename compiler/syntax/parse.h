// The front end's first phase: bytes -> syntax tree. Lexer and parser errors go
// to the one Diagnostics engine, worded for people; no input crashes or hangs it
// (invalid UTF-8, binary garbage, deep nesting, huge numbers are all diagnosed).
#pragma once

#include <optional>

#include "compiler/syntax/ast.h"
#include "compiler/syntax/diagnostics.h"

namespace ctl {

struct ParseLimits {
  int maxNesting = 64;           // '{' and '(' open at once
  size_t maxCsgTerms = 4096;     // leaves of one display expression
  size_t maxFileBytes = 64 << 20;
};

// Parses one source file. Returns the tree even when there were errors (as much
// as recovery allows); callers check diags.hasErrors().
ast::File parse(const SourceFile& file, Diagnostics& diags, const ParseLimits& limits = {});

}  // namespace ctl
