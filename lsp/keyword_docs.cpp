#include "lsp/keyword_docs.h"

#include <fmt/format.h>

#include <map>

#include "compiler/sema/forms.h"

namespace ctl::lsp {

std::vector<KeywordDoc> keywordDocs() {
  std::vector<KeywordDoc> out;
  for (const auto& [context, words] : formVocabulary())
    for (const auto& w : words)
      out.push_back(
          {context, w, "",
           context == "top level"
               ? "a top-level statement"
               : fmt::format("a statement of {} blocks", context == "path of" ? "path" : context)});
  return out;
}

std::string blockContext(const std::string& head) {
  static const std::map<std::string, std::string> contexts = {
      {"", "top level"},  {"scene", "scene"},         {"material", "material"},
      {"model", "model"}, {"primitive", "primitive"}, {"set", "set"},
      {"light", "light"}, {"cast", "cast member"},    {"camera", "camera"},
      {"track", "track"}, {"path", "path of"},        {"render", "render"},
  };
  auto it = contexts.find(head);
  return it == contexts.end() ? head : it->second;
}

const KeywordDoc* findKeyword(const std::vector<KeywordDoc>& docs, const std::string& context,
                              const std::string& word) {
  const KeywordDoc* any = nullptr;
  for (const auto& d : docs) {
    if (d.word != word) continue;
    if (d.context == context) return &d;
    if (!any) any = &d;
  }
  return any;
}

}  // namespace ctl::lsp
