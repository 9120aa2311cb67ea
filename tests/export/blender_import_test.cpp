// Blender opens the exported flagship (docs/export.md): its bundled glTF importer, run
// headless, finds a Blender object for every glTF node, the chief's head where the table
// puts it at three frames (to 1e-4), the wide camera's lens from its lens angle and the
// animation over the scene's frames (tests/export/blender_check.py asserts them).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace {

namespace fs = std::filesystem;

TEST(BlenderImport, OpensTheFlagshipWithItsCamerasAndMotion) {
  if (std::string(BLENDER_PROGRAM).find("NOTFOUND") != std::string::npos)
    GTEST_SKIP() << "blender is not installed (scripts/setup installs it)";
  const fs::path dir = fs::path(CTL_WORK_DIR) / "blender";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string room = std::string(CTL_SOURCE_DIR) + "/examples/hit-the-show/room.ctl";
  // From the table, as a studio would: compile once, export the table.
  ASSERT_EQ(std::system(
                fmt::format("'{}' compile '{}' -o '{}/room.table'", CTL_BINARY, room, dir.string())
                    .c_str()),
            0);
  ASSERT_EQ(std::system(fmt::format("'{}' export '{}/room.table' -o '{}/room.gltf' 2>/dev/null",
                                    CTL_BINARY, dir.string(), dir.string())
                            .c_str()),
            0);
  const int rc = std::system(
      fmt::format("'{}' -b --python-exit-code 1 --python '{}/tests/export/blender_check.py' -- "
                  "'{}/room.gltf' '{}/room.table' chief_head wide 1,60,150 > '{}/blender.log' 2>&1",
                  BLENDER_PROGRAM, CTL_SOURCE_DIR, dir.string(), dir.string(), dir.string())
          .c_str());
  EXPECT_EQ(rc, 0) << "see " << (dir / "blender.log");
}

}  // namespace
