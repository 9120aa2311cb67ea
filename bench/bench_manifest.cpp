// bench_manifest: recording frames in the manifest, before and after the append-only log —
// a benchmark, not a test.
//   build/bench/bench_manifest [--entries N] [--baseline M] [--synced K] [--dir DIR]
// Before: the manifest as `ctl` kept it until the log (copied below, as it was): every
// recorded frame read the whole manifest and replaced it, O(n) a frame, O(n²) a film. It
// records M/2 and M entries (default 2000; its time grows with the square, so 10,000 would take
// minutes) and its figure for N is extrapolated, a·n + b·n² fitted to the two, and printed as such.
// After: recordFrame (runtime/output/manifest.h) records N entries (default 10,000) without
// the fsync, then K (default 200) with it — the fsync is the disk's latency, the same for
// every entry, whatever the film's length. Then reads the N back. Wall and CPU seconds.
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "runtime/output/manifest.h"

namespace {

namespace fs = std::filesystem;
using ctl::runtime::Manifest;
using ctl::runtime::ManifestEntry;

// ---- before: render_job.cpp's manifest at commit d3c04ec, unchanged but for names.
Manifest readWholeManifest(const fs::path& dir) {
  Manifest m;
  std::ifstream in(dir / ".ctl-manifest");
  std::string line;
  if (!std::getline(in, line) || line != "ctl-manifest 1") return m;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    ManifestEntry e;
    if (!(ss >> e.frame >> e.hash >> e.fileHash)) continue;
    std::getline(ss >> std::ws, e.file);
    if (!e.file.empty()) m[e.file] = e;
  }
  return m;
}

bool recordByRewrite(const fs::path& dir, const ManifestEntry& entry, std::string& error) {
  const fs::path lockPath = dir / ".ctl-manifest.lock";
  const int fd = ::open(lockPath.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0 || ::flock(fd, LOCK_EX) != 0) {
    error = "cannot lock";
    if (fd >= 0) ::close(fd);
    return false;
  }
  Manifest m = readWholeManifest(dir);
  m[entry.file] = entry;
  std::string text = "ctl-manifest 1\n";
  for (const auto& [file, e] : m)
    text += fmt::format("{} {} {} {}\n", e.frame, e.hash, e.fileHash, file);
  const fs::path path = dir / ".ctl-manifest";
  const fs::path tmp = dir / fmt::format(".ctl-manifest.tmp-{}", long(::getpid()));
  bool ok = false;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    ok = bool(out);
  }
  std::error_code ec;
  if (ok) fs::rename(tmp, path, ec);
  if (!ok || ec) {
    fs::remove(tmp, ec);
    error = "cannot write";
    ok = false;
  }
  ::flock(fd, LOCK_UN);
  ::close(fd);
  return ok;
}
// ---- end of before.

ManifestEntry entry(int frame) {
  return {frame, fmt::format("{:032x}", 0x5eed0000 + frame), fmt::format("{:032x}", frame),
          fmt::format("frame.{:05}.png", frame)};
}

double cpuSeconds() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         double(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

struct Timing {
  double wall = 0, cpu = 0;
};

template <class F>
Timing timed(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = cpuSeconds();
  f();
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
          cpuSeconds() - c0};
}

fs::path fresh(const fs::path& root, const char* name) {
  const fs::path d = root / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void record(int count, const fs::path& dir,
            bool (*how)(const fs::path&, const ManifestEntry&, std::string&)) {
  std::string error;
  for (int f = 1; f <= count; ++f)
    if (!how(dir, entry(f), error)) {
      std::cerr << "bench_manifest: " << error << "\n";
      std::exit(1);
    }
}

bool appendUnsynced(const fs::path& d, const ManifestEntry& e, std::string& error) {
  return ctl::runtime::recordFrame(d, e, error, false);
}
bool appendSynced(const fs::path& d, const ManifestEntry& e, std::string& error) {
  return ctl::runtime::recordFrame(d, e, error, true);
}

}  // namespace

int main(int argc, char** argv) {
  int entries = 10'000, baseline = 2'000, synced = 200;
  fs::path root = fs::temp_directory_path() / fmt::format("ctl-bench-manifest-{}", ::getpid());
  std::string dir;
  CLI::App app{"Recording manifest entries: a rewrite a frame against the append-only log"};
  app.add_option("--entries", entries, "Entries recorded")->check(CLI::Range(1, 1 << 30));
  app.add_option("--baseline", baseline, "Entries of the baseline")->check(CLI::Range(2, 1 << 30));
  app.add_option("--synced", synced, "Entries recorded with fsync")->check(CLI::Range(1, 1 << 30));
  app.add_option("--dir", dir, "Work in DIR/ctl-bench-manifest (default: a temporary folder)");
  CLI11_PARSE(app, argc, argv);
  if (!dir.empty()) root = fs::path(dir) / "ctl-bench-manifest";
  fs::create_directories(root);

  const int half = baseline / 2;
  const Timing beforeHalf =
      timed([&] { record(half, fresh(root, "before-half"), recordByRewrite); });
  const Timing before = timed([&] { record(baseline, fresh(root, "before"), recordByRewrite); });
  const Timing afterSame =
      timed([&] { record(baseline, fresh(root, "after-same"), appendUnsynced); });
  const fs::path afterDir = fresh(root, "after");
  const Timing after = timed([&] { record(entries, afterDir, appendUnsynced); });
  const Timing afterSynced =
      timed([&] { record(synced, fresh(root, "after-synced"), appendSynced); });
  size_t read = 0;
  const Timing reading = timed([&] { read = ctl::runtime::readManifest(afterDir).size(); });
  fs::remove_all(root);
  if (read != size_t(entries)) {
    std::cerr << fmt::format("bench_manifest: read back {} of {} entries\n", read, entries);
    return 1;
  }

  // t(n) = a·n + b·n²: a the fixed cost of a rewrite, b the growing one; fitted to the
  // two runs (if noise makes b negative, the linear part alone: a floor, not an estimate).
  const double n1 = half, n2 = baseline;
  double b = (before.wall / n2 - beforeHalf.wall / n1) / (n2 - n1);
  double a = before.wall / n2 - b * n2;
  if (b < 0) a = before.wall / n2, b = 0;
  const double extrapolated = a * entries + b * double(entries) * entries;
  fmt::print("recording manifest entries (wall s, cpu s in brackets)\n");
  fmt::print(
      "  before, rewrite a frame: {:6} entries {:8.3f} s ({:.3f}); {:6} entries {:.3f} s "
      "({:.3f}): {:.1f}x for 2x the entries\n",
      half, beforeHalf.wall, beforeHalf.cpu, baseline, before.wall, before.cpu,
      before.wall / beforeHalf.wall);
  fmt::print(
      "  before, extrapolated:    {:6} entries {:8.1f} s (a·n + b·n², fitted to the two "
      "runs{})\n",
      entries, extrapolated, b == 0 ? "; noise hid the square, so linear: a floor" : "");
  fmt::print("  after, append a line:    {:6} entries {:8.3f} s ({:.3f}): {:.0f}x faster at {}\n",
             baseline, afterSame.wall, afterSame.cpu, before.wall / afterSame.wall, baseline);
  fmt::print("  after, append a line:    {:6} entries {:8.3f} s ({:.3f}), {:.1f} us an entry\n",
             entries, after.wall, after.cpu, after.wall / entries * 1e6);
  fmt::print(
      "  after, each line fsync'd:{:6} entries {:8.3f} s ({:.3f}), {:.2f} ms an entry "
      "(the disk's fsync)\n",
      synced, afterSynced.wall, afterSynced.cpu, afterSynced.wall / synced * 1e3);
  fmt::print("  reading {} entries back: {:.3f} s ({:.3f})\n", entries, reading.wall, reading.cpu);
  return 0;
}
