#include "live/preview_server.h"

#include <httplib.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "live/page_files.h"  // generated from live/page/ (live/CMakeLists.txt)
#include "live/request_path.h"

namespace ctl::live {
namespace fs = std::filesystem;

std::string stateJson(const LiveState& s) {
  using nlohmann::json;
  json shots = json::array();
  for (const auto& shot : s.shots)
    shots.push_back({{"camera", shot.camera}, {"first", shot.first}, {"last", shot.last}});
  return json{{"generation", s.generation},
              {"ok", s.ok},
              {"diagnostics", s.diagnostics},
              {"errors", s.errors},
              {"warnings", s.warnings},
              {"title", s.title},
              {"first", s.firstFrame},
              {"last", s.lastFrame},
              {"fps", s.fps},
              {"shots", shots},
              {"frames", s.frames},
              {"rewritten", s.rewritten},
              {"traced", s.traced},
              {"tracing", s.tracing},
              {"plan", s.hasPlan},
              {"planError", s.planError},
              {"renderError", s.renderError},
              {"seconds", s.seconds}}
      .dump();
}

struct PreviewServer::Impl {
  LiveBuild& build;
  httplib::Server server;
  std::atomic<bool> stopping{false};

  explicit Impl(LiveBuild& b) : build(b) {}

  static std::optional<std::string> readBytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

  // A file the build wrote, if it is inside the folder it was written to.
  void sendFile(httplib::Response& res, const fs::path& folder, const fs::path& file) {
    std::optional<std::string> bytes;
    if (insideFolder(folder, file)) bytes = readBytes(file);
    if (!bytes) {
      res.status = 404;
      res.set_content("not found\n", "text/plain");
      return;
    }
    const std::string ext = file.extension().string();
    res.set_header("Cache-Control", "no-store");
    res.set_content(std::move(*bytes),
                    ext == ".jpg" || ext == ".jpeg" ? "image/jpeg" : "image/png");
  }

  void handle(const httplib::Request& req, httplib::Response& res) {
    const auto route = routeOf(req.path);
    if (!route) {
      res.status = 404;
      res.set_content("not found\n", "text/plain");
      return;
    }
    switch (route->kind) {
      case Route::Kind::page:
        res.set_content(std::string(kPageIndexHtml), "text/html; charset=utf-8");
        return;
      case Route::Kind::script:
        res.set_content(std::string(kPageAppJs), "text/javascript; charset=utf-8");
        return;
      case Route::Kind::style:
        res.set_content(std::string(kPageStyleCss), "text/css; charset=utf-8");
        return;
      case Route::Kind::state:
        res.set_header("Cache-Control", "no-store");
        res.set_content(stateJson(build.state()), "application/json");
        return;
      case Route::Kind::events:
        events(res);
        return;
      case Route::Kind::frame: {
        const auto file = build.frameFile(route->frame);
        if (!file) {
          res.status = 404;
          res.set_content("no such frame\n", "text/plain");
          return;
        }
        sendFile(res, file->parent_path(), *file);
        return;
      }
      case Route::Kind::plan: {
        const fs::path plan = build.options().planPath;
        if (plan.empty() || !build.state().hasPlan) {
          res.status = 404;
          res.set_content("no plan view\n", "text/plain");
          return;
        }
        sendFile(res, plan.parent_path().empty() ? fs::path(".") : plan.parent_path(), plan);
        return;
      }
    }
  }

  // Server-sent events: the state now, then again at each change (a rebuild, a traced
  // frame); a comment every 15 s keeps the connection open.
  void events(httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    auto seen = std::make_shared<LiveState>();
    seen->generation = -1;
    res.set_chunked_content_provider(
        "text/event-stream", [this, seen](size_t, httplib::DataSink& sink) {
          if (stopping) return false;
          LiveState now = build.state();
          if (now.generation == seen->generation && now.traced.size() == seen->traced.size() &&
              now.tracing == seen->tracing)
            now = build.waitForUpdate(*seen, std::chrono::milliseconds(1000));
          if (stopping) return false;
          std::string message;
          if (now.generation == seen->generation && now.traced.size() == seen->traced.size() &&
              now.tracing == seen->tracing)
            message = ": still here\n\n";
          else
            message = "data: " + stateJson(now) + "\n\n";
          *seen = now;
          return sink.write(message.data(), message.size());
        });
  }
};

PreviewServer::PreviewServer(LiveBuild& build) : impl_(std::make_unique<Impl>(build)) {
  impl_->server.Get(".*", [this](const httplib::Request& req, httplib::Response& res) {
    impl_->handle(req, res);
  });
  // Every other method: 404 as well (httplib would answer 400/405 on its own).
  const auto notFound = [](const httplib::Request&, httplib::Response& res) { res.status = 404; };
  impl_->server.Post(".*", notFound);
  impl_->server.Put(".*", notFound);
  impl_->server.Delete(".*", notFound);
}

PreviewServer::~PreviewServer() {
  stop();
}

int PreviewServer::bind(int port) {
  if (port == 0) return impl_->server.bind_to_any_port("127.0.0.1");
  return impl_->server.bind_to_port("127.0.0.1", port) ? port : -1;
}

void PreviewServer::serve() {
  impl_->server.listen_after_bind();
}

void PreviewServer::stop() {
  impl_->stopping = true;
  impl_->server.stop();
}

}  // namespace ctl::live
