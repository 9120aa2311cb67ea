#include "compiler/motion/squash.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace ctl {
namespace {

constexpr double kEps = 1e-9;

void expectNear(glm::dvec3 a, glm::dvec3 b) {
  EXPECT_NEAR(a.x, b.x, kEps);
  EXPECT_NEAR(a.y, b.y, kEps);
  EXPECT_NEAR(a.z, b.z, kEps);
}

TEST(Squash, PreservesVolume) {
  const glm::dvec3 dirs[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 2}, {1, 1, 1}, {-3, 0.5, 2}};
  for (glm::dvec3 d : dirs) {
    for (double s : {0.25, 0.5, 0.9, 1.0, 1.3, 2.0, 4.0}) {
      SquashScale m = squashStretch(d, s);
      ASSERT_TRUE(m.ok()) << m.error;
      EXPECT_NEAR(glm::determinant(m.scale), 1.0, kEps) << s;
    }
  }
}

TEST(Squash, StretchesAlongAndThinsAcross) {
  glm::dvec3 d = glm::normalize(glm::dvec3(1, 2, 2));
  SquashScale m = squashStretch(d * 3.0, 4.0);  // the direction's length does not matter
  ASSERT_TRUE(m.ok());
  expectNear(m.scale * d, 4.0 * d);
  glm::dvec3 across = glm::normalize(glm::cross(d, glm::dvec3(0, 0, 1)));
  expectNear(m.scale * across, 0.5 * across);  // 1/√4
  glm::dvec3 across2 = glm::cross(d, across);
  expectNear(m.scale * across2, 0.5 * across2);
  // Symmetric: a pure scale, no rotation.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(m.scale[i][j], m.scale[j][i], kEps);
}

TEST(Squash, VerticalSquashOnImpact) {
  SquashScale m = squashStretch({0, -1, 0}, 0.5);
  ASSERT_TRUE(m.ok());
  EXPECT_NEAR(m.scale[1][1], 0.5, kEps);
  EXPECT_NEAR(m.scale[0][0], std::sqrt(2.0), kEps);
  EXPECT_NEAR(m.scale[2][2], std::sqrt(2.0), kEps);
  EXPECT_NEAR(m.scale[0][1], 0, kEps);
}

TEST(Squash, FactorOneIsIdentity) {
  SquashScale m = squashStretch({0.3, 0.4, 0.5}, 1.0);
  ASSERT_TRUE(m.ok());
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(m.scale[i][j], i == j ? 1.0 : 0.0, kEps);
}

TEST(Squash, StretchFromSpeedUsesTheGain) {
  EXPECT_NEAR(stretchFromSpeed(0).factor, 1.0, kEps);
  EXPECT_NEAR(stretchFromSpeed(1).factor, 1.1, kEps);
  EXPECT_NEAR(stretchFromSpeed(5).factor, 1.5, kEps);
  StretchFactor fast = stretchFromSpeed(50);
  ASSERT_TRUE(fast.ok());
  EXPECT_TRUE(fast.limited);
  EXPECT_EQ(fast.factor, kDefaultMaxStretch);
  StretchSettings thesis{.gain = 0.01, .maxStretch = 3};
  EXPECT_NEAR(stretchFromSpeed(50, thesis).factor, 1.5, kEps);
}

TEST(Squash, StretchForVelocity) {
  SquashScale m = stretchForVelocity({0, 0, 5});
  ASSERT_TRUE(m.ok());
  EXPECT_NEAR(m.scale[2][2], 1.5, kEps);
  EXPECT_NEAR(m.scale[0][0], 1 / std::sqrt(1.5), kEps);
  EXPECT_NEAR(glm::determinant(m.scale), 1.0, kEps);
  SquashScale still = stretchForVelocity({0, 0, 0});
  ASSERT_TRUE(still.ok());
  EXPECT_EQ(still.scale, glm::dmat3(1.0));
}

TEST(Squash, InvalidArgumentsAreErrors) {
  EXPECT_FALSE(squashStretch({0, 0, 0}, 2).ok());
  EXPECT_FALSE(squashStretch({1, 0, 0}, 0).ok());
  EXPECT_FALSE(squashStretch({1, 0, 0}, -1).ok());
  EXPECT_FALSE(squashStretch({1, 0, 0}, NAN).ok());
  EXPECT_FALSE(squashStretch({NAN, 0, 0}, 2).ok());
  EXPECT_EQ(squashStretch({0, 0, 0}, 2).scale, glm::dmat3(1.0));
  EXPECT_FALSE(stretchFromSpeed(-1).ok());
  EXPECT_FALSE(stretchFromSpeed(INFINITY).ok());
  EXPECT_FALSE(stretchFromSpeed(1, {.gain = -0.1}).ok());
  EXPECT_FALSE(stretchFromSpeed(1, {.maxStretch = 0.5}).ok());
  EXPECT_FALSE(stretchForVelocity({1, 0, 0}, {.gain = -1}).ok());
  EXPECT_FALSE(stretchForVelocity({NAN, 0, 0}).ok());
}

}  // namespace
}  // namespace ctl
