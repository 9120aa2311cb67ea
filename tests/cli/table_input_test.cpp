// A hand-edited or corrupted table is refused with `FILE:LINE: error: …` and exit 1 by
// every command that reads one (issue 17), never rendered, looped over or divided by: each
// case is a line of the table `ctl compile` writes for tests/render/roll.ctl, changed.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "tests/support/ctl_run.h"

namespace fs = std::filesystem;

namespace {

using ctl::test_support::CtlOutcome;

class TableInput : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           fmt::format("ctl-table-input-{}-{}", ::getpid(),
                       testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const CtlOutcome r = ctl(fmt::format("compile '{}/roll.ctl' -o good.table", CTL_RENDER_DIR));
    ASSERT_EQ(r.status, 0) << r.out;
    std::ifstream in(dir_ / "good.table");
    good_.assign(std::istreambuf_iterator<char>(in), {});
    ASSERT_NE(good_.find("\nfield 36:50\n"), std::string::npos);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  CtlOutcome ctl(const std::string& args) {
    return ctl::test_support::runCtl(dir_, CTL_BINARY, args);
  }
  // The good table with its line starting `key ` replaced by `line`, as bad.table.
  void writeBad(const std::string& key, const std::string& line) {
    std::string t = good_;
    const size_t at = t.find("\n" + key + " ");
    ASSERT_NE(at, std::string::npos) << key;
    t.replace(at + 1, t.find('\n', at + 1) - at - 1, line);
    std::ofstream(dir_ / "bad.table", std::ios::binary) << t;
  }
  // `ctl ARGS` refuses bad.table with an error at its line of `key`, naming `what`, and
  // writes no frame.
  void refused(const std::string& args, const std::string& what) {
    const CtlOutcome r = ctl(args);
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_TRUE(std::regex_search(r.out, std::regex("bad\\.table:[1-9][0-9]*: error: "))) << r.out;
    EXPECT_NE(r.out.find(what), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << args;
  }
  fs::path dir_;
  std::string good_;
};

// UBSan found `ctl info` dividing by a field of 0 to get the image height.
TEST_F(TableInput, FieldOfZeroIsRefusedNotDividedBy) {
  writeBad("field", "field 0:0");
  refused("info bad.table", "a field ratio is two whole numbers from 1 to 1000, not 0:0");
  writeBad("field", "field -36:50");
  refused("render bad.table -o out/f.####.png", "not -36:50");
}

// `frames 1 2147483647` made `ctl render` loop over frames until allocation failed.
TEST_F(TableInput, FramesPastTheScriptLimitAreRefused) {
  writeBad("frames", "frames 1 2147483647");
  refused("render bad.table -o out/f.####.png", "frame 2147483647 is not from 0 to 10000000");
  writeBad("frames", "frames 40 1");
  refused("render bad.table -o out/f.####.png",
          "the scene ends (frame 1) before it starts (frame 40)");
}

TEST_F(TableInput, WidthOutsideTheScriptsRangeIsRefused) {
  writeBad("width", "width 0");
  refused("render bad.table -o out/f.####.png", "image width 0 is not from 8 to 16384");
  writeBad("width", "width -320");
  refused("info bad.table", "image width -320");
}

// A sample count of 2147483647 or a trace depth of 10000 hung or overflowed the tracer.
TEST_F(TableInput, SamplesAndDepthPastTheScriptLimitAreRefused) {
  writeBad("render", "render ray 2147483647 4 \"out/f.####.png\"");
  refused("render bad.table -o out/f.####.png",
          "samples per pixel 2147483647 is not from 1 to 1024");
  writeBad("render", "render ray 1 10000 \"out/f.####.png\"");
  refused("render bad.table -o out/f.####.png", "ray depth 10000 is not from 1 to 64");
}

// Rows out of order rendered a frame without an object (rowsAt binary-searches), exit 0.
TEST_F(TableInput, RowsOutOfOrderAreRefused) {
  std::string t = good_;
  const size_t columns = t.find("\ncolumns ");
  const size_t first = t.find('\n', columns + 1) + 1;  // the first row
  const size_t second = t.find('\n', first) + 1;
  std::string row = t.substr(first, second - first);
  t.erase(first, second - first);
  t += row;  // frame 1's first row after the last frame's
  std::ofstream(dir_ / "bad.table", std::ios::binary) << t;
  refused("render bad.table -o out/f.####.png", "is out of order");
}

}  // namespace
