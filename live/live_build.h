// The edit → see loop that `ctl watch` and `ctl preview` share: re-check the script,
// re-render only the frames whose content hashes changed (the manifest that
// `ctl render --skip-existing` keeps, runtime/output/manifest.h), redraw the plan view,
// and — with the ray renderer — trace the frames in the background, a newer build
// cancelling the older one's tracing between frames.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "compiler/plan/provenance.h"
#include "compiler/sema/program.h"
#include "compiler/syntax/diagnostics.h"
#include "runtime/output/render_job.h"
#include "table/table.h"

namespace ctl::live {

class FileWatch;  // live/file_watch.h

// Draws the plan view of a planned script to `path`; "" or the error. (The plan view's
// picture is `ctl plan`'s: cli/plan_command.cpp hands its drawing in.)
using PlanWriter = std::function<std::string(const Program&, const table::Table&, const Provenance&,
                                             const std::string& path)>;

struct LiveOptions {
  std::string script;
  std::string pattern;      // the frames: out/frame.####.png
  std::vector<int> frames;  // empty: every frame of the scene
  runtime::Renderer renderer = runtime::Renderer::wire;
  int width = 0;         // 0: the scene's
  std::string planPath;  // empty: no plan view
  PlanWriter writePlan;  // needed with planPath
  std::vector<std::string> includes;
  DiagnosticOptions diagnostics;
};

// Where the wire frames go: the pattern itself with the wire renderer; with the ray
// renderer a `wire/` folder beside the frames (its own manifest, the same file names).
std::string wirePattern(const LiveOptions& options);

// One build's outcome: what `ctl watch` prints and `ctl preview` shows.
struct LiveState {
  int generation = 0;       // 1 for the first build, one more for each rebuild
  bool ok = false;          // checked and planned without errors
  std::string diagnostics;  // as `ctl check` prints them, plain text (the page's)
  std::string printed;      // as the diagnostic options say (colour, JSON): the terminal's
  size_t errors = 0, warnings = 0;
  std::string title;
  int firstFrame = 1, lastFrame = 1;
  double fps = 25;
  std::vector<table::Shot> shots;
  std::vector<int> frames;     // the frames rendered
  std::vector<int> rewritten;  // the wire frames this build wrote (the others were unchanged)
  std::set<int> traced;        // ray renderer: the frames traced for this build so far
  bool tracing = false;        // ray frames still being traced
  std::string planError, renderError;
  bool hasPlan = false;
  double seconds = 0;  // check, plan, wire frames and plan view
};

class LiveBuild {
 public:
  explicit LiveBuild(LiveOptions options);
  ~LiveBuild();  // stops the tracing
  LiveBuild(const LiveBuild&) = delete;
  LiveBuild& operator=(const LiveBuild&) = delete;

  // Checks and plans the script, writes the wire frames whose content changed and the plan
  // view, and starts tracing (ray renderer), cancelling an older build's tracing first.
  LiveState rebuild();

  // The files the last build read: the script, its imports, model files and textures.
  std::vector<std::filesystem::path> inputs() const;

  // The latest state (tracing updates it); thread-safe.
  LiveState state() const;

  // The file that shows frame `frame` now: the traced one when this build traced it, else
  // the wire frame; nullopt for a frame the build does not render.
  std::optional<std::filesystem::path> frameFile(int frame) const;

  // Called (on the builder's or the tracer's thread) after each build and each traced frame.
  void onUpdate(std::function<void(const LiveState&)> f);

  // Blocks until the state's generation or traced count differs from `seen`, or `timeout`.
  LiveState waitForUpdate(const LiveState& seen, std::chrono::milliseconds timeout) const;

  const LiveOptions& options() const { return options_; }

 private:
  void stopTracing();
  void trace(table::Table table, std::vector<int> frames, runtime::JobOptions job, int generation);
  void publish(const std::function<void(LiveState&)>& change);

  LiveOptions options_;
  mutable std::mutex mutex_;
  mutable std::condition_variable updated_;
  LiveState state_;
  std::vector<std::filesystem::path> inputs_;
  std::function<void(const LiveState&)> onUpdate_;
  std::atomic<int> current_{0};  // the generation the tracer must belong to
  std::thread tracer_;
};

// ctl watch and ctl preview's loop: build, wait for a save of any input, build again,
// until `stop` is set (and the watch interrupted). `after` sees each build's state.
void runLoop(LiveBuild& build, FileWatch& watch, const std::atomic<bool>& stop,
             const std::function<void(const LiveState&)>& after);

}  // namespace ctl::live
