#include "compiler/motion/heading.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ctl {
namespace {

constexpr double kEps = 1e-9;

TEST(Heading, DirectionConvention) {
  glm::dvec3 z = headingDirection(0);
  EXPECT_NEAR(z.x, 0, kEps);
  EXPECT_NEAR(z.y, 0, kEps);
  EXPECT_NEAR(z.z, 1, kEps);
  glm::dvec3 x = headingDirection(90);
  EXPECT_NEAR(x.x, 1, kEps);
  EXPECT_NEAR(x.z, 0, kEps);
  glm::dvec3 back = headingDirection(180);
  EXPECT_NEAR(back.z, -1, kEps);
  glm::dvec3 w = headingDirection(-90);
  EXPECT_NEAR(w.x, -1, kEps);
  glm::dvec3 d = headingDirection(30);
  EXPECT_NEAR(d.x, 0.5, kEps);
  EXPECT_NEAR(d.z, std::sqrt(3.0) / 2, kEps);
}

TEST(Heading, PointAtPlusXIs90) {
  auto h = headingToward({0, 0}, {5, 0});
  ASSERT_TRUE(h.has_value());
  EXPECT_NEAR(*h, 90, kEps);
}

TEST(Heading, PointInEachQuadrant) {
  EXPECT_NEAR(*headingToward({0, 0}, {0, 3}), 0, kEps);
  EXPECT_NEAR(*headingToward({0, 0}, {0, -3}), 180, kEps);
  EXPECT_NEAR(*headingToward({0, 0}, {-3, 0}), 270, kEps);
  EXPECT_NEAR(*headingToward({0, 0}, {1, 1}), 45, kEps);
  EXPECT_NEAR(*headingToward({0, 0}, {-1, -1}), 225, kEps);
  // From a camera at (2, -4) to the point (2, 1): straight along +z.
  EXPECT_NEAR(*headingToward({2, -4}, {2, 1}), 0, kEps);
  // From (1, 1) to (2, 1): along +x.
  EXPECT_NEAR(*headingToward({1, 1}, {2, 1}), 90, kEps);
}

TEST(Heading, PointRoundTripsWithDirection) {
  for (double a = 0; a < 360; a += 17.5) {
    glm::dvec3 d = headingDirection(a);
    EXPECT_NEAR(*headingOf({d.x, d.z}), a, 1e-9) << a;
  }
}

TEST(Heading, SamePointHasNoHeading) {
  EXPECT_FALSE(headingToward({3, 4}, {3, 4}).has_value());
  EXPECT_FALSE(headingOf({0, 0}).has_value());
}

TEST(Heading, Normalise) {
  EXPECT_NEAR(normaliseHeading(370), 10, kEps);
  EXPECT_NEAR(normaliseHeading(-10), 350, kEps);
  EXPECT_NEAR(normaliseHeading(720), 0, kEps);
  EXPECT_NEAR(normaliseHeading(-720), 0, kEps);
  EXPECT_LT(normaliseHeading(-1e-15), 360.0);
  EXPECT_GE(normaliseHeading(-1e-15), 0.0);
  EXPECT_NEAR(normaliseTurn(190), -170, kEps);
  EXPECT_NEAR(normaliseTurn(180), 180, kEps);
  EXPECT_NEAR(normaliseTurn(-180), 180, kEps);
  EXPECT_NEAR(normaliseTurn(-170), -170, kEps);
  EXPECT_NEAR(normaliseTurn(540), 180, kEps);
}

TEST(Heading, UnwrapNearKeepsSeriesContinuous) {
  EXPECT_NEAR(unwrapNear(2, 359), 362, kEps);
  EXPECT_NEAR(unwrapNear(358, 1), -2, kEps);
  EXPECT_NEAR(unwrapNear(90, 90 + 720), 810, kEps);
  EXPECT_NEAR(unwrapNear(180, 0), 180, kEps);  // a tie goes up
}

TEST(Heading, RevolveClockwiseAndAnticlockwise) {
  Series cw = revolve(10, 90, Turn::Clockwise, 3);
  ASSERT_TRUE(cw.ok());
  ASSERT_EQ(cw.values.size(), 4u);
  EXPECT_NEAR(cw.values[0], 10, kEps);
  EXPECT_NEAR(cw.values[1], 40, kEps);
  EXPECT_NEAR(cw.values[3], 100, kEps);
  Series acw = revolve(10, 90, Turn::Anticlockwise, 3);
  ASSERT_TRUE(acw.ok());
  EXPECT_NEAR(acw.values[3], -80, kEps);
  EXPECT_NEAR(normaliseHeading(acw.values[3]), 280, kEps);
}

TEST(Heading, RevolveSeveralTurnsIsNotWrapped) {
  Series r = revolve(0, 720, Turn::Clockwise, 8, Interp::Faired);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.values.back(), 720, kEps);
  EXPECT_NEAR(r.values[4], 360, kEps);
  for (size_t i = 1; i < r.values.size(); ++i) EXPECT_GT(r.values[i], r.values[i - 1]);
}

TEST(Heading, RevolveErrors) {
  EXPECT_FALSE(revolve(0, -90, Turn::Clockwise, 4).ok());
  EXPECT_FALSE(revolve(0, NAN, Turn::Clockwise, 4).ok());
  EXPECT_FALSE(revolve(0, 90, Turn::Clockwise, -1).ok());
}

TEST(Heading, PanShortestWay) {
  Series p = pan(350, 10, 2, PanWay::Shortest, Interp::Linear);
  ASSERT_TRUE(p.ok());
  EXPECT_NEAR(p.values[0], 350, kEps);
  EXPECT_NEAR(p.values[1], 360, kEps);
  EXPECT_NEAR(p.values[2], 370, kEps);
  EXPECT_NEAR(normaliseHeading(p.values[2]), 10, kEps);
  Series q = pan(10, 350, 2, PanWay::Shortest, Interp::Linear);
  EXPECT_NEAR(q.values[2], -10, kEps);
  Series half = pan(0, 180, 2, PanWay::Shortest, Interp::Linear);
  EXPECT_NEAR(half.values[2], 180, kEps);  // exactly 180° goes clockwise
}

TEST(Heading, PanAsWritten) {
  Series p = pan(10, 350, 4, PanWay::AsWritten, Interp::Linear);
  ASSERT_TRUE(p.ok());
  EXPECT_NEAR(p.values[2], 180, kEps);
  EXPECT_NEAR(p.values[4], 350, kEps);
}

TEST(Heading, PanIsFairedByDefault) {
  Series p = pan(0, 90, 4);
  ASSERT_TRUE(p.ok());
  EXPECT_NEAR(p.values[1], 90 * (1 - std::cos(std::numbers::pi / 4)) / 2, kEps);
  EXPECT_NEAR(p.values[2], 45, kEps);
  EXPECT_FALSE(pan(0, 90, -2).ok());
}

}  // namespace
}  // namespace ctl
