#include "table/rotation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ctl {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(Rotation, HeadingAndTiltFollowSpec12) {
  // +z looks along (sin h cos t, sin t, cos h cos t): the runtime's view direction.
  for (double h : {0.0, 30.0, 90.0, -135.0})
    for (double t : {0.0, 20.0, -45.0}) {
      glm::dvec3 d = orientation(h, t) * glm::dvec3(0, 0, 1);
      EXPECT_NEAR(d.x, std::sin(h * kDeg) * std::cos(t * kDeg), 1e-12);
      EXPECT_NEAR(d.y, std::sin(t * kDeg), 1e-12);
      EXPECT_NEAR(d.z, std::cos(h * kDeg) * std::cos(t * kDeg), 1e-12);
    }
  glm::dvec3 x = headingMatrix(90) * glm::dvec3(0, 0, 1);  // +z turns toward +x
  EXPECT_NEAR(x.x, 1, 1e-12);
}

TEST(Rotation, AxisAngleIsCanonical) {
  AxisAngle a = axisAngleOf(axisRotation({0, 0, 1}, -12));
  EXPECT_NEAR(a.degrees, -12, 1e-9);  // the axis keeps its positive sense; the angle is signed
  EXPECT_NEAR(a.axis.z, 1, 1e-12);
  AxisAngle b = axisAngleOf(axisRotation({0, 0, -2}, 12));
  EXPECT_NEAR(b.degrees, -12, 1e-9);
  EXPECT_NEAR(b.axis.z, 1, 1e-12);
  AxisAngle id = axisAngleOf(glm::dmat3(1.0));
  EXPECT_EQ(id.degrees, 0);
  EXPECT_EQ(id.axis, glm::dvec3(0, 1, 0));
  // Round trip of an arbitrary rotation.
  glm::dvec3 k = glm::dvec3(1, 2, -0.5) / std::sqrt(5.25);
  AxisAngle c = axisAngleOf(axisRotation(k, 70));
  glm::dmat3 back = axisRotation(c.axis, c.degrees), want = axisRotation(k, 70);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(back[i][j], want[i][j], 1e-12);
}

}  // namespace
}  // namespace ctl
