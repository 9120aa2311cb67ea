#include "compiler/sema/script_path.h"

#include <filesystem>

namespace ctl {

std::string scriptPath(const std::string& scriptFolder, const std::string& name) {
  std::filesystem::path path(name);
  if (path.is_absolute()) return name;
  return (std::filesystem::path(scriptFolder) / path).lexically_normal().string();
}

}  // namespace ctl
