// The farm's scripts: chunks and frame lists in closed form, shell quoting, and the
// generated Slurm array script, report script and GNU parallel command line against golden
// files (tests/farm/*.expected; refresh with CTL_UPDATE_GOLDEN=1 and review the diff).
#include "runtime/output/farm_script.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "runtime/output/render_job.h"
#include "table/frame_list.h"

namespace ctl::runtime {
namespace {

using Frames = std::vector<int>;

TEST(FarmScript, ChunksAreConsecutiveRunsOfTheList) {
  EXPECT_EQ(chunkFrames({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, 4),
            (std::vector<Frames>{{1, 2, 3, 4}, {5, 6, 7, 8}, {9, 10}}));
  EXPECT_EQ(chunkFrames({3, 9, 12}, 1), (std::vector<Frames>{{3}, {9}, {12}}));
  EXPECT_EQ(chunkFrames({3, 9, 12}, 10), (std::vector<Frames>{{3, 9, 12}}));
  EXPECT_TRUE(chunkFrames({}, 4).empty());
}

TEST(FarmScript, FrameListsAreShortAndReadBack) {
  EXPECT_EQ(frameListText({1, 2, 3, 4, 7, 9, 10}), "1-4,7,9-10");
  EXPECT_EQ(frameListText({5}), "5");
  EXPECT_EQ(frameListText({}), "");
  std::vector<int> frames;
  for (int f = 1; f <= 500; f += (f % 7 == 0 ? 3 : 1)) frames.push_back(f);
  std::string error;
  EXPECT_EQ(table::parseFrameList(frameListText(frames), error), frames) << error;
}

TEST(FarmScript, ShellQuotingLeavesSafeWordsAlone) {
  EXPECT_EQ(shellQuote("/srv/film/out/f.####.png"), "'/srv/film/out/f.####.png'");
  EXPECT_EQ(shellQuote("/srv/film/scene.table"), "/srv/film/scene.table");
  EXPECT_EQ(shellQuote("it's here"), "'it'\\''s here'");
  EXPECT_EQ(shellQuote(""), "''");
}

FarmJob job() {
  FarmJob j;
  j.name = "ctl-hit-the-show";
  j.ctl = "/opt/controller/bin/ctl";
  j.table = "/srv/film/out/.ctl/farm/1/scene.table";
  j.pattern = "/srv/film/out/frame.####.png";
  j.farmDir = "/srv/film/out/.ctl";
  j.renderer = "ray";
  j.width = 768;
  j.samples = 4;
  std::string error;
  j.chunks = chunkFrames(*table::parseFrameList("1-10,21-22", error), 4);
  j.partition = "render";
  j.time = "02:00:00";
  j.mem = "4G";
  j.cpusPerTask = 8;
  j.maxRunning = 20;
  return j;
}

void expectGolden(const std::string& name, const std::string& actual) {
  const std::string path = std::string(CTL_TEST_DATA) + "/farm/" + name;
  if (std::getenv("CTL_UPDATE_GOLDEN")) std::ofstream(path, std::ios::binary) << actual;
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << "no golden file " << path << " (CTL_UPDATE_GOLDEN=1 makes it)";
  std::stringstream expected;
  expected << in.rdbuf();
  EXPECT_EQ(actual, expected.str()) << "golden file " << path;
}

TEST(FarmScript, TheSlurmArrayScript) {
  expectGolden("array.sbatch.expected", slurmArrayScript(job()));
}

TEST(FarmScript, TheSlurmArrayScriptWithSlurmsDefaults) {
  FarmJob j = job();
  j.partition = j.time = j.mem = "";
  j.cpusPerTask = j.maxRunning = j.width = j.samples = 0;
  const std::string s = slurmArrayScript(j);
  EXPECT_NE(s.find("#SBATCH --array=0-2\n"), std::string::npos) << s;
  EXPECT_EQ(s.find("--partition"), std::string::npos) << s;
  EXPECT_EQ(s.find("--width"), std::string::npos) << s;
}

TEST(FarmScript, TheReportScript) {
  expectGolden("report.sbatch.expected", slurmReportScript(job(), "/srv/film/out"));
}

TEST(FarmScript, TheParallelCommandLine) {
  expectGolden("parallel.expected",
               parallelCommand(job(), "/srv/film/scene.ctl", {"4/node1", "4/node2"}, 1));
}

}  // namespace
}  // namespace ctl::runtime
