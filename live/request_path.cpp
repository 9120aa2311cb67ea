#include "live/request_path.h"

#include <map>

namespace ctl::live {
namespace fs = std::filesystem;

std::optional<Route> routeOf(const std::string& path) {
  static const std::map<std::string, Route::Kind> fixed = {
      {"/", Route::Kind::page},         {"/index.html", Route::Kind::page},
      {"/app.js", Route::Kind::script}, {"/style.css", Route::Kind::style},
      {"/state", Route::Kind::state},   {"/events", Route::Kind::events},
      {"/plan.png", Route::Kind::plan}};
  if (auto it = fixed.find(path); it != fixed.end()) return Route{it->second};
  const std::string prefix = "/frame/";
  if (path.rfind(prefix, 0) != 0) return std::nullopt;
  const std::string digits = path.substr(prefix.size());
  if (digits.empty() || digits.size() > 9) return std::nullopt;
  int frame = 0;
  for (char c : digits) {
    if (c < '0' || c > '9') return std::nullopt;
    frame = frame * 10 + (c - '0');
  }
  return Route{Route::Kind::frame, frame};
}

bool insideFolder(const fs::path& folder, const fs::path& file) {
  std::error_code ec1, ec2;
  const fs::path root = fs::weakly_canonical(fs::absolute(folder), ec1);
  const fs::path target = fs::weakly_canonical(fs::absolute(file), ec2);
  if (ec1 || ec2) return false;
  auto r = root.begin(), t = target.begin();
  for (; r != root.end(); ++r, ++t)
    if (t == target.end() || *r != *t) return false;
  return t != target.end();  // the folder itself is not a file in it
}

}  // namespace ctl::live
