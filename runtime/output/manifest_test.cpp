// The manifest log: entries read back as recorded, the last line for a file winning; a
// folder from an earlier `ctl` (the manifest written whole) reads unchanged; a torn last
// line is skipped and the next entry still reads; reading compacts a log of superseded
// lines; and 8 writer processes recording into one folder at once — one of them
// compacting as it goes — lose no entry.
#include "runtime/output/manifest.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "tests/support/test_folder.h"

namespace ctl::runtime {
namespace {

namespace fs = std::filesystem;

class ManifestLog : public testing::Test {
 protected:
  static ManifestEntry entry(int frame, int version = 0) {
    return {frame, fmt::format("{:032x}", frame * 1000 + version),
            fmt::format("{:032x}", 7 + frame), fmt::format("f.{:04}.png", frame)};
  }
  void record(const ManifestEntry& e) {
    std::string error;
    ASSERT_TRUE(recordFrame(dir_, e, error)) << error;
  }
  std::string text() {
    std::ifstream in(dir_ / kManifestName, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  size_t lines() {
    const std::string t = text();
    return size_t(std::count(t.begin(), t.end(), '\n'));
  }
  ctl::test_support::TestFolder folder_{"ctl-manifest"};
  const fs::path dir_ = folder_.path();
};

TEST_F(ManifestLog, EntriesReadBackTheLastLineWinning) {
  record(entry(1));
  record(entry(2));
  record(entry(1, 5));
  const Manifest m = readManifest(dir_);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m.at("f.0001.png"), entry(1, 5));
  EXPECT_EQ(m.at("f.0002.png"), entry(2));
  EXPECT_EQ(text(), fmt::format("ctl-manifest 1\n{}\n{}\n{}\n", manifestLine(entry(1)),
                                manifestLine(entry(2)), manifestLine(entry(1, 5))));
}

TEST_F(ManifestLog, NoManifestIsEmpty) {
  EXPECT_TRUE(readManifest(dir_).empty());
}

TEST_F(ManifestLog, FileNamesMayHoldSpacesAndFramesMayBeNegative) {
  ManifestEntry e = entry(3);
  e.frame = -3;
  e.file = "take two.-003.png";
  record(e);
  EXPECT_EQ(readManifest(dir_).at("take two.-003.png"), e);
}

// Earlier versions replaced the whole file, one line per file, in name order.
TEST_F(ManifestLog, AFolderFromAnEarlierCtlReadsUnchanged) {
  {
    std::ofstream out(dir_ / kManifestName);
    out << "ctl-manifest 1\n" << manifestLine(entry(1)) << "\n" << manifestLine(entry(2)) << "\n";
  }
  EXPECT_EQ(readManifest(dir_).size(), 2u);
  record(entry(3));
  const Manifest m = readManifest(dir_);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m.at("f.0001.png"), entry(1));
  EXPECT_EQ(m.at("f.0003.png"), entry(3));
}

TEST_F(ManifestLog, ATornLastLineIsSkippedAndEndedByTheNextWriter) {
  record(entry(1));
  {
    std::ofstream out(dir_ / kManifestName, std::ios::app);
    out << manifestLine(entry(2)).substr(0, 40);  // killed mid-line
  }
  EXPECT_EQ(readManifest(dir_).size(), 1u);
  record(entry(3));
  const Manifest m = readManifest(dir_);
  EXPECT_EQ(m.size(), 2u);
  EXPECT_EQ(m.at("f.0003.png"), entry(3));
  EXPECT_FALSE(m.count("f.0002.png"));
}

TEST_F(ManifestLog, AForeignFileIsReplacedNotAppendedTo) {
  {
    std::ofstream out(dir_ / kManifestName);
    out << "something else\n";
  }
  EXPECT_TRUE(readManifest(dir_).empty());
  record(entry(4));
  EXPECT_EQ(text(), fmt::format("ctl-manifest 1\n{}\n", manifestLine(entry(4))));
}

TEST_F(ManifestLog, ReadingCompactsALogOfSupersededLines) {
  for (int version = 0; version < 30; ++version)
    for (int f = 1; f <= 10; ++f) record(entry(f, version));
  EXPECT_EQ(lines(), 301u);
  const Manifest m = readManifest(dir_);
  ASSERT_EQ(m.size(), 10u);
  EXPECT_EQ(m.at("f.0007.png"), entry(7, 29));
  EXPECT_EQ(lines(), 11u);  // the header and one line a file
  EXPECT_EQ(readManifest(dir_), m);
}

TEST_F(ManifestLog, AFewSupersededLinesAreLeft) {
  for (int f = 1; f <= 10; ++f) record(entry(f));
  record(entry(3, 1));
  readManifest(dir_);
  EXPECT_EQ(lines(), 12u);
}

// 8 processes, 250 frames each, interleaved into one folder; writer 0 records each of its
// frames twice and reads (so compacts) as it goes, so compactions race the appends.
TEST_F(ManifestLog, EightConcurrentWritersLoseNoEntry) {
  constexpr int kWriters = 8, kFrames = 250;
  std::vector<pid_t> pids;
  for (int w = 0; w < kWriters; ++w) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      bool ok = true;
      for (int k = 0; k < kFrames && ok; ++k) {
        std::string error;
        const int frame = k * kWriters + w;
        ok = recordFrame(dir_, entry(frame, 0), error);
        if (w == 0) {
          ok = ok && recordFrame(dir_, entry(frame, 1), error);
          if (k % 10 == 0) readManifest(dir_);
        }
      }
      ::_exit(ok ? 0 : 1);
    }
    pids.push_back(pid);
  }
  for (pid_t pid : pids) {
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  const Manifest m = readManifest(dir_);
  ASSERT_EQ(m.size(), size_t(kWriters * kFrames));
  for (int frame = 0; frame < kWriters * kFrames; ++frame) {
    auto it = m.find(fmt::format("f.{:04}.png", frame));
    ASSERT_NE(it, m.end()) << "frame " << frame << " lost";
    EXPECT_EQ(it->second, entry(frame, frame % kWriters == 0 ? 1 : 0));
  }
  // Every line is whole: no two writers' lines were mixed.
  std::ifstream in(dir_ / kManifestName);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, kManifestHeader);
  size_t count = 0;
  while (std::getline(in, line)) {
    ++count;
    const int frame = std::atoi(line.c_str());
    EXPECT_TRUE(line == manifestLine(entry(frame, 0)) || line == manifestLine(entry(frame, 1)))
        << "a torn or mixed line: " << line;
  }
  EXPECT_GE(count, m.size());
}

}  // namespace
}  // namespace ctl::runtime
