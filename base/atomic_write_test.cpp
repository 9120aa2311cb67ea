// The atomic writer against every kind of thing an output path can name (base/atomic_write.h):
// nothing, a file, a symlink, a directory, a device node, a FIFO; and against the failures
// that must leave the previous file as it was: a read-only folder and a full disk. Each
// checks the bytes of what was there before.
//
// Running as root, permissions do not stop a write, so the read-only folder and the full
// disk are small tmpfs mounts of the test's own (tests/support/scratch_mount.h), remounted
// read-only or filled. Without root the read-only folder is a chmod 0555 folder and the
// full disk a file-size limit (RLIMIT_FSIZE: the write fails with EFBIG, as a full disk
// fails it with ENOSPC); the device node, which only root can make, is skipped.
#include "base/atomic_write.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <csignal>
#include <fstream>
#include <thread>

#include "base/file_read.h"
#include "tests/support/scratch_mount.h"
#include "tests/support/test_folder.h"

namespace ctl::base {
namespace {

namespace fs = std::filesystem;

class AtomicWrite : public testing::Test {
 protected:
  static std::string contents(const fs::path& p) {
    std::string error;
    return readFile(p, error).value_or("<unreadable: " + error + ">");
  }
  // The names in a folder, sorted: a temporary left behind shows here.
  static std::vector<std::string> names(const fs::path& d) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(d)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
  ctl::test_support::TestFolder folder_{"ctl-atomic"};
  const fs::path dir_ = folder_.path();
};

TEST_F(AtomicWrite, WritesANewFileAndLeavesNoTemporary) {
  const fs::path p = dir_ / "out.table";
  ASSERT_TRUE(writeFileAtomic(p, std::string("a\0b", 3)));
  EXPECT_EQ(contents(p), std::string("a\0b", 3));
  EXPECT_EQ(names(dir_), std::vector<std::string>{"out.table"});
}

TEST_F(AtomicWrite, ReplacesAFileAndKeepsItsPermissions) {
  const fs::path p = dir_ / "out.table";
  ASSERT_TRUE(writeFileAtomic(p, "old"));
  fs::permissions(p, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  ASSERT_TRUE(writeFileAtomic(p, "new"));
  EXPECT_EQ(contents(p), "new");
  EXPECT_EQ(fs::status(p).permissions(),
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  EXPECT_EQ(names(dir_), std::vector<std::string>{"out.table"});
}

TEST_F(AtomicWrite, WritesThroughASymlinkToItsTarget) {
  fs::create_directories(dir_ / "real");
  std::ofstream(dir_ / "real/frame.png") << "old";
  fs::create_symlink("real/frame.png", dir_ / "link.png");
  ASSERT_TRUE(writeFileAtomic(dir_ / "link.png", "new"));
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.png"));
  EXPECT_EQ(fs::read_symlink(dir_ / "link.png"), "real/frame.png");
  EXPECT_EQ(contents(dir_ / "real/frame.png"), "new");
  EXPECT_EQ(names(dir_ / "real"), std::vector<std::string>{"frame.png"});
  EXPECT_EQ(names(dir_), (std::vector<std::string>{"link.png", "real"}));
}

TEST_F(AtomicWrite, ADanglingSymlinkCreatesItsTarget) {
  fs::create_symlink("made.txt", dir_ / "link.txt");
  ASSERT_TRUE(writeFileAtomic(dir_ / "link.txt", "made"));
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.txt"));
  EXPECT_EQ(contents(dir_ / "made.txt"), "made");
}

TEST_F(AtomicWrite, RefusesADirectory) {
  fs::create_directories(dir_ / "out");
  std::ofstream(dir_ / "out/keep") << "kept";
  const WriteResult r = writeFileAtomic(dir_ / "out", "x");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, fmt::format("cannot write '{}': it is a directory", (dir_ / "out").string()));
  EXPECT_TRUE(fs::is_directory(dir_ / "out"));
  EXPECT_EQ(contents(dir_ / "out/keep"), "kept");
  EXPECT_EQ(names(dir_), std::vector<std::string>{"out"});
}

TEST_F(AtomicWrite, WritesToACharacterDeviceWithoutReplacingIt) {
  // A node of the test's own with /dev/null's numbers (1, 3): `ctl compile -o /dev/null`
  // run as root once replaced the device with a regular file.
  const fs::path node = dir_ / "null";
  if (::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0)
    GTEST_SKIP() << "cannot make a device node (needs root): " << std::strerror(errno);
  const WriteResult r = writeFileAtomic(node, "discarded");
  if (!r && r.error.find("Permission denied") != std::string::npos)
    GTEST_SKIP() << "device nodes cannot be opened here (a nodev mount): " << r.error;
  ASSERT_TRUE(r) << r.error;
  struct stat st {};
  ASSERT_EQ(::lstat(node.c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_EQ(st.st_rdev, makedev(1, 3));
  EXPECT_EQ(names(dir_), std::vector<std::string>{"null"});
}

TEST_F(AtomicWrite, WritesIntoAFifoForItsReader) {
  const fs::path fifo = dir_ / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0) << std::strerror(errno);
  std::string got;
  std::thread reader([&] {
    std::ifstream in(fifo, std::ios::binary);
    got.assign(std::istreambuf_iterator<char>(in), {});
  });
  const WriteResult r = writeFileAtomic(fifo, "through the pipe");
  reader.join();
  ASSERT_TRUE(r) << r.error;
  EXPECT_EQ(got, "through the pipe");
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_EQ(names(dir_), std::vector<std::string>{"pipe"});
}

TEST_F(AtomicWrite, AReadOnlyFolderKeepsThePreviousFileAndNamesTheUsersPath) {
  const fs::path ro = dir_ / "ro";
  test_support::ScratchMount mount(ro, 64 * 1024);
  ASSERT_TRUE(writeFileAtomic(ro / "f.0001.png", "the good frame"));
  std::string reason;
  if (mount.mounted()) {
    ASSERT_TRUE(mount.makeReadOnly());
    reason = "Read-only file system";
  } else if (::geteuid() != 0) {
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
    reason = "Permission denied";
  } else {
    GTEST_SKIP() << "root without a read-only mount to test with: " << mount.why();
  }
  const WriteResult r = writeFileAtomic(ro / "f.0001.png", "a new frame");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, fmt::format("cannot write '{}': {}", (ro / "f.0001.png").string(), reason));
  EXPECT_EQ(contents(ro / "f.0001.png"), "the good frame");
  EXPECT_EQ(names(ro), std::vector<std::string>{"f.0001.png"});
}

TEST_F(AtomicWrite, AFullDiskKeepsThePreviousFileAndSaysSo) {
  const fs::path disk = dir_ / "disk";
  test_support::ScratchMount mount(disk, 64 * 1024);
  const std::string good(8192, 'g'), next(8192, 'n');
  ASSERT_TRUE(writeFileAtomic(disk / "f.0001.png", good));
  WriteResult r;
  if (mount.mounted()) {
    ASSERT_TRUE(mount.fill());
    r = writeFileAtomic(disk / "f.0001.png", next);
    EXPECT_EQ(r.error, fmt::format("cannot write '{}': No space left on device; the previous "
                                   "file is unchanged",
                                   (disk / "f.0001.png").string()));
    EXPECT_EQ(names(disk), (std::vector<std::string>{".filler", "f.0001.png"}));
  } else {
    // The stand-in: a file-size limit below the new file's size fails its write.
    std::cout << "no tmpfs mount (" << mount.why() << "): RLIMIT_FSIZE stands in\n";
    struct rlimit old {};
    ::getrlimit(RLIMIT_FSIZE, &old);
    auto previous = std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit small = old;
    small.rlim_cur = 4096;
    ::setrlimit(RLIMIT_FSIZE, &small);
    r = writeFileAtomic(disk / "f.0001.png", next);
    ::setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, previous);
    EXPECT_NE(r.error.find("File too large"), std::string::npos) << r.error;
    EXPECT_EQ(names(disk), std::vector<std::string>{"f.0001.png"});
  }
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error.find(".tmp-"), std::string::npos) << r.error;
  EXPECT_EQ(contents(disk / "f.0001.png"), good);
}

TEST_F(AtomicWrite, AFileAtATemporarysNameIsNeverOpened) {
  // Temporaries are .STEM.tmp-PID-RANDOM.EXT, made with O_EXCL: symlinks planted at the
  // old predictable names (PATH.ctl-tmp, .NAME.tmp-PID…) are left alone, and so is the file
  // they point at.
  std::ofstream(dir_ / "victim") << "precious";
  for (const std::string& planted :
       {std::string("out.svg.ctl-tmp"), fmt::format(".out.tmp-{}.svg", ::getpid()),
        fmt::format(".out.tmp-{}-0.svg", ::getpid())})
    fs::create_symlink("victim", dir_ / planted);
  ASSERT_TRUE(writeFileAtomic(dir_ / "out.svg", "<svg/>"));
  EXPECT_EQ(contents(dir_ / "victim"), "precious");
  EXPECT_EQ(contents(dir_ / "out.svg"), "<svg/>");
  EXPECT_EQ(names(dir_).size(), 5u);
}

TEST_F(AtomicWrite, AnUncommittedFileLeavesTheTargetAsItWas) {
  std::ofstream(dir_ / "keep.txt") << "before";
  {
    AtomicFile f(dir_ / "keep.txt");
    ASSERT_TRUE(f.open());
    ASSERT_TRUE(f.write("half of it"));
  }  // destroyed without commit(): a failure elsewhere in the writer
  EXPECT_EQ(contents(dir_ / "keep.txt"), "before");
  EXPECT_EQ(names(dir_), std::vector<std::string>{"keep.txt"});
}

TEST_F(AtomicWrite, AFolderThatDoesNotExistIsTheWritesError) {
  const WriteResult r = writeFileAtomic(dir_ / "no/such/f.png", "x");
  EXPECT_EQ(r.error, fmt::format("cannot write '{}': No such file or directory",
                                 (dir_ / "no/such/f.png").string()));
}

TEST_F(AtomicWrite, StaleTemporariesOfGoneProcessesAreRemoved) {
  std::ofstream(dir_ / ".f.0004.tmp-999999999-1.png") << "partial";
  const std::string mine = fmt::format(".f.0004.tmp-{}-2.png", ::getpid());
  std::ofstream(dir_ / mine) << "being written";
  std::ofstream(dir_ / ".g.0004.tmp-999999999-1.png") << "another file's";
  removeStaleTemporaries(dir_ / "f.0004.png");
  EXPECT_EQ(names(dir_), (std::vector<std::string>{mine, ".g.0004.tmp-999999999-1.png"}));
}

}  // namespace
}  // namespace ctl::base
