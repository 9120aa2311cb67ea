#include "runtime/output/video.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>

#include "runtime/image/raster.h"

namespace ctl::runtime {
namespace {

namespace fs = std::filesystem;

TEST(Video, EveryFrameGetsItsSlotsAndMissingFramesHoldThePreviousOne) {
  PlaybackSettings s;
  EXPECT_EQ(playbackOrder(1, 4, {1, 2, 3, 4}, s), (std::vector<int>{1, 2, 3, 4}));
  // Rendered on twos (odd frames only): each picture fills two slots, in time.
  EXPECT_EQ(playbackOrder(1, 6, {1, 3, 5}, s), (std::vector<int>{1, 1, 3, 3, 5, 5}));
  // A pencil test of every 4th frame, starting late: the first picture fills the start.
  EXPECT_EQ(playbackOrder(1, 6, {2, 6}, s), (std::vector<int>{2, 2, 2, 2, 2, 6}));
  s.each = 2;  // double framing
  EXPECT_EQ(playbackOrder(1, 2, {1, 2}, s), (std::vector<int>{1, 1, 2, 2}));
  s.each = 1;
  s.holds[2] = 3;
  s.holds[3] = 0;  // a hold of 0 drops the frame
  EXPECT_EQ(playbackOrder(1, 4, {1, 2, 3, 4}, s), (std::vector<int>{1, 2, 2, 2, 4}));
  s.holds.clear();
  s.reverse = true;
  EXPECT_EQ(playbackOrder(1, 3, {1, 2, 3}, s), (std::vector<int>{3, 2, 1}));
  EXPECT_TRUE(playbackOrder(1, 3, {}, s).empty());
}

std::string bytesOf(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Video, AnimatedGifHasOneSubimagePerSlotAtTheRate) {
  const fs::path dir = fs::temp_directory_path() / "ctl_video_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  Image a = makeImage(12, 8), b = makeImage(12, 8);
  fillImage(a, {1, 0, 0});
  fillImage(b, {0, 0, 1});
  const std::vector<const Image*> slots = {&a, &b, &b};
  const fs::path once = dir / "once.gif", loop = dir / "loop.gif";
  ASSERT_TRUE(writeGif(once.string(), slots, 25, false));
  ASSERT_TRUE(writeGif(loop.string(), slots, 25, true));
  EXPECT_EQ(bytesOf(once).find("NETSCAPE2.0"), std::string::npos) << "plays once";
  EXPECT_NE(bytesOf(loop).find("NETSCAPE2.0"), std::string::npos) << "loops";
  for (const fs::path& p : {once, loop}) {
    auto in = OIIO::ImageInput::open(p.string());
    ASSERT_TRUE(in) << OIIO::geterror();
    int n = 0;
    while (in->seek_subimage(n, 0)) ++n;
    EXPECT_EQ(n, 3);
    in->seek_subimage(0, 0);
    EXPECT_NEAR(in->spec().get_float_attribute("FramesPerSecond", 0), 25.0f, 1e-3);
    std::vector<unsigned char> px(size_t(in->spec().image_pixels()) * in->spec().nchannels);
    ASSERT_TRUE(in->read_image(1, 0, 0, -1, OIIO::TypeDesc::UINT8, px.data()));
    EXPECT_GT(px[2], 200);  // the second picture is blue
    EXPECT_LT(px[0], 50);
  }
  // Rates that are not whole hundredths of a second say so.
  const VideoResult r = writeGif((dir / "r.gif").string(), slots, 30, false);
  ASSERT_TRUE(r);
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("33.3"), std::string::npos);
  EXPECT_FALSE(writeGif((dir / "none.gif").string(), {}, 25, false));
  fs::remove_all(dir);
}

TEST(Video, Mp4NeedsFfmpegAndFeedsItRawFrames) {
  const fs::path dir = fs::temp_directory_path() / "ctl_video_mp4_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  Image a = makeImage(5, 3);
  const std::vector<const Image*> slots = {&a, &a};
  const VideoResult missing =
      writeMp4((dir / "x.mp4").string(), slots, 25, "ctl-no-such-ffmpeg-program");
  EXPECT_FALSE(missing);
  EXPECT_NE(missing.error.find("needs ffmpeg"), std::string::npos);
  // A stand-in ffmpeg that stores what it is fed under the last argument.
  const fs::path fake = dir / "fake-ffmpeg";
  std::ofstream(fake) << "#!/bin/sh\nfor last; do :; done\ncat > \"$last\"\n";
  fs::permissions(fake, fs::perms::owner_all);
  const fs::path out = dir / "x.mp4";
  ASSERT_TRUE(writeMp4(out.string(), slots, 25, fake.string()));
  EXPECT_EQ(fs::file_size(out), 2u * 5 * 3 * 3);
  const fs::path failing = dir / "failing-ffmpeg";
  std::ofstream(failing) << "#!/bin/sh\nexit 3\n";
  fs::permissions(failing, fs::perms::owner_all);
  const VideoResult bad = writeMp4((dir / "y.mp4").string(), slots, 25, failing.string());
  EXPECT_FALSE(bad);
  EXPECT_FALSE(fs::exists(dir / "y.mp4"));
  fs::remove_all(dir);
}

// Issue 17: an empty PATH entry (a leading, trailing or doubled ':') meant the current
// folder, so an `ffmpeg` planted beside someone else's script was run.
TEST(Video, FindProgramIgnoresEmptyAndRelativePathEntries) {
  const fs::path dir = fs::temp_directory_path() / "ctl_video_path_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "bin");
  for (const fs::path& p : {dir / "ctl-planted", dir / "bin" / "ctl-planted"}) {
    std::ofstream(p) << "#!/bin/sh\n";
    fs::permissions(p, fs::perms::owner_all);
  }
  const fs::path cwd = fs::current_path();
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  fs::current_path(dir);
  for (const char* path :
       {":/nonexistent", "/nonexistent:", "/nonexistent::/nonexistent", "", ".", "bin"}) {
    ::setenv("PATH", path, 1);
    EXPECT_EQ(findProgram("ctl-planted"), std::nullopt) << "PATH=" << path;
  }
  ::setenv("PATH", (":" + (dir / "bin").string()).c_str(), 1);
  EXPECT_EQ(findProgram("ctl-planted"), (dir / "bin" / "ctl-planted").string());
  fs::current_path(cwd);
  ::setenv("PATH", saved.c_str(), 1);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ctl::runtime
