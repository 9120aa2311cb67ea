// ctl watch FILE [--renderer wire|ray] [--frames …] [--plan] [--width W] -o out/frame.####.png:
// re-check and re-render on every save of the script or anything it reads (live/,
// docs/seeing.md). Only the frames whose content hashes changed are written again.
#include <fmt/format.h>

#include <atomic>
#include <iostream>

#include "cli/command.h"
#include "cli/live_session.h"

namespace ctl::cli {
namespace {

struct WatchArgs {
  LiveArgs live;
};

int run(WatchArgs& a, Common& common) {
  live::LiveOptions options;
  live::FileWatch watch;
  if (int rc = startLive(a.live, common, options, watch); rc != kOk) return rc;
  StopOnSignal stop(watch);
  live::LiveBuild build(options);
  // The tracer's end, once per build: it reports on its own thread.
  std::atomic<int> reported{0};
  build.onUpdate([&](const live::LiveState& s) {
    if (s.tracing || s.traced.empty() || common.quiet) return;
    if (reported.exchange(s.generation) == s.generation) return;
    std::cout << fmt::format("ctl watch: build {}: {} frame{} ray traced{}\n", s.generation,
                             s.traced.size(), s.traced.size() == 1 ? "" : "s",
                             s.renderError.empty() ? "" : ", error: " + s.renderError)
              << std::flush;
  });
  runPrinting(build, watch, stop, common);
  return kOk;
}

}  // namespace

Command addWatchCommand(CLI::App& app, Common& common) {
  auto a = std::make_shared<WatchArgs>();
  auto* sub = addLiveCommand(app, "watch",
                             "Re-check and re-render on every save: wire frames, the plan view, "
                             "ray frames (Ctrl-C stops)",
                             a->live);
  sub->footer(
      "Examples:\n  ctl watch examples/procession.ctl --plan -o out/wire.####.png\n  ctl watch "
      "examples/procession.ctl --renderer ray --frames 1-100x5 -o out/frame.####.png");
  addCommonFlags(sub, common);
  return {sub, [a, &common] { return run(*a, common); }};
}

}  // namespace ctl::cli
