// bench_lsp: how long `ctl lsp` takes to re-check a 1,000-line script after an edit — a
// benchmark, not a test.
//   build/bench/bench_lsp [--lines N] [--edits K]
// The script (N lines, default 1000: imports of the stdlib's studio and robots, a scene,
// then cast members with their tracks and paths) is opened in the server, then edited K
// times (default 20: one cast member's mass changes each time); each edit is a didChange
// and the publication of its diagnostics, timed from the change to the message. The
// baseline of the same run is checkText on the same text, what `ctl check` does: the
// ratio shows what the server adds to the compiler's own check. Target (issue 14): under
// 50 ms after an edit.
#include <fmt/format.h>
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "compiler/sema/check.h"
#include "lsp/server.h"

namespace {

using Clock = std::chrono::steady_clock;

double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         double(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

std::string script(int lines, int edit) {
  std::string s =
      "import \"stdlib/sets/studio.ctl\"\nimport \"stdlib/cast/robot.ctl\"\n\n"
      "scene \"bench\" { start 1; end 100; width 320; set studio }\n";
  for (int i = 0; std::count(s.begin(), s.end(), '\n') < lines; ++i)
    s += fmt::format(
        "cast r{0} = robot {{ mass {1} }}\ntrack t{0} = bspline ({2}, -9) ({2}, 0) ({3}, 9)\n"
        "path r{0} on t{0} {{\n  accelerate 10 frames for 2\n  constant 30 frames\n"
        "  decelerate 10 frames to end\n}}\n",
        i, i == 0 ? 40 + edit : 40, -9 + i % 18, -8 + i % 18);
  return s;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int lines = 1000, edits = 20;
  CLI::App app("ctl lsp: the re-check of a script after an edit, against checkText");
  app.add_option("--lines", lines, "The script's length in lines")->check(CLI::Range(10, 1000000));
  app.add_option("--edits", edits, "Edits, each timed")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  const std::string uri = "file:///tmp/bench-lsp/scene.ctl";
  size_t published = 0, problems = 0;
  ctl::lsp::Server server([&](const ctl::lsp::Json& m) {
    if (m.value("method", "") != "textDocument/publishDiagnostics") return;
    ++published;
    problems += m["params"]["diagnostics"].size();
  });
  server.handle({{"jsonrpc", "2.0"}, {"id", 1}, {"method", "initialize"}, {"params", {}}});
  server.handle(
      {{"jsonrpc", "2.0"},
       {"method", "textDocument/didOpen"},
       {"params", {{"textDocument", {{"uri", uri}, {"version", 1}, {"text", script(lines, 0)}}}}}});
  server.publishPending();

  std::vector<double> lspWall, lspCpu, checkWall, checkCpu;
  for (int e = 1; e <= edits; ++e) {
    std::string text = script(lines, e);
    // The server: the change, its check and its diagnostics' publication.
    auto t0 = Clock::now();
    double c0 = cpuSeconds();
    server.handle({{"jsonrpc", "2.0"},
                   {"method", "textDocument/didChange"},
                   {"params",
                    {{"textDocument", {{"uri", uri}, {"version", e + 1}}},
                     {"contentChanges", {{{"text", text}}}}}}});
    server.publishPending();
    lspCpu.push_back(cpuSeconds() - c0);
    lspWall.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    // The baseline: the compiler's check of the same text.
    t0 = Clock::now();
    c0 = cpuSeconds();
    ctl::SourceSet sources;
    ctl::Diagnostics diags;
    ctl::checkText("/tmp/bench-lsp/scene.ctl", text, sources, diags);
    checkCpu.push_back(cpuSeconds() - c0);
    checkWall.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  // A script with errors would stop the check early and time less than the real work.
  if (problems) {
    fmt::print(stderr, "bench_lsp: the generated script has {} diagnostics\n", problems);
    return 1;
  }
  if (published != size_t(edits) + 1) {
    fmt::print(stderr, "bench_lsp: {} publications for {} checks\n", published, edits + 1);
    return 1;
  }
  fmt::print("script: {} lines, {} edits (medians)\n", lines, edits);
  fmt::print("ctl lsp re-check after an edit: {:.1f} ms wall, {:.1f} ms CPU (target < 50 ms)\n",
             median(lspWall) * 1e3, median(lspCpu) * 1e3);
  fmt::print("checkText baseline (ctl check): {:.1f} ms wall, {:.1f} ms CPU\n",
             median(checkWall) * 1e3, median(checkCpu) * 1e3);
  fmt::print("ratio server / check: {:.2f} (CPU)\n", median(lspCpu) / median(checkCpu));
  return 0;
}
