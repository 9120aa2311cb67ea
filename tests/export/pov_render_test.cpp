// POV-Ray renders the exported frame as `ctl render` does (docs/export.md): a cross-check
// of the exporter and of the tracer. Both images are 160 × 115 with one ray per pixel
// through its centre; they are compared in their 8-bit sRGB values (0..1): the mean
// absolute difference and the share of pixels differing by more than 0.1 in a channel.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "runtime/image/image_io.h"

namespace ctl::runtime {
namespace {

namespace fs = std::filesystem;

int run(const std::string& command) {
  return std::system(command.c_str());
}

struct Difference {
  double mean = 0;      // mean absolute difference per channel, sRGB 0..1
  double outliers = 0;  // share of pixels with a channel more than 0.1 off
};

Difference compare(const Image& a, const Image& b) {
  Difference d;
  size_t out = 0;
  const size_t pixels = size_t(a.width) * size_t(a.height);
  for (size_t p = 0; p < pixels; ++p) {
    bool off = false;
    for (size_t c = 0; c < 3; ++c) {
      const double e = std::abs(encodeSrgb(a.rgb[3 * p + c]) - encodeSrgb(b.rgb[3 * p + c]));
      d.mean += e;
      off = off || e > 0.1;
    }
    out += off;
  }
  d.mean /= double(3 * pixels);
  d.outliers = double(out) / double(pixels);
  return d;
}

Difference povAgainstCtl(const std::string& script, int frame, const std::string& name) {
  const fs::path dir = fs::path(CTL_WORK_DIR) / "pov" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string file = std::string(CTL_SOURCE_DIR) + "/" + script;
  EXPECT_EQ(run(fmt::format("'{}' export '{}' --frames {}-{} -o '{}/scene.pov'", CTL_BINARY, file,
                            frame, frame, dir.string())),
            0);
  EXPECT_EQ(run(fmt::format("cd '{}' && '{}' scene.ini +W160 +H115 -GA 2>/dev/null", dir.string(),
                            POVRAY_PROGRAM)),
            0);
  EXPECT_EQ(run(fmt::format("'{}' render '{}' --frames {} --width 160 --samples 1 -o "
                            "'{}/ctl.####.png' 2>/dev/null",
                            CTL_BINARY, file, frame, dir.string())),
            0);
  std::string error;
  auto pov = readImage(dir / fmt::format("scene_{}.png", frame), &error);
  auto ctl = readImage(dir / fmt::format("ctl.{:04}.png", frame), &error);
  if (!pov || !ctl) {
    ADD_FAILURE() << error;
    return {1, 1};
  }
  EXPECT_EQ(pov->width, ctl->width);
  EXPECT_EQ(pov->height, ctl->height);
  if (pov->width != ctl->width || pov->height != ctl->height) return {1, 1};
  const Difference d = compare(*pov, *ctl);
  std::cout << fmt::format("{} frame {}: mean {:.5f}, {:.2f} % of pixels over 0.1\n", script, frame,
                           d.mean, 100 * d.outliers);
  return d;
}

bool havePovray() {
  return std::string(POVRAY_PROGRAM).find("NOTFOUND") == std::string::npos;
}

// The room at frame 100: the robots awake, lit by the ceiling and the moonlight. Measured:
// mean 0.00002 and 0.01 % of pixels over 0.1 (alien frame 60: 0.00008, 0.05 %) — single
// pixels at edges, where a ray grazes a curved surface and the two tracers' intersection
// tolerances differ. The tolerance is 0.002 and 0.5 %.
TEST(PovRayExport, RendersTheRoomAsCtlDoes) {
  if (!havePovray()) GTEST_SKIP() << "povray is not installed (scripts/setup installs it)";
  const Difference d = povAgainstCtl("examples/hit-the-show/room.ctl", 100, "room");
  EXPECT_LT(d.mean, 0.002);
  EXPECT_LT(d.outliers, 0.005);
}

TEST(PovRayExport, RendersTheAlienLandscapeAsCtlDoes) {
  if (!havePovray()) GTEST_SKIP() << "povray is not installed (scripts/setup installs it)";
  const Difference d = povAgainstCtl("examples/hit-the-show/alien.ctl", 60, "alien");
  EXPECT_LT(d.mean, 0.002);
  EXPECT_LT(d.outliers, 0.005);
}

}  // namespace
}  // namespace ctl::runtime
