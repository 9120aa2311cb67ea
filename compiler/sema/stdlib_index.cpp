#include "compiler/sema/stdlib_index.h"

#include <algorithm>
#include <filesystem>
#include <vector>

#include "base/file_read.h"
#include "compiler/syntax/parse.h"

namespace fs = std::filesystem;

namespace ctl {

void StdlibIndex::load() {
  loaded_ = true;
  std::error_code ec;
  std::vector<fs::path> files;
  for (fs::recursive_directory_iterator it(root_, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec) && it->path().extension() == ".ctl") files.push_back(it->path());
  std::sort(files.begin(), files.end());  // path order: the same hint on every machine
  const std::string prefix = fs::path(root_).lexically_normal().filename().string();
  for (const auto& f : files) {
    std::string error;
    std::optional<std::string> text = base::readFile(f.string(), error);
    if (!text) continue;  // an unreadable stdlib file gives no hint, not an error here
    SourceFile source(f.string(), std::move(*text));
    Diagnostics quiet;  // the stdlib's own mistakes are reported when it is imported
    ast::File tree = parse(source, quiet);
    const std::string name =
        (fs::path(prefix) / fs::relative(f, root_, ec)).lexically_normal().generic_string();
    for (const auto& s : tree.stmts)
      if ((s.head == "model" || s.head == "material" || s.head == "set") && !s.values.empty() &&
          s.values[0].kind == ast::Value::Kind::Word)
        where_.emplace(std::make_pair(s.head, s.values[0].text), name);
  }
}

std::optional<std::string> StdlibIndex::definition(const std::string& kind,
                                                   const std::string& name) {
  if (!loaded_) load();
  auto it = where_.find({kind, name});
  if (it == where_.end()) return {};
  return it->second;
}

}  // namespace ctl
