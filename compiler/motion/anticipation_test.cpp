#include "compiler/motion/anticipation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ctl {
namespace {

constexpr double kEps = 1e-9;

double faired(double t) {
  return (1 - std::cos(std::numbers::pi * t)) / 2;
}

TEST(Anticipation, OutAndBackFaired) {
  // 12 frames, 2/3 out: back 3 units over offsets 0..8, return over 8..12.
  Series s = anticipation(3, 12);
  ASSERT_TRUE(s.ok()) << s.error;
  ASSERT_EQ(s.values.size(), 13u);
  EXPECT_EQ(s.values.front(), 0.0);
  EXPECT_EQ(s.values.back(), 0.0);  // at its own position when the action starts
  EXPECT_EQ(s.values[8], -3.0);     // the wind-up extreme
  for (int k = 0; k <= 8; ++k) EXPECT_NEAR(s.values[k], -3 * faired(k / 8.0), kEps) << k;
  for (int k = 8; k <= 12; ++k)
    EXPECT_NEAR(s.values[k], -3 * (1 - faired((k - 8) / 4.0)), kEps) << k;
}

TEST(Anticipation, OppositeToTheMotionAndNeverPastTheExtreme) {
  Series s = anticipation(2, 9);
  ASSERT_TRUE(s.ok());
  for (double v : s.values) {
    EXPECT_LE(v, 0.0);
    EXPECT_GE(v, -2.0);
  }
  // Monotonic out, monotonic back.
  int m = 6;
  for (int k = 1; k <= m; ++k) EXPECT_LT(s.values[k], s.values[k - 1]);
  for (int k = m + 1; k <= 9; ++k) EXPECT_GT(s.values[k], s.values[k - 1]);
}

TEST(Anticipation, WindUpIsSlowerThanTheRelease) {
  Series s = anticipation(4, 15);
  ASSERT_TRUE(s.ok());
  double fastestOut = 0, fastestBack = 0;
  for (int k = 1; k <= 10; ++k) fastestOut = std::max(fastestOut, s.values[k - 1] - s.values[k]);
  for (int k = 11; k <= 15; ++k) fastestBack = std::max(fastestBack, s.values[k] - s.values[k - 1]);
  EXPECT_LT(fastestOut, fastestBack);
}

TEST(Anticipation, EvenSplitAndTinyWindUp) {
  Series s = anticipation(1, 4, 0.5);
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(s.values[1], -0.5, kEps);
  EXPECT_EQ(s.values[2], -1.0);
  EXPECT_NEAR(s.values[3], -0.5, kEps);
  Series two = anticipation(1, 2, 0.9);  // the split is kept within 1..frames − 1
  ASSERT_TRUE(two.ok());
  EXPECT_EQ(two.values, (std::vector<double>{0, -1, 0}));
  Series none = anticipation(0, 5);
  ASSERT_TRUE(none.ok());
  for (double v : none.values) EXPECT_EQ(v, 0.0);
}

TEST(Anticipation, OffsetsPointAgainstTheComingMotion) {
  AnticipationPath p = anticipationOffsets({3, 0, 4}, 5, 6);  // moving toward +x+z
  ASSERT_TRUE(p.ok()) << p.error;
  ASSERT_EQ(p.offsets.size(), 7u);
  glm::dvec3 extreme = p.offsets[4];
  EXPECT_NEAR(extreme.x, -3, kEps);
  EXPECT_NEAR(extreme.y, 0, kEps);
  EXPECT_NEAR(extreme.z, -4, kEps);
  EXPECT_EQ(p.offsets.front(), glm::dvec3(0));
  EXPECT_EQ(p.offsets.back(), glm::dvec3(0));
}

TEST(Anticipation, InvalidArgumentsAreErrors) {
  EXPECT_FALSE(anticipation(1, 1).ok());
  EXPECT_FALSE(anticipation(1, 0).ok());
  EXPECT_FALSE(anticipation(1, -4).ok());
  EXPECT_FALSE(anticipation(-1, 8).ok());
  EXPECT_FALSE(anticipation(NAN, 8).ok());
  EXPECT_FALSE(anticipation(1, 8, 0).ok());
  EXPECT_FALSE(anticipation(1, 8, 1).ok());
  EXPECT_FALSE(anticipationOffsets({0, 0, 0}, 1, 8).ok());
  EXPECT_FALSE(anticipationOffsets({1, 0, 0}, 1, 1).ok());
  EXPECT_TRUE(anticipationOffsets({1, 0, 0}, 1, 1).offsets.empty());
}

}  // namespace
}  // namespace ctl
