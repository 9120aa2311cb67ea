// The canonical layout of a .ctl script, behind `ctl fmt` (gofmt: one layout,
// no options). format() prints a syntax tree; parsing its output gives the same
// tree (ast_equal.h's sameTree) and formatting that again gives the same text —
// with one rewrite: `frames A-B` (which lexes as A and the number -B, and which the
// checker answers with a hint) is written `frames A..B`, the range it means.
//
// Layout rules:
//   - One statement per line; `;` separators become line breaks.
//   - Two spaces of indentation per block level; tabs and runs of spaces between
//     tokens become one space. No trailing whitespace anywhere.
//   - A statement is `head`, then `name =` when bound, then its values, each
//     separated by one space: `cast chief = robot`.
//   - Numbers keep the user's spelling (`1.50`, `.5`, `1e3`, `007` stay as
//     written), so no precision is lost; a negative number is written `-5`.
//   - Vectors `(1, 2, 3)`, ranges `1..2`, ratios `16:9`, percents `50%`, arrows
//     `->`. A plain number followed by the word `deg` is glued: `turn 30deg`
//     (the word after any other value, or any other word, is spaced).
//   - Strings are re-escaped: `\\`, `\"`, `\n` and `\t`; other characters as is.
//   - CSG (`display`): binary operators spaced (`a + b * c`), the fewest
//     parentheses that keep the tree (`*` binds tighter than `+` and `-`, which
//     associate to the left, so a right operand of the same level is bracketed:
//     `a - (b - c)`), plus the user's own parentheses, which the tree records
//     (`((a))` is written `(a)`).
//   - A block opens with ` {` on its statement's line and closes with `}` alone at
//     the statement's indentation. A block written on one line whose statements
//     have no blocks and no comments stays on one line: `cast c = robot { mass
//     40; height 2 }`. An empty block without comments is written `{}`.
//   - Comments are kept exactly (their trailing whitespace dropped): those on their
//     own lines stay on their own lines at the indentation of what follows them
//     (the next statement, or the block's `}` for comments closing a block, which
//     are indented as the block's statements); a comment after code stays on that
//     line, after one space: `mass 40 // kg`, `path p { // why`.
//   - Blank lines between statements and comments are kept, each run collapsed to
//     one (a line holding only `;` counts as blank); none at the start of the
//     file, right after `{`, right before `}` or at the end of the file.
//   - Lines are not wrapped: a long statement or inline block stays on its line.
//   - The file ends with exactly one newline; a file with no statements and no
//     comments formats to the empty string.
#pragma once

#include <string>

#include "compiler/syntax/ast.h"

namespace ctl {

// The canonical text of a tree. Only format a tree that parsed without errors:
// parse() returns an empty tree after an error, and its "canonical text" is "".
std::string format(const ast::File& file);

}  // namespace ctl
