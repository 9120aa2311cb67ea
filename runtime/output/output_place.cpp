#include "runtime/output/output_place.h"

#include <fmt/format.h>

#include <system_error>

namespace ctl::runtime {
namespace fs = std::filesystem;
namespace {

// True when `path` is `folder` or below it; both absolute and normal.
bool within(const fs::path& path, const fs::path& folder) {
  const fs::path rel = path.lexically_relative(folder);
  return !rel.empty() && *rel.begin() != "..";
}

}  // namespace

std::optional<std::string> scriptOutputPattern(const fs::path& input, const std::string& pattern,
                                               bool allowOutside, std::string& error) {
  const fs::path folder = input == "-" ? fs::path() : input.parent_path();
  const fs::path given(pattern);
  const fs::path resolved =
      given.is_absolute() ? given.lexically_normal() : (folder / given).lexically_normal();
  if (allowOutside) return resolved.string();
  std::error_code ec;
  const fs::path project = fs::weakly_canonical(fs::absolute(folder.empty() ? "." : folder), ec);
  // The folder the frames go to as it is on disk: a symlink inside the project that points
  // out of it counts as outside. Names not made yet are taken as written.
  const fs::path target =
      fs::weakly_canonical(fs::absolute(resolved).lexically_normal().parent_path(), ec);
  if (!ec && within(target, project)) return resolved.string();
  const std::string shown = folder.empty() ? std::string(".") : folder.string();
  error = fmt::format(
      "the script's render output '{}' is outside the script's folder '{}' (it would write in "
      "'{}'): give the frames' place with -o, or --allow-outside to write there",
      pattern, shown, ec ? fs::absolute(resolved).parent_path().string() : target.string());
  return std::nullopt;
}

}  // namespace ctl::runtime
