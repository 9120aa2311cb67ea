#include "runtime/output/output_place.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace ctl::runtime {
namespace {

namespace fs = std::filesystem;

std::string placed(const fs::path& input, const std::string& pattern, bool allowOutside = false) {
  std::string error;
  const auto p = scriptOutputPattern(input, pattern, allowOutside, error);
  return p ? *p : "refused: " + error;
}

TEST(OutputPlace, AScriptsOutputIsRelativeToTheScript) {
  EXPECT_EQ(placed("x.ctl", "out/f.####.png"), "out/f.####.png");
  EXPECT_EQ(placed("-", "out/f.####.png"), "out/f.####.png");
  EXPECT_EQ(placed("shots/x.ctl", "out/f.####.png"), "shots/out/f.####.png");
  EXPECT_EQ(placed("shots/x.ctl", "a/../b/f.png"), "shots/b/f.png");
  EXPECT_EQ(placed("shots/x.ctl", "f.png"), "shots/f.png");
}

// Issue 17: `render { output "../../…" }` or an absolute path wrote anywhere.
TEST(OutputPlace, AnOutputLeavingTheScriptsFolderIsRefused) {
  EXPECT_EQ(placed("shots/x.ctl", "../f.png"),
            "refused: the script's render output '../f.png' is outside the script's folder "
            "'shots' (it would write in '" +
                fs::current_path().string() +
                "'): give the frames' place with -o, or --allow-outside to write there");
  EXPECT_NE(placed("x.ctl", "../../etc/f.####.png").find("refused: "), std::string::npos);
  EXPECT_NE(placed("-", "../f.png").find("refused: "), std::string::npos);
  EXPECT_NE(placed("shots/x.ctl", "/tmp/f.png").find("refused: "), std::string::npos);
  EXPECT_NE(placed("shots/x.ctl", "out/../../f.png").find("refused: "), std::string::npos);
  // ..f.png is a name, not a step up.
  EXPECT_EQ(placed("shots/x.ctl", "..f.png"), "shots/..f.png");
}

TEST(OutputPlace, AllowOutsideWritesWhereTheScriptSays) {
  EXPECT_EQ(placed("shots/x.ctl", "../f.png", true), "f.png");
  EXPECT_EQ(placed("shots/x.ctl", "/tmp/f.png", true), "/tmp/f.png");
}

TEST(OutputPlace, ASymlinkOutOfTheScriptsFolderCountsAsOutside) {
  const fs::path dir =
      fs::temp_directory_path() / ("ctl_output_place_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "project" / "real");
  fs::create_directories(dir / "elsewhere");
  fs::create_directory_symlink(dir / "elsewhere", dir / "project" / "out");
  fs::create_directory_symlink(dir / "project" / "real", dir / "project" / "inside");
  const fs::path script = dir / "project" / "x.ctl";
  const std::string refused = placed(script, "out/f.####.png");
  EXPECT_NE(refused.find("it would write in '" + (dir / "elsewhere").string() + "'"),
            std::string::npos)
      << refused;
  EXPECT_EQ(placed(script, "inside/f.####.png"), (dir / "project" / "inside/f.####.png").string());
  EXPECT_EQ(placed(script, "new/deeper/f.png"), (dir / "project" / "new/deeper/f.png").string());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ctl::runtime
