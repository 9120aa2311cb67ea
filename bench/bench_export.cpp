// Export time for the flagship (examples/hit-the-show, both scenes, every frame), in each
// format, as CPU seconds and as a ratio to writing the same table as text in the same run
// (a baseline every export also pays for once). A plain driver, no Google Benchmark.
// Run: build/bench/bench_export [--repeat N]
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "compiler/plan/plan.h"
#include "compiler/sema/check.h"
#include "runtime/export/export.h"

namespace {

double cpuSeconds() {
  return double(std::clock()) / CLOCKS_PER_SEC;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ctl;
  int repeat = 1;
  CLI::App app{"The flagship exported to each format, against writing its table"};
  app.add_option("--repeat", repeat, "Exports of each format, timed together")
      ->check(CLI::Range(1, 1 << 30));
  CLI11_PARSE(app, argc, argv);
  std::filesystem::current_path(CTL_SOURCE_DIR);  // the scripts import stdlib/ from here
  const char* scripts[] = {"examples/hit-the-show/room.ctl", "examples/hit-the-show/alien.ctl"};
  const char* formats[] = {"pov", "gltf", "glb", "usda"};
  for (const char* script : scripts) {
    SourceSet sources;
    Diagnostics diags;
    std::ifstream in(script);
    std::stringstream text;
    text << in.rdbuf();
    auto program = checkText(script, text.str(), sources, diags);
    std::optional<table::Table> t;
    if (program) t = plan(*program, diags);
    if (!t) {
      diags.print(std::cerr);
      return 1;
    }
    // Interleaved, repeated: the baseline and each format in every round (FACTS.md).
    double base = 0, spent[4] = {0, 0, 0, 0};
    size_t bytes[4] = {0, 0, 0, 0}, tableBytes = 0;
    for (int r = 0; r < repeat; ++r) {
      double c0 = cpuSeconds();
      tableBytes = table::write(*t).size();
      base += cpuSeconds() - c0;
      for (int f = 0; f < 4; ++f) {
        c0 = cpuSeconds();
        const runtime::ExportScene scene = runtime::exportSceneOf(*t, t->firstFrame, t->lastFrame);
        std::vector<runtime::ExportWarning> warnings;
        const auto files = runtime::exportFiles(scene, *runtime::exportFormatNamed(formats[f]),
                                                std::string("/tmp/bench.") + formats[f], warnings);
        spent[f] += cpuSeconds() - c0;
        bytes[f] = 0;
        for (const auto& file : files) bytes[f] += file.bytes.size();
      }
    }
    std::cout << fmt::format("{}: {} frames, {} objects; table text {:.3f} s CPU ({} KB)\n", script,
                             t->lastFrame - t->firstFrame + 1, t->objects.size(), base / repeat,
                             tableBytes / 1024);
    for (int f = 0; f < 4; ++f)
      std::cout << fmt::format("  {:5} {:7.3f} s CPU  {:6.1f}x the table  {:8} KB\n", formats[f],
                               spent[f] / repeat, spent[f] / std::max(base, 1e-9), bytes[f] / 1024);
  }
  return 0;
}
