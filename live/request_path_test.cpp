#include "live/request_path.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

namespace {

using ctl::live::Route;
using ctl::live::routeOf;
namespace fs = std::filesystem;

TEST(PreviewRoutes, TheFixedNamesAndFrames) {
  EXPECT_EQ(routeOf("/")->kind, Route::Kind::page);
  EXPECT_EQ(routeOf("/app.js")->kind, Route::Kind::script);
  EXPECT_EQ(routeOf("/events")->kind, Route::Kind::events);
  EXPECT_EQ(routeOf("/plan.png")->kind, Route::Kind::plan);
  auto f = routeOf("/frame/42");
  ASSERT_TRUE(f);
  EXPECT_EQ(f->kind, Route::Kind::frame);
  EXPECT_EQ(f->frame, 42);
  EXPECT_EQ(routeOf("/frame/007")->frame, 7);
}

TEST(PreviewRoutes, AnythingElseIsNotFound) {
  for (const char* p :
       {"/../../etc/passwd", "/frame/../../etc/passwd", "/frame/%2e%2e/%2e%2e/etc/passwd",
        "/frame/..%2F..%2Fetc%2Fpasswd", "/frame/", "/frame/-1", "/frame/1.5", "/frame/12abc",
        "/frame/1234567890", "/frame/1/", "//etc/passwd", "/app.js/..", "/state?x", "",
        "/etc/passwd", "/index.html/../../etc/passwd", "/frame/ 1", "/frame/+1"})
    EXPECT_FALSE(routeOf(p)) << p;
}

TEST(PreviewRoutes, FilesOutsideTheFolderAreRefused) {
  const fs::path dir = fs::temp_directory_path() / ("ctl-route-" + std::to_string(::getpid()));
  fs::create_directories(dir / "out");
  std::ofstream(dir / "out" / "frame.0001.png") << "x";
  std::ofstream(dir / "secret") << "x";
  fs::create_symlink(dir / "secret", dir / "out" / "link.png");
  EXPECT_TRUE(ctl::live::insideFolder(dir / "out", dir / "out" / "frame.0001.png"));
  EXPECT_TRUE(ctl::live::insideFolder(dir / "out", dir / "out" / "frame.0002.png"));  // not yet
  EXPECT_FALSE(ctl::live::insideFolder(dir / "out", dir / "out" / ".." / "secret"));
  EXPECT_FALSE(ctl::live::insideFolder(dir / "out", dir / "out" / "link.png"));  // leads out
  EXPECT_FALSE(ctl::live::insideFolder(dir / "out", "/etc/passwd"));
  EXPECT_FALSE(ctl::live::insideFolder(dir / "out", dir / "out"));
  EXPECT_FALSE(ctl::live::insideFolder(dir / "out", dir / "outside.png"));
  fs::remove_all(dir);
}

}  // namespace
