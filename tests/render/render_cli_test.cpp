// `ctl render` through the real binary (docs/render.md): a script and its compiled table
// give the same bytes; thread counts do not change them; shards split a range exactly;
// an interrupted render — simulated, and really killed — is completed by --skip-existing; an edit
// to the last motion segment re-renders only the frames it changed; bad arguments fail with the
// documented exit codes.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "runtime/image/image_io.h"
#include "tests/support/ctl_run.h"
#include "tests/support/scratch_mount.h"
#include "tests/support/test_folder.h"

namespace fs = std::filesystem;

namespace {

using Outcome = ctl::test_support::CtlOutcome;

class RenderCli : public testing::Test {
 protected:
  // `ctl ARGS` in the test's folder; scripts are named relative to tests/render.
  Outcome ctl(const std::string& args) { return ctl::test_support::runCtl(dir_, CTL_BINARY, args); }
  static std::string script(const std::string& name) {
    return fmt::format("'{}/{}'", CTL_RENDER_DIR, name);
  }
  std::string bytes(const fs::path& p) {
    std::ifstream in(dir_ / p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  // The frame files in a folder of the test's, by name.
  std::vector<std::string> frames(const std::string& sub) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_ / sub))
      if (e.path().filename().string()[0] != '.') out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
  // "N frames rendered, M skipped" from the summary.
  static std::pair<int, int> counts(const Outcome& r) {
    std::smatch m;
    static const std::regex re("ctl render: ([0-9]+) frames? rendered, ([0-9]+) skipped");
    if (!std::regex_search(r.out, m, re)) {
      ADD_FAILURE() << "no summary in:\n" << r.out;
      return {-1, -1};
    }
    return {std::stoi(m[1]), std::stoi(m[2])};
  }
  ctl::test_support::TestFolder folder_{"ctl-render-cli"};
  const fs::path dir_ = folder_.path();
};

constexpr const char* kFast = "--width 64 --samples 1";

TEST_F(RenderCli, ScriptAndCompiledTableGiveTheSameBytes) {
  ASSERT_EQ(ctl(fmt::format("compile {} -o roll.table", script("roll.ctl"))).status, 0);
  Outcome a = ctl(fmt::format("render {} {} -o s/f.####.png", script("roll.ctl"), kFast));
  ASSERT_EQ(a.status, 0) << a.out;
  Outcome b = ctl(fmt::format("render roll.table {} -o t/f.####.png", kFast));
  ASSERT_EQ(b.status, 0) << b.out;
  std::vector<std::string> names = frames("s");
  ASSERT_EQ(names.size(), 10u);  // frames 1..10
  EXPECT_EQ(names.front(), "f.0001.png");
  EXPECT_EQ(names, frames("t"));
  for (const auto& n : names) EXPECT_EQ(bytes("s/" + n), bytes("t/" + n)) << n;
  auto img = ctl::runtime::readImage(dir_ / "s/f.0005.png");
  ASSERT_TRUE(img);
  EXPECT_EQ(img->width, 64);
  EXPECT_EQ(img->height, 46);  // 64 × 36 / 50
}

TEST_F(RenderCli, ThreadCountsGiveTheSameBytes) {
  for (int n : {1, 2})
    ASSERT_EQ(
        ctl(fmt::format("render {} --width 64 --samples 4 --frames 4 --threads {} -o t{}/f.##.png",
                        script("roll.ctl"), n, n))
            .status,
        0);
  EXPECT_FALSE(bytes("t1/f.04.png").empty());
  EXPECT_EQ(bytes("t1/f.04.png"), bytes("t2/f.04.png"));
}

TEST_F(RenderCli, ShardsTogetherCoverTheRangeExactly) {
  Outcome one = ctl(fmt::format("render {} {} --frames 2-9 --shard 1/2 -o out/f.####.png",
                                script("roll.ctl"), kFast));
  Outcome two = ctl(fmt::format("render {} {} --frames 2-9 --shard 2/2 -o out/f.####.png",
                                script("roll.ctl"), kFast));
  ASSERT_EQ(one.status, 0) << one.out;
  ASSERT_EQ(two.status, 0) << two.out;
  EXPECT_EQ(counts(one).first + counts(two).first, 8);
  std::vector<std::string> want;
  for (int f = 2; f <= 9; ++f) want.push_back(fmt::format("f.{:04d}.png", f));
  EXPECT_EQ(frames("out"), want);
  // Both shards' lines are in the one manifest.
  std::ifstream in(dir_ / "out/.ctl-manifest");
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) ++lines;
  EXPECT_EQ(lines, 1 + 8);
}

TEST_F(RenderCli, SkipExistingCompletesAnInterruptedRender) {
  Outcome first = ctl(fmt::format("render {} {} -o out/f.####.png", script("roll.ctl"), kFast));
  ASSERT_EQ(first.status, 0) << first.out;
  EXPECT_EQ(counts(first), (std::pair<int, int>{10, 0}));
  // Killed mid-way: frame 7 never renamed into place (a stale temporary instead), frame 8
  // never started.
  fs::remove(dir_ / "out/f.0007.png");
  fs::remove(dir_ / "out/f.0008.png");
  std::ofstream(dir_ / "out/.f.0007.tmp-999999999-7.png") << "half a frame";
  Outcome again =
      ctl(fmt::format("render {} {} --skip-existing -o out/f.####.png", script("roll.ctl"), kFast));
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_EQ(counts(again), (std::pair<int, int>{2, 8}));
  EXPECT_TRUE(fs::exists(dir_ / "out/f.0007.png"));
  EXPECT_FALSE(fs::exists(dir_ / "out/.f.0007.tmp-999999999-7.png"));
  EXPECT_NE(again.out.find("frame 3 unchanged, skipped"), std::string::npos) << again.out;
}

// A real kill: SIGKILL while frames are being rendered. Every file under a frame's name
// is a whole picture (frames are written to a temporary and renamed), and
// --skip-existing then finishes the sequence with the same bytes as an unbroken render.
TEST_F(RenderCli, ARenderKilledMidWayLeavesNoPartialFrame) {
  constexpr const char* kSlow = "--width 160 --samples 4 --threads 1";
  const std::string args =
      fmt::format("render {} {} -o killed/f.####.png", script("roll.ctl"), kSlow);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const std::string cmd =
        fmt::format("cd '{}' && exec '{}' {} >/dev/null 2>&1", dir_.string(), CTL_BINARY, args);
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill it as soon as the first frame is recorded in the manifest (or give up after 60 s).
  bool exitedByItself = false;
  for (int i = 0; i < 12000; ++i) {
    if (fs::exists(dir_ / "killed/.ctl-manifest")) break;
    int st = 0;
    if (::waitpid(child, &st, WNOHANG) == child) {
      exitedByItself = true;
      break;
    }
    ::usleep(5000);
  }
  ASSERT_FALSE(exitedByItself) << "ctl render ended before it could be killed";
  ::kill(child, SIGKILL);
  int st = 0;
  ::waitpid(child, &st, 0);
  ASSERT_TRUE(WIFSIGNALED(st));
  const std::vector<std::string> left = frames("killed");
  ASSERT_LT(left.size(), 10u) << "the render finished before the kill";
  for (const auto& name : left) {
    auto image = ctl::runtime::readImage(dir_ / "killed" / name);
    EXPECT_TRUE(image) << name << " is not a whole picture";
  }
  Outcome again = ctl(
      fmt::format("render {} {} --skip-existing -o killed/f.####.png", script("roll.ctl"), kSlow));
  ASSERT_EQ(again.status, 0) << again.out;
  const auto [rendered, skipped] = counts(again);
  EXPECT_EQ(rendered + skipped, 10);
  EXPECT_GE(skipped, 1);
  EXPECT_EQ(frames("killed").size(), 10u);
  for (const auto& e : fs::directory_iterator(dir_ / "killed"))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos)
        << "a temporary was left: " << e.path();
  Outcome clean = ctl(fmt::format("render {} {} -o clean/f.####.png", script("roll.ctl"), kSlow));
  ASSERT_EQ(clean.status, 0) << clean.out;
  for (const auto& name : frames("clean"))
    EXPECT_EQ(bytes(fs::path("killed") / name), bytes(fs::path("clean") / name)) << name;
}

TEST_F(RenderCli, EditingTheLastSegmentRendersOnlyTheChangedFrames) {
  ASSERT_EQ(ctl(fmt::format("compile {} -o a.table", script("roll.ctl"))).status, 0);
  ASSERT_EQ(ctl(fmt::format("compile {} -o b.table", script("roll_edited.ctl"))).status, 0);
  // The frames whose rows differ between the two tables.
  auto rows = [&](const std::string& table) {
    std::map<std::string, std::string> byFrame;
    std::istringstream in(bytes(table));
    std::string line;
    bool body = false;
    while (std::getline(in, line)) {
      if (body) byFrame[line.substr(0, line.find(' '))] += line + "\n";
      body = body || line.rfind("columns ", 0) == 0;
    }
    return byFrame;
  };
  auto a = rows("a.table"), b = rows("b.table");
  ASSERT_EQ(a.size(), b.size());
  int changed = 0;
  for (const auto& [frame, text] : a) changed += b[frame] != text;
  ASSERT_GT(changed, 0);
  ASSERT_LE(changed, 3);  // the last segment's frames
  ASSERT_EQ(ctl(fmt::format("render a.table {} --skip-existing -o out/f.####.png", kFast)).status,
            0);
  Outcome edited = ctl(fmt::format("render {} {} --skip-existing -o out/f.####.png",
                                   script("roll_edited.ctl"), kFast));
  ASSERT_EQ(edited.status, 0) << edited.out;
  EXPECT_EQ(counts(edited), (std::pair<int, int>{changed, int(a.size()) - changed}));
}

TEST_F(RenderCli, EveryFormatByItsExtension) {
  for (const char* ext : {"png", "exr", "tif", "jpg"}) {
    Outcome r =
        ctl(fmt::format("render {} {} --frames 5 -o f.####.{}", script("roll.ctl"), kFast, ext));
    ASSERT_EQ(r.status, 0) << r.out;
    auto img = ctl::runtime::readImage(dir_ / fmt::format("f.0005.{}", ext));
    ASSERT_TRUE(img) << ext;
    EXPECT_EQ(img->width, 64);
  }
}

TEST_F(RenderCli, BadArgumentsFailClearly) {
  struct Case {
    std::string args;
    int status;
    std::string message;
  } cases[] = {
      {"--frames 1-x", 2, "bad frame list '1-x'"},
      {"--frames 5-1", 2, "ends before it starts"},
      {"--frames 1-99", 2, "frame 11 is outside the scene (frames 1..10)"},
      {"--shard 3/2", 2, "bad shard '3/2'"},
      {"--shard x", 2, "write i/n"},
      {"-o out/frame.gif", 2, "the extension names the format"},
      {"-o out/still.png", 2, "write #### or %04d for the frame number"},
      {"--width 0", 2, "--width"},
  };
  for (const auto& c : cases) {
    Outcome r = ctl(fmt::format("render {} {} {}", script("roll.ctl"), kFast, c.args));
    EXPECT_EQ(r.status, c.status) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.message), std::string::npos) << c.args << "\n" << r.out;
  }
  std::ofstream(dir_ / "blocker") << "a file, not a folder";
  Outcome unwritable =
      ctl(fmt::format("render {} {} --frames 1 -o blocker/f.####.png", script("roll.ctl"), kFast));
  EXPECT_EQ(unwritable.status, 4) << unwritable.out;
  EXPECT_NE(unwritable.out.find("cannot create the folder"), std::string::npos) << unwritable.out;
  Outcome missing = ctl("render nothing.ctl -o f.####.png");
  EXPECT_EQ(missing.status, 3) << missing.out;
}

// Issue 17: on a full disk `ctl render` exited 0, replaced a good frame with an empty file
// and recorded that file in the manifest, so --skip-existing kept the empty frame forever.
// The disk is a 256 KiB tmpfs of the test's own, filled after the first render (root only:
// the atomic writer's own test has a stand-in for the rest).
TEST_F(RenderCli, AFullDiskFailsTheRenderAndKeepsTheGoodFrame) {
  ctl::test_support::ScratchMount disk(dir_ / "disk", 256 * 1024);
  if (!disk.mounted()) GTEST_SKIP() << disk.why();
  const std::string render =
      fmt::format("render {} {} --frames 3 -o disk/f.####.png", script("roll.ctl"), kFast);
  ASSERT_EQ(ctl(render).status, 0);
  const std::string frame = bytes("disk/f.0003.png"), manifest = bytes("disk/.ctl-manifest");
  ASSERT_FALSE(frame.empty());
  ASSERT_TRUE(disk.fill());
  const Outcome full = ctl(render);
  EXPECT_EQ(full.status, 4) << full.out;
  EXPECT_NE(full.out.find("cannot write 'disk/f.0003.png': No space left on device; the "
                          "previous file is unchanged"),
            std::string::npos)
      << full.out;
  EXPECT_EQ(full.out.find(".tmp-"), std::string::npos) << full.out;  // never the temporary
  EXPECT_EQ(bytes("disk/f.0003.png"), frame);
  EXPECT_EQ(bytes("disk/.ctl-manifest"), manifest);
  // The space back: the good frame is still the recorded one, so nothing needs rendering.
  fs::remove(dir_ / "disk/.filler");
  EXPECT_EQ(counts(ctl(render + " --skip-existing")), std::make_pair(0, 1));
  EXPECT_EQ(bytes("disk/f.0003.png"), frame);
}

// Issue 15: a write failure names the user's path and the OS reason. Root writes through
// permissions, so the read-only folder is a tmpfs remounted read-only (chmod 0555 without root).
TEST_F(RenderCli, AReadOnlyFolderNamesTheFrameAndTheReason) {
  ctl::test_support::ScratchMount ro(dir_ / "ro", 256 * 1024);
  const std::string render =
      fmt::format("render {} {} --frames 1 -o ro/f.####.png", script("roll.ctl"), kFast);
  ASSERT_EQ(ctl(render).status, 0);
  const std::string frame = bytes("ro/f.0001.png");
  std::string reason = "Permission denied";
  if (ro.mounted()) {
    ASSERT_TRUE(ro.makeReadOnly());
    reason = "Read-only file system";
  } else if (::geteuid() == 0) {
    GTEST_SKIP() << ro.why();
  } else {
    fs::permissions(dir_ / "ro", fs::perms::owner_read | fs::perms::owner_exec);
  }
  const Outcome r = ctl(render);
  if (!ro.mounted()) fs::permissions(dir_ / "ro", fs::perms::owner_all);
  EXPECT_EQ(r.status, 4) << r.out;
  EXPECT_NE(r.out.find("ctl render: error: cannot write 'ro/f.0001.png': " + reason),
            std::string::npos)
      << r.out;
  EXPECT_EQ(bytes("ro/f.0001.png"), frame);
}

// --json-report: every frame with its status, the totals, and the failure when there is one.
TEST_F(RenderCli, JsonReportSummarisesTheRun) {
  auto report = [&](const std::string& name) { return nlohmann::json::parse(bytes(name)); };
  Outcome first =
      ctl(fmt::format("render {} {} --frames 2-4 -o out/f.####.png --json-report r1.json",
                      script("roll.ctl"), kFast));
  ASSERT_EQ(first.status, 0) << first.out;
  const auto r1 = report("r1.json");
  EXPECT_EQ(r1["rendered"], 3);
  EXPECT_EQ(r1["skipped"], 0);
  EXPECT_EQ(r1["failed"], 0);
  ASSERT_EQ(r1["frames"].size(), 3u);
  EXPECT_EQ(r1["frames"][0]["frame"], 2);
  EXPECT_EQ(r1["frames"][0]["file"], "out/f.0002.png");
  EXPECT_EQ(r1["frames"][0]["status"], "rendered");
  EXPECT_GT(r1["rays"].get<std::uint64_t>(), 0u);
  EXPECT_EQ(r1["width"], 64);

  Outcome again = ctl(fmt::format(
      "render {} {} --frames 2-5 --skip-existing -o out/f.####.png --json-report r2.json",
      script("roll.ctl"), kFast));
  ASSERT_EQ(again.status, 0) << again.out;
  const auto r2 = report("r2.json");
  EXPECT_EQ(r2["rendered"], 1);
  EXPECT_EQ(r2["skipped"], 3);
  EXPECT_EQ(r2["frames"][3]["status"], "rendered");
  EXPECT_EQ(r2["frames"][2]["status"], "skipped");

  std::ofstream(dir_ / "blocker") << "a file, not a folder";
  Outcome failed =
      ctl(fmt::format("render {} {} --frames 1 -o blocker/f.####.png --json-report r3.json",
                      script("roll.ctl"), kFast));
  EXPECT_EQ(failed.status, 4) << failed.out;
  const auto r3 = report("r3.json");
  EXPECT_EQ(r3["failed"], 1);
  EXPECT_EQ(r3["failures"][0]["kind"], "write");
  EXPECT_EQ(r3["failures"][0]["frame"], 1);
  EXPECT_NE(r3["failures"][0]["error"].get<std::string>().find("cannot create the folder"),
            std::string::npos);
}

}  // namespace
