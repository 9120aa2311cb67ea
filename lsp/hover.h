// What the editor shows when the pointer rests on a word (textDocument/hover), as
// Markdown: a name's definition; a statement word's doc and usage (lsp/keyword_docs.h);
// a motion segment's planned result (frames, distance, speed in and out, the method
// used); a keyed parameter's planned values over its frames; a `nowarn` code's doc.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lsp/analysis.h"
#include "lsp/keyword_docs.h"

namespace ctl::lsp {

struct Hover {
  std::string markdown;
  SourceRange range;  // the word hovered
};

// At 1-based (line, col) of the analysis' own document.
std::optional<Hover> hoverAt(Analysis& analysis, const std::vector<KeywordDoc>& keywords, int line,
                             int col);

}  // namespace ctl::lsp
