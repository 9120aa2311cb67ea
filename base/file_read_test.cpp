// Reading input files (base/file_read.h): a regular file whole; anything else — a directory,
// /dev/zero, a FIFO with no writer — refused at once with the path and what it is.
#include "base/file_read.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>

namespace ctl::base {
namespace {

namespace fs = std::filesystem;

class FileRead : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           fmt::format("ctl-read-{}-{}", ::getpid(),
                       testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(FileRead, ReadsAFileWhole) {
  std::string big(200000, 'x');
  big[7] = '\0';
  std::ofstream(dir_ / "f", std::ios::binary) << big;
  std::string error;
  EXPECT_EQ(readFile(dir_ / "f", error), big);
  EXPECT_EQ(notReadableFile(dir_ / "f"), std::nullopt);
}

TEST_F(FileRead, AMissingFileGivesTheOsReason) {
  std::string error;
  EXPECT_FALSE(readFile(dir_ / "absent.ctl", error));
  EXPECT_EQ(error, fmt::format("cannot read '{}': No such file or directory",
                               (dir_ / "absent.ctl").string()));
}

TEST_F(FileRead, ADirectoryIsRefused) {
  std::string error;
  EXPECT_FALSE(readFile(dir_, error));
  EXPECT_EQ(error, fmt::format("cannot read '{}': it is a directory, not a file", dir_.string()));
  EXPECT_EQ(fileTypeName(dir_), "a directory");
}

TEST_F(FileRead, ADeviceIsRefusedInsteadOfReadWithoutBound) {
  std::string error;
  EXPECT_FALSE(readFile("/dev/zero", error));
  EXPECT_EQ(error, "cannot read '/dev/zero': it is a character device, not a file");
  EXPECT_EQ(notReadableFile("/dev/zero"), error);
}

TEST_F(FileRead, AFifoWithNoWriterIsRefusedWithoutWaiting) {
  const fs::path fifo = dir_ / "script.ctl";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  std::string error;
  EXPECT_FALSE(readFile(fifo, error));
  EXPECT_EQ(error, fmt::format("cannot read '{}': it is a FIFO, not a file", fifo.string()));
}

TEST_F(FileRead, AFileOverTheLimitIsRefused) {
  std::ofstream(dir_ / "f") << "0123456789";
  std::string error;
  EXPECT_TRUE(readFile(dir_ / "f", error, 10));
  EXPECT_FALSE(readFile(dir_ / "f", error, 9));
  EXPECT_EQ(error, fmt::format("cannot read '{}': it is 10 bytes, more than the limit of 9",
                               (dir_ / "f").string()));
}

}  // namespace
}  // namespace ctl::base
