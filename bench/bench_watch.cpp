// bench_watch: `ctl watch --plan` on examples/procession.ctl, an edit saved → the new plan
// view and the changed wire frames on disk (the build's line printed after both are
// written) — a benchmark, not a test. Target (issue 14): under 200 ms.
//   build/bench/bench_watch [--edits N] [--width W]
// The edit moves the rusher's meeting point (`constant to (-1, 21)` ↔ `(-1, 21.5)`), as an
// animator adjusting a segment would; the baseline of the same run is a save that changes
// nothing (the check, plan, hashes and plan view, no frame written), and `ctl render
// --renderer wire` of every frame (what the edit costs without the manifest). Medians.
#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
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

}  // namespace

int main(int argc, char** argv) {
  int edits = 7, width = 320;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--edits")
      edits = std::atoi(argv[i + 1]);
    else if (a == "--width")
      width = std::atoi(argv[i + 1]);
    else {
      std::cerr << "usage: bench_watch [--edits N] [--width W]\n";
      return 2;
    }
  }
  const fs::path dir = fs::temp_directory_path() / fmt::format("ctl-bench-watch-{}", ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path script = dir / "procession.ctl";
  const std::string original = readAll(fs::path(CTL_SOURCE_DIR) / "examples/procession.ctl");
  const std::string from = "constant to (-1, 21)", to = "constant to (-1, 21.5)";
  if (original.find(from) == std::string::npos) {
    std::cerr << "bench_watch: examples/procession.ctl no longer has '" << from << "'\n";
    return 1;
  }
  std::string edited = original;
  edited.replace(edited.find(from), from.size(), to);
  save(script, original);
  const std::string pattern = (dir / "out" / "frame.####.png").string();
  const fs::path log = dir / "watch.log";

  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    const std::string w = std::to_string(width);
    ::execl(CTL_BINARY, CTL_BINARY, "watch", script.c_str(), "--plan", "--width", w.c_str(), "-o",
            pattern.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto t0 = Clock::now();
  std::cout << "first build: " << waitForBuild(log, 1) << " ("
            << std::chrono::duration<double>(Clock::now() - t0).count() << " s wall)\n";

  std::vector<double> editSeconds, noopSeconds;
  int build = 1;
  const std::regex written(R"((\d+) wire frames? written)");
  std::string lastEditLine;
  for (int i = 0; i < edits; ++i) {
    // An edit (alternately there and back), then a save of the same text again.
    const std::string& text = i % 2 ? original : edited;
    for (int noop = 0; noop < 2; ++noop) {
      const auto start = Clock::now();
      save(script, text);
      const std::string line = waitForBuild(log, ++build);
      const double s = std::chrono::duration<double>(Clock::now() - start).count();
      (noop ? noopSeconds : editSeconds).push_back(s);
      if (!noop) lastEditLine = line;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);

  const auto r0 = Clock::now();
  const std::string render =
      fmt::format("'{}' render '{}' --renderer wire --width {} -q -o '{}'", CTL_BINARY,
                  script.string(), width, (dir / "full" / "frame.####.png").string());
  if (std::system(render.c_str()) != 0) return 1;
  const double full = std::chrono::duration<double>(Clock::now() - r0).count();

  std::smatch m;
  const std::string frames =
      std::regex_search(lastEditLine, m, written) ? m[1].str() : std::string("?");
  const double e = median(editSeconds), n = median(noopSeconds);
  std::cout << fmt::format(
      "edit → plan view + {} changed wire frames on disk: median {:.0f} ms over {} edits "
      "(target < 200 ms)\n"
      "save with no change (check, plan, hashes, plan view): median {:.0f} ms; edit / no "
      "change = {:.2f}\n"
      "ctl render --renderer wire, all 100 frames: {:.0f} ms; edit / full render = {:.2f}\n",
      frames, e * 1e3, edits, n * 1e3, n > 0 ? e / n : 0, full * 1e3, full > 0 ? e / full : 0);
  fs::remove_all(dir);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? 0 : 1;
}
