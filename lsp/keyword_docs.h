// The language's statement words with their usage and one line of doc, for the keyword
// hover and completion, read from the form table (formDocs(), compiler/sema/forms.h: the
// same usage lines `ctl help forms`, the errors and docs/language.md §12 quote).
#pragma once

#include <string>
#include <vector>

namespace ctl::lsp {

struct KeywordDoc {
  std::string context;  // "top level", "scene", "path of", … (formVocabulary's contexts)
  std::string word;
  std::string usage;  // "accelerate N frames for D"
  std::string doc;    // one line
};

std::vector<KeywordDoc> keywordDocs();

// The context name of the block a statement with head word `head` opens ("cast" ->
// "cast member", "path" -> "path of"); "top level" for an empty head.
std::string blockContext(const std::string& head);

// The doc of `word` in `context`, else of `word` in any context; null when the word is
// no statement word.
const KeywordDoc* findKeyword(const std::vector<KeywordDoc>& docs, const std::string& context,
                              const std::string& word);

}  // namespace ctl::lsp
