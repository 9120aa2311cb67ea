#include "live/file_watch.h"

#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include "tests/support/test_folder.h"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// A folder of the test's own holding a.ctl, and a watch on that one file.
class FileWatch : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ofstream(script_) << "scene";
    ASSERT_TRUE(watch_.ok()) << watch_.error();
    watch_.watch({script_});
  }
  // A save as editors make it: a new file beside it, renamed over it.
  void saveByRename(const std::string& text) {
    std::ofstream(dir() / ".a.ctl.swp") << text;
    fs::rename(dir() / ".a.ctl.swp", script_);
  }
  const fs::path& dir() const { return folder_.path(); }

  ctl::test_support::TestFolder folder_{"ctl-watch"};
  fs::path script_ = dir() / "a.ctl";
  ctl::live::FileWatch watch_;
};

// The waits are generous: a change is seen long before; none is a timing assertion.
TEST_F(FileWatch, SeesAWriteOfAWatchedFile) {
  std::ofstream(script_) << "scene 2";
  EXPECT_TRUE(watch_.wait(10s));
}

TEST_F(FileWatch, SeesAnEditorsRenameOverTheFile) {
  saveByRename("scene 2");
  EXPECT_TRUE(watch_.wait(10s));
  // And the next save too: the folder is watched, not the replaced inode.
  saveByRename("scene 3");
  EXPECT_TRUE(watch_.wait(10s));
}

TEST_F(FileWatch, IgnoresOtherFilesInTheFolder) {
  std::ofstream(dir() / "frame.0001.png") << "png";
  EXPECT_FALSE(watch_.wait(200ms));
}

TEST_F(FileWatch, InterruptWakesAWait) {
  std::thread t([&] { watch_.interrupt(); });
  EXPECT_FALSE(watch_.wait(std::chrono::hours(1)));  // returns at once, unchanged
  t.join();
}

}  // namespace
