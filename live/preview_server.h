// `ctl preview`'s HTTP side (cpp-httplib), on 127.0.0.1 only: the page (live/page/,
// embedded at build time), the build's state as JSON, server-sent events when it
// changes, and the frames and plan view the build wrote. Requests route by
// live/request_path.h; anything else is a 404.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "live/live_build.h"

namespace ctl::live {

// The state as the page reads it (GET /state, and each event).
std::string stateJson(const LiveState& state);

class PreviewServer {
 public:
  explicit PreviewServer(LiveBuild& build);
  ~PreviewServer();
  // Binds 127.0.0.1:port (0: any free port); the port bound, or -1 (the port is taken).
  int bind(int port);
  // Serves until stop() (blocking).
  void serve();
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ctl::live
