// Which stdlib file defines a model, material or set: for the hint on a name a
// script uses without importing it ("defined in stdlib/cast/robot.ctl: add
// `import "stdlib/cast/robot.ctl"`"). The stdlib is read the first time a hint
// is asked for, never when a script has no unknown name.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>

namespace ctl {

class StdlibIndex {
 public:
  // `root` is the stdlib folder (stdlibRoot()); its files are named as an import
  // names them: the folder's own name, then the path inside it.
  explicit StdlibIndex(std::string root) : root_(std::move(root)) {}

  // The import name of the stdlib file whose top level defines `name` as a `kind`
  // ("model", "material", "set"), if one does (the first, in path order).
  std::optional<std::string> definition(const std::string& kind, const std::string& name);

 private:
  void load();

  std::string root_;
  bool loaded_ = false;
  std::map<std::pair<std::string, std::string>, std::string> where_;  // (kind, name) -> file
};

}  // namespace ctl
