#include "runtime/wire/plan_view.h"

#include <gtest/gtest.h>

#include <cmath>

#include "runtime/trace/csg.h"

namespace ctl::runtime {
namespace {

table::Row row(int frame, int object, double x, double z, double heading = 0) {
  table::Row r;
  r.frame = frame;
  r.object = object;
  r.position = {x, 0, z};
  r.heading = heading;
  return r;
}

// A camera (code 1) standing at (-6, -6) and turning from heading 90 to 0; a cast member
// (code 2) moving along +x at z = 2, one unit a frame; a light (code 3) fixed at (6, -6).
table::Table sample() {
  table::Table t;
  t.firstFrame = 1;
  t.lastFrame = 5;
  t.title = "test";
  t.objects = {{1, table::ObjectKind::Camera, "cam", "-"},
               {2, table::ObjectKind::Cast, "bot", "ball"},
               {3, table::ObjectKind::Light, "key", "-"}};
  for (int f = 1; f <= 5; ++f) {
    t.rows.push_back(row(f, 1, -6, -6, f < 3 ? 90 : 0));
    t.rows.push_back(row(f, 2, -4 + 2 * f, 2));
    t.rows.push_back(row(f, 3, 6, -6));
  }
  return t;
}

std::vector<PlanTrack> sampleTracks() {
  PlanTrack t;
  t.name = "line";
  t.points = {{-4, 2}, {8, 2}};
  t.riders = {2};
  return {t};
}

PlanRequest sampleRequest() {
  PlanRequest r;
  r.projection.centre = {0, 0};
  r.projection.height = 20;
  r.projection.size = 200;
  return r;
}

void expectColour(const Image& im, glm::dvec2 p, const Colour& want, const char* what) {
  const glm::vec3 got = pixelAt(im, int(p.x), int(p.y));
  EXPECT_NEAR(got.r, want.r, 0.02) << what << " at " << p.x << "," << p.y;
  EXPECT_NEAR(got.g, want.g, 0.02) << what << " at " << p.x << "," << p.y;
  EXPECT_NEAR(got.b, want.b, 0.02) << what << " at " << p.x << "," << p.y;
}

TEST(PlanView, GroundPointsMapLikeSection241) {
  PlanProjection p;
  p.centre = {1, 2};
  p.height = 10;
  p.size = 100;
  EXPECT_EQ(planPixel(p, {1, 2}), glm::dvec2(50, 50));
  EXPECT_EQ(planPixel(p, {6, 7}), glm::dvec2(100, 0));  // +x right, +z up the picture
  EXPECT_EQ(planGround(p, {100, 0}), glm::dvec2(6, 7));
  // The perspective plan is the tracer's camera over the centre with a 1 x 1 screen one
  // unit away: ground points land where planPixel says, whatever the ground level.
  p.ground = 1.5;
  const WireView v = planWireView(p);
  const auto q = projectPoint(v, {4, 1.5, -1});
  ASSERT_TRUE(q);
  EXPECT_NEAR(q->x, planPixel(p, {4, -1}).x, 1e-9);
  EXPECT_NEAR(q->y, planPixel(p, {4, -1}).y, 1e-9);
  EXPECT_NEAR(planCamera(p).lensAngle, 53.130102354, 1e-8);
  // A point above the ground leans outward in perspective, not in parallel.
  const auto up = projectPoint(v, {4, 3.5, -1});
  EXPECT_GT(up->x, q->x);
  p.parallel = true;
  const auto par = projectPoint(planWireView(p), {4, 3.5, -1});
  EXPECT_NEAR(par->x, q->x, 1e-9);
}

TEST(PlanView, TrackPointsCarryTheirObjectColour) {
  const auto t = sample();
  PlanLayout layout;
  const Image im = renderPlan(t, sampleTracks(), sampleRequest(), &layout);
  EXPECT_EQ(im.width, 200);
  EXPECT_GT(im.height, 200);
  EXPECT_EQ(layout.stripTop, 200);
  // Between frame squares (frames sit at x = -2, 0, …), on the track's axis.
  const Colour green = objectColour(table::ObjectKind::Cast, 0);
  expectColour(im, planPixel(sampleRequest().projection, {-1, 2}), green, "track");
  expectColour(im, planPixel(sampleRequest().projection, {7, 2}), green, "track past the frames");
}

TEST(PlanView, AFrameSquareSitsAtEveryFrameLocation) {
  const auto t = sample();
  PlanLayout layout;
  const auto req = sampleRequest();
  const Image im = renderPlan(t, {}, req, &layout);  // no tracks: squares alone
  const Colour green = objectColour(table::ObjectKind::Cast, 0);
  const double h = 0.5 * layout.squareSize;
  for (int f = 1; f <= 5; ++f) {
    const glm::dvec2 p = planPixel(req.projection, {-4 + 2 * f, 2});
    expectColour(im, p + glm::dvec2(0, -h), green, "square top");
    expectColour(im, p + glm::dvec2(0, h), green, "square bottom");
    const glm::vec3 inside = pixelAt(im, int(p.x), int(p.y));
    EXPECT_LT(inside.g, 0.1f) << "the square is hollow at frame " << f;
  }
  // The light's square is blue.
  const glm::dvec2 l = planPixel(req.projection, {6, -6});
  expectColour(im, l + glm::dvec2(0, -h), objectColour(table::ObjectKind::Light, 0), "light");
}

TEST(PlanView, CameraHeadingLinesPointTheRightWay) {
  auto t = sample();
  const auto req = sampleRequest();
  // Frames 1..2 only: heading 90, +x, to the right of the camera square.
  auto q = req;
  q.first = 1, q.last = 2;
  PlanLayout layout;
  Image im = renderPlan(t, {}, q, &layout);
  const glm::dvec2 c = planPixel(req.projection, {-6, -6});
  const double L = 0.75 * layout.headingLength;
  EXPECT_GT(pixelAt(im, int(c.x + L), int(c.y)).r, 0.5f) << "heading 90 points +x";
  EXPECT_LT(pixelAt(im, int(c.x - L), int(c.y)).r, 0.1f);
  EXPECT_LT(pixelAt(im, int(c.x), int(c.y - L)).r, 0.1f);
  // Frames 3..5: heading 0 points +z, up the picture.
  q.first = 3, q.last = 5;
  im = renderPlan(t, {}, q, &layout);
  EXPECT_GT(pixelAt(im, int(c.x), int(c.y - L)).r, 0.5f) << "heading 0 points +z (up)";
  EXPECT_LT(pixelAt(im, int(c.x + L), int(c.y)).r, 0.1f);
  EXPECT_LT(pixelAt(im, int(c.x), int(c.y + L)).r, 0.1f);
}

TEST(PlanView, ControlVerticesAreCrossesAndTheUnderlayIsDrawn) {
  auto t = sample();
  auto tracks = sampleTracks();
  tracks[0].controlVertices = {{-4, 6}, {0, 8}};
  Scene set;
  Model m;
  Primitive cube;
  cube.shape = Shape::Cube;
  cube.scale = tableVec(Vec3(4.0));
  m.primitives = {cube};
  Solid s;
  csgLeaf(s.tree, 0);
  m.solids = {s};
  set.models = {m};
  set.instances = {{0, Mat4(1.0), {}}};
  auto req = sampleRequest();
  req.underlay = &set;
  const Image im = renderPlan(t, tracks, req, nullptr);
  const glm::dvec2 cv = planPixel(req.projection, {-4, 6});
  EXPECT_GT(pixelAt(im, int(cv.x), int(cv.y)).g, 0.3f) << "a cross at the vertex";
  // The cube's top edge at z = +2 (4 across about the origin), x = 0.5: grey, not ground.
  const glm::dvec2 edge = planPixel(req.projection, {0.5, 2.0});
  // In perspective the top face (y = 2) leans outward: look along the column above.
  float best = 0;
  for (int dy = -8; dy <= 0; ++dy)
    best = std::max(best, pixelAt(im, int(edge.x), int(edge.y) + dy).r);
  EXPECT_GT(best, 0.1f);
}

TEST(PlanView, SameInputSameBytes) {
  const auto t = sample();
  const Image a = renderPlan(t, sampleTracks(), sampleRequest());
  const Image b = renderPlan(t, sampleTracks(), sampleRequest());
  EXPECT_EQ(a.rgb, b.rgb);
}

TEST(PlanView, FitTakesInEverything) {
  const auto t = sample();
  const PlanProjection p = fitPlan(t, sampleTracks(), {}, {}, false, 0, 300);
  for (const auto& r : t.rows) {
    const glm::dvec2 px = planPixel(p, {r.position[0], r.position[2]});
    EXPECT_GT(px.x, 0);
    EXPECT_LT(px.x, 300);
    EXPECT_GT(px.y, 0);
    EXPECT_LT(px.y, 300);
  }
  EXPECT_NEAR(p.centre.x, 1, 1e-9);  // x from -6 to 8
}

}  // namespace
}  // namespace ctl::runtime
