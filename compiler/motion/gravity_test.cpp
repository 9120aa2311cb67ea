#include "compiler/motion/gravity.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ctl {
namespace {

constexpr double kEps = 1e-9;

// s = ut + at²/2 with a pointing down.
double law(double start, double u, double a, int k) {
  return start + u * k - 0.5 * a * k * k;
}

TEST(Gravity, DefaultIsTenUnitsPerFrameSquared) {
  Gravity g;
  EXPECT_EQ(g.g, 10.0);
  EXPECT_EQ(g.airResistance, 0.0);
  EXPECT_EQ(effectiveGravity(g), 10.0);
}

TEST(Gravity, PerSecondSquaredConversion) {
  EXPECT_NEAR(*perFrameSquared(9.81, 25), 9.81 / 625, kEps);
  EXPECT_NEAR(*perFrameSquared(250, 5), 10, kEps);
  EXPECT_FALSE(perFrameSquared(9.81, 0).has_value());
  EXPECT_FALSE(perFrameSquared(9.81, -25).has_value());
}

TEST(Gravity, FallFromRestFollowsTheLawToTheGround) {
  // From 350 at rest: y = 350 − 5k²; y(8) = 30, y(9) would be −55.
  GravityPath p = gravityFall(350, 0, 20, 0, Gravity{});
  ASSERT_TRUE(p.ok()) << p.error;
  EXPECT_EQ(p.impactFrame, 9);
  EXPECT_TRUE(p.hitGround);
  ASSERT_EQ(p.heights.size(), 10u);  // frames 10..20 after impact are dropped
  for (int k = 0; k <= 8; ++k) EXPECT_NEAR(p.heights[k], law(350, 0, 10, k), kEps) << k;
  EXPECT_EQ(p.heights[9], 0.0);  // stops on the ground
  // The crash: the last step is shorter than the free-fall step and than the step before.
  double last = p.heights[8] - p.heights[9];
  EXPECT_NEAR(last, 30, kEps);
  EXPECT_LT(last, law(350, 0, 10, 8) - law(350, 0, 10, 9));
  EXPECT_LT(last, p.heights[7] - p.heights[8]);
  EXPECT_NEAR(p.endSpeed, -30, kEps);
}

TEST(Gravity, CrashIsShorterThanTheFreeStepEvenWhenCrossingLate) {
  // From 400: y(8) = 80, y(9) would be −5. The last step (80) is shorter than the free step
  // (85) but longer than the one before (75): documented, not clamped further.
  GravityPath p = gravityFall(400, 0, 20, 0, Gravity{});
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.impactFrame, 9);
  EXPECT_NEAR(p.heights[8] - p.heights[9], 80, kEps);
  EXPECT_LT(p.heights[8] - p.heights[9], 85);
}

TEST(Gravity, ExactLandingIsNotShortened) {
  GravityPath p = gravityFall(500, 0, 20, 0, Gravity{});  // 500 − 5·10² = 0
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.impactFrame, 10);
  EXPECT_NEAR(p.heights[9] - p.heights[10], 95, kEps);
}

TEST(Gravity, AirResistanceHalvesTheDisplacement) {
  Gravity none, half;
  half.airResistance = 0.5;
  EXPECT_EQ(effectiveGravity(half), 5.0);
  GravityPath a = gravityFall(1000, 0, 10, 0, none);
  GravityPath b = gravityFall(1000, 0, 10, 0, half);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a.heights.size(), 11u);
  ASSERT_EQ(b.heights.size(), 11u);
  for (int k = 1; k <= 10; ++k) {
    EXPECT_NEAR(1000 - b.heights[k], 0.5 * (1000 - a.heights[k]), kEps) << k;
    EXPECT_NEAR(1000 - b.heights[k], 2.5 * k * k, kEps);
  }
}

TEST(Gravity, FullAirResistanceCancelsGravity) {
  Gravity g;
  g.airResistance = 1;
  GravityPath p = gravityFall(100, 0, 5, 0, g);
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.impactFrame, -1);
  for (double h : p.heights) EXPECT_EQ(h, 100);
}

TEST(Gravity, FallStopsAtTheEndHeightWhenAboveTheGround) {
  // Onto a table at 200: y = 350 − 5k² passes 200 between k = 5 (225) and 6 (170).
  GravityPath p = gravityFall(350, 200, 20, 0, Gravity{});
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.impactFrame, 6);
  EXPECT_FALSE(p.hitGround);
  EXPECT_EQ(p.heights.back(), 200.0);
  EXPECT_NEAR(p.heights[5], 225, kEps);
}

TEST(Gravity, GroundComesFirstWhenTheEndIsBelowIt) {
  Gravity g;
  g.ground = 50;
  GravityPath p = gravityFall(350, -100, 20, 0, g);
  ASSERT_TRUE(p.ok());
  EXPECT_TRUE(p.hitGround);
  EXPECT_EQ(p.heights.back(), 50.0);
  EXPECT_EQ(p.impactFrame, 8);  // 350 − 5·8² = 30 < 50; 350 − 5·7² = 105
}

TEST(Gravity, FallCarriesItsVerticalSpeed) {
  // Moving up at 20 per frame: rises to 20k − 5k², apex at k = 2 (+20), lands from 100 later.
  GravityPath p = gravityFall(100, 0, 30, 20, Gravity{});
  ASSERT_TRUE(p.ok());
  for (int k = 0; k < p.impactFrame; ++k) EXPECT_NEAR(p.heights[k], law(100, 20, 10, k), kEps);
  EXPECT_GT(p.heights[1], 100);
  EXPECT_EQ(p.initialSpeed, 20);
  // 100 + 20k − 5k² ≤ 0 first at k = 7 (100 + 140 − 245 = −5).
  EXPECT_EQ(p.impactFrame, 7);
  // A downward carried speed falls faster than from rest.
  GravityPath q = gravityFall(350, 0, 20, -30, Gravity{});
  ASSERT_TRUE(q.ok());
  EXPECT_LT(q.impactFrame, 9);
  EXPECT_NEAR(q.heights[1], 350 - 30 - 5, kEps);
}

TEST(Gravity, StillFallingAtTheLastFrame) {
  GravityPath p = gravityFall(1000, 0, 5, 0, Gravity{});
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.impactFrame, -1);
  ASSERT_EQ(p.heights.size(), 6u);
  EXPECT_NEAR(p.heights[5], 875, kEps);
  EXPECT_NEAR(p.endSpeed, -45, kEps);  // the last step, carried on
}

TEST(Gravity, RestingOnTheLevelLandsAtFrameZero) {
  GravityPath p = gravityFall(0, 0, 10, 0, Gravity{});
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.impactFrame, 0);
  EXPECT_EQ(p.heights, std::vector<double>{0});
}

TEST(Gravity, ThrowMeetsItsEndHeightAtItsEndFrame) {
  GravityPath p = gravityThrow(0, 50, 10, Gravity{});
  ASSERT_TRUE(p.ok()) << p.error;
  ASSERT_EQ(p.heights.size(), 11u);
  EXPECT_EQ(p.impactFrame, 10);
  EXPECT_NEAR(p.initialSpeed, 55, kEps);  // 50/10 + 10·10/2
  for (int k = 0; k <= 10; ++k) EXPECT_NEAR(p.heights[k], law(0, 55, 10, k), kEps) << k;
  EXPECT_EQ(p.heights.back(), 50.0);
}

TEST(Gravity, ThrowRisesAndFallsSymmetrically) {
  GravityPath p = gravityThrow(0, 0, 20, Gravity{});
  ASSERT_TRUE(p.ok());
  EXPECT_NEAR(p.initialSpeed, 100, kEps);
  EXPECT_NEAR(p.heights[10], 500, kEps);  // the apex
  for (int k = 0; k <= 20; ++k) {
    EXPECT_NEAR(p.heights[k], p.heights[20 - k], kEps);
    EXPECT_GE(p.heights[k], 0);
  }
  EXPECT_TRUE(p.hitGround);
}

TEST(Gravity, ThrowWithAirResistanceRisesHalfAsHigh) {
  // Fig 5.6: two spheres rising and falling, ar 0 and 0.5 side by side.
  Gravity half;
  half.airResistance = 0.5;
  GravityPath a = gravityThrow(0, 0, 20, Gravity{});
  GravityPath b = gravityThrow(0, 0, 20, half);
  ASSERT_TRUE(a.ok() && b.ok());
  for (int k = 0; k <= 20; ++k) EXPECT_NEAR(b.heights[k], 0.5 * a.heights[k], kEps);
  EXPECT_EQ(b.heights.back(), 0.0);
}

TEST(Gravity, ThrowInOuterSpaceIsLinear) {
  Gravity space;
  space.g = 0;
  GravityPath p = gravityThrow(10, 30, 4, space);
  ASSERT_TRUE(p.ok());
  EXPECT_NEAR(p.heights[1], 15, kEps);
  EXPECT_NEAR(p.heights[2], 20, kEps);
}

TEST(Gravity, InvalidArgumentsAreErrorsNotCrashes) {
  Gravity badAr;
  badAr.airResistance = 1.5;
  EXPECT_FALSE(gravityFall(100, 0, 10, 0, badAr).ok());
  EXPECT_FALSE(gravityThrow(0, 0, 10, badAr).ok());
  EXPECT_LT(effectiveGravity(badAr), 0);
  badAr.airResistance = -0.1;
  EXPECT_FALSE(gravityError(badAr).empty());
  Gravity badG;
  badG.g = -10;
  EXPECT_FALSE(gravityFall(100, 0, 10, 0, badG).ok());
  badG.g = NAN;
  EXPECT_FALSE(gravityThrow(0, 0, 10, badG).ok());
  EXPECT_FALSE(gravityFall(100, 0, 0, 0, Gravity{}).ok());
  EXPECT_FALSE(gravityFall(100, 0, -3, 0, Gravity{}).ok());
  EXPECT_FALSE(gravityThrow(0, 0, 0, Gravity{}).ok());
  EXPECT_FALSE(gravityFall(-5, -10, 10, 0, Gravity{}).ok());  // starts below the ground
  EXPECT_FALSE(gravityFall(10, 20, 10, 0, Gravity{}).ok());   // ends above its start
  EXPECT_FALSE(gravityThrow(0, -1, 10, Gravity{}).ok());      // ends below the ground
  EXPECT_FALSE(gravityFall(NAN, 0, 10, 0, Gravity{}).ok());
  GravityPath bad = gravityFall(10, 20, 10, 0, Gravity{});
  EXPECT_TRUE(bad.heights.empty());
}

}  // namespace
}  // namespace ctl
