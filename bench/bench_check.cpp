// bench_check: large generated scripts parsed and checked, timed — a benchmark, not a test.
//   build/bench/bench_check [--mb N] [--small-mb N] [--baseline CTL] [--keep DIR]
//   build/bench/bench_check --check FILE   (one in-process check, for a profiler)
// Scripts of N megabytes (default 10) of the kinds tools write:
//   crowd     a generated crowd: per member a cast statement, its B-spline track and its path;
//   drawn     the same crowd, each member on a long freehand track (400 drawn points on one
//             line), with a comment per member: what a drawing tool exports;
//   mix       every kind of value, a block, comments and a display expression (parse only:
//             its names repeat, so it does not check).
// Each step runs in a child process of its own, so the peak resident memory printed is
// that step's alone: `parse` (ctl::parse), `check` (ctl::checkText, in process) and
// `ctl` (this build's `ctl check FILE`, reading the file as a user's run does).
// `--baseline CTL` also runs another build's `ctl check` (e.g. a copy of main's) on the
// same files in the same run, and prints the ratio of CPU seconds. The same steps on a
// script of --small-mb (default 1) show whether the cost is linear (`per MB` equal).
// Target (issue 17): a 10 MB script checked in under 2 s and under 500 MB.
#include <fmt/format.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "base/allocator.h"
#include "compiler/sema/check.h"
#include "compiler/syntax/parse.h"

namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

const char* const kPrelude =
    "scene \"bench\" { number 1; start 1; end 100; width 320 }\n"
    "material grey { color (0.5, 0.5, 0.5) }\n"
    "model ball {\n  primitive b = sphere { scale 0.5 }\n  display b made_of grey\n}\n";

std::string pathOf(int i) {
  return fmt::format(
      "path c{} on t{} {{\n  accelerate 2 frames for 0.55%\n  constant for 98%\n"
      "  decelerate 2 frames to end\n}}\n",
      i, i);
}

// A crowd of cast members, each with its own track and path, to `bytes`.
std::string crowd(size_t bytes) {
  std::string s = kPrelude;
  for (int i = 0; s.size() < bytes; ++i) {
    s += fmt::format("cast c{} = ball\ntrack t{} = bspline", i, i);
    for (int k = 0; k < 9; ++k)
      s += fmt::format(" ({:.3f}, {:.3f})", 90.0 * k / 8, 3.0 * i + (k % 2 ? 0.2 : -0.2) * 90 / 8);
    s += "\n" + pathOf(i);
  }
  return s;
}

// A crowd on drawn (freehand) tracks: long lines of points, a comment per member.
std::string drawn(size_t bytes) {
  std::string s = kPrelude;
  constexpr int kPoints = 400;
  for (int i = 0; s.size() < bytes; ++i) {
    s += fmt::format("// member {}, drawn by hand\ncast c{} = ball\ntrack t{} = freehand", i, i, i);
    for (int k = 0; k < kPoints; ++k)
      s += fmt::format(" ({:.3f}, {:.3f})", 0.25 * k, 3.0 * i + 0.4 * ((k * 7 + i) % 5) - 0.8);
    s += "\n" + pathOf(i);
  }
  return s;
}

// Every kind of value, a block, a comment and a display expression, to `bytes`.
std::string mix(size_t bytes) {
  const char* stmts =
      "cast chief = robot { mass 40 }\n"
      "path chief on floor {\n"
      "  accelerate 12 frames to 4.0  // a comment\n"
      "  turn 45% over 1..2 at 3:4 -> (1, -2.5, 3e2) \"label \\\"q\\\"\"\n"
      "}\n"
      "display head2 * (head - head5) - head3\n"
      "\n";
  std::string s;
  while (s.size() < bytes) s += stmts;
  return s;
}

struct Result {
  double seconds = 0;  // wall
  double cpu = 0;      // user + system: what the step costs on a busy machine
  double peakMb = 0;
  bool ok = false;
};

Result fromUsage(const rusage& usage, Result r) {
  r.peakMb = double(usage.ru_maxrss) / 1024.0;  // kilobytes on Linux
  r.cpu = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
          1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  return r;
}

// Runs `step` in a child process: its wall time and the child's peak resident memory.
Result measured(const std::function<bool()>& step) {
  int pipeFd[2];
  if (pipe(pipeFd) != 0) return {};
  pid_t pid = fork();
  if (pid == 0) {
    close(pipeFd[0]);
    auto t0 = Clock::now();
    bool ok = step();
    double s = std::chrono::duration<double>(Clock::now() - t0).count();
    char buf[64];
    int n = std::snprintf(buf, sizeof buf, "%.6f %d", s, ok ? 1 : 0);
    if (write(pipeFd[1], buf, size_t(n)) != n) _exit(2);
    _exit(0);
  }
  close(pipeFd[1]);
  char buf[64] = {};
  ssize_t n = read(pipeFd[0], buf, sizeof buf - 1);
  close(pipeFd[0]);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  Result r;
  int ok = 0;
  if (n > 0 && std::sscanf(buf, "%lf %d", &r.seconds, &ok) == 2) r.ok = ok == 1;
  return fromUsage(usage, r);
}

// `CTL check FILE` as a user runs it, its output discarded.
Result measuredCommand(const std::string& ctl, const std::string& file) {
  auto t0 = Clock::now();
  pid_t pid = fork();
  if (pid == 0) {
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    execl(ctl.c_str(), ctl.c_str(), "check", "--quiet", file.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  Result r;
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  r.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  return fromUsage(usage, r);
}

bool parseOnly(const std::string& text) {
  ctl::SourceFile file("bench.ctl", text);
  ctl::Diagnostics diags;
  ctl::ast::File tree = ctl::parse(file, diags);
  return !diags.hasErrors() && !tree.stmts.empty();
}

bool checkOnly(const std::string& text) {
  ctl::SourceSet sources;
  ctl::Diagnostics diags;
  auto program = ctl::checkText("bench.ctl", text, sources, diags);
  if (!program) {
    diags.print(std::cerr);
    return false;
  }
  return true;
}

void printRow(const std::string& script, double mb, const std::string& step, const Result& r,
              const std::string& extra) {
  fmt::print("{:<7} {:>6.2f} {:<9} {:>8.3f} {:>8.3f} {:>10.3f} {:>8.1f} {:>11.1f}{}{}\n", script,
             mb, step, r.seconds, r.cpu, r.cpu / mb, r.peakMb, r.peakMb / mb, extra,
             r.ok ? "" : "  FAILED");
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  ctl::base::tuneAllocator();  // as ctl does
  double mb = 10, smallMb = 1;
  std::string baseline, keep, profile;
  CLI::App app{"Parsing and checking generated scripts of N MB (a benchmark, not a test)"};
  app.add_option("--mb", mb, "Size of the large scripts, MB")->check(CLI::Range(0.01, 4096.0));
  app.add_option("--small-mb", smallMb, "Size of the small scripts, MB (linearity)")
      ->check(CLI::Range(0.01, 4096.0));
  app.add_option("--baseline", baseline, "Another build's ctl, run on the same scripts");
  app.add_option("--keep", keep, "Keep the generated scripts in this folder");
  app.add_option("--check", profile, "Only check this file in-process (for a profiler)");
  CLI11_PARSE(app, argc, argv);
  if (!profile.empty()) {
    std::ifstream in(profile, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return checkOnly(text.str()) ? 0 : 1;
  }
  struct Case {
    const char* name;
    std::string (*make)(size_t);
    bool checks;
  };
  const Case cases[] = {{"crowd", crowd, true}, {"drawn", drawn, true}, {"mix", mix, false}};
  const fs::path dir = keep.empty() ? fs::temp_directory_path() : fs::path(keep);
  fmt::print("{:<7} {:>6} {:<9} {:>8} {:>8} {:>10} {:>8} {:>11}\n", "script", "MB", "step",
             "seconds", "cpu s", "cpu per MB", "peak MB", "peak per MB");
  bool allOk = true;
  for (const Case& c : cases)
    for (double size : {smallMb, mb}) {
      const std::string text = c.make(size_t(size * (1 << 20)));
      const double actual = double(text.size()) / (1 << 20);
      printRow(c.name, actual, "parse", measured([&] { return parseOnly(text); }), "");
      if (!c.checks) continue;
      printRow(c.name, actual, "check", measured([&] { return checkOnly(text); }), "");
      const fs::path file = dir / fmt::format("bench_check.{}.{}.{}.ctl", getpid(), c.name, size);
      {
        std::ofstream out(file, std::ios::binary);
        out << text;
      }
      std::optional<Result> base;
      if (!baseline.empty()) {
        base = measuredCommand(baseline, file.string());
        printRow(c.name, actual, "baseline", *base, "");
        allOk &= base->ok;
      }
      Result r = measuredCommand(CTL_BINARY, file.string());
      allOk &= r.ok;
      printRow(c.name, actual, "ctl check", r,
               base ? fmt::format("  cpu {:.2f}x, peak {:.2f}x of the baseline", r.cpu / base->cpu,
                                  r.peakMb / base->peakMb)
                    : std::string());
      if (keep.empty()) fs::remove(file);
    }
  return allOk ? 0 : 1;
}
