#include "runtime/trace/camera.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ctl::runtime {
namespace {

void expectVec(const Vec3& got, const Vec3& want, double tol = 1e-12) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(got.z, want.z, tol);
}

double angleBetween(const Vec3& a, const Vec3& b) {
  return glm::degrees(
      std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)));
}

TEST(Camera, HeadingZeroLooksAlongPlusZ) {
  Camera c;
  const CameraFrame f = cameraFrame(c, 64, 48);
  expectVec(primaryRay(f, 32, 24).direction, {0, 0, 1});
  expectVec(f.right, {1, 0, 0});
  expectVec(f.up, {0, 1, 0});
}

TEST(Camera, PositiveHeadingTurnsPlusZTowardPlusX) {
  expectVec(viewDirection(90, 0), {1, 0, 0});
  expectVec(viewDirection(30, 0), {0.5, 0, std::sqrt(3.0) / 2});
  expectVec(viewDirection(-90, 0), {-1, 0, 0});
  Camera c;
  c.heading = 90;
  const CameraFrame f = cameraFrame(c, 64, 48);
  expectVec(f.forward, {1, 0, 0});
  expectVec(f.right, {0, 0, -1});  // looking along +x, -z is on the right
}

TEST(Camera, PositiveTiltLooksUp) {
  Camera c;
  c.tilt = 30;
  const CameraFrame f = cameraFrame(c, 64, 48);
  expectVec(f.forward, {0, 0.5, std::sqrt(3.0) / 2});
  EXPECT_NEAR(glm::dot(f.up, f.forward), 0, 1e-15);
  EXPECT_GT(f.up.y, 0);
  EXPECT_LT(f.up.z, 0);
}

TEST(Camera, LensAngleIsTheHorizontalFieldOfView) {
  Camera c;
  c.lensAngle = 50;
  const CameraFrame f = cameraFrame(c, 64, 48);
  EXPECT_NEAR(angleBetween(primaryRay(f, 0, 24).direction, primaryRay(f, 64, 24).direction), 50,
              1e-9);
  // Square pixels: the vertical field follows from the image's aspect.
  EXPECT_NEAR(std::tan(glm::radians(0.5 * angleBetween(primaryRay(f, 32, 0).direction,
                                                       primaryRay(f, 32, 48).direction))),
              std::tan(glm::radians(25.0)) * 48 / 64, 1e-12);
  EXPECT_NEAR(lensAngleForScreen(1, 1), 53.130102354, 1e-8);
}

TEST(Camera, ImageTopLeftIsUpAndLeft) {
  Camera c;
  const CameraFrame f = cameraFrame(c, 64, 48);
  const Vec3 d = primaryRay(f, 0, 0).direction;
  EXPECT_LT(d.x, 0);
  EXPECT_GT(d.y, 0);
}

TEST(Camera, ScreenRotationRollsTheCameraClockwise) {
  Camera c;
  c.screenRotation = 90;
  const CameraFrame f = cameraFrame(c, 64, 64);
  expectVec(f.up, {1, 0, 0});
  expectVec(f.right, {0, -1, 0});
  // A point up in the world now appears on the image's left: the picture turned
  // anticlockwise.
  const auto p = projectToImage(f, Vec3(0, 1, 5));
  ASSERT_TRUE(p.has_value());
  EXPECT_LT(p->x, 32);
  EXPECT_NEAR(p->y, 32, 1e-9);
}

TEST(Camera, ProjectionInvertsPrimaryRays) {
  Camera c;
  c.position = {1, 2, -3};
  c.heading = 35;
  c.tilt = -12;
  c.screenRotation = 17;
  c.lensAngle = 40;
  const CameraFrame f = cameraFrame(c, 320, 240);
  for (auto [x, y] : {std::pair{10.5, 20.25}, std::pair{160.0, 120.0}, std::pair{300.0, 7.0}}) {
    const Ray r = primaryRay(f, x, y);
    const auto p = projectToImage(f, r.origin + 17.0 * r.direction);
    ASSERT_TRUE(p.has_value());
    EXPECT_NEAR(p->x, x, 1e-9);
    EXPECT_NEAR(p->y, y, 1e-9);
  }
  EXPECT_FALSE(projectToImage(f, c.position - f.forward).has_value());
}

TEST(Camera, LookAtAimsAtTheTarget) {
  Camera c;
  lookAt(c, {0, 1, -6}, {0, 1, 0});
  EXPECT_DOUBLE_EQ(c.heading, 0);
  EXPECT_DOUBLE_EQ(c.tilt, 0);
  lookAt(c, {0, 0, 0}, {1, 1, 0});
  EXPECT_DOUBLE_EQ(c.heading, 90);
  EXPECT_NEAR(c.tilt, 45, 1e-12);
  const CameraFrame f = cameraFrame(c, 10, 10);
  expectVec(f.forward, glm::normalize(Vec3(1, 1, 0)));
}

TEST(Camera, ExplicitAspectOverridesTheImage) {
  Camera c;
  c.aspect = 50.0 / 36.0;  // the academy field ratio on a square image
  const CameraFrame f = cameraFrame(c, 100, 100);
  EXPECT_NEAR(f.halfWidth / f.halfHeight, 50.0 / 36.0, 1e-12);
}

}  // namespace
}  // namespace ctl::runtime
