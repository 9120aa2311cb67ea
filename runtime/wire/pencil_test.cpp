#include "runtime/wire/pencil.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>

#include "runtime/image/frame_pattern.h"
#include "runtime/image/image_io.h"
#include "runtime/trace/csg.h"

namespace ctl::runtime {
namespace {

namespace fs = std::filesystem;

TEST(Pencil, EveryNthFrame) {
  EXPECT_EQ(pencilFrames(1, 20, 8), (std::vector<int>{1, 9, 17}));
  EXPECT_EQ(pencilFrames(5, 7, 1), (std::vector<int>{5, 6, 7}));
  EXPECT_EQ(pencilFrames(5, 7, 0), (std::vector<int>{5, 6, 7}));
  EXPECT_TRUE(pencilFrames(5, 4, 1).empty());
}

// A source like scene_from_table's: a sphere moving along +x, one unit a frame.
std::optional<Scene> movingSphere(int frame, std::string&) {
  Scene s;
  Model m;
  Primitive p;
  p.shape = Shape::Sphere;
  m.primitives = {p};
  Solid solid;
  csgLeaf(solid.tree, 0);
  m.solids = {solid};
  s.models = {m};
  s.instances = {{0, glm::translate(Mat4(1.0), Vec3(frame - 10.0, 0, 12)), {}}};
  return s;
}

TEST(Pencil, WritesTheChosenFramesUnderTheirNumbers) {
  const fs::path dir = fs::temp_directory_path() / "ctl_pencil_test";
  fs::remove_all(dir);
  PencilRequest req;
  req.first = 8;
  req.last = 12;
  req.every = 2;
  req.output = (dir / "sub" / "pencil.####.png").string();
  req.style.width = 64;
  req.style.height = 48;
  const PencilResult r = runPencil(req, movingSphere);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.written.size(), 3u);
  EXPECT_EQ(existingFrames(req.output), (std::vector<int>{8, 10, 12}));
  // The sphere moves right from frame to frame: the lit pixels' mean x grows.
  double last = -1;
  for (int f : {8, 10, 12}) {
    auto im = readImage(framePath(req.output, f));
    ASSERT_TRUE(im);
    double sum = 0, n = 0;
    for (int y = 0; y < im->height; ++y)
      for (int x = 0; x < im->width; ++x)
        if (pixelAt(*im, x, y).r > 0.3f) sum += x, n += 1;
    ASSERT_GT(n, 0);
    EXPECT_GT(sum / n, last);
    last = sum / n;
  }
  fs::remove_all(dir);
}

TEST(Pencil, FailuresAreReported) {
  PencilRequest req;
  req.output = "no-field.png";
  EXPECT_FALSE(runPencil(req, movingSphere).ok);
  req.output = (fs::temp_directory_path() / "ctl_pencil_fail.####.png").string();
  const PencilResult r = runPencil(req, [](int, std::string& e) -> std::optional<Scene> {
    e = "no scene";
    return std::nullopt;
  });
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "frame 1: no scene");
}

}  // namespace
}  // namespace ctl::runtime
