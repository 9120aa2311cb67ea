// bench_info: `ctl info` on generated tables of many objects, timed — a benchmark, not a
// test.
//   build/bench/bench_info [--objects N] [--baseline N] [--frames F]
// A table of N cast members (default 200000) over F frames (default 4), and one of
// --baseline objects (default 20000) as the baseline of the same run, each written to a
// temporary file and summarised by the built `ctl info` in a child process. `per object`
// equal at both sizes means the summary is linear in the objects (issue 17: it was
// quadratic, 40k objects 7.6 s). The time includes reading the table.
#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "table/table.h"

namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

ctl::table::Table crowd(int objects, int frames) {
  using namespace ctl::table;
  Table t;
  t.lastFrame = frames;
  t.objects.push_back({1, ObjectKind::Camera, "cam", "-"});
  t.shots.push_back({"cam", 1, frames});
  Material grey;
  grey.name = "grey";
  t.models.materials.push_back(grey);
  Model ball;
  ball.name = "ball";
  ball.primitives.push_back({"b", Shape::Sphere, {0, 0, 0}, {0, 0, 0}, {0.5, 0.5, 0.5}, 0.25});
  Display d;
  d.material = "grey";
  csgLeaf(d.shape, 0);
  ball.displays.push_back(d);
  t.models.models.push_back(ball);
  for (int i = 0; i < objects; ++i) {
    const int code = int(t.objects.size()) + 1;
    t.objects.push_back({code, ObjectKind::Cast, fmt::format("c{}", i), "ball"});
    t.models.cast.push_back({code, {0, 0, 0}, {}});
  }
  for (int f = 1; f <= frames; ++f)
    for (const auto& o : t.objects) {
      Row r;
      r.frame = f;
      r.object = o.code;
      r.position = {double(o.code % 1000), 0, double(f)};
      if (o.kind == ObjectKind::Cast) r.pose = "ball";
      t.rows.push_back(r);
    }
  return t;
}

// Seconds `ctl info` takes on a table of `objects` objects.
double timeInfo(const std::string& ctl, int objects, int frames) {
  const fs::path file =
      fs::temp_directory_path() / fmt::format("bench_info.{}.{}.table", getpid(), objects);
  {
    std::ofstream out(file, std::ios::binary);
    out << ctl::table::write(crowd(objects, frames));
  }
  const std::string command = fmt::format("'{}' info '{}' > /dev/null", ctl, file.string());
  const auto start = Clock::now();
  const int status = std::system(command.c_str());
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  fs::remove(file);
  if (status != 0) {
    std::cerr << "bench_info: '" << command << "' failed\n";
    std::exit(1);
  }
  return seconds;
}

}  // namespace

int main(int argc, char** argv) {
  int objects = 200000, baseline = 20000, frames = 4;
  CLI::App app{"`ctl info` on a table of many objects, against a tenth of them"};
  app.add_option("--objects", objects, "Objects in the large table")->check(CLI::Range(1, 1 << 30));
  app.add_option("--baseline", baseline, "Objects in the baseline table")
      ->check(CLI::Range(1, 1 << 30));
  app.add_option("--frames", frames, "Frames of each table")->check(CLI::Range(1, 1 << 30));
  CLI11_PARSE(app, argc, argv);
  const double base = timeInfo(CTL_BINARY, baseline, frames);
  const double big = timeInfo(CTL_BINARY, objects, frames);
  const double perBase = base / baseline, perBig = big / objects;
  fmt::print("ctl info, {} frames\n", frames);
  fmt::print("  {:>8} objects  {:.3f} s  {:.2f} us per object  (baseline)\n", baseline, base,
             perBase * 1e6);
  fmt::print("  {:>8} objects  {:.3f} s  {:.2f} us per object  ratio {:.2f}\n", objects, big,
             perBig * 1e6, perBig / perBase);
  return 0;
}
