#include "lsp/keyword_docs.h"

#include <map>

#include "compiler/sema/forms.h"

namespace ctl::lsp {

std::vector<KeywordDoc> keywordDocs() {
  std::vector<KeywordDoc> out;
  for (const auto& f : formDocs()) out.push_back({f.context, f.word, f.usage, f.doc});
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
