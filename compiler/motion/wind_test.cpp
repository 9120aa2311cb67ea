#include "compiler/motion/wind.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/matrix.hpp>
#include <numbers>

namespace ctl {
namespace {

constexpr double kEps = 1e-9;

TEST(Wind, StrengthTable) {
  // §5.3.2: 0, 1, 3, 7, 15, 31, 63, 127, 255, 511, 1023, 2047, 4095.
  const int table[] = {0, 1, 3, 7, 15, 31, 63, 127, 255, 511, 1023, 2047, 4095};
  for (int b = 0; b <= 12; ++b) {
    ASSERT_TRUE(windStrength(b).has_value());
    EXPECT_EQ(*windStrength(b), table[b]) << "B = " << b;
    EXPECT_EQ(*windStrength(b), std::lround(std::pow(2.0, b)) - 1);
  }
  EXPECT_FALSE(windStrength(-1).has_value());
  EXPECT_FALSE(windStrength(13).has_value());
}

TEST(Wind, WhichMassesItMoves) {
  EXPECT_TRUE(windMoves(*windStrength(5), 25));   // S = 31 ≥ 25
  EXPECT_FALSE(windMoves(*windStrength(4), 25));  // S = 15 < 25
  EXPECT_TRUE(windMoves(31, 31));                 // not less than the mass: moved
  EXPECT_FALSE(windMoves(31, 31.5));
  EXPECT_FALSE(windMoves(0, 0.001));  // calm moves nothing
  EXPECT_TRUE(windMoves(4095, 4095));
  EXPECT_FALSE(windMoves(4095, 4095.5));  // immune
  EXPECT_FALSE(windMoves(4095, 0));
  // A moderate wind (4) moves only masses below 15 units; a hurricane all below 4095.
  EXPECT_TRUE(windMoves(*windStrength(4), 14));
  EXPECT_TRUE(windMoves(*windStrength(12), 4000));
}

TEST(Wind, RampFramesDefault) {
  for (int b = 0; b <= 12; ++b) EXPECT_EQ(*windRampFrames(b), 2 * (13 - b));
  EXPECT_EQ(*windRampFrames(0), 26);
  EXPECT_EQ(*windRampFrames(12), 2);
  EXPECT_FALSE(windRampFrames(13).has_value());
  EXPECT_EQ(windEffect({5, 0}, 25).rampFrames, 16);
}

TEST(Wind, Fig52ForceFiveMassTwentyFive) {
  WindEffect e = windEffect({5, 90}, 25);
  ASSERT_TRUE(e.ok()) << e.error;
  EXPECT_TRUE(e.affected);
  EXPECT_FALSE(e.immune);
  EXPECT_EQ(e.strength, 31);
  EXPECT_NEAR(e.maxTilt, 31.0 / 25.0, kEps);  // k·S/mass, k = 1, degrees
  EXPECT_NEAR(e.acceleration, 0.01 * 31.0 / 25.0, kEps);
  // From 90° (+x) it blows toward −x.
  EXPECT_NEAR(e.downwind.x, -1, kEps);
  EXPECT_NEAR(e.downwind.y, 0, kEps);
  // The documented drift: 0.62 units at 10 frames, 2.48 at 20, growing every frame.
  EXPECT_NEAR(windAt(e, 10).offset.x, -0.62, kEps);
  EXPECT_NEAR(windAt(e, 20).offset.x, -2.48, kEps);
  for (int k = 1; k <= 40; ++k) {
    EXPECT_NEAR(-windAt(e, k).offset.x, 0.5 * e.acceleration * k * k, kEps);
    EXPECT_NEAR(windAt(e, k).offset.y, 0, kEps);
    EXPECT_GT(-windAt(e, k).offset.x, -windAt(e, k - 1).offset.x);
  }
}

TEST(Wind, TiltRampIsFairedOverTwiceThirteenMinusB) {
  WindEffect e = windEffect({5, 0}, 25);
  ASSERT_TRUE(e.ok());
  const int r = 16;
  EXPECT_EQ(windAt(e, 0).tilt, 0.0);
  for (int k = 0; k <= r; ++k)
    EXPECT_NEAR(windAt(e, k).tilt, e.maxTilt * (1 - std::cos(std::numbers::pi * k / r)) / 2, kEps)
        << k;
  EXPECT_NEAR(windAt(e, r / 2).tilt, e.maxTilt / 2, kEps);
  EXPECT_LT(windAt(e, r - 1).tilt, e.maxTilt);
  EXPECT_EQ(windAt(e, r).tilt, e.maxTilt);
  EXPECT_EQ(windAt(e, r + 10).tilt, e.maxTilt);
  // Faster for a stronger wind: B = 10 reaches its tilt in 6 frames.
  WindEffect g = windEffect({10, 0}, 25);
  EXPECT_EQ(g.rampFrames, 6);
  EXPECT_EQ(windAt(g, 6).tilt, g.maxTilt);
  EXPECT_NEAR(g.maxTilt, 1023.0 / 25.0, kEps);
}

TEST(Wind, RampFramesOverride) {
  WindSettings s;
  s.rampFrames = 10;
  WindEffect e = windEffect({5, 0}, 25, s);
  ASSERT_TRUE(e.ok());
  EXPECT_EQ(e.rampFrames, 10);
  EXPECT_NEAR(windAt(e, 5).tilt, e.maxTilt / 2, kEps);
  EXPECT_EQ(windAt(e, 10).tilt, e.maxTilt);
}

TEST(Wind, UnaffectedAndImmuneStayPut) {
  WindEffect heavy = windEffect({4, 0}, 25);
  ASSERT_TRUE(heavy.ok());
  EXPECT_FALSE(heavy.affected);
  EXPECT_FALSE(heavy.immune);
  EXPECT_EQ(heavy.maxTilt, 0.0);
  WindEffect building = windEffect({12, 0}, 5000);
  ASSERT_TRUE(building.ok());
  EXPECT_TRUE(building.immune);
  EXPECT_FALSE(building.affected);
  for (const WindFrame& f : windFrames(building, 30)) {
    EXPECT_EQ(f.tilt, 0.0);
    EXPECT_EQ(f.offset, glm::dvec2(0.0));
  }
  WindEffect calm = windEffect({0, 0}, 0.5);
  EXPECT_FALSE(calm.affected);
}

TEST(Wind, TiltIsCappedAndSaysSo) {
  WindEffect e = windEffect({12, 0}, 1);  // 4095°
  ASSERT_TRUE(e.ok());
  EXPECT_TRUE(e.tiltLimited);
  EXPECT_EQ(e.maxTilt, 90.0);
  WindSettings s;
  s.tiltLimit = 180;
  EXPECT_NEAR(windEffect({12, 0}, 100, s).maxTilt, 40.95, kEps);
  EXPECT_FALSE(windEffect({12, 0}, 100).tiltLimited);
}

TEST(Wind, DirectionFollowsTheHeadingConvention) {
  // From +z (0°) it blows toward −z; from 270° (−x) toward +x.
  EXPECT_NEAR(downwindOf({3, 0}).y, -1, kEps);
  EXPECT_NEAR(downwindOf({3, 270}).x, 1, kEps);
  WindEffect e = windEffect({6, 225}, 10);  // from −x −z, toward +x +z
  ASSERT_TRUE(e.ok());
  glm::dvec2 off = windAt(e, 10).offset;
  EXPECT_NEAR(off.x, off.y, kEps);
  EXPECT_GT(off.x, 0);
  EXPECT_NEAR(std::hypot(off.x, off.y), 0.5 * e.acceleration * 100, kEps);
}

TEST(Wind, CarriedDriftSpeedAndScale) {
  WindSettings s;
  s.initialSpeed = 0.5;
  s.scale = 0.02;
  WindEffect e = windEffect({5, 180}, 25, s);  // toward +z
  ASSERT_TRUE(e.ok());
  EXPECT_NEAR(e.acceleration, 0.02 * 1.24, kEps);
  EXPECT_NEAR(windAt(e, 4).offset.y, 0.5 * 4 + 0.5 * e.acceleration * 16, kEps);
}

TEST(Wind, FramesList) {
  WindEffect e = windEffect({5, 0}, 25);
  std::vector<WindFrame> f = windFrames(e, 20);
  ASSERT_EQ(f.size(), 20u);
  EXPECT_EQ(f[0].tilt, 0.0);
  EXPECT_EQ(f[0].offset, glm::dvec2(0.0));
  EXPECT_NEAR(f[19].offset.y, windAt(e, 19).offset.y, kEps);
  EXPECT_TRUE(windFrames(e, 0).empty());
  EXPECT_TRUE(windFrames(e, -4).empty());
  EXPECT_EQ(windAt(e, -3).tilt, 0.0);
}

TEST(Wind, InvalidArgumentsAreErrors) {
  EXPECT_FALSE(windEffect({13, 0}, 25).ok());
  EXPECT_FALSE(windEffect({-1, 0}, 25).ok());
  EXPECT_FALSE(windEffect({5, 0}, 0).ok());
  EXPECT_FALSE(windEffect({5, 0}, -3).ok());
  EXPECT_FALSE(windEffect({5, 0}, NAN).ok());
  EXPECT_FALSE(windEffect({5, NAN}, 25).ok());
  WindSettings s;
  s.scale = -1;
  EXPECT_FALSE(windEffect({5, 0}, 25, s).ok());
  s = {};
  s.tiltLimit = 0;
  EXPECT_FALSE(windEffect({5, 0}, 25, s).ok());
  s = {};
  s.rampFrames = -2;
  EXPECT_FALSE(windEffect({5, 0}, 25, s).ok());
  s = {};
  s.tiltGain = -1;
  EXPECT_FALSE(windEffect({5, 0}, 25, s).ok());
  WindEffect bad = windEffect({13, 0}, 25);
  EXPECT_TRUE(windFrames(bad, 10).empty());
  EXPECT_EQ(windAt(bad, 5).tilt, 0.0);
}

TEST(Wind, MatrixTiltsAboutThePivotThenDisplaces) {
  WindFrame f;
  f.tilt = 30;
  f.offset = {0.5, -0.25};
  glm::dvec2 down(1, 0);
  glm::dvec3 pivot(1, 2, 3);
  glm::dmat4 m = windMatrix(f, down, pivot);
  glm::dvec4 p = m * glm::dvec4(pivot, 1);
  EXPECT_NEAR(p.x, 1.5, kEps);
  EXPECT_NEAR(p.y, 2, kEps);
  EXPECT_NEAR(p.z, 2.75, kEps);
  // The top leans downwind (+x) by 30°.
  glm::dvec4 top = m * glm::dvec4(pivot + glm::dvec3(0, 1, 0), 1);
  EXPECT_NEAR(top.x - p.x, 0.5, kEps);
  EXPECT_NEAR(top.y - p.y, std::sqrt(3.0) / 2, kEps);
  EXPECT_NEAR(top.z - p.z, 0, kEps);
  // A point across the wind is not moved by the tilt.
  glm::dvec4 side = m * glm::dvec4(pivot + glm::dvec3(0, 0, 1), 1);
  EXPECT_NEAR(side.z - p.z, 1, kEps);
  EXPECT_NEAR(side.x - p.x, 0, kEps);
  EXPECT_NEAR(glm::determinant(glm::dmat3(m)), 1.0, kEps);
  // Any downwind direction: the top leans along it.
  glm::dvec2 diag(-std::sqrt(0.5), std::sqrt(0.5));
  glm::dmat4 m2 = windMatrix(f, diag, glm::dvec3(0));
  glm::dvec4 t2 = m2 * glm::dvec4(0, 1, 0, 1);
  EXPECT_NEAR(t2.x - f.offset.x, 0.5 * diag.x, kEps);
  EXPECT_NEAR(t2.z - f.offset.y, 0.5 * diag.y, kEps);
}

TEST(Wind, MatrixWithoutTiltIsATranslation) {
  WindFrame f;
  f.offset = {2, 3};
  glm::dmat4 m = windMatrix(f, {0, 1}, glm::dvec3(5, 1, 5));
  glm::dvec4 q = m * glm::dvec4(7, 8, 9, 1);
  EXPECT_NEAR(q.x, 9, kEps);
  EXPECT_NEAR(q.y, 8, kEps);
  EXPECT_NEAR(q.z, 12, kEps);
}

}  // namespace
}  // namespace ctl
