// Frames from the table: the row transform of docs/table-format.md, the camera of the live
// shot, cue/cut, poses, schemes and colours, lights, the set — on small compiled scripts.
#include "runtime/trace/scene_from_table.h"

#include <gtest/gtest.h>

#include <cmath>

#include "runtime/trace/frame_transform.h"
#include "runtime/trace/tracer.h"
#include "tests/support/compiled_script.h"

namespace ctl::runtime {
namespace {

table::Table compile(const std::string& script) {
  return test_support::compiledTable("test.ctl", script);
}

Vec3 apply(const Mat4& m, Vec3 p) {
  return Vec3(m * glm::dvec4(p, 1.0));
}

void expectNear(Vec3 a, Vec3 b, double eps = 1e-9) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

TEST(FrameTransform, HeadingTurnsZTowardX) {
  table::Row r;
  r.position = {1, 2, 3};
  r.heading = 90;
  const Mat4 m = castTransform(r, Vec3(0.0));
  expectNear(apply(m, {0, 0, 0}), {1, 2, 3});
  expectNear(apply(m, {0, 0, 1}), {2, 2, 3});  // +z looks along +x
}

TEST(FrameTransform, TiltLooksUpAndTurnsAboutThePivot) {
  table::Row r;
  r.tilt = 90;
  const Vec3 pivot(0, 1, 0);
  const Mat4 m = castTransform(r, pivot);
  expectNear(apply(m, pivot), pivot);          // the pivot stays put
  expectNear(apply(m, {0, 1, 1}), {0, 2, 0});  // +z turns up
}

TEST(FrameTransform, ScaleAndSquashKeepTheVolumeShape) {
  table::Row r;
  r.scale = 2;
  r.squash = 0.5;
  r.squashAxis = {0, 1, 0};
  const Mat4 m = castTransform(r, Vec3(0.0));
  expectNear(apply(m, {0, 1, 0}), {0, 1, 0});                   // 2 · 0.5 along y
  expectNear(apply(m, {1, 0, 0}), {2 / std::sqrt(0.5), 0, 0});  // 2 / √0.5 across
  EXPECT_NEAR(glm::determinant(glm::dmat3(m)), 8.0, 1e-9);
}

TEST(FrameTransform, ExtraRotationComesBeforeTiltAndHeading) {
  table::Row r;
  r.heading = 90;
  r.rotation = 90;
  r.rotationAxis = {1, 0, 0};  // in the object's own space: +z turns to −y, +y to +z first
  const Mat4 m = castTransform(r, Vec3(0.0));
  expectNear(apply(m, {0, 0, 1}), {0, -1, 0});
  expectNear(apply(m, {0, 1, 0}), {1, 0, 0});  // then the heading takes +z to +x
}

TEST(FrameTransform, CameraShakeFoldsIntoTheView) {
  table::Row r;
  r.heading = 30;
  r.tilt = 10;
  r.zoom = 40;
  Camera plain = cameraFromRow(r, 1.5);
  EXPECT_EQ(plain.heading, 30);
  EXPECT_EQ(plain.tilt, 10);
  EXPECT_EQ(plain.lensAngle, 40);
  EXPECT_EQ(plain.aspect, 1.5);
  r.rotation = 5;
  r.rotationAxis = {0, 0, 1};  // a roll about the view axis
  Camera rolled = cameraFromRow(r, 1.5);
  EXPECT_NEAR(rolled.heading, 30, 1e-9);
  EXPECT_NEAR(rolled.tilt, 10, 1e-9);
  EXPECT_NEAR(rolled.screenRotation, -5, 1e-9);
  r.rotationAxis = {1, 0, 0};  // a nod: tilt down by 5
  Camera nodded = cameraFromRow(r, 1.5);
  EXPECT_NEAR(nodded.heading, 30, 1e-9);
  EXPECT_NEAR(nodded.tilt, 5, 1e-9);
  EXPECT_NEAR(nodded.screenRotation, 0, 1e-9);
}

const char* kScript = R"(
scene "t" { start 1; end 6; width 64; set studio }
material red { color (1, 0, 0) }
material blue { color (0, 0, 1) }
material grey { color (0.5, 0.5, 0.5) }
model ball {
  primitive b = sphere { scale 0.5 }
  display b made_of red
}
model flat {
  primitive b = ellipsoid { scale (0.5, 0.2, 0.5) }
  display b made_of red
}
model floor {
  primitive p = plane
  display p made_of grey
}
set studio {
  model floor
  background (0.1, 0.2, 0.3)
  ambient (0.2, 0.15, 0.1)
  fog 0.01
  light sun = infinite { direction (0, -1, 1); intensity 0.8 }
}
cast a = ball { at (0, 1, 0); pivot (0, 0.5, 0); cycle bounce = ball flat; cue 2; cut 5 }
cast b = ball { at (2, 1, 0); scheme red = blue; color red (1, 1, 0) frames 3..4 }
camera near { at (0, 1, -5) }
camera far { at (0, 3, -15); lens 30deg }
shots { near 1..3; far 4..6 }
)";

TEST(SceneFromTable, FramesCarryTheTablesScene) {
  const table::Table t = compile(kScript);
  ASSERT_FALSE(t.rows.empty());
  EXPECT_EQ(imageHeight(t, 64), 46);
  TableScenes sc = prepareScenes(t);
  ASSERT_EQ(sc.models.size(), 3u);  // ball, flat, floor
  ASSERT_EQ(sc.staticInstances.size(), 1u);

  Scene s1 = sceneAt(sc, 1);
  EXPECT_EQ(s1.camera.position, Vec3(0, 1, -5));
  EXPECT_NEAR(s1.camera.aspect, 50.0 / 36.0, 1e-12);
  EXPECT_EQ(s1.instances.size(), 2u);  // floor and b: a is not cued yet
  EXPECT_EQ(s1.background, Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(s1.fog.density, 0.01);
  EXPECT_EQ(s1.ambient, Vec3(0.2, 0.15, 0.1));
  ASSERT_EQ(s1.lights.size(), 1u);  // the set's light: the script has none
  EXPECT_EQ(s1.lights[0].type, LightType::Infinite);
  EXPECT_NEAR(s1.lights[0].intensity, 0.8, 1e-12);

  Scene s2 = sceneAt(sc, 2);
  ASSERT_EQ(s2.instances.size(), 3u);
  const Instance& a2 = s2.instances[1];
  // The cycle runs from the scene's first frame, cued or not: ball, flat, ball, …
  EXPECT_EQ(sc.models[size_t(a2.model)].name, "flat");
  expectNear(apply(a2.transform, {0, 0, 0}), {0, 1, 0});
  EXPECT_EQ(sc.models[size_t(sceneAt(sc, 3).instances[1].model)].name, "ball");

  // b: its scheme everywhere; from frame 3 its colour key, which starts from the colour b
  // shows, blue's (its scheme replaces red), and reaches (1, 1, 0) at frame 4.
  const Instance& b2 = s2.instances[2];
  ASSERT_EQ(b2.overrides.size(), 1u);
  EXPECT_EQ(b2.overrides[0].material, "red");
  EXPECT_EQ(b2.overrides[0].replacement.name, "blue");
  EXPECT_EQ(b2.overrides[0].replacement.colour, (table::Vec3{0, 0, 1}));
  // Held by value: a reference into sceneAt's temporary dangled (AddressSanitizer:
  // stack-use-after-scope).
  const Instance b3 = sceneAt(sc, 3).instances[2];
  ASSERT_EQ(b3.overrides.size(), 1u);
  EXPECT_EQ(b3.overrides[0].replacement.name, "blue");
  EXPECT_EQ(b3.overrides[0].replacement.colour, (table::Vec3{0, 0, 1}));
  const Instance b4 = sceneAt(sc, 4).instances[2];
  ASSERT_EQ(b4.overrides.size(), 1u);
  EXPECT_EQ(b4.overrides[0].replacement.colour, (table::Vec3{1, 1, 0}));

  Scene s4 = sceneAt(sc, 4);
  EXPECT_EQ(s4.camera.position, Vec3(0, 3, -15));  // the second shot
  EXPECT_EQ(s4.camera.lensAngle, 30);
  EXPECT_EQ(sceneAt(sc, 6).instances.size(), 2u);  // a is cut after frame 5
}

// The pencil test's view (§4.3.2): a chosen camera, the set and one cast member.
TEST(SceneFromTable, AViewChoosesTheCameraAndTheCast) {
  const table::Table t = compile(kScript);
  TableScenes sc = prepareScenes(t);
  int a = 0, b = 0, far = 0;
  for (const auto& o : t.objects) {
    if (o.name == "a") a = o.code;
    if (o.name == "b") b = o.code;
    if (o.name == "far") far = o.code;
  }
  ASSERT_TRUE(a && b && far);
  FrameView onlyB;
  onlyB.camera = far;
  onlyB.allCast = false;
  onlyB.onlyCast = b;
  Scene s = sceneAt(sc, 2, onlyB);
  EXPECT_EQ(s.camera.position, Vec3(0, 3, -15));  // far, though the shot is near's
  ASSERT_EQ(s.instances.size(), 2u);              // the floor and b only
  expectNear(apply(s.instances[1].transform, {0, 0, 0}), {2, 1, 0});
  FrameView setOnly;
  setOnly.allCast = false;
  Scene bare = sceneAt(sc, 2, setOnly);
  EXPECT_EQ(bare.camera.position, Vec3(0, 1, -5));  // the shot's camera
  EXPECT_EQ(bare.instances.size(), 1u);             // the floor
}

TEST(SceneFromTable, SpotsAimedByHeadingAndTilt) {
  const table::Table t = compile(R"(
scene "t" { start 1; end 2 }
camera c { at (0, 1, -5) }
light s = spot { at (0, 5, 0); heading 90deg; tilt -30deg; angle 20deg; color (1, 0.5, 0) }
light d = spot { at (0, 5, 0); direction (0, -1, 0) }
light p = point { at (1, 2, 3); intensity 0.25 }
)");
  Scene s = sceneAt(prepareScenes(t), 1);
  EXPECT_EQ(s.ambient, Vec3(0.1));  // no set: the default ambient light
  ASSERT_EQ(s.lights.size(), 3u);
  EXPECT_EQ(s.lights[0].type, LightType::Spot);
  expectNear(s.lights[0].direction, {std::cos(glm::radians(30.0)), -0.5, 0});
  EXPECT_EQ(s.lights[0].spotAngle, 20);
  EXPECT_EQ(s.lights[0].colour, Vec3(1, 0.5, 0));
  expectNear(s.lights[1].direction, {0, -1, 0});
  EXPECT_EQ(s.lights[2].type, LightType::Point);
  EXPECT_EQ(s.lights[2].origin, Vec3(1, 2, 3));
  EXPECT_EQ(s.lights[2].intensity, 0.25);
}

TEST(SceneFromTable, ABallCoversTheMiddleOfThePicture) {
  const table::Table t = compile(R"(
scene "t" { start 1; end 1; width 64 }
material white { color (1, 1, 1) }
model ball {
  primitive b = sphere
  display b made_of white
}
cast a = ball { at (0, 0, 0) }
camera c { at (0, 0, -5); lens 40deg }
light key = point { at (0, 0, -10) }
)");
  RenderSettings rs;
  rs.width = 64;
  rs.height = imageHeight(t, 64);
  rs.samplesPerAxis = 1;
  Image img = render(sceneAt(prepareScenes(t), 1), rs);
  EXPECT_GT(pixelAt(img, 32, 23).r, 0.5f);  // the ball, lit from the camera's side
  EXPECT_EQ(pixelAt(img, 1, 1).r, 0.0f);    // the black background
}

TEST(SceneFromTable, MissingPoseIsAnError) {
  table::Table t = compile(kScript);
  for (auto& r : t.rows)
    if (r.frame == 2 && r.pose == "ball") r.pose = "nothing";
  TableScenes sc = prepareScenes(t);
  EXPECT_THROW(sceneAt(sc, 2), std::runtime_error);
}

}  // namespace
}  // namespace ctl::runtime
