// The set and cast menus (runtime/output/catalogue.h): the front elevation frames what is
// there, and a catalogue of a small script shows each model in its labelled view.
#include "runtime/output/catalogue.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "compiler/plan/catalogue_entries.h"
#include "compiler/sema/check.h"
#include "runtime/trace/camera.h"
#include "runtime/trace/csg.h"

namespace ctl::runtime {
namespace {

Model cubeModel(const Vec3& centre, const Vec3& scale) {
  Model m;
  Primitive p;
  p.shape = Shape::Cube;
  p.centre = tableVec(centre);
  p.scale = tableVec(scale);
  m.primitives.push_back(p);
  Solid s;
  s.tree.root = csgLeaf(s.tree, 0);
  m.solids.push_back(s);
  return m;
}

TEST(Catalogue, TheFrontElevationFramesTheBoxOnItsAxis) {
  const Aabb box{{-1.0, 0.0, -0.5}, {3.0, 2.0, 0.5}};
  const int width = 240, height = 180;
  for (Elevation e : {Elevation::set, Elevation::cast}) {
    const Camera c = frontElevation({box}, e, double(width) / height, 40.0, 0.85);
    // On the axis, level, in front: a set from -z, a cast member from +z.
    EXPECT_DOUBLE_EQ(c.position.x, 1.0);
    EXPECT_DOUBLE_EQ(c.position.y, 1.0);
    EXPECT_DOUBLE_EQ(c.tilt, 0.0);
    if (e == Elevation::set)
      EXPECT_LT(c.position.z, box.lo.z);
    else
      EXPECT_GT(c.position.z, box.hi.z);
    const CameraFrame frame = cameraFrame(c, width, height);
    const auto centre = projectToImage(frame, {1.0, 1.0, 0.0});
    ASSERT_TRUE(centre);
    EXPECT_NEAR(centre->x, width / 2.0, 1e-6);
    EXPECT_NEAR(centre->y, height / 2.0, 1e-6);
    // Every corner is in the picture; the near face reaches 85% of the width (it is the
    // wider way) on both sides.
    double left = width, right = 0;
    for (int i = 0; i < 8; ++i) {
      const Vec3 corner{i & 1 ? box.hi.x : box.lo.x, i & 2 ? box.hi.y : box.lo.y,
                        i & 4 ? box.hi.z : box.lo.z};
      const auto p = projectToImage(frame, corner);
      ASSERT_TRUE(p);
      EXPECT_GE(p->x, 0.0);
      EXPECT_LE(p->x, width);
      EXPECT_GE(p->y, 0.0);
      EXPECT_LE(p->y, height);
      left = std::min(left, p->x);
      right = std::max(right, p->x);
    }
    EXPECT_NEAR(right - left, 0.85 * width, 1e-6);
  }
}

TEST(Catalogue, TheNearestBoxThatLimitsTheViewSetsTheDistance) {
  // A small box in front of a wide one: the wide one, further off, sets the distance, and
  // comes out at 85% of the width; the small one is well inside.
  const Aabb nearBox{{-0.5, 1.5, -10.0}, {0.5, 2.5, -9.0}};
  const Aabb farBox{{-12.0, 0.0, 20.0}, {12.0, 4.0, 24.0}};
  const int width = 200, height = 150;
  const Camera c = frontElevation({nearBox, farBox}, Elevation::set, 4.0 / 3.0, 40.0, 0.85);
  EXPECT_LT(c.position.z, nearBox.lo.z);
  const CameraFrame frame = cameraFrame(c, width, height);
  const auto left = projectToImage(frame, {-12.0, 2.0, 20.0});
  const auto right = projectToImage(frame, {12.0, 2.0, 20.0});
  ASSERT_TRUE(left && right);
  EXPECT_NEAR(right->x - left->x, 0.85 * width, 1e-6);
  for (const Vec3& p : {Vec3(-0.5, 1.5, -10.0), Vec3(0.5, 2.5, -10.0)}) {
    const auto q = projectToImage(frame, p);
    ASSERT_TRUE(q);
    EXPECT_GT(q->x, 0.1 * width);
    EXPECT_LT(q->x, 0.9 * width);
  }
}

TEST(Catalogue, FlatAndUnboundedSolidsFrameOnlyWhenNothingElseDoes) {
  Scene scene;
  scene.models.push_back(cubeModel({0, -0.05, 0}, {160, 0.1, 160}));  // the ground
  scene.models.push_back(cubeModel({0, 2, 30}, {4, 4, 4}));           // a hut on it
  Model plane;
  plane.primitives.push_back({"p", Shape::Plane});
  Solid s;
  s.tree.root = csgLeaf(s.tree, 0);
  plane.solids.push_back(s);
  scene.models.push_back(plane);
  for (int i : {0, 1, 2}) scene.instances.push_back({i, Mat4(1.0), {}});
  scene.instances[1].transform = glm::translate(Mat4(1.0), Vec3(5, 0, 0));
  std::vector<Aabb> boxes = framingBoxes(scene);
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_NEAR(boxes[0].lo.x, 3.0, 1e-9);
  EXPECT_NEAR(boxes[0].hi.x, 7.0, 1e-9);
  EXPECT_NEAR(boxes[0].lo.z, 28.0, 1e-9);
  EXPECT_NEAR(boxes[0].hi.y, 4.0, 1e-9);
  scene.instances.erase(scene.instances.begin() + 1);
  boxes = framingBoxes(scene);
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_NEAR(boxes[0].lo.x, -80.0, 1e-9);
  EXPECT_NEAR(boxes[0].hi.z, 80.0, 1e-9);
  scene.instances.clear();
  boxes = framingBoxes(scene);
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_EQ(boxes[0].lo, Vec3(-1.0));
  EXPECT_EQ(boxes[0].hi, Vec3(1.0));
}

TEST(Catalogue, ASmallScriptGivesTwoLabelledViewsShowingTheirModels) {
  SourceSet sources;
  Diagnostics diags;
  auto program = checkText("menu.ctl", R"(
material red { color (1, 0, 0) }
material grey { color (0.7, 0.7, 0.7) }
model room {
  primitive floor = cube { center (0, -0.05, 0); scale (10, 0.1, 10) }
  primitive back = cube { center (0, 2, 5); scale (10, 4, 0.2) }
  display floor + back made_of grey
}
model bot {
  primitive body = sphere { center (0, 1, 0) }
  display body made_of red
}
set yard {
  model room
  ground 0
  light lamp = point { at (0, 8, -12); intensity 0.9 }
  background (0, 0, 0.2)
}
cast robbie = bot { }
)",
                           sources, diags);
  ASSERT_TRUE(program);
  const auto entries = catalogueEntries(*program, sources.files.front().get());
  ASSERT_EQ(entries.size(), 2u);
  CatalogueSettings settings;
  settings.width = 64;
  settings.samplesPerAxis = 1;
  std::vector<CatalogueCell> cells;
  for (const auto& e : entries)
    cells.push_back({e.label, renderElevation(e.table,
                                              e.kind == CatalogueEntry::Kind::set ? Elevation::set
                                                                                  : Elevation::cast,
                                              settings)});
  SheetLayout layout;
  const Image sheet = catalogueSheet(cells, settings, &layout);
  ASSERT_EQ(layout.tileOrigin.size(), 2u);
  EXPECT_EQ(layout.tileWidth, 64);
  EXPECT_EQ(layout.tileHeight, 48);
  // The set's view: its lit grey wall in the middle, not the dark blue background.
  const auto a = layout.tileOrigin[0];
  const glm::vec3 wall = pixelAt(sheet, a.x + 32, a.y + 24);
  EXPECT_GT(wall.r, 0.1f);
  EXPECT_NEAR(wall.r, wall.g, 0.02f);
  // The cast member's: the red ball, on the cast background.
  const auto b = layout.tileOrigin[1];
  const glm::vec3 ball = pixelAt(sheet, b.x + 32, b.y + 24);
  EXPECT_GT(ball.r, 0.2f);
  EXPECT_LT(ball.g, 0.1f * ball.r);
  const glm::vec3 corner = pixelAt(sheet, b.x + 1, b.y + 1);
  EXPECT_NEAR(corner.b, float(settings.castBackground.b), 0.01f);
  // Each view has its name under it: light pixels in the label strip.
  for (const auto& o : layout.tileOrigin) {
    int lit = 0;
    for (int y = o.y + layout.tileHeight; y < o.y + layout.tileHeight + layout.labelHeight; ++y)
      for (int x = o.x; x < o.x + layout.tileWidth; ++x) lit += pixelAt(sheet, x, y).r > 0.5f;
    EXPECT_GT(lit, 20);
  }
}

}  // namespace
}  // namespace ctl::runtime
