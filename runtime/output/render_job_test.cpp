// Frame selection, output names, content hashes and the manifest of `ctl render`, and the
// job loop on a tiny scene: thread counts, an interrupted render, incremental re-renders.
#include "runtime/output/render_job.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <fstream>
#include <map>

#include "runtime/image/image_io.h"
#include "runtime/trace/scene_from_table.h"
#include "tests/support/compiled_script.h"

namespace ctl::runtime {
namespace {

namespace fs = std::filesystem;

TEST(RenderJob, ShardsCoverTheFramesExactlyOnce) {
  std::vector<int> all;
  for (int f = 1; f <= 97; ++f) all.push_back(f);
  for (int n : {1, 2, 3, 7, 100}) {
    std::vector<int> seen;
    for (int i = 1; i <= n; ++i) {
      std::string error;
      auto s = parseShard(fmt::format("{}/{}", i, n), error);
      ASSERT_TRUE(s) << error;
      auto part = shardOf(all, *s);
      seen.insert(seen.end(), part.begin(), part.end());
    }
    std::sort(seen.begin(), seen.end());
    EXPECT_EQ(seen, all) << n << " shards";
  }
  std::string error;
  for (const char* bad : {"0/2", "3/2", "1/0", "1", "a/b", "1/2/3", "-1/2"}) {
    EXPECT_FALSE(parseShard(bad, error)) << bad;
    EXPECT_NE(error.find("write i/n"), std::string::npos);
  }
}

TEST(RenderJob, FramePatterns) {
  // The one pattern rule of frame_pattern.h, which the storyboard and video read by:
  // only the last run of '#' is the frame number.
  EXPECT_EQ(framePath("f#.exr", 12), "f12.exr");
  EXPECT_EQ(framePath("r##/f.####.tif", 5), "r##/f.0005.tif");
  EXPECT_EQ(samplesPerAxis(1), 1);
  EXPECT_EQ(samplesPerAxis(4), 2);
  EXPECT_EQ(samplesPerAxis(9), 3);
  EXPECT_EQ(samplesPerAxis(10), 3);
}

// A ball rolling along x for six frames, then (`tail`) a last segment.
std::string script(const std::string& tail) {
  return R"(
scene "job" { start 1; width 64; set studio }
material red { color (0.9, 0.1, 0.1); reflection 0.3 }
material grey { color (0.6, 0.6, 0.6) }
model ball {
  primitive b = sphere { scale 0.5 }
  display b made_of red
}
model floor {
  primitive p = plane
  display p made_of grey
}
set studio { model floor }
cast a = ball { at (0, 0.5, 0) }
track line = polyline (-4, 0) (4, 0)
path a on line {
  accelerate 3 frames for 1
  )" + tail +
         R"(
}
camera c { at (0, 2, -8); tilt -10deg }
light key = point { at (-4, 6, -6) }
)";
}

table::Table compile(const std::string& text) {
  return test_support::compiledTable("job.ctl", text);  // canonical: as its text reads back
}

class Job : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           fmt::format("ctl-render-job-{}-{}", ::getpid(),
                       testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  JobOptions options(const table::Table& t, const std::string& name = "f.####.png") {
    JobOptions o;
    for (int f = t.firstFrame; f <= t.lastFrame; ++f) o.frames.push_back(f);
    o.pattern = (dir_ / name).string();
    o.settings = renderSettingsFor(t, 64, 1);
    return o;
  }
  std::string bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  fs::path dir_;
};

TEST_F(Job, HashesFollowWhatAFrameDependsOn) {
  const table::Table t = compile(script("constant 3 frames"));
  const RenderSettings rs = renderSettingsFor(t, 64, 1);
  const std::string h1 = frameHash(t, 1, rs);
  EXPECT_EQ(h1.size(), 32u);
  EXPECT_EQ(h1, frameHash(t, 1, rs));
  EXPECT_NE(h1, frameHash(t, 2, rs));
  RenderSettings wider = rs;
  wider.width = 65;
  EXPECT_NE(h1, frameHash(t, 1, wider));
  table::Table moved = t;
  for (auto& r : moved.rows)
    if (r.frame == 2) r.position[0] += 1;
  EXPECT_EQ(h1, frameHash(moved, 1, rs));
  EXPECT_NE(frameHash(t, 2, rs), frameHash(moved, 2, rs));
  table::Table recoloured = t;
  recoloured.models.materials[0].colour[0] = 0.5;
  EXPECT_NE(h1, frameHash(recoloured, 1, rs));
}

TEST_F(Job, ThreadCountsGiveTheSameBytes) {
  const table::Table t = compile(script("constant 3 frames"));
  JobOptions o = options(t, "one.####.png");
  o.frames = {3};
  o.settings.samplesPerAxis = 2;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    ASSERT_EQ(runRenderJob(t, o).rendered, 1);
  }
  o.pattern = (dir_ / "two.####.png").string();
  {
    tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
    ASSERT_EQ(runRenderJob(t, o).rendered, 1);
  }
  const std::string a = bytes(dir_ / "one.0003.png"), b = bytes(dir_ / "two.0003.png");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
}

TEST_F(Job, WireFramesDrawnSideBySideAreTheSameBytesWhateverTheThreadCount) {
  // Wire frames draw, encode and write in parallel; each must come out as on one thread,
  // and every frame be recorded with its bytes' hash.
  const table::Table t = compile(script("constant 3 frames"));
  std::map<int, std::string> files[2];
  for (int threads : {1, 2}) {
    JobOptions o = options(t, fmt::format("w{}.####.png", threads));
    o.renderer = Renderer::wire;
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
    ASSERT_EQ(runRenderJob(t, o).rendered, int(o.frames.size()));
    const Manifest m = readManifest(dir_);
    for (int f : o.frames) {
      const std::string name = fmt::format("w{}.{:04d}.png", threads, f);
      files[threads - 1][f] = bytes(dir_ / name);
      ASSERT_TRUE(m.count(name)) << name;
      EXPECT_EQ(m.at(name).fileHash, bytesHash(files[threads - 1][f])) << name;
    }
  }
  EXPECT_GT(files[0].size(), 2u);
  EXPECT_EQ(files[0], files[1]);
}

TEST_F(Job, AnInterruptedRenderIsCompleted) {
  const table::Table t = compile(script("constant 3 frames"));
  JobOptions o = options(t);
  JobSummary first = runRenderJob(t, o);
  ASSERT_EQ(first.failure, JobSummary::Failure::none) << first.error;
  const int total = t.lastFrame - t.firstFrame + 1;
  ASSERT_EQ(first.rendered, total);
  EXPECT_GT(first.rays, 0u);
  const std::string frame4 = bytes(dir_ / "f.0004.png");
  // A kill mid-way: frame 4 never renamed into place, its temporary left behind by a
  // process that is gone; frame 5 cut short by something else (not our atomic writer).
  fs::remove(dir_ / "f.0004.png");
  std::ofstream(dir_ / ".f.0004.tmp-999999999-1.png") << "partial";
  {
    std::string five = bytes(dir_ / "f.0005.png");
    std::ofstream(dir_ / "f.0005.png", std::ios::binary) << five.substr(0, five.size() / 2);
  }
  o.skipExisting = true;
  JobSummary again = runRenderJob(t, o);
  EXPECT_EQ(again.rendered, 2);
  EXPECT_EQ(again.skipped, total - 2);
  EXPECT_EQ(bytes(dir_ / "f.0004.png"), frame4);
  EXPECT_FALSE(fs::exists(dir_ / ".f.0004.tmp-999999999-1.png"));
  const Manifest m = readManifest(dir_);
  ASSERT_EQ(m.size(), size_t(total));
  EXPECT_EQ(m.at("f.0004.png").frame, 4);
  EXPECT_EQ(m.at("f.0004.png").fileHash, fileHash(dir_ / "f.0004.png"));
  // Nothing changed: nothing rendered.
  EXPECT_EQ(runRenderJob(t, o).rendered, 0);
}

TEST_F(Job, EditingTheLastSegmentRendersOnlyTheFramesItChanges) {
  const table::Table before = compile(script("constant 3 frames\n  decelerate 3 frames for 1"));
  const table::Table after = compile(script("constant 3 frames\n  decelerate 3 frames for 1.5"));
  ASSERT_EQ(before.lastFrame, after.lastFrame);
  JobOptions o = options(before);
  o.skipExisting = true;
  ASSERT_EQ(runRenderJob(before, o).rendered, before.lastFrame);
  // Which frames' rows differ between the two tables.
  int changed = 0;
  for (int f = before.firstFrame; f <= before.lastFrame; ++f) {
    auto a = rowsAt(before, f), b = rowsAt(after, f);
    changed += !std::equal(a.begin(), a.end(), b.begin(), b.end());
  }
  ASSERT_GT(changed, 0);
  ASSERT_LT(changed, before.lastFrame - 3);
  JobSummary s = runRenderJob(after, o);
  EXPECT_EQ(s.rendered, changed);
  EXPECT_EQ(s.skipped, after.lastFrame - changed);
}

TEST_F(Job, UnwritableOutputIsAWriteError) {
  const table::Table t = compile(script("constant 3 frames"));
  std::ofstream(dir_ / "file") << "x";
  JobOptions o = options(t, "file/f.####.png");  // a folder that is a file
  JobSummary s = runRenderJob(t, o);
  EXPECT_EQ(s.failure, JobSummary::Failure::write);
  EXPECT_EQ(s.rendered, 0);
  EXPECT_NE(s.error.find("cannot create the folder"), std::string::npos) << s.error;
}

TEST_F(Job, AFrameThatCannotBeWrittenEndsTheJobInOrder) {
  // Frames are encoded and written while later ones render: the failure at frame 3 must
  // still leave exactly frames 1 and 2 written and recorded, reported in order, and
  // nothing after it.
  const table::Table t = compile(script("constant 3 frames"));
  fs::create_directories(dir_ / "f.0003.png");  // a folder where frame 3 goes
  JobOptions o = options(t);
  std::vector<int> reported;
  const JobSummary s = runRenderJob(t, o, [&](const FrameReport& r, size_t done) {
    reported.push_back(r.frame);
    EXPECT_EQ(done, reported.size());
  });
  EXPECT_EQ(s.failure, JobSummary::Failure::write);
  EXPECT_NE(s.error.find("f.0003.png"), std::string::npos) << s.error;
  EXPECT_EQ(s.rendered, 2);
  EXPECT_EQ(reported, (std::vector<int>{1, 2}));
  const Manifest m = readManifest(dir_);
  EXPECT_EQ(m.size(), 2u);
  for (const char* name : {"f.0001.png", "f.0002.png"}) {
    ASSERT_TRUE(m.count(name)) << name;
    EXPECT_EQ(m.at(name).fileHash, fileHash(dir_ / name));  // the bytes hashed in memory
  }
  for (int f = 4; f <= t.lastFrame; ++f)
    EXPECT_FALSE(fs::exists(dir_ / fmt::format("f.{:04d}.png", f))) << f;
}

TEST_F(Job, TheJobsHasherGivesFrameHashAndAdaptiveIsInIt) {
  const table::Table t = compile(script("constant 3 frames"));
  RenderSettings rs = renderSettingsFor(t, 64, 4);
  const FrameHasher hasher(t, rs, Renderer::ray);
  for (int f = t.firstFrame; f <= t.lastFrame; ++f) EXPECT_EQ(hasher(f), frameHash(t, f, rs));
  RenderSettings adaptive = rs;
  adaptive.adaptive = true;
  EXPECT_NE(frameHash(t, 1, adaptive), frameHash(t, 1, rs));
  RenderSettings lower = adaptive;
  lower.adaptiveThreshold = 0.1;
  EXPECT_NE(frameHash(t, 1, adaptive), frameHash(t, 1, lower));
  // One sample a pixel has nothing to refine: the same picture, the same hash.
  RenderSettings one = renderSettingsFor(t, 64, 1), oneAdaptive = one;
  oneAdaptive.adaptive = true;
  EXPECT_EQ(frameHash(t, 1, one), frameHash(t, 1, oneAdaptive));
}

TEST_F(Job, AdaptiveFramesAreTheSameWhateverTheThreadCount) {
  const table::Table t = compile(script("constant 3 frames"));
  JobOptions o = options(t, "one.####.png");
  o.settings.samplesPerAxis = 2;
  o.settings.adaptive = true;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    ASSERT_EQ(runRenderJob(t, o).failure, JobSummary::Failure::none);
  }
  o.pattern = (dir_ / "two.####.png").string();
  {
    tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
    ASSERT_EQ(runRenderJob(t, o).failure, JobSummary::Failure::none);
  }
  for (int f = t.firstFrame; f <= t.lastFrame; ++f) {
    const std::string a = bytes(dir_ / fmt::format("one.{:04d}.png", f));
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, bytes(dir_ / fmt::format("two.{:04d}.png", f))) << f;
  }
}

TEST_F(Job, FramesThatReusePixelsAreTheBytesOfFramesTracedInFull) {
  // The camera stands still and a ball rolls: later frames copy most pixels from earlier
  // ones (runtime/trace/frame_reuse.h), and every file is the one --no-reuse writes.
  const table::Table t = compile(script("constant 3 frames"));
  for (const bool adaptive : {false, true}) {
    JobOptions o = options(t, "reused.####.png");
    o.settings.samplesPerAxis = 2;
    o.settings.adaptive = adaptive;
    o.reuseHorizon = 3;  // some pixels run out and are traced again
    const JobSummary reused = runRenderJob(t, o);
    ASSERT_EQ(reused.failure, JobSummary::Failure::none) << reused.error;
    o.reuse = false;
    o.pattern = (dir_ / "full.####.png").string();
    const JobSummary full = runRenderJob(t, o);
    ASSERT_EQ(full.failure, JobSummary::Failure::none) << full.error;
    EXPECT_EQ(full.reusedPixels, 0u);
    const std::uint64_t pixels = std::uint64_t(reused.rendered) * std::uint64_t(o.settings.width) *
                                 std::uint64_t(o.settings.height);
    EXPECT_GT(reused.reusedPixels, pixels / 2);
    EXPECT_LT(reused.rays, full.rays / 2);
    for (int f = t.firstFrame; f <= t.lastFrame; ++f) {
      const std::string a = bytes(dir_ / fmt::format("reused.{:04d}.png", f));
      EXPECT_FALSE(a.empty());
      EXPECT_EQ(a, bytes(dir_ / fmt::format("full.{:04d}.png", f)))
          << f << " adaptive " << adaptive;
    }
  }
}

TEST_F(Job, AMovingCameraReusesNothing) {
  std::string text = script("constant 3 frames");
  text.replace(text.find("tilt -10deg"), 11, "tilt -10deg; heading 0deg -> 20deg frames 1..9");
  const table::Table t = compile(text);
  JobOptions o = options(t);
  const JobSummary s = runRenderJob(t, o);
  ASSERT_EQ(s.failure, JobSummary::Failure::none) << s.error;
  EXPECT_GT(s.rendered, 2);
  EXPECT_EQ(s.reusedPixels, 0u);
}

TEST_F(Job, AFrameWhoseSceneFailsIsReportedAsItselfNotByTheFramesBefore) {
  // Reuse looks ahead at the scenes of later frames: frame 7's broken scene (its camera
  // row gone) must fail frame 7, after frames 1-6 are written, not the frame looking.
  table::Table t = compile(script("constant 3 frames"));
  int camera = 0;
  for (const auto& obj : t.objects)
    if (obj.name == "c") camera = obj.code;
  ASSERT_NE(camera, 0);
  std::erase_if(t.rows, [&](const table::Row& r) { return r.frame == 7 && r.object == camera; });
  JobOptions o = options(t);
  const JobSummary s = runRenderJob(t, o);
  EXPECT_EQ(s.failure, JobSummary::Failure::scene);
  EXPECT_EQ(s.rendered, 6);
  EXPECT_NE(s.error.find("frame 7"), std::string::npos) << s.error;
}

TEST_F(Job, ATextureIsReadOncePerJob) {
  // Frames that copy pixels keep the texture they were traced with, so every frame of a
  // job must see the same one (runtime/trace/trace_resources.h): a texture file rewritten
  // after the first frame is written changes none of the job's frames.
  const fs::path texture = dir_ / "skin.png";
  const auto paint = [&](float r, float b) {
    Image img = makeImage(4, 4);
    for (std::size_t k = 0; k < img.rgb.size(); k += 3) {
      img.rgb[k] = r;
      img.rgb[k + 2] = b;
    }
    const ImageIoResult written = writeImage(texture, img);
    ASSERT_TRUE(written.ok) << written.error;
  };
  std::string text = script("constant 3 frames");
  const std::string grey = "material grey { color (0.6, 0.6, 0.6) }";
  text.replace(text.find(grey), grey.size(),
               fmt::format("material grey {{ texture \"{}\" }}", texture.string()));
  const table::Table t = compile(text);
  for (const bool reuse : {true, false}) {
    paint(0.9f, 0.1f);
    JobOptions o = options(t, "first.####.png");
    o.reuse = reuse;
    const JobSummary first = runRenderJob(t, o);
    ASSERT_EQ(first.failure, JobSummary::Failure::none) << first.error;
    o.pattern = (dir_ / "rewritten.####.png").string();
    const JobSummary s = runRenderJob(t, o, [&](const FrameReport& r, size_t) {
      if (r.frame == t.firstFrame) paint(0.1f, 0.9f);
    });
    ASSERT_EQ(s.failure, JobSummary::Failure::none) << s.error;
    for (int f = t.firstFrame; f <= t.lastFrame; ++f)
      EXPECT_EQ(bytes(dir_ / fmt::format("rewritten.{:04d}.png", f)),
                bytes(dir_ / fmt::format("first.{:04d}.png", f)))
          << "frame " << f << (reuse ? "" : ", --no-reuse");
    // The next job reads the rewritten texture.
    o.pattern = (dir_ / "next.####.png").string();
    ASSERT_EQ(runRenderJob(t, o).failure, JobSummary::Failure::none);
    const std::string last = fmt::format("{:04d}.png", t.lastFrame);
    EXPECT_NE(bytes(dir_ / ("next." + last)), bytes(dir_ / ("first." + last)));
  }
}

}  // namespace
}  // namespace ctl::runtime
