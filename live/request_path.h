// What `ctl preview` answers: a handful of fixed names and frame numbers, never a path
// taken from the request (so `/../../etc/passwd`, encoded or not, names nothing).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace ctl::live {

struct Route {
  enum class Kind { page, script, style, state, events, frame, plan } kind;
  int frame = 0;  // for Kind::frame
};

// The route of a request's path, as the HTTP library decoded it; nullopt (a 404) for
// anything else: "/", "/app.js", "/style.css", "/state", "/events", "/plan.png",
// "/frame/N" with N a frame number of at most 9 digits.
std::optional<Route> routeOf(const std::string& path);

// Whether `file` is inside `folder` once both are resolved (symlinks, "..") — the last
// check before a file is served, so a pattern or a link that leads elsewhere serves nothing.
bool insideFolder(const std::filesystem::path& folder, const std::filesystem::path& file);

}  // namespace ctl::live
