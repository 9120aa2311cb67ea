#include "runtime/wire/wire.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>

#include "runtime/trace/csg.h"
#include "runtime/trace/tracer.h"

namespace ctl::runtime {
namespace {

Model single(Shape kind, Vec3 centre, Vec3 scale, Vec3 rotation = Vec3(0.0),
             Rgb colour = Rgb(1.0)) {
  Model m;
  Primitive p;
  p.shape = kind;
  p.centre = tableVec(centre);
  p.scale = tableVec(scale);
  p.rotation = tableVec(rotation);
  m.primitives.push_back(p);
  Solid s;
  csgLeaf(s.tree, 0);
  s.material.name = "white";
  s.material.colour = tableVec(colour);
  m.solids.push_back(s);
  return m;
}

void place(Scene& s, Model m, Mat4 transform = Mat4(1.0)) {
  s.models.push_back(std::move(m));
  s.instances.push_back({int(s.models.size()) - 1, transform, {}});
}

struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  bool empty() const { return x1 < 0; }
};

template <class Lit>
Box boundingBox(const Image& im, Lit lit) {
  Box b;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      if (lit(pixelAt(im, x, y))) {
        b.x0 = std::min(b.x0, x), b.y0 = std::min(b.y0, y);
        b.x1 = std::max(b.x1, x), b.y1 = std::max(b.y1, y);
      }
  return b;
}

Box wireBox(const Scene& s, int w, int h) {
  WireSettings ws;
  ws.width = w, ws.height = h;
  return boundingBox(renderWire(s, ws), [](glm::vec3 c) { return c.r > 0.25f; });
}

Box tracedBox(const Scene& s, int w, int h) {
  RenderSettings rs;
  rs.width = w, rs.height = h;
  rs.samplesPerAxis = 1;
  return boundingBox(render(s, rs), [](glm::vec3 c) { return c.r + c.g + c.b > 0.01f; });
}

void expectClose(const Box& wire, const Box& traced, int tolerance) {
  ASSERT_FALSE(wire.empty());
  ASSERT_FALSE(traced.empty());
  EXPECT_NEAR(wire.x0, traced.x0, tolerance);
  EXPECT_NEAR(wire.y0, traced.y0, tolerance);
  EXPECT_NEAR(wire.x1, traced.x1, tolerance);
  EXPECT_NEAR(wire.y1, traced.y1, tolerance);
}

Scene cameraScene() {
  Scene s;
  s.camera.position = {0.3, 1.2, -1};
  s.camera.heading = 8;
  s.camera.tilt = -9;
  s.camera.screenRotation = 12;
  s.camera.lensAngle = 50;
  Light key;
  key.origin = {-3, 6, -4};
  s.lights.push_back(key);
  return s;
}

// The wire frame of a camera view has the ray-traced silhouette: the box round the lit
// wire pixels is the box round the traced object's pixels, within a pixel or two.
TEST(Wire, SilhouetteAgreesWithTheRayTracer) {
  const int w = 200, h = 150;
  Scene sphere = cameraScene();
  place(sphere, single(Shape::Sphere, {-1.1, 0.4, 6}, Vec3(1.0)));
  expectClose(wireBox(sphere, w, h), tracedBox(sphere, w, h), 2);

  Scene cube = cameraScene();
  place(cube, single(Shape::Cube, {0, 0, 0}, Vec3(1.3), {20, 35, 0}),
        glm::translate(Mat4(1.0), Vec3(1.6, 0.2, 5.5)));
  expectClose(wireBox(cube, w, h), tracedBox(cube, w, h), 2);

  Scene both = cameraScene();
  place(both, single(Shape::Sphere, {-1.1, 0.4, 6}, Vec3(1.0)));
  place(both, single(Shape::Cube, {0, 0, 0}, Vec3(1.3), {20, 35, 0}),
        glm::translate(Mat4(1.0), Vec3(1.6, 0.2, 5.5)));
  expectClose(wireBox(both, w, h), tracedBox(both, w, h), 2);
}

TEST(Wire, OutlinesOfEllipsoidsCylindersAndConesAgreeToo) {
  const int w = 200, h = 150;
  Scene e = cameraScene();
  place(e, single(Shape::Ellipsoid, {0.5, 0.3, 7}, {1.6, 0.7, 1.0}, {0, 30, 20}));
  expectClose(wireBox(e, w, h), tracedBox(e, w, h), 2);
  Scene c = cameraScene();
  place(c, single(Shape::Cylinder, {0.5, 0, 6}, {0.8, 2.0, 0.8}, {25, 0, 15}));
  expectClose(wireBox(c, w, h), tracedBox(c, w, h), 2);
  Scene k = cameraScene();
  place(k, single(Shape::Cone, {-0.5, 0, 6}, {1.2, 1.5, 1.2}, {-30, 0, 10}));
  expectClose(wireBox(k, w, h), tracedBox(k, w, h), 2);
}

TEST(Wire, ProjectsWithTheTracersCamera) {
  const Scene s = cameraScene();
  const WireView v = perspectiveView(s.camera, 64, 48);
  for (Vec3 p : {Vec3(0, 0, 5), Vec3(1, -2, 9), Vec3(-3, 1, 4)}) {
    const auto a = projectPoint(v, p), b = projectToImage(cameraFrame(s.camera, 64, 48), p);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(*a, *b);
  }
  EXPECT_FALSE(projectPoint(v, s.camera.position - 2.0 * v.frame.forward));
}

TEST(Wire, CubeCornersLandWhereTheCameraPutsThem) {
  Scene s;
  s.camera.lensAngle = 60;
  place(s, single(Shape::Cube, {0.2, -0.1, 4}, Vec3(1.0)));
  WireSettings ws;
  ws.width = 120, ws.height = 90;
  const Image im = renderWire(s, ws);
  const CameraFrame f = cameraFrame(s.camera, 120, 90);
  for (double dx : {-0.5, 0.5})
    for (double dy : {-0.5, 0.5})
      for (double dz : {-0.5, 0.5}) {
        const auto p = projectToImage(f, Vec3(0.2 + dx, -0.1 + dy, 4 + dz));
        ASSERT_TRUE(p);
        // Three edges meet at a corner: the pixel holding it is well covered.
        EXPECT_GT(pixelAt(im, int(p->x), int(p->y)).r, 0.4f) << p->x << "," << p->y;
      }
  // The middle of the front face is empty (no hidden-line fill, no diagonals).
  const auto c = projectToImage(f, Vec3(0.2, -0.1, 3.5));
  EXPECT_EQ(pixelAt(im, int(c->x), int(c->y)).r, 0.0f);
}

TEST(Wire, SameSceneSameBytes) {
  Scene s = cameraScene();
  place(s, single(Shape::Torus, {0, 0, 6}, Vec3(1.5), {40, 0, 0}));
  place(s, single(Shape::Plane, {0, -1.5, 0}, Vec3(1.0)));
  WireSettings ws;
  ws.width = 96, ws.height = 72;
  const Image a = renderWire(s, ws), b = renderWire(s, ws);
  EXPECT_EQ(a.rgb, b.rgb);
  // The plane passes under the camera: its lines are clipped at the near plane, drawn.
  float sum = 0;
  for (float v : a.rgb) sum += v;
  EXPECT_GT(sum, 10.0f);
}

TEST(Wire, ColoursByMaterialOverrideOrKind) {
  Scene s;
  s.camera.lensAngle = 40;
  place(s, single(Shape::Cube, {0, 0, 4}, Vec3(1.0), Vec3(0.0), {0.9, 0.2, 0.1}));
  WireSettings ws;
  ws.width = 80, ws.height = 60;
  const auto corner = *projectToImage(cameraFrame(s.camera, 80, 60), Vec3(0.5, 0.5, 3.5));
  auto at = [&](const Image& im) { return pixelAt(im, int(corner.x), int(corner.y)); };
  glm::vec3 m = at(renderWire(s, ws));
  EXPECT_GT(m.r, 0.5f);
  EXPECT_LT(m.g, 0.3f);
  ws.colouring = WireColouring::kind;
  glm::vec3 k = at(renderWire(s, ws));
  EXPECT_GT(k.b, 0.5f);  // cubes are cyan
  s.instances[0].overrides.push_back({"white", Material{}});
  s.instances[0].overrides[0].replacement.colour = {0.1, 0.9, 0.1};
  ws.colouring = WireColouring::material;
  glm::vec3 o = at(renderWire(s, ws));
  EXPECT_GT(o.g, 0.5f);
  EXPECT_LT(o.r, 0.3f);
}

TEST(Wire, OnlyTheChosenInstancesAreDrawn) {
  Scene s;
  place(s, single(Shape::Sphere, {-2, 0, 8}, Vec3(1.0)));
  place(s, single(Shape::Sphere, {2, 0, 8}, Vec3(1.0)));
  Image im = makeImage(80, 60);
  const std::vector<int> second = {1};
  drawWire(im, s, perspectiveView(s.camera, 80, 60), WireSettings{}, &second);
  const Box b = boundingBox(im, [](glm::vec3 c) { return c.r > 0.25f; });
  ASSERT_FALSE(b.empty());
  EXPECT_GT(b.x0, 40);  // the left sphere is not there
}

TEST(Wire, ParallelViewScalesByTheScreen) {
  Camera top;
  top.position = {1, 20, 2};
  top.tilt = -90;
  const WireView v = parallelView(top, 10, 100, 100);
  auto p = projectPoint(v, {1, 0, 2});
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x, 50, 1e-9);
  EXPECT_NEAR(p->y, 50, 1e-9);
  p = projectPoint(v, {6, 3, 7});  // +x right, +z up the picture; height does not matter
  EXPECT_NEAR(p->x, 100, 1e-9);
  EXPECT_NEAR(p->y, 0, 1e-9);
}

TEST(Wire, SegmentCount) {
  Scene s;
  place(s, single(Shape::Cube, {0, 0, 4}, Vec3(1.0)));
  EXPECT_EQ(wireSegmentCount(s, true), 12u);
}

}  // namespace
}  // namespace ctl::runtime
