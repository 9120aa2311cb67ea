// What `ctl watch` and `ctl preview` share on the command line: their options, the
// build's report on the terminal, and stopping on Ctrl-C (live/ does the work).
#pragma once

#include <atomic>
#include <functional>
#include <thread>

#include "cli/command.h"
#include "live/file_watch.h"
#include "live/live_build.h"

namespace ctl::cli {

struct LiveArgs {
  std::string file, output, frames, renderer = "wire";
  int width = 0;
  bool plan = false;
};

// The subcommand `name` with the options both commands take: FILE, -o, --frames,
// --renderer, --width, --plan. The caller adds its own, its footer and the common flags.
CLI::App* addLiveCommand(CLI::App& app, const std::string& name, const std::string& help,
                         LiveArgs& a, bool outputRequired = true);
// The options checked (a frame-numbered PNG or JPEG pattern, a frame list) and the inotify
// watch ready; kOk, or the usage or read error printed.
int startLive(const LiveArgs& a, const Common& common, live::LiveOptions& out,
              live::FileWatch& watch);
// Where --plan writes the plan view: plan.png beside the frames.
std::string planPathFor(const std::string& pattern);

// One build: its diagnostics on stderr, then a line such as
// "ctl watch: build 2: 4 wire frames written, 96 unchanged, plan view, 0.08 s".
void printBuild(const Common& common, const live::LiveOptions& options, const live::LiveState& s);

// Ctrl-C (SIGINT) or SIGTERM sets the flag and wakes the watch (and calls `also`): the
// signals are taken by a thread of their own with sigwait, so nothing runs in a handler.
// Construct it before any other thread starts, so every thread leaves the signals to it.
class StopOnSignal {
 public:
  explicit StopOnSignal(live::FileWatch& watch, std::function<void()> also = {});
  ~StopOnSignal();
  const std::atomic<bool>& flag() const { return stop_; }

 private:
  std::atomic<bool> stop_{false};
  std::thread waiter_;
};

// live::runLoop with each build printed (printBuild), until the signal.
void runPrinting(live::LiveBuild& build, live::FileWatch& watch, const StopOnSignal& stop,
                 const Common& common);

}  // namespace ctl::cli
