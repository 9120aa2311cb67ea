// ctl preview FILE [--port N] [--renderer wire|ray] [--frames …] [-o out/frame.####.png]:
// `ctl watch` with a page in the browser (live/preview_server.h, docs/seeing.md), served on
// 127.0.0.1 only: the current frame, a scrubber with play/pause, the plan view, the shot
// list and the diagnostics, updated on every save.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <thread>

#include "cli/command.h"
#include "cli/live_session.h"
#include "live/preview_server.h"

namespace ctl::cli {
namespace {

struct PreviewArgs {
  LiveArgs live;
  int port = 8017;
};

int run(PreviewArgs& a, Common& common) {
  if (a.live.output.empty()) {
    // Beside the script, out of the way of its own render output.
    const std::filesystem::path dir = std::filesystem::path(a.live.file).parent_path();
    a.live.output = (dir / "out" / "preview" / "frame.####.png").string();
  }
  a.live.plan = true;  // the page shows it beside the frame
  live::LiveOptions options;
  live::FileWatch watch;
  if (int rc = startLive(a.live, common, options, watch); rc != kOk) return rc;
  live::LiveBuild build(options);
  live::PreviewServer server(build);
  StopOnSignal stop(watch, [&server] { server.stop(); });
  const int port = server.bind(a.port);
  if (port < 0) {
    report(common, "error") << fmt::format(
        "cannot listen on 127.0.0.1:{} (is another ctl preview running? try --port)\n", a.port);
    return kWriteError;
  }
  // The first build before the address is printed: the page has something to show.
  std::thread loop([&] { runPrinting(build, watch, stop, common); });
  build.waitForUpdate(live::LiveState{}, std::chrono::seconds(600));
  std::cout << fmt::format("ctl preview: http://127.0.0.1:{}/ (Ctrl-C to stop)\n", port)
            << std::flush;
  server.serve();  // until the signal's server.stop()
  loop.join();
  return kOk;
}

}  // namespace

Command addPreviewCommand(CLI::App& app, Common& common) {
  auto a = std::make_shared<PreviewArgs>();
  auto* sub = addLiveCommand(app, "preview",
                             "Serve a live page on 127.0.0.1: the frame, a scrubber, the plan, "
                             "diagnostics (Ctrl-C stops)",
                             a->live, /*outputRequired=*/false);
  sub->add_option("--port", a->port, "The port on 127.0.0.1 (0: any free one)")
      ->check(CLI::Range(0, 65535))
      ->default_str("8017");
  sub->footer(
      "Examples:\n  ctl preview examples/procession.ctl\n  ctl preview examples/procession.ctl "
      "--renderer ray --frames 1-100x5 --port 9000");
  addCommonFlags(sub, common);
  return {sub, [a, &common] { return run(*a, common); }};
}

}  // namespace ctl::cli
