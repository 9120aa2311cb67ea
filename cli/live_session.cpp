#include "cli/live_session.h"

#include <fmt/format.h>
#include <pthread.h>
#include <signal.h>

#include <filesystem>
#include <iostream>

#include "runtime/image/frame_pattern.h"
#include "table/limits.h"

namespace ctl::cli {

CLI::App* addLiveCommand(CLI::App& app, const std::string& name, const std::string& help,
                         LiveArgs& a, bool outputRequired) {
  auto* sub = app.add_subcommand(name, help);
  sub->add_option("FILE", a.file, "The script")->required();
  auto* o = sub->add_option(
      "-o,--output", a.output,
      outputRequired ? "Frame file pattern (.png or .jpg), #### = the frame number"
                     : "Frame file pattern (.png or .jpg), #### = the frame number (default: "
                       "out/preview/frame.####.png beside the script)");
  if (outputRequired) o->required();
  sub->add_option("--frames", a.frames, "Frames: 1-420x2,500 or 1..420 (default: all)");
  sub->add_option("--renderer", a.renderer,
                  "wire: wire frames only; ray: wire frames first, then ray-traced ones in the "
                  "background (the wire frames go to wire/ beside them)")
      ->check(CLI::IsMember({"ray", "wire"}))
      ->default_str("wire");
  sub->add_option("--width", a.width, "Frame width in pixels (default: the scene's)")
      ->check(CLI::Range(table::kMinWidth, table::kMaxWidth));
  sub->add_flag("--plan", a.plan, "Also draw the plan view, to plan.png beside the frames");
  return sub;
}

std::string planPathFor(const std::string& pattern) {
  return (std::filesystem::path(pattern).parent_path() / "plan.png").string();
}

int startLive(const LiveArgs& a, const Common& common, live::LiveOptions& out,
              live::FileWatch& watch) {
  const std::string ext = std::filesystem::path(a.output).extension().string();
  if (ext != ".png" && ext != ".jpg" && ext != ".jpeg")
    return usage(common, fmt::format("output '{}': frames to watch are .png or .jpg", a.output));
  if (!runtime::hasFrameField(a.output))
    return usage(common, fmt::format("output '{}' has no frame number field: write {}", a.output,
                                     runtime::kFrameFieldForms));
  if (!a.frames.empty())
    if (int rc = framesOption(common, a.frames, out.frames); rc != kOk) return rc;
  out.script = a.file;
  out.pattern = a.output;
  out.renderer = a.renderer == "ray" ? runtime::Renderer::ray : runtime::Renderer::wire;
  out.width = a.width;
  if (a.plan) {
    out.planPath = planPathFor(a.output);
    out.writePlan = [](const Program& p, const table::Table& t, const Provenance& prov,
                       const std::string& path) { return writePlanView(p, t, prov, path); };
  }
  out.includes = common.includes;
  out.diagnostics = diagOptions(common);
  if (!watch.ok()) {
    report(common, "error") << watch.error() << "\n";
    return kReadError;
  }
  return kOk;
}

void printBuild(const Common& common, const live::LiveOptions& o, const live::LiveState& s) {
  std::cerr << s.printed;
  const std::string who = "ctl " + common.command;
  if (!s.ok) {
    std::cerr << fmt::format(
        "{}: build {}: {} error{}; the frames stay as the last good build "
        "left them; watching {}\n",
        who, s.generation, s.errors, s.errors == 1 ? "" : "s", o.script);
    return;
  }
  if (common.quiet) return;
  std::string line = fmt::format(
      "{}: build {}: {} wire frame{} written, {} unchanged", who, s.generation, s.rewritten.size(),
      s.rewritten.size() == 1 ? "" : "s", s.frames.size() - s.rewritten.size());
  if (!o.planPath.empty())
    line += s.hasPlan ? ", plan view" : fmt::format(", no plan view ({})", s.planError);
  if (!s.renderError.empty()) line += fmt::format(", error: {}", s.renderError);
  if (s.tracing) line += ", tracing in the background";
  std::cout << fmt::format("{}, {:.2f} s\n", line, s.seconds) << std::flush;
}

void runPrinting(live::LiveBuild& build, live::FileWatch& watch, const StopOnSignal& stop,
                 const Common& common) {
  live::runLoop(build, watch, stop.flag(),
                [&](const live::LiveState& s) { printBuild(common, build.options(), s); });
}

namespace {

sigset_t stopSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGUSR1);  // the destructor's own wake-up
  return set;
}

}  // namespace

StopOnSignal::StopOnSignal(live::FileWatch& watch, std::function<void()> also) {
  const sigset_t set = stopSignals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  waiter_ = std::thread([this, &watch, also = std::move(also)] {
    const sigset_t set = stopSignals();
    int sig = 0;
    sigwait(&set, &sig);
    stop_ = true;
    watch.interrupt();
    if (also) also();
  });
}

StopOnSignal::~StopOnSignal() {
  if (!stop_) pthread_kill(waiter_.native_handle(), SIGUSR1);
  waiter_.join();
}

}  // namespace ctl::cli
