#include "runtime/image/frame_pattern.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace ctl::runtime {
namespace {

TEST(FramePattern, TheLastRunOfHashesIsTheFrameNumber) {
  EXPECT_EQ(framePath("out/frame.####.png", 7), "out/frame.0007.png");
  EXPECT_EQ(framePath("out/frame.##.png", 1234), "out/frame.1234.png");
  EXPECT_EQ(framePath("a#/f.###.png", -3), "a#/f.-03.png");
  EXPECT_EQ(framePath("plain.png", 3), "plain.png");
  EXPECT_TRUE(hasFrameField("x.#.png"));
  EXPECT_FALSE(hasFrameField("x.png"));
}

TEST(FramePattern, APrintfFieldIsTheSameAsHashes) {
  EXPECT_EQ(framePath("out/frame.%04d.png", 7), "out/frame.0007.png");
  EXPECT_EQ(framePath("out/frame.%04d.png", 7), framePath("out/frame.####.png", 7));
  EXPECT_EQ(framePath("f.%d.png", 42), "f.42.png");
  EXPECT_EQ(framePath("f.%02d.png", 1234), "f.1234.png");
  EXPECT_EQ(framePath("f.%03d.png", -3), "f.-03.png");
  EXPECT_EQ(framePath("a%04d/f.####.png", 5), "a%04d/f.0005.png");  // the later field counts
  EXPECT_EQ(framePath("a##/f.%02d.png", 5), "a##/f.05.png");
  EXPECT_TRUE(hasFrameField("x.%04d.png"));
  EXPECT_TRUE(hasFrameField("x.%d.png"));
  EXPECT_FALSE(hasFrameField("x.%4d.png"));  // not zero-padded: not a frame field
  EXPECT_FALSE(hasFrameField("100%.png"));
  EXPECT_FALSE(hasFrameField("x.%s.png"));
}

TEST(FramePattern, ExistingFramesAreFoundAndSorted) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "ctl_frame_pattern_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* name : {"f.0003.png", "f.0001.png", "f.0010.png", "f.001.png", "f.0002.jpg",
                           "g.0004.png", "f.00x1.png"})
    std::ofstream(dir / name) << "x";
  EXPECT_EQ(existingFrames((dir / "f.####.png").string()), (std::vector<int>{1, 3, 10}));
  EXPECT_EQ(existingFrames((dir / "f.%04d.png").string()), (std::vector<int>{1, 3, 10}));
  EXPECT_TRUE(existingFrames((dir / "none.####.png").string()).empty());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ctl::runtime
