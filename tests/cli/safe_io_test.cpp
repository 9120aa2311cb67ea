// Output that never damages anything and inputs that are checked before they are read
// (issues 15 and 17), through the real binary: `-o` naming a device node, a FIFO, a symlink
// or a directory; a read-only folder and a full disk keeping the previous file; symlinks
// planted at the old predictable temporary names; a script, an import or a texture that is
// a directory, a device or a FIFO. Each checks the bytes of what was there before.
//
// As root, permissions do not stop a write: the read-only folder and the full disk are tmpfs
// mounts of the test's own (tests/support/scratch_mount.h); without root the read-only folder
// is chmod 0555 and the full disk is skipped (base/atomic_write_test.cpp has a stand-in).
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "base/file_read.h"
#include "tests/support/ctl_run.h"
#include "tests/support/scratch_mount.h"
#include "tests/support/test_folder.h"

namespace fs = std::filesystem;

namespace {

using ctl::test_support::CtlOutcome;

class SafeIo : public testing::Test {
 protected:
  CtlOutcome ctl(const std::string& args) {
    return ctl::test_support::runCtl(dir_, CTL_BINARY, args);
  }
  std::string bytes(const fs::path& p) {
    std::string error;
    return ctl::base::readFile(dir_ / p, error).value_or("<" + error + ">");
  }
  // The table `ctl compile` writes for tests/render/roll.ctl.
  std::string rollTable() {
    const CtlOutcome r = ctl(fmt::format("compile {} -o -", roll()));
    EXPECT_EQ(r.status, 0) << r.out;
    return r.out;
  }
  static std::string roll() { return fmt::format("'{}/roll.ctl'", CTL_RENDER_DIR); }
  ctl::test_support::TestFolder folder_{"ctl-safe-io"};
  const fs::path dir_ = folder_.path();
};

TEST_F(SafeIo, ACharacterDeviceIsWrittenNotReplaced) {
  // `ctl compile x.ctl -o /dev/null` as root replaced /dev/null with a regular file. The
  // test's own node with /dev/null's numbers stands for it.
  if (::mknod((dir_ / "null").c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0)
    GTEST_SKIP() << "cannot make a device node (needs root): " << std::strerror(errno);
  const CtlOutcome r = ctl(fmt::format("compile {} -o null", roll()));
  EXPECT_EQ(r.status, 0) << r.out;
  struct stat st {};
  ASSERT_EQ(::lstat((dir_ / "null").c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_EQ(st.st_rdev, makedev(1, 3));
}

TEST_F(SafeIo, AFifoGetsTheOutputAndItsReaderDoesNotHang) {
  ASSERT_EQ(::mkfifo((dir_ / "pipe").c_str(), 0644), 0);
  std::string got;
  std::thread reader([&] {
    std::ifstream in(dir_ / "pipe", std::ios::binary);
    got.assign(std::istreambuf_iterator<char>(in), {});
  });
  const CtlOutcome r = ctl(fmt::format("compile {} -o pipe", roll()));
  reader.join();
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(got, rollTable());
  EXPECT_EQ(ctl::base::fileTypeName(dir_ / "pipe"), "a FIFO");
}

TEST_F(SafeIo, ASymlinkIsWrittenThroughToItsTarget) {
  fs::create_directories(dir_ / "tables");
  std::ofstream(dir_ / "tables/roll.table") << "old";
  fs::create_symlink("tables/roll.table", dir_ / "latest.table");
  const CtlOutcome r = ctl(fmt::format("compile {} -o latest.table", roll()));
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::is_symlink(dir_ / "latest.table"));
  EXPECT_EQ(bytes("tables/roll.table"), rollTable());
}

TEST_F(SafeIo, AFullStandardOutputIsAWriteError) {
  // /dev/full: every write fails with ENOSPC. `ctl compile` to standard output exited 0.
  const CtlOutcome r = ctl(fmt::format("compile {} -o - 2>&1 >/dev/full; exit $?", roll()));
  EXPECT_EQ(r.status, 4) << r.out;
  EXPECT_EQ(r.out,
            "ctl compile: error: cannot write the standard output: No space left on device\n");
  // Named with -o, the device is written directly (and there was no previous file).
  const CtlOutcome named = ctl(fmt::format("compile {} -o /dev/full", roll()));
  EXPECT_EQ(named.status, 4) << named.out;
  EXPECT_EQ(named.out, "ctl compile: error: cannot write '/dev/full': No space left on device\n");
}

TEST_F(SafeIo, ADirectoryIsRefused) {
  fs::create_directories(dir_ / "out.table");
  const CtlOutcome r = ctl(fmt::format("compile {} -o out.table", roll()));
  EXPECT_EQ(r.status, 4) << r.out;
  EXPECT_EQ(r.out, "ctl compile: error: cannot write 'out.table': it is a directory\n");
  EXPECT_TRUE(fs::is_directory(dir_ / "out.table"));
}

TEST_F(SafeIo, AReadOnlyFolderKeepsTheTableAndSaysWhy) {
  ctl::test_support::ScratchMount ro(dir_ / "ro", 64 * 1024);
  std::ofstream(dir_ / "ro/roll.table") << "the previous table";
  std::string reason = "Permission denied";
  if (ro.mounted()) {
    ASSERT_TRUE(ro.makeReadOnly());
    reason = "Read-only file system";
  } else if (::geteuid() == 0) {
    GTEST_SKIP() << ro.why();
  } else {
    fs::permissions(dir_ / "ro", fs::perms::owner_read | fs::perms::owner_exec);
  }
  const CtlOutcome r = ctl(fmt::format("compile {} -o ro/roll.table", roll()));
  EXPECT_EQ(r.status, 4) << r.out;
  EXPECT_EQ(r.out, "ctl compile: error: cannot write 'ro/roll.table': " + reason + "\n");
  EXPECT_EQ(bytes("ro/roll.table"), "the previous table");
}

TEST_F(SafeIo, AFullDiskKeepsTheTableAndSaysSo) {
  ctl::test_support::ScratchMount disk(dir_ / "disk", 64 * 1024);
  if (!disk.mounted()) GTEST_SKIP() << disk.why();
  std::ofstream(dir_ / "disk/roll.table") << "the previous table";
  ASSERT_TRUE(disk.fill());
  const CtlOutcome r = ctl(fmt::format("compile {} -o disk/roll.table", roll()));
  EXPECT_EQ(r.status, 4) << r.out;
  EXPECT_EQ(
      r.out,
      "ctl compile: error: cannot write 'disk/roll.table': No space left on device; the previous "
      "file is unchanged\n");
  EXPECT_EQ(bytes("disk/roll.table"), "the previous table");
}

TEST_F(SafeIo, SymlinksPlantedAtTheOldTemporaryNamesAreNotFollowed) {
  // compile, plot and fmt wrote PATH.ctl-tmp: a symlink there made ctl overwrite its target.
  std::ofstream(dir_ / "victim") << "precious";
  fs::create_symlink("victim", dir_ / "out.table.ctl-tmp");
  fs::create_symlink("victim", dir_ / "out.svg.ctl-tmp");
  fs::create_symlink("victim", dir_ / "messy.ctl.ctl-tmp");
  EXPECT_EQ(ctl(fmt::format("compile {} -o out.table", roll())).status, 0);
  const CtlOutcome plot = ctl(fmt::format("plot {} --object a --param x -o out.svg", roll()));
  EXPECT_EQ(plot.status, 0) << plot.out;
  std::ofstream(dir_ / "messy.ctl") << "scene \"m\" {   end 2 }\n";
  const CtlOutcome fmt = ctl("fmt messy.ctl");
  EXPECT_EQ(fmt.status, 0) << fmt.out;
  EXPECT_EQ(bytes("victim"), "precious");
  EXPECT_EQ(bytes("out.table"), rollTable());
  EXPECT_TRUE(fs::is_symlink(dir_ / "out.table.ctl-tmp"));
  EXPECT_NE(bytes("messy.ctl"), "scene \"m\" {   end 2 }\n");
}

TEST_F(SafeIo, AScriptThatIsNotAFileIsRefused) {
  // A directory as the script once compiled silently to an empty table; /dev/zero read
  // without bound; a FIFO hung.
  fs::create_directories(dir_ / "folder.ctl");
  ASSERT_EQ(::mkfifo((dir_ / "pipe.ctl").c_str(), 0644), 0);
  for (const auto& [file, what] : {std::pair{std::string("folder.ctl"), "a directory"},
                                   {"/dev/zero", "a character device"},
                                   {"pipe.ctl", "a FIFO"}}) {
    for (const char* command : {"check", "compile"}) {
      const CtlOutcome r = ctl(fmt::format("{} {}", command, file));
      EXPECT_EQ(r.status, 3) << command << " " << file << ": " << r.out;
      EXPECT_NE(r.out.find(fmt::format("cannot read '{}': it is {}, not a file", file, what)),
                std::string::npos)
          << r.out;
    }
  }
}

TEST_F(SafeIo, AnImportThatIsNotAFileIsAnError) {
  fs::create_directories(dir_ / "lib.ctl");
  ASSERT_EQ(::mkfifo((dir_ / "pipe.ctl").c_str(), 0644), 0);
  // A .ctl name for the device: any other name is refused before its type is looked at.
  fs::create_symlink("/dev/zero", dir_ / "zero.ctl");
  for (const auto& [file, what] : {std::pair{"lib.ctl", "a directory"},
                                   {"zero.ctl", "a character device"},
                                   {"pipe.ctl", "a FIFO"}}) {
    std::ofstream(dir_ / "main.ctl")
        << fmt::format("import \"{}\"\nscene \"s\" {{ end 2 }}\n", file);
    const CtlOutcome r = ctl("check main.ctl");
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_NE(r.out.find(fmt::format("main.ctl:1:8: error: cannot read '{}': it is {}, not a file",
                                     file, what)),
              std::string::npos)
        << r.out;
  }
}

TEST_F(SafeIo, ATextureThatIsNotAFileFailsTheRender) {
  fs::create_directories(dir_ / "wood.png");
  std::ofstream(dir_ / "tex.ctl") << R"(scene "t" { end 1; width 64; set s }
material wood { texture "wood.png" }
model m {
  primitive b = sphere
  display b made_of wood
}
set s { model m }
camera c { at (0, 0, -5) }
)";
  const CtlOutcome r = ctl("render tex.ctl -o f.####.png");
  EXPECT_NE(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("wood.png': it is a directory, not a file"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "f.0001.png"));
}

}  // namespace
