// Structural equality of syntax trees: what a script says, not how it is laid
// out. Used to prove that `ctl fmt` (compiler/syntax/format.h) keeps the tree.
//
// Compared: statement heads, bindings, values (kind; numeric value, sign of zero
// included; words; unescaped strings), `display` CSG trees (operators, operand
// order, leaf names) and blocks, recursively. Ignored: source ranges and token
// indices, comments and blank lines, block layout (inline or not), the user's
// redundant CSG parentheses and the spelling of numbers (`1.50` equals `1.5`).
#pragma once

#include <string>

#include "compiler/syntax/ast.h"

namespace ctl {

bool sameTree(const ast::File& a, const ast::File& b);

// The first difference, for test messages: where it is (statement numbers from 1,
// with the line in `a` when known) and both sides, e.g.
//   statement 2 (line 4, 'path') > block > statement 1 (line 5, 'accelerate'): value 3: 4 vs 4.5
// Empty when sameTree(a, b).
std::string firstDifference(const ast::File& a, const ast::File& b);

}  // namespace ctl
