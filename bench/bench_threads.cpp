// bench_threads: the 1 → 2 thread speed-up of ray tracing — a benchmark, not a test.
//   build/bench/bench_threads [--width W] [--samples S] [--adaptive] [--frame F]
//                             [--frames N] [--rounds R] [--still-pairs P] [SCRIPT]
// On the flagship (examples/hit-the-show/room.ctl; 768 px, 4 samples, frame 45, a
// 24-frame sequence): the still traced with 1 and with 2 TBB threads in P back-to-back
// pairs (--still-pairs, default 5; each pair's order alternated, after one untimed
// render), its speed-up the median pair's; then the sequence as `ctl render` runs it
// (runRenderJob: scene, trace, encode, write, manifest) with 1 and with 2, interleaved R
// times, with frame-to-frame reuse (runtime/trace/frame_reuse.h) and with every pixel
// traced (--no-reuse); wall and CPU seconds, and the speed-up. Then the serial parts of a
// job — compiling the script, preparing the scenes, hashing a frame — as shares of the
// sequence's time, to show what would cap the scaling.
// Speed-ups are only meaningful on an idle machine: the load average is printed. The
// development machine's speed can change by half from one minute to the next, which is
// why the still's two sides are timed side by side and the median pair kept.
#include <fmt/format.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "runtime/output/render_job.h"
#include "runtime/trace/scene_from_table.h"
#include "runtime/trace/tracer.h"
#include "tests/support/compiled_script.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Times {
  double wall = 0, cpu = 0;
};

// The still traced with 1 and with 2 threads, back to back.
struct StillPair {
  Times one, two;
  double speedUp() const { return one.wall / two.wall; }
};

double cpuNow() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

template <typename F>
Times timed(int threads, const F& f) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
  const double c0 = cpuNow();
  const auto t0 = Clock::now();
  f();
  return {std::chrono::duration<double>(Clock::now() - t0).count(), cpuNow() - c0};
}

std::string loadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return fmt::format("{} {} {}", a, b, c);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ctl;
  std::string script = std::string(CTL_SOURCE_DIR) + "/examples/hit-the-show/room.ctl";
  int width = 768, samples = 4, frame = 45, frames = 24, rounds = 1, stillPairs = 5;
  bool adaptive = false;
  CLI::App app{"The 1 -> 2 thread speed-up of ray tracing (a benchmark, not a test)"};
  app.add_option("SCRIPT", script, "The script (default: examples/hit-the-show/room.ctl)");
  app.add_option("--width", width, "Image width in pixels")->check(CLI::Range(1, 1 << 30));
  app.add_option("--samples", samples, "Samples per pixel")->check(CLI::Range(0, 1 << 30));
  app.add_option("--frame", frame, "The still's frame")->check(CLI::Range(0, 1 << 30));
  app.add_option("--frames", frames, "Frames in the sequence")->check(CLI::Range(1, 1 << 30));
  app.add_option("--rounds", rounds, "Interleaved rounds of 1 and 2 threads")
      ->check(CLI::Range(1, 1 << 30));
  app.add_option("--still-pairs", stillPairs, "Back-to-back pairs of 1 and 2 threads on the still")
      ->check(CLI::Range(1, 1 << 30));
  app.add_flag("--adaptive", adaptive, "Adaptive anti-aliasing");
  CLI11_PARSE(app, argc, argv);
  std::cout << fmt::format("bench_threads: {} at {} px, {} samples{}; {} cores, load {}\n",
                           std::filesystem::path(script).filename().string(), width, samples,
                           adaptive ? ", adaptive" : "", sysconf(_SC_NPROCESSORS_ONLN),
                           loadAverage());

  test_support::CompiledScript compiled;
  const Times compile = timed(1, [&] { compiled = test_support::compileScriptFile(script); });
  if (!compiled.table) {
    std::cerr << compiled.diagnostics;
    return 1;
  }
  const table::Table& t = *compiled.table;
  runtime::RenderSettings rs = runtime::renderSettingsFor(t, width, samples);
  rs.adaptive = adaptive;
  std::optional<runtime::TableScenes> scenes;
  const Times prepare = timed(1, [&] { scenes = runtime::prepareScenes(t); });
  frame = std::clamp(frame, t.firstFrame, t.lastFrame);
  const runtime::Scene still = runtime::sceneAt(*scenes, frame);
  const runtime::Tracer tracer(still);

  runtime::JobOptions job;
  job.settings = rs;
  for (int f = t.firstFrame; f < t.firstFrame + frames && f <= t.lastFrame; ++f)
    job.frames.push_back(f);
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / fmt::format("ctl-bench-threads-{}", ::getpid());
  job.pattern = (out / "f.####.png").string();

  runtime::JobOptions traceAll = job;
  traceAll.reuse = false;

  // The still: one untimed render (first touches, the second thread's arena), then the
  // pairs, 1 then 2 threads and 2 then 1 in turn.
  (void)timed(2, [&] { tracer.render(rs); });
  std::vector<StillPair> pairs;
  for (int p = 0; p < stillPairs; ++p) {
    StillPair pair;
    for (int threads : p % 2 == 0 ? std::array{1, 2} : std::array{2, 1})
      (threads == 1 ? pair.one : pair.two) = timed(threads, [&] { tracer.render(rs); });
    pairs.push_back(pair);
  }
  std::sort(pairs.begin(), pairs.end(),
            [](const StillPair& a, const StillPair& b) { return a.speedUp() < b.speedUp(); });

  Times seq1, seq2, all1, all2;
  bool written = true;
  for (int r = 0; r < rounds; ++r) {
    for (int threads : {1, 2}) {
      std::filesystem::remove_all(out);
      const Times q = timed(threads, [&] {
        written =
            runtime::runRenderJob(t, job).failure == runtime::JobSummary::Failure::none && written;
      });
      std::filesystem::remove_all(out);
      const Times a = timed(threads, [&] {
        written =
            runtime::runRenderJob(t, traceAll).failure == runtime::JobSummary::Failure::none &&
            written;
      });
      Times& qa = threads == 1 ? seq1 : seq2;
      Times& aa = threads == 1 ? all1 : all2;
      qa.wall += q.wall, qa.cpu += q.cpu;
      aa.wall += a.wall, aa.cpu += a.cpu;
    }
  }
  std::filesystem::remove_all(out);
  if (!written) {
    std::cerr << "bench_threads: the sequence could not be rendered\n";
    return 1;
  }
  const runtime::FrameHasher hasher(t, rs, runtime::Renderer::ray);
  const Times hashing = timed(1, [&] {
    for (int f : job.frames) (void)hasher(f);
  });

  const auto line = [&](const char* what, Times one, Times two) {
    std::cout << fmt::format(
        "  {:<28} 1 thread {:7.2f} s ({:.2f} CPU), 2 threads {:7.2f} s ({:.2f} CPU): "
        "speed-up {:.2f}x\n",
        what, one.wall / rounds, one.cpu / rounds, two.wall / rounds, two.cpu / rounds,
        one.wall / two.wall);
  };
  // The median pair: the lower middle one of an even count, as pov_compare takes it.
  const StillPair& middle = pairs[(pairs.size() - 1) / 2];
  std::cout << fmt::format(
      "  {:<28} 1 thread {:7.2f} s ({:.2f} CPU), 2 threads {:7.2f} s ({:.2f} CPU): "
      "speed-up {:.2f}x (the median of {} pairs; {:.2f}-{:.2f}x)\n",
      fmt::format("frame {}", frame), middle.one.wall, middle.one.cpu, middle.two.wall,
      middle.two.cpu, middle.speedUp(), pairs.size(), pairs.front().speedUp(),
      pairs.back().speedUp());
  line(fmt::format("{} frames, as ctl render", job.frames.size()).c_str(), seq1, seq2);
  line(fmt::format("{} frames, --no-reuse", job.frames.size()).c_str(), all1, all2);
  const double seq = seq2.wall / rounds;
  std::cout << fmt::format(
      "  serial: compile {:.2f} s, scenes {:.3f} s (both once a job), hashing {:.2f} ms a frame; "
      "{:.1f}% of the 2-thread sequence\n",
      compile.wall, prepare.wall, 1e3 * hashing.wall / double(job.frames.size()),
      100 * (compile.wall + prepare.wall + hashing.wall) / (seq + compile.wall + prepare.wall));
  std::cout << fmt::format("  load average after: {}\n", loadAverage());
  return 0;
}
