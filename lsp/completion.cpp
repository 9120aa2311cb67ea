#include "lsp/completion.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>

#include "base/file_read.h"
#include "compiler/syntax/parse.h"
#include "lsp/position.h"

namespace fs = std::filesystem;

namespace ctl::lsp {

namespace {

// The protocol's CompletionItemKind values used here.
constexpr int kKeyword = 14, kFile = 17, kUnit = 11, kClass = 7, kConstant = 21, kModule = 9,
              kVariable = 6;

int itemKind(const std::string& kind) {
  if (kind == "model") return kClass;
  if (kind == "material") return kConstant;
  if (kind == "set") return kModule;
  return kVariable;
}

// The context of the innermost block holding (line, col): "top level" outside any.
std::string contextAt(const std::vector<ast::Stmt>& stmts, int line, int col,
                      const std::string& outer) {
  for (const auto& s : stmts) {
    if (!s.block) continue;
    SourceRange inside = SourceRange::span(s.block->open, s.block->close);
    if (!contains(inside, line, col) || (line == s.block->open.line && col <= s.block->open.col))
      continue;
    return contextAt(s.block->stmts, line, col, blockContext(s.head));
  }
  return outer;
}

}  // namespace

StdlibNames readStdlibNames(const std::string& root) {
  StdlibNames out;
  std::error_code ec;
  std::vector<fs::path> files;
  for (fs::recursive_directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec) && it->path().extension() == ".ctl") files.push_back(it->path());
  std::sort(files.begin(), files.end());
  const std::string folder = fs::path(root).filename().string();
  for (const auto& f : files) {
    std::string error;
    auto text = base::readFile(f.string(), error);
    if (!text) continue;
    std::string importName = folder + "/" + fs::relative(f, root, ec).string();
    out.files.push_back(importName);
    SourceSet one;
    one.files.push_back(std::make_unique<SourceFile>(f.string(), std::move(*text)));
    Diagnostics diags;
    one.trees.push_back(std::make_unique<ast::File>(parse(*one.files.back(), diags)));
    SymbolIndex index = indexSymbols(one);
    for (auto& d : index.definitions)
      if (d.kind == "model" || d.kind == "material" || d.kind == "set") {
        // The trees go with `one`: keep only what outlives it.
        Symbol kept{d.name, d.kind, {}, nullptr};
        out.names.emplace_back(kept, importName);
      }
  }
  return out;
}

std::vector<CompletionItem> completions(const Analysis* a, const std::vector<KeywordDoc>& keywords,
                                        const StdlibNames& stdlib, const std::string& documentPath,
                                        const std::string& prefix, int line, int col) {
  std::vector<CompletionItem> out;
  // After `import "`: the stdlib's files and the scripts beside the document.
  size_t imp = prefix.find_first_not_of(" \t");
  if (imp != std::string::npos && prefix.compare(imp, 6, "import") == 0) {
    size_t quote = prefix.find('"', imp + 6);
    if (quote != std::string::npos && prefix.find('"', quote + 1) == std::string::npos) {
      for (const auto& f : stdlib.files) out.push_back({f, kFile, "stdlib"});
      std::error_code ec;
      fs::path dir = fs::path(documentPath).parent_path();
      std::vector<std::string> local;
      for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
        if (it->path().extension() == ".ctl" && it->path() != fs::path(documentPath))
          local.push_back(it->path().filename().string());
      std::sort(local.begin(), local.end());
      for (const auto& f : local) out.push_back({f, kFile, "beside this script"});
      return out;
    }
  }
  // The word being typed, and what comes before it on the line.
  size_t start = prefix.size();
  while (start > 0 &&
         (std::isalnum(static_cast<unsigned char>(prefix[start - 1])) || prefix[start - 1] == '_'))
    --start;
  std::string before = prefix.substr(0, start);
  size_t last = before.find_last_not_of(" \t");
  bool statementStart = last == std::string::npos || before[last] == '{' || before[last] == ';';
  if (statementStart) {
    std::string context = a && a->tree() ? contextAt(a->tree()->stmts, line, col, "top level")
                                         : std::string("top level");
    for (const auto& k : keywords)
      if (k.context == context) out.push_back({k.word, kKeyword, k.doc});
    return out;
  }
  // A value: names in scope, then the stdlib's that are not imported, then units.
  std::set<std::string> seen;
  if (a)
    for (const auto& d : a->symbols.definitions)
      if (seen.insert(d.name).second) out.push_back({d.name, itemKind(d.kind), d.kind});
  for (const auto& [sym, file] : stdlib.names)
    if (seen.insert(sym.name).second)
      out.push_back({sym.name, itemKind(sym.kind), sym.kind + " in " + file + " (import it)"});
  for (const char* unit : {"deg", "rad", "frames", "s"}) out.push_back({unit, kUnit, "unit"});
  return out;
}

}  // namespace ctl::lsp
