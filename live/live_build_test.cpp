// The rebuild loop of `ctl watch` and `ctl preview`, driven by real edits: a script written
// to a scratch folder, watched with inotify, edited; only the frames the edit changed are
// written again. The waits are generous limits for a change that comes much sooner, never
// timing assertions.
#include "live/live_build.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <thread>

#include "live/file_watch.h"
#include "runtime/image/frame_pattern.h"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// Two balls; the second rises over frames 5..8, so an edit of its rise changes only those.
std::string script(double rise) {
  return R"(import "stdlib/cast/ball.ctl"
scene "watch" { start 1; end 8; width 64 }
cast still = ball { at (-1, 0, 0) }
cast riser = ball { at (1, 0, 0); height 0 -> )" +
         std::to_string(rise) + R"( linear frames 5..8 }
camera front { at (0, 1, -8) }
)";
}

struct Scratch {
  fs::path dir =
      fs::temp_directory_path() / ("ctl-live-" + std::to_string(::getpid()) + "-" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  Scratch() {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() { fs::remove_all(dir); }
  void write(const std::string& text) const {
    // As editors do: a new file renamed over the old one.
    std::ofstream(dir / ".scene.ctl.new") << text;
    fs::rename(dir / ".scene.ctl.new", dir / "scene.ctl");
  }
  std::string bytes(int frame) const {
    std::ifstream in(runtime_frame(frame), std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  fs::path runtime_frame(int frame) const {
    return ctl::runtime::framePath((dir / "out" / "frame.####.png").string(), frame);
  }
};

ctl::live::LiveOptions optionsFor(const Scratch& s) {
  ctl::live::LiveOptions o;
  o.script = (s.dir / "scene.ctl").string();
  o.pattern = (s.dir / "out" / "frame.####.png").string();
  return o;
}

TEST(LiveBuild, RewritesOnlyTheFramesAnEditChanged) {
  Scratch s;
  s.write(script(1));
  ctl::live::LiveBuild build(optionsFor(s));
  const auto first = build.rebuild();
  ASSERT_TRUE(first.ok) << first.diagnostics;
  EXPECT_EQ(first.frames, (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(first.rewritten, first.frames);
  std::map<int, std::string> before;
  for (int f = 1; f <= 8; ++f) before[f] = s.bytes(f);

  const auto again = build.rebuild();  // nothing saved: nothing written
  EXPECT_TRUE(again.rewritten.empty());
  EXPECT_EQ(again.generation, first.generation + 1);

  s.write(script(3));  // a higher rise: frames 6..8 move (frame 5 starts at 0 either way)
  const auto edited = build.rebuild();
  ASSERT_TRUE(edited.ok) << edited.diagnostics;
  EXPECT_EQ(edited.rewritten, (std::vector<int>{6, 7, 8}));
  for (int f = 1; f <= 5; ++f) EXPECT_EQ(s.bytes(f), before[f]) << "frame " << f;
  for (int f = 6; f <= 8; ++f) EXPECT_NE(s.bytes(f), before[f]) << "frame " << f;
}

TEST(LiveBuild, AnErrorKeepsTheLastGoodFrames) {
  Scratch s;
  s.write(script(1));
  ctl::live::LiveBuild build(optionsFor(s));
  ASSERT_TRUE(build.rebuild().ok);
  const std::string frame3 = s.bytes(3);
  s.write(script(1) + "cast oops = no_such_model\n");
  const auto broken = build.rebuild();
  EXPECT_FALSE(broken.ok);
  EXPECT_GE(broken.errors, 1u);
  EXPECT_NE(broken.diagnostics.find("scene.ctl:6:"), std::string::npos) << broken.diagnostics;
  EXPECT_EQ(broken.frames.size(), 8u);  // the page still shows the last good build
  EXPECT_EQ(s.bytes(3), frame3);
  ASSERT_TRUE(build.frameFile(3));
  EXPECT_FALSE(build.frameFile(9));
}

TEST(LiveBuild, TheInputsAreTheScriptAndItsImports) {
  Scratch s;
  s.write(script(1));
  ctl::live::LiveBuild build(optionsFor(s));
  build.rebuild();
  bool ball = false, materials = false;
  for (const auto& f : build.inputs()) {
    ball = ball || f.filename() == "ball.ctl";
    materials = materials || f.filename() == "materials.ctl";
  }
  EXPECT_TRUE(ball);
  EXPECT_TRUE(materials);
  EXPECT_EQ(build.inputs().front(), s.dir / "scene.ctl");
}

// --frames beyond the scene (an edit may shorten it) are said, not dropped in silence.
TEST(LiveBuild, FramesOutsideTheSceneAreReported) {
  Scratch s;
  s.write(script(1));
  auto o = optionsFor(s);
  o.frames = {7, 8, 9, 10};
  ctl::live::LiveBuild build(o);
  const auto state = build.rebuild();
  ASSERT_TRUE(state.ok) << state.diagnostics;
  EXPECT_EQ(state.frames, (std::vector<int>{7, 8}));
  EXPECT_NE(state.renderError.find("2 frames are outside the scene (frames 1..8), from 9"),
            std::string::npos)
      << state.renderError;
}

// The loop as `ctl watch` runs it: a save is seen, rebuilt, and only its frames rewritten.
TEST(LiveBuild, TheLoopRebuildsOnASave) {
  Scratch s;
  s.write(script(1));
  ctl::live::LiveBuild build(optionsFor(s));
  ctl::live::FileWatch watch;
  ASSERT_TRUE(watch.ok()) << watch.error();
  std::atomic<bool> stop{false};
  std::thread loop([&] { ctl::live::runLoop(build, watch, stop, {}); });
  auto state = build.waitForUpdate({}, 60s);
  ASSERT_EQ(state.generation, 1);
  ASSERT_TRUE(state.ok) << state.diagnostics;
  const std::string frame2 = s.bytes(2);
  s.write(script(2));
  state = build.waitForUpdate(state, 60s);
  stop = true;
  watch.interrupt();
  loop.join();
  EXPECT_EQ(state.generation, 2);
  EXPECT_EQ(state.rewritten, (std::vector<int>{6, 7, 8}));
  EXPECT_EQ(s.bytes(2), frame2);
}

// The ray renderer: wire frames at once in wire/, the traced frames after, in the
// background; a newer build cancels the older one's tracing.
TEST(LiveBuild, RayFramesFollowInTheBackground) {
  Scratch s;
  s.write(script(1));
  auto o = optionsFor(s);
  o.renderer = ctl::runtime::Renderer::ray;
  o.width = 32;
  o.frames = {1, 2, 3};
  ctl::live::LiveBuild build(o);
  auto state = build.rebuild();
  ASSERT_TRUE(state.ok) << state.diagnostics;
  EXPECT_TRUE(fs::exists(s.dir / "out" / "wire" / "frame.0001.png"));
  EXPECT_EQ(*build.frameFile(1), s.dir / "out" / "wire" / "frame.0001.png");
  while (state.tracing) state = build.waitForUpdate(state, 60s);
  EXPECT_EQ(state.traced, (std::set<int>{1, 2, 3}));
  EXPECT_TRUE(fs::exists(s.dir / "out" / "frame.0003.png"));
  EXPECT_EQ(*build.frameFile(1), s.dir / "out" / "frame.0001.png");
  // A newer build starts with no frame traced for it, whatever the older one finished.
  s.write(script(2));
  state = build.rebuild();
  EXPECT_EQ(state.generation, 2);
  EXPECT_TRUE(state.traced.empty());
}

}  // namespace
