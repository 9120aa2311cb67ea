// bench_render: ray-traced frames of a shipped scene, timed — a benchmark, not a test.
//   build/bench/bench_render [--frames N] [--width W] [--samples S] [--threads T] [SCRIPT]
// Renders N frames spread over the scene (default 10 of examples/procession.ctl, at the
// scene's width, 1 sample) the way `ctl render` does, and prints seconds per frame,
// Mrays/s and the shares of the frame time: building the frame's scene from the table,
// building the tracer (Embree's BVH over the frame's solids: what instancing the static
// set would save), tracing, and encoding the image.
#include <fmt/format.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "runtime/image/image_io.h"
#include "runtime/output/render_job.h"
#include "runtime/trace/scene_from_table.h"
#include "runtime/trace/tracer.h"
#include "tests/support/compiled_script.h"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ctl;
  std::string script = std::string(CTL_SOURCE_DIR) + "/examples/procession.ctl";
  int frames = 10, width = 0, samples = 0, threads = 0;
  CLI::App app{"Frames of a script ray-traced, timed (a benchmark, not a test)"};
  app.add_option("SCRIPT", script, "The script (default: examples/procession.ctl)");
  app.add_option("--frames", frames, "Frames rendered")->check(CLI::Range(0, 1 << 30));
  app.add_option("--width", width, "Image width in pixels (0: the script's)")
      ->check(CLI::Range(0, 1 << 30));
  app.add_option("--samples", samples, "Samples per pixel (0: the script's)")
      ->check(CLI::Range(0, 1 << 30));
  app.add_option("--threads", threads, "TBB threads (0: all)")->check(CLI::Range(0, 1 << 30));
  CLI11_PARSE(app, argc, argv);
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  size_t(threads));

  const test_support::CompiledScript compiled = test_support::compileScriptFile(script);
  if (!compiled.table) {
    std::cerr << compiled.diagnostics;
    return 1;
  }
  const table::Table& t = *compiled.table;  // canonical: what its text reads back as
  const runtime::RenderSettings rs = runtime::renderSettingsFor(t, width, samples);
  const runtime::TableScenes scenes = runtime::prepareScenes(t);
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / fmt::format("ctl-bench-render-{}", ::getpid());
  std::filesystem::create_directories(out);

  double sceneS = 0, buildS = 0, traceS = 0, encodeS = 0;
  std::uint64_t rays = 0;
  const int span = t.lastFrame - t.firstFrame;
  const int n = std::max(1, frames);
  size_t solids = 0;
  const auto all0 = Clock::now();
  for (int k = 0; k < n; ++k) {
    const int frame = t.firstFrame + (n > 1 ? int(std::lround(double(span) * k / (n - 1))) : 0);
    auto t0 = Clock::now();
    const runtime::Scene scene = runtime::sceneAt(scenes, frame);
    sceneS += since(t0);
    t0 = Clock::now();
    const runtime::Tracer tracer(scene);
    buildS += since(t0);
    t0 = Clock::now();
    runtime::RenderStats stats;
    const runtime::Image image = tracer.render(rs, &stats);
    traceS += since(t0);
    rays += stats.rays;
    t0 = Clock::now();
    if (!runtime::writeImage(out / fmt::format("f.{:04d}.png", frame), image)) return 4;
    encodeS += since(t0);
    for (const auto& inst : scene.instances)
      solids += scene.models[size_t(inst.model)].solids.size();
  }
  const double total = since(all0);
  std::filesystem::remove_all(out);

  // The same build cost for a set a thousand times bigger: one tracer over 1000 copies of
  // the first frame's instances, spread out.
  runtime::Scene big = runtime::sceneAt(scenes, t.firstFrame);
  const auto base = big.instances;
  big.instances.clear();
  for (int c = 0; c < 1000; ++c)
    for (auto inst : base) {
      inst.transform[3] += glm::dvec4(40.0 * (c % 32), 0, 40.0 * (c / 32), 0);
      big.instances.push_back(inst);
    }
  auto b0 = Clock::now();
  { const runtime::Tracer bigTracer(big); }
  const double bigBuild = since(b0);

  auto pct = [&](double s) { return 100.0 * s / total; };
  std::cout << fmt::format("bench_render: {} frames of {} at {}x{}, {} sample(s) a pixel\n", n,
                           std::filesystem::path(script).filename().string(), rs.width, rs.height,
                           rs.samplesPerAxis * rs.samplesPerAxis);
  std::cout << fmt::format(
      "  {:.4f} s a frame, {:.2f} Mrays/s ({:.0f} rays a frame, {:.1f} solids)\n", total / n,
      double(rays) / traceS / 1e6, double(rays) / n, double(solids) / n);
  std::cout << fmt::format(
      "  shares: scene from table {:.2f}%, tracer build {:.2f}%, tracing {:.1f}%, image encoding "
      "{:.1f}%\n",
      pct(sceneS), pct(buildS), pct(traceS), pct(encodeS));
  std::cout << fmt::format(
      "  tracer build per frame {:.3f} ms; for {} solids (1000 copies) {:.1f} ms\n",
      1e3 * buildS / n, solids / n * 1000, 1e3 * bigBuild);
  return 0;
}
