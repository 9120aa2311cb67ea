// Compile throughput in object-frames per second: a generated scene of N cast members
// over F frames (half of them leaders on their own long tracks, half followers riding a
// leader's path with a lag, §5.4.3) is checked and planned into the animation table, and
// the table is written as text. Two sizes in one run, 10 x 1,000 and 100 x 10,000, so
// the figures can be compared as a ratio: equal throughput means the planner is linear
// in objects x frames.
#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <malloc.h>

#include <string>

#include "compiler/plan/plan.h"
#include "compiler/sema/check.h"
#include "table/table.h"
#include "tests/support/compiled_script.h"

namespace {

// Leader i rides a track about `frames` units long (a B-spline through a meander, or a
// zigzag polyline, alternately) at about one unit a frame: it accelerates over the first
// 1% of the frames, keeps a constant speed for 99% of the track and decelerates to the
// end; follower i rides leader i's path 1 to 20 frames behind.
std::string makeScript(int objects, int frames) {
  std::string s =
      fmt::format("scene \"bench\" {{ number 1; start 1; end {}; width 320 }}\n", frames);
  s += "material grey { color (0.5, 0.5, 0.5) }\n";
  s += "model ball {\n  primitive b = sphere { scale 0.5 }\n  display b made_of grey\n}\n";
  const int leaders = (objects + 1) / 2;
  for (int i = 0; i < objects; ++i) s += fmt::format("cast c{} = ball\n", i);
  const double span = frames * 0.9;  // the meander adds about a tenth to the length
  for (int i = 0; i < leaders; ++i) {
    const bool spline = i % 2 == 0;
    const int points = spline ? 9 : 21;
    s += fmt::format("track t{} = {}", i, spline ? "bspline" : "polyline");
    for (int k = 0; k < points; ++k) {
      const double x = span * k / (points - 1);
      const double z = 3.0 * i + (k % 2 ? 0.2 : -0.2) * span / (points - 1);
      s += fmt::format(" ({:.3f}, {:.3f})", x, z);
    }
    s += "\n";
    const int accel = std::max(2, frames / 100), decel = std::max(2, frames / 50);
    s += fmt::format(
        "path c{} on t{} {{\n  accelerate {} frames for 0.55%\n  constant for 98%\n"
        "  decelerate {} frames to end\n}}\n",
        i, i, accel, decel);
  }
  for (int i = leaders; i < objects; ++i)
    s += fmt::format("path c{} follows c{} lag {} frames\n", i, i - leaders, 1 + i % 20);
  return s;
}

void setRate(benchmark::State& state, int objects, int frames) {
  state.counters["object_frames"] = double(objects) * frames;
  state.counters["object_frames_per_s"] =
      benchmark::Counter(double(objects) * frames, benchmark::Counter::kIsIterationInvariantRate);
}

// check + plan, the whole of `ctl compile` but the writing.
void BM_CheckAndPlan(benchmark::State& state) {
  const int objects = int(state.range(0)), frames = int(state.range(1));
  const std::string text = makeScript(objects, frames);
  for (auto _ : state) {
    ctl::Diagnostics diags;
    ctl::SourceSet sources;
    auto program = ctl::checkText("bench.ctl", text, sources, diags);
    std::optional<ctl::table::Table> t;
    if (program) t = ctl::plan(*program, diags);
    if (!t || diags.hasErrors()) {
      state.SkipWithError("the generated script does not compile");
      break;
    }
    if (t->rows.size() != size_t(objects) * size_t(frames)) {
      state.SkipWithError("unexpected table size");
      break;
    }
    benchmark::DoNotOptimize(t->rows.data());
  }
  setRate(state, objects, frames);
}

// checkText alone: the front end (parse, resolve, check) of the generated script.
void BM_Check(benchmark::State& state) {
  const int objects = int(state.range(0)), frames = int(state.range(1));
  const std::string text = makeScript(objects, frames);
  for (auto _ : state) {
    ctl::Diagnostics diags;
    ctl::SourceSet sources;
    auto program = ctl::checkText("bench.ctl", text, sources, diags);
    if (!program) {
      state.SkipWithError("the generated script does not check");
      break;
    }
    benchmark::DoNotOptimize(program->objects.data());
  }
  // Its cost follows the script's size, not the frames: bytes per second.
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(text.size()));
  state.counters["script_bytes"] = double(text.size());
}

// plan alone, from a checked program.
void BM_Plan(benchmark::State& state) {
  const int objects = int(state.range(0)), frames = int(state.range(1));
  ctl::Diagnostics diags;
  ctl::SourceSet sources;
  auto program = ctl::checkText("bench.ctl", makeScript(objects, frames), sources, diags);
  if (!program) {
    state.SkipWithError("the generated script does not check");
    return;
  }
  for (auto _ : state) {
    ctl::Diagnostics d;
    auto t = ctl::plan(*program, d);
    benchmark::DoNotOptimize(t);
  }
  setRate(state, objects, frames);
}

// table::write of the planned table.
void BM_WriteTable(benchmark::State& state) {
  const int objects = int(state.range(0)), frames = int(state.range(1));
  const std::optional<ctl::table::Table> t =
      ctl::test_support::compileScript("bench.ctl", makeScript(objects, frames)).table;
  if (!t) {
    state.SkipWithError("the generated script does not compile");
    return;
  }
  size_t bytes = 0;
  for (auto _ : state) {
    std::string text = ctl::table::write(*t);
    bytes = text.size();
    benchmark::DoNotOptimize(text.data());
  }
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(bytes));
  setRate(state, objects, frames);
}

void sizes(benchmark::internal::Benchmark* b) {
  b->Args({10, 1000})->Args({100, 10000})->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_CheckAndPlan)->Apply(sizes);
BENCHMARK(BM_Check)->Apply(sizes);
BENCHMARK(BM_Plan)->Apply(sizes);
BENCHMARK(BM_WriteTable)->Apply(sizes);

}  // namespace

int main(int argc, char** argv) {
  // A fixed mmap threshold: every large block (the table's rows) is freshly mapped and
  // faulted in each iteration, as in a fresh `ctl compile`, whichever benchmark ran
  // before. glibc's default raises the threshold after a big free, and then a later,
  // smaller case reuses warm heap pages and looks up to 20x faster.
  mallopt(M_MMAP_THRESHOLD, 128 * 1024);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
