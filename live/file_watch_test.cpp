#include "live/file_watch.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <thread>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

struct Folder {
  fs::path dir =
      fs::temp_directory_path() / ("ctl-watch-" + std::to_string(::getpid()) + "-" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  Folder() { fs::create_directories(dir); }
  ~Folder() { fs::remove_all(dir); }
};

// The waits are generous: a change is seen long before; none is a timing assertion.
TEST(FileWatch, SeesAWriteOfAWatchedFile) {
  Folder f;
  std::ofstream(f.dir / "a.ctl") << "scene";
  ctl::live::FileWatch w;
  ASSERT_TRUE(w.ok()) << w.error();
  w.watch({f.dir / "a.ctl"});
  std::ofstream(f.dir / "a.ctl") << "scene 2";
  EXPECT_TRUE(w.wait(10s));
}

TEST(FileWatch, SeesAnEditorsRenameOverTheFile) {
  Folder f;
  std::ofstream(f.dir / "a.ctl") << "scene";
  ctl::live::FileWatch w;
  w.watch({f.dir / "a.ctl"});
  std::ofstream(f.dir / ".a.ctl.swp") << "scene 2";
  fs::rename(f.dir / ".a.ctl.swp", f.dir / "a.ctl");
  EXPECT_TRUE(w.wait(10s));
  // And the next save too: the folder is watched, not the replaced inode.
  std::ofstream(f.dir / ".a.ctl.swp") << "scene 3";
  fs::rename(f.dir / ".a.ctl.swp", f.dir / "a.ctl");
  EXPECT_TRUE(w.wait(10s));
}

TEST(FileWatch, IgnoresOtherFilesInTheFolder) {
  Folder f;
  std::ofstream(f.dir / "a.ctl") << "scene";
  ctl::live::FileWatch w;
  w.watch({f.dir / "a.ctl"});
  std::ofstream(f.dir / "frame.0001.png") << "png";
  EXPECT_FALSE(w.wait(200ms));
}

TEST(FileWatch, InterruptWakesAWait) {
  Folder f;
  ctl::live::FileWatch w;
  w.watch({f.dir / "a.ctl"});
  std::thread t([&] { w.interrupt(); });
  EXPECT_FALSE(w.wait(std::chrono::hours(1)));  // returns at once, unchanged
  t.join();
}

}  // namespace
