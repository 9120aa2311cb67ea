// bench_check: a large generated script parsed and checked, timed — a benchmark, not a test.
//   build/bench/bench_check [--mb N] [--small-mb N]
// Two scripts of N megabytes (default 10) that tools write: a crowd (a cast member, its
// B-spline track and its path per object: the scripts a crowd generator makes) and a
// mix of every kind of value with comments (the syntax test's statements). Each is
// parsed (ctl::parse) and checked (ctl::checkText, what `ctl check` does) in a child
// process of its own, so the peak resident memory printed is that step's alone. The
// same steps on a script of --small-mb (default 1) give the baseline of the same run:
// `per MB` equal at both sizes means the front end is linear in the script's size.
// Target (issue 17): a 10 MB script checked in under 2 s and under 500 MB.
#include <fmt/format.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>

#include "compiler/sema/check.h"
#include "compiler/syntax/parse.h"

namespace {

using Clock = std::chrono::steady_clock;

// A crowd of cast members, each with its own track and path, to `bytes`.
std::string crowd(size_t bytes) {
  std::string s =
      "scene \"bench\" { number 1; start 1; end 100; width 320 }\n"
      "material grey { color (0.5, 0.5, 0.5) }\n"
      "model ball {\n  primitive b = sphere { scale 0.5 }\n  display b made_of grey\n}\n";
  for (int i = 0; s.size() < bytes; ++i) {
    s += fmt::format("cast c{} = ball\ntrack t{} = bspline", i, i);
    for (int k = 0; k < 9; ++k)
      s += fmt::format(" ({:.3f}, {:.3f})", 90.0 * k / 8, 3.0 * i + (k % 2 ? 0.2 : -0.2) * 90 / 8);
    s += fmt::format(
        "\npath c{} on t{} {{\n  accelerate 2 frames for 0.55%\n  constant for 98%\n"
        "  decelerate 2 frames to end\n}}\n",
        i, i);
  }
  return s;
}

// Every kind of value, a block, a comment and a display expression, to `bytes`
// (parse only: the names repeat, so it does not check).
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
  r.peakMb = double(usage.ru_maxrss) / 1024.0;  // kilobytes on Linux
  r.cpu = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
          1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  return r;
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

}  // namespace

int main(int argc, char** argv) {
  double mb = 10, smallMb = 1;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--mb" && i + 1 < argc)
      mb = std::atof(argv[++i]);
    else if (a == "--small-mb" && i + 1 < argc)
      smallMb = std::atof(argv[++i]);
    else {
      std::fprintf(stderr, "usage: bench_check [--mb N] [--small-mb N]\n");
      return 2;
    }
  }
  struct Case {
    const char* name;
    std::string (*make)(size_t);
    bool checks;
  };
  const Case cases[] = {{"crowd", crowd, true}, {"mix", mix, false}};
  fmt::print("{:<6} {:>7} {:<6} {:>9} {:>9} {:>10} {:>9} {:>11}\n", "script", "MB", "step",
             "seconds", "cpu s", "cpu per MB", "peak MB", "peak per MB");
  bool allOk = true;
  for (const Case& c : cases)
    for (double size : {smallMb, mb}) {
      const std::string text = c.make(size_t(size * (1 << 20)));
      const double actual = double(text.size()) / (1 << 20);
      for (int step = 0; step < (c.checks ? 2 : 1); ++step) {
        Result r = measured(step == 0 ? std::function<bool()>([&] { return parseOnly(text); })
                                      : std::function<bool()>([&] { return checkOnly(text); }));
        allOk &= r.ok;
        fmt::print("{:<6} {:>7.2f} {:<6} {:>9.3f} {:>9.3f} {:>10.3f} {:>9.1f} {:>11.1f}{}\n",
                   c.name, actual, step == 0 ? "parse" : "check", r.seconds, r.cpu, r.cpu / actual,
                   r.peakMb, r.peakMb / actual, r.ok ? "" : "  FAILED");
        std::fflush(stdout);
      }
    }
  return allOk ? 0 : 1;
}
