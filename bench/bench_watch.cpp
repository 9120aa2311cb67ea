// bench_watch: `ctl watch --plan` on examples/procession.ctl, an edit saved → the new plan
// view and the changed wire frames on disk (the build's line printed after both are
// written) — a benchmark, not a test. Target (issue 14): under 200 ms.
//   build/bench/bench_watch [--edits N] [--width W] [--rounds R] [--ctl CTL] [--baseline CTL]
// The edit moves the rusher's meeting point (`constant to (-1, 21)` ↔ `(-1, 21.5)`), as an
// animator adjusting a segment would; the baselines of the same run are a save that changes
// nothing (the check, plan, hashes and plan view, no frame written), `ctl render --renderer
// wire` of every frame (what the edit costs without the manifest) and, with --baseline,
// another build's ctl watch: its sessions and this one's take turns, R rounds of N edits
// each, so that a busy machine slows both alike. Medians.
#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void save(const fs::path& p, const std::string& text) {  // as editors do: write, rename
  const fs::path tmp = p.string() + ".new";
  std::ofstream(tmp, std::ios::binary) << text;
  fs::rename(tmp, p);
}

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Waits for the log to hold `build N:`'s line; that line's text.
std::string waitForBuild(const fs::path& log, int n) {
  const std::string key = fmt::format("build {}:", n);
  const auto end = Clock::now() + std::chrono::seconds(120);
  while (Clock::now() < end) {
    const std::string text = readAll(log);
    const size_t at = text.find(key);
    if (at != std::string::npos && text.find('\n', at) != std::string::npos)
      return text.substr(at, text.find('\n', at) - at);
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  std::cerr << "bench_watch: no '" << key << "' in " << log << ":\n" << readAll(log);
  std::exit(1);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

struct Times {
  std::vector<double> edits, noops;
  std::string lastEditLine;
};

// One `ctl watch` session in a fresh folder: the first build, then `edits` edits, each
// followed by a save of the same text again; appends the times to `times`.
bool session(const std::string& ctl, const fs::path& dir, const std::string& original,
             const std::string& edited, int edits, int width, Times& times) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path script = dir / "procession.ctl";
  save(script, original);
  const std::string pattern = (dir / "out" / "frame.####.png").string();
  const fs::path log = dir / "watch.log";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    const std::string w = std::to_string(width);
    ::execl(ctl.c_str(), ctl.c_str(), "watch", script.c_str(), "--plan", "--width", w.c_str(), "-o",
            pattern.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  waitForBuild(log, 1);
  int build = 1;
  for (int i = 0; i < edits; ++i) {
    // An edit (alternately there and back), then a save of the same text again.
    const std::string& text = i % 2 ? original : edited;
    for (int noop = 0; noop < 2; ++noop) {
      const auto start = Clock::now();
      save(script, text);
      const std::string line = waitForBuild(log, ++build);
      (noop ? times.noops : times.edits).push_back(secondsSince(start));
      if (!noop) times.lastEditLine = line;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

double fullRender(const std::string& ctl, const fs::path& dir, const std::string& original,
                  int width) {
  fs::create_directories(dir);
  const fs::path script = dir / "procession.ctl";
  save(script, original);
  const auto r0 = Clock::now();
  const std::string render =
      fmt::format("'{}' render '{}' --renderer wire --width {} -q -o '{}'", ctl, script.string(),
                  width, (dir / "full" / "frame.####.png").string());
  if (std::system(render.c_str()) != 0) std::exit(1);
  return secondsSince(r0);
}

}  // namespace

int main(int argc, char** argv) {
  int edits = 7, width = 320, rounds = 1;
  std::string ctl = CTL_BINARY, baseline;
  CLI::App app("ctl watch: an edit saved → the plan view and the changed wire frames on disk");
  app.add_option("--edits", edits, "Edits a session")->check(CLI::PositiveNumber);
  app.add_option("--width", width, "Frame width")->check(CLI::Range(16, 4096));
  app.add_option("--rounds", rounds, "Sessions of each ctl, taking turns")
      ->check(CLI::PositiveNumber);
  app.add_option("--ctl", ctl, "The ctl to time (default: this build's)")->check(CLI::ExistingFile);
  app.add_option("--baseline", baseline, "Another build's ctl, timed in the same run")
      ->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);

  const std::string original = readAll(fs::path(CTL_SOURCE_DIR) / "examples/procession.ctl");
  const std::string from = "constant to (-1, 21)", to = "constant to (-1, 21.5)";
  if (original.find(from) == std::string::npos) {
    std::cerr << "bench_watch: examples/procession.ctl no longer has '" << from << "'\n";
    return 1;
  }
  std::string edited = original;
  edited.replace(edited.find(from), from.size(), to);
  const fs::path dir = fs::temp_directory_path() / fmt::format("ctl-bench-watch-{}", ::getpid());

  Times now, base;
  bool ok = true;
  for (int r = 0; r < rounds; ++r) {
    ok = session(ctl, dir / "now", original, edited, edits, width, now) && ok;
    if (!baseline.empty())
      ok = session(baseline, dir / "base", original, edited, edits, width, base) && ok;
  }
  const double full = fullRender(ctl, dir / "render", original, width);

  std::smatch m;
  const std::regex written(R"((\d+) wire frames? written)");
  const std::string frames =
      std::regex_search(now.lastEditLine, m, written) ? m[1].str() : std::string("?");
  const double e = median(now.edits), n = median(now.noops);
  std::cout << fmt::format(
      "edit → plan view + {} changed wire frames on disk: median {:.0f} ms over {} edits "
      "(target < 200 ms)\n"
      "save with no change (check, plan, hashes, plan view): median {:.0f} ms; edit / no "
      "change = {:.2f}\n"
      "ctl render --renderer wire, all 100 frames: {:.0f} ms; edit / full render = {:.2f}\n",
      frames, e * 1e3, now.edits.size(), n * 1e3, n > 0 ? e / n : 0, full * 1e3,
      full > 0 ? e / full : 0);
  if (!baseline.empty()) {
    const double be = median(base.edits), bn = median(base.noops);
    std::cout << fmt::format(
        "baseline {}: edit median {:.0f} ms, no change {:.0f} ms over {} edits; "
        "this / baseline: edit {:.2f}, no change {:.2f}\n",
        baseline, be * 1e3, bn * 1e3, base.edits.size(), be > 0 ? e / be : 0, bn > 0 ? n / bn : 0);
  }
  fs::remove_all(dir);
  return ok ? 0 : 1;
}
