// ctl render FILE|TABLE [--frames 1-420x2,500] [--shard i/n] [--width W] [--samples N]
// [--adaptive [THRESHOLD]] [--threads N] [--renderer ray|wire] [--skip-existing] [--no-reuse]
// [--json-report FILE]
// [-o out/frame.####.png]: ray-traced
// or wire-frame frames (SPEC §9, §11;
// docs/render.md). A script is compiled and its table written and read back first, so a
// script and its compiled table give the same frames bit for bit (SPEC §2).
#include <fmt/format.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "cli/command.h"
#include "runtime/image/image_io.h"
#include "runtime/output/output_place.h"
#include "runtime/output/render_job.h"
#include "table/limits.h"

namespace ctl::cli {
namespace {

struct RenderArgs {
  std::string file, output, frames, shard, renderer, jsonReport;
  std::optional<std::string> adaptive;  // --adaptive's threshold; "" when given bare
  int width = 0, samples = 0, threads = 0;
  bool skipExisting = false, allowOutside = false, noReuse = false;
};

std::string frameCount(int n) {
  return fmt::format("{} frame{}", n, n == 1 ? "" : "s");
}

// "1 min 05 s": a duration for the progress line.
std::string duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  if (s < 60) return fmt::format("{} s", s);
  if (s < 3600) return fmt::format("{} min {:02} s", s / 60, s % 60);
  return fmt::format("{} h {:02} min", s / 3600, s % 3600 / 60);
}

// On a terminal, one bar redrawn in place; otherwise (or with --verbose) one line per frame;
// nothing with --quiet. The time left is the rendered frames' mean time, times the frames to go.
class Progress {
 public:
  Progress(size_t total, const Common& c)
      : total_(total), quiet_(c.quiet), bar_(::isatty(STDERR_FILENO) != 0 && !c.verbose) {}
  void operator()(const runtime::FrameReport& r, size_t done) {
    if (quiet_) return;
    if (!r.skipped) {
      ++rendered_;
      spent_ += r.seconds;
    }
    std::string what =
        r.skipped ? "unchanged, skipped" : fmt::format("rendered in {:.2f} s", r.seconds);
    const std::string eta =
        rendered_ && done < total_
            ? fmt::format(", about {} left",
                          duration(spent_ / double(rendered_) * double(total_ - done)))
            : "";
    if (!bar_) {
      std::cerr << fmt::format("frame {} {}: {} ({}/{}{})\n", r.frame, what, r.file, done, total_,
                               eta);
      return;
    }
    const int width = 30, filled = total_ ? int(width * done / total_) : width;
    std::cerr << fmt::format("\r[{}{}] {}/{} frame {} {}{}\033[K", std::string(size_t(filled), '#'),
                             std::string(size_t(width - filled), '.'), done, total_, r.frame, what,
                             eta);
    if (done == total_) std::cerr << "\n";
    std::cerr.flush();
  }

 private:
  size_t total_;
  bool quiet_, bar_;
  size_t rendered_ = 0;
  double spent_ = 0;
};

// --json-report: what the run did, for `ctl farm report` and other tools (docs/render.md).
nlohmann::json jsonReport(const RenderArgs& a, const runtime::JobOptions& job,
                          const std::vector<runtime::FrameReport>& reports,
                          const runtime::JobSummary& s) {
  using nlohmann::json;
  json frames = json::array();
  for (const auto& r : reports)
    frames.push_back({{"frame", r.frame},
                      {"file", r.file},
                      {"status", r.skipped ? "skipped" : "rendered"},
                      {"seconds", r.seconds},
                      {"rays", r.rays},
                      {"reused_pixels", r.reusedPixels}});
  json failures = json::array();
  if (s.failure != runtime::JobSummary::Failure::none) {
    json f = {{"kind", s.failure == runtime::JobSummary::Failure::write ? "write" : "scene"},
              {"error", s.error}};
    if (reports.size() < job.frames.size()) f["frame"] = job.frames[reports.size()];
    failures.push_back(f);
  }
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  json j = {{"ctl_render_report", 1},
            {"input", a.file},
            {"pattern", job.pattern},
            {"renderer", runtime::rendererName(job.renderer)},
            {"width", job.settings.width},
            {"height", job.settings.height},
            {"host", host},
            {"requested", job.frames.size()},
            {"rendered", s.rendered},
            {"skipped", s.skipped},
            {"failed", failures.size()},
            {"seconds", s.seconds},
            {"render_seconds", s.renderSeconds},
            {"rays", s.rays},
            {"reused_pixels", s.reusedPixels},
            {"frames", frames},
            {"failures", failures}};
  for (const char* v : {"SLURM_ARRAY_JOB_ID", "SLURM_ARRAY_TASK_ID", "SLURM_JOB_ID"})
    if (const char* value = std::getenv(v)) j["slurm"][v] = value;
  return j;
}

// `--adaptive FILE` (FILE after a bare --adaptive): CLI11 hands FILE to --adaptive as its
// value; a value that is not a number is FILE when FILE is missing.
std::optional<double> threshold(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) return std::nullopt;
  return v;
}

int run(RenderArgs a, const Common& common) {
  if (a.file.empty() && a.adaptive && !threshold(*a.adaptive)) {
    a.file = *a.adaptive;
    a.adaptive = "";
  }
  if (a.file.empty()) return usage(common, "FILE is required");
  int status = kOk;
  // The planned table is canonical (table::canonicalise): the renderer sees exactly what
  // `ctl compile` writes without writing and reading it back.
  auto t = loadTable(a.file, common, status);
  if (!t) return status;
  const std::string rendererWord = a.renderer.empty() ? t->models.render.renderer : a.renderer;
  const auto renderer = runtime::rendererNamed(rendererWord);
  if (!renderer) {
    report(common, "error") << fmt::format("unknown renderer '{}' (ray or wire)\n", rendererWord);
    return kScriptError;
  }

  std::vector<int> frames;
  if (a.frames.empty()) {
    for (int f = t->firstFrame; f <= t->lastFrame; ++f) frames.push_back(f);
  } else {
    std::vector<int> parsed;
    if (int rc = framesOption(common, a.frames, parsed); rc != kOk) return rc;
    for (int f : parsed)
      if (f < t->firstFrame || f > t->lastFrame)
        return usage(common, fmt::format("--frames: frame {} is outside the scene (frames {}..{})",
                                         f, t->firstFrame, t->lastFrame));
    frames = std::move(parsed);
  }
  if (!a.shard.empty()) {
    std::string error;
    auto shard = runtime::parseShard(a.shard, error);
    if (!shard) return usage(common, "--shard: " + error);
    frames = runtime::shardOf(frames, *shard);
  }

  runtime::JobOptions job;
  job.frames = std::move(frames);
  if (a.output.empty()) {
    // The script's own pattern: relative to the script, and inside its folder (issue 17).
    std::string error;
    auto pattern =
        runtime::scriptOutputPattern(a.file, t->models.render.output, a.allowOutside, error);
    if (!pattern) {
      report(common, "error") << fmt::format("{}: {}\n", a.file, error);
      return kScriptError;
    }
    job.pattern = std::move(*pattern);
  } else {
    job.pattern = a.output;
  }
  job.settings = runtime::renderSettingsFor(*t, a.width, a.samples);
  if (a.adaptive) {
    job.settings.adaptive = true;
    if (!a.adaptive->empty()) {
      const std::optional<double> v = threshold(*a.adaptive);
      if (!v || !(*v >= 0 && *v <= 3))
        return usage(common, fmt::format("--adaptive: '{}' is not a threshold from 0 to 3 "
                                         "(a colour distance; 0.3 when left out)",
                                         *a.adaptive));
      job.settings.adaptiveThreshold = *v;
    }
  }
  job.renderer = *renderer;
  job.skipExisting = a.skipExisting;
  job.reuse = !a.noReuse;
  if (!runtime::isImageFormat(job.pattern))
    return usage(
        common, fmt::format("output '{}': the extension names the format: .png, .exr, .tif, .tiff, "
                            ".jpg or .jpeg",
                            job.pattern));
  if (job.frames.size() > 1 && !runtime::hasFrameField(job.pattern))
    return usage(
        common,
        fmt::format("output '{}' has no frame number field, and {} frames are rendered: write {}",
                    job.pattern, job.frames.size(), runtime::kFrameFieldForms));

  std::unique_ptr<tbb::global_control> threads;
  if (a.threads > 0)
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    size_t(a.threads));
  Progress progress(job.frames.size(), common);
  std::vector<runtime::FrameReport> reports;
  const runtime::JobSummary s =
      runtime::runRenderJob(*t, job, [&](const runtime::FrameReport& r, size_t done) {
        progress(r, done);
        reports.push_back(r);
      });
  if (!a.jsonReport.empty() &&
      writeOutput(common, a.jsonReport, jsonReport(a, job, reports, s).dump(2) + "\n") != kOk) {
    if (s.failure == runtime::JobSummary::Failure::none) return kWriteError;
  }
  if (s.failure != runtime::JobSummary::Failure::none) {
    report(common, "error") << fmt::format("{}\n", s.error);
    std::cout << fmt::format("ctl render: {} rendered, {} skipped before the error\n",
                             frameCount(s.rendered), s.skipped);
    return s.failure == runtime::JobSummary::Failure::write ? kWriteError : kScriptError;
  }
  std::string perFrame =
      s.rendered ? fmt::format(" ({:.3f} s a frame)", s.renderSeconds / s.rendered) : std::string();
  std::string rays = s.renderSeconds > 0 && s.rays
                         ? fmt::format(", {:.2f} Mrays/s", double(s.rays) / s.renderSeconds / 1e6)
                         : std::string();
  if (s.reusedPixels > 0)
    rays += fmt::format(", {:.0f}% of pixels reused",  // only traced frames reuse any
                        100.0 * double(s.reusedPixels) /
                            (double(s.rendered) * std::max(job.settings.width, 1) *
                             std::max(job.settings.height, 1)));
  std::string encoding = s.renderSeconds > 0 ? fmt::format(", {:.0f}% writing images",
                                                           100 * s.encodeSeconds / s.renderSeconds)
                                             : std::string();
  if (common.quiet) return kOk;
  std::cout << fmt::format("ctl render: {} rendered, {} skipped, {:.2f} s{}{}{}\n",
                           frameCount(s.rendered), s.skipped, s.seconds, perFrame, rays, encoding);
  return kOk;
}

}  // namespace

Command addRenderCommand(CLI::App& app, Common& common) {
  auto* sub = app.add_subcommand("render", "Ray trace (or wire-frame) frames to image files");
  auto a = std::make_shared<RenderArgs>();
  // Not ->required(): run() says so, after taking FILE back from a bare --adaptive.
  sub->add_option("FILE", a->file, "The script or animation table");
  sub->add_option(
      "-o,--output", a->output,
      "Frame file pattern, #### = the frame number (default: the script's render output)");
  sub->add_option("--frames", a->frames, "Frames to render: 1-420x2,500 or 1..420 (default: all)");
  sub->add_option("--shard", a->shard, "Render only the i-th of n shares of the frames: i/n");
  sub->add_option("--width", a->width, "Image width in pixels (default: the scene's)")
      ->check(CLI::Range(table::kMinWidth, table::kMaxWidth));
  sub->add_option("--samples", a->samples, "Samples per pixel (default: the script's)")
      ->check(CLI::Range(1, table::kMaxSamples));
  sub->add_option_function<std::string>(
         "--adaptive", [a](const std::string& v) { a->adaptive = v; },
         "One ray a pixel, then the --samples pattern only where a neighbour differs by at "
         "least THRESHOLD (0-3, default 0.3)")
      ->expected(0, 1)
      ->type_name("[THRESHOLD]");
  sub->add_option("--threads", a->threads, "Worker threads (default: all cores)")
      ->check(CLI::Range(1, 4096));
  sub->add_option("--renderer", a->renderer,
                  "ray (the tracer) or wire (wire frames, no CSG); default: the script's")
      ->check(CLI::IsMember({"ray", "wire"}));
  sub->add_flag("--allow-outside", a->allowOutside,
                "Let the script's render output leave the script's folder");
  sub->add_flag("--skip-existing", a->skipExisting,
                "Skip frames whose file is intact and whose content hash is unchanged");
  sub->add_flag("--no-reuse", a->noReuse,
                "Trace every pixel of every frame, even those a still shot lets a frame copy "
                "from an earlier one (the pictures are the same)");
  sub->add_option("--json-report", a->jsonReport,
                  "Also write a summary as JSON: frames, seconds, rays, failures");
  sub->footer(
      "Examples:\n  ctl render examples/procession.ctl --frames 1-120x10 --width 320 -o "
      "out/frame.####.png\n  ctl render examples/procession.ctl --samples 4 --adaptive\n  "
      "ctl render out/procession.table --shard 1/4 --skip-existing -o "
      "out/frame.####.png\n  ctl render examples/procession.ctl --renderer wire -o "
      "out/wire.%04d.png");
  addCommonFlags(sub, common);
  return {sub, [a, &common] { return run(*a, common); }};
}

}  // namespace ctl::cli
