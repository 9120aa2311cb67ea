#include "live/live_build.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <future>
#include <sstream>

#include "base/file_read.h"
#include "compiler/plan/plan.h"
#include "compiler/sema/check.h"
#include "live/file_watch.h"

namespace ctl::live {
namespace fs = std::filesystem;

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::string wirePattern(const LiveOptions& o) {
  if (o.renderer == runtime::Renderer::wire) return o.pattern;
  const fs::path p(o.pattern);
  return (p.parent_path() / "wire" / p.filename()).string();
}

LiveBuild::LiveBuild(LiveOptions options) : options_(std::move(options)) {}

LiveBuild::~LiveBuild() {
  stopTracing();
}

void LiveBuild::stopTracing() {
  ++current_;  // the tracer checks it between frames
  if (tracer_.joinable()) tracer_.join();
}

void LiveBuild::publish(const std::function<void(LiveState&)>& change) {
  LiveState copy;
  std::function<void(const LiveState&)> f;
  {
    std::lock_guard lock(mutex_);
    change(state_);
    copy = state_;
    f = onUpdate_;
  }
  updated_.notify_all();
  if (f) f(copy);
}

LiveState LiveBuild::rebuild() {
  stopTracing();
  const auto t0 = std::chrono::steady_clock::now();
  LiveState next;
  next.generation = state().generation + 1;
  std::vector<fs::path> inputs = {options_.script};

  Diagnostics diags(options_.diagnostics);
  SourceSet sources;
  Provenance prov;
  std::optional<Program> program;
  std::optional<table::Table> table;
  std::string readError;
  if (auto text = base::readFile(options_.script, readError)) {
    program = checkText(options_.script, std::move(*text), sources, diags,
                        {options_.includes, /*requireScene=*/true});
    if (program && !diags.hasErrors()) table = plan(*program, diags, &prov);
  }
  // Every file the check read, so that a save of an import, a model file or a texture
  // rebuilds too; files of a failed check as far as it got.
  for (const auto& f : sources.files)
    if (f->path != options_.script) inputs.push_back(f->path);
  if (program)
    for (const auto& [name, m] : program->models)
      if (!m.sourceFile.empty()) inputs.push_back(m.sourceFile);
  if (table)
    for (const auto& m : table->models.materials)
      if (!m.texture.empty()) inputs.push_back(m.texture);

  // The terminal's as the options say (colour, JSON); the page's plain text.
  std::ostringstream printed;
  if (!readError.empty()) next.diagnostics = "error: " + readError + "\n";
  diags.print(printed);
  next.printed = next.diagnostics + printed.str();
  for (const auto& d : diags.all())
    if (d.severity != Severity::Warning || options_.diagnostics.warnings)
      next.diagnostics += Diagnostics::render(d, false);
  next.errors = diags.errorCount() + (readError.empty() ? 0 : 1);
  next.warnings = diags.warningCount();
  next.ok = table && next.errors == 0;
  {
    std::lock_guard lock(mutex_);
    inputs_ = inputs;
  }
  if (!next.ok) {
    // The pictures of the last good build stay; the page and the terminal show the errors.
    const LiveState last = state();
    next.frames = last.frames, next.traced = last.traced, next.hasPlan = last.hasPlan;
    next.title = last.title, next.firstFrame = last.firstFrame, next.lastFrame = last.lastFrame;
    next.fps = last.fps, next.shots = last.shots;
    next.seconds = secondsSince(t0);
    publish([&](LiveState& s) { s = next; });
    return next;
  }

  next.title = table->title;
  next.firstFrame = table->firstFrame, next.lastFrame = table->lastFrame;
  next.fps = table->fps;
  next.shots = table->shots;
  std::vector<int> outside;  // --frames beyond the scene (an edit may have shortened it)
  for (int f : options_.frames)
    (f >= table->firstFrame && f <= table->lastFrame ? next.frames : outside).push_back(f);
  if (!outside.empty())
    next.renderError =
        fmt::format("--frames: {} frame{} outside the scene (frames {}..{}), from {}",
                    outside.size(), outside.size() == 1 ? " is" : "s are", table->firstFrame,
                    table->lastFrame, outside.front());
  if (options_.frames.empty())
    for (int f = table->firstFrame; f <= table->lastFrame; ++f) next.frames.push_back(f);

  // The plan view is drawn while the wire frames render: neither reads what the other
  // writes, and the frames' job leaves a core idle while it waits on the disk.
  std::future<std::string> planned;
  if (!options_.planPath.empty() && options_.writePlan)
    planned = std::async(std::launch::async, [&] {
      return options_.writePlan(*program, *table, prov, options_.planPath);
    });

  runtime::JobOptions wire;
  wire.frames = next.frames;
  wire.pattern = wirePattern(options_);
  wire.settings = runtime::renderSettingsFor(*table, options_.width);
  wire.renderer = runtime::Renderer::wire;
  wire.skipExisting = true;  // only the frames whose content hash changed
  const runtime::JobSummary s =
      runtime::runRenderJob(*table, wire, [&](const runtime::FrameReport& r, size_t) {
        if (!r.skipped) next.rewritten.push_back(r.frame);
      });
  if (s.failure != runtime::JobSummary::Failure::none)
    next.renderError += (next.renderError.empty() ? "" : "; ") + s.error;
  const bool traceable = s.failure == runtime::JobSummary::Failure::none;

  if (planned.valid()) {
    next.planError = planned.get();
    next.hasPlan = next.planError.empty();
  }
  next.seconds = secondsSince(t0);
  next.tracing = options_.renderer == runtime::Renderer::ray && traceable;
  publish([&](LiveState& st) { st = next; });

  if (next.tracing) {
    runtime::JobOptions ray = wire;
    ray.pattern = options_.pattern;
    ray.renderer = runtime::Renderer::ray;
    const int generation = current_.load();
    tracer_ = std::thread(&LiveBuild::trace, this, std::move(*table), next.frames, std::move(ray),
                          generation);
  }
  return next;
}

void LiveBuild::trace(table::Table table, std::vector<int> frames, runtime::JobOptions job,
                      int generation) {
  std::string error;
  for (int f : frames) {
    if (current_.load() != generation) return;  // a newer edit: its build traces instead
    job.frames = {f};
    const runtime::JobSummary s = runtime::runRenderJob(table, job);
    if (s.failure != runtime::JobSummary::Failure::none) {
      error = s.error;
      break;
    }
    if (current_.load() != generation) return;
    publish([&](LiveState& st) { st.traced.insert(f); });
  }
  publish([&](LiveState& st) {
    st.tracing = false;
    if (!error.empty()) st.renderError = error;
  });
}

std::vector<fs::path> LiveBuild::inputs() const {
  std::lock_guard lock(mutex_);
  return inputs_;
}

LiveState LiveBuild::state() const {
  std::lock_guard lock(mutex_);
  return state_;
}

std::optional<fs::path> LiveBuild::frameFile(int frame) const {
  std::lock_guard lock(mutex_);
  const auto& f = state_.frames;
  if (!std::binary_search(f.begin(), f.end(), frame)) return std::nullopt;
  if (state_.traced.count(frame)) return runtime::framePath(options_.pattern, frame);
  return runtime::framePath(wirePattern(options_), frame);
}

void LiveBuild::onUpdate(std::function<void(const LiveState&)> f) {
  std::lock_guard lock(mutex_);
  onUpdate_ = std::move(f);
}

LiveState LiveBuild::waitForUpdate(const LiveState& seen, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  updated_.wait_for(lock, timeout, [&] {
    return state_.generation != seen.generation || state_.traced.size() != seen.traced.size() ||
           state_.tracing != seen.tracing;
  });
  return state_;
}

void runLoop(LiveBuild& build, FileWatch& watch, const std::atomic<bool>& stop,
             const std::function<void(const LiveState&)>& after) {
  while (!stop) {
    const auto started = fs::file_time_type::clock::now();
    const LiveState s = build.rebuild();
    if (after) after(s);
    const auto inputs = build.inputs();
    watch.watch(inputs);
    // A save while the build ran came before the watch: build again at once.
    bool savedMeanwhile = false;
    for (const auto& f : inputs) {
      std::error_code ec;
      const auto t = fs::last_write_time(f, ec);
      if (!ec && t > started) savedMeanwhile = true;
    }
    while (!savedMeanwhile && !stop && !watch.wait(std::chrono::milliseconds(500))) {
    }
  }
}

}  // namespace ctl::live
