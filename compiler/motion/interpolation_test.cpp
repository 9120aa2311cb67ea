#include "compiler/motion/interpolation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ctl {
namespace {

constexpr double kEps = 1e-9;
constexpr Interp kAll[] = {Interp::Linear, Interp::Faired, Interp::Constant, Interp::Accelerate,
                           Interp::Decelerate};

TEST(Interpolation, EndsAreExactForEveryKind) {
  for (Interp k : kAll) {
    EXPECT_EQ(ease(k, 0.0), 0.0) << interpName(k);
    EXPECT_EQ(ease(k, 1.0), 1.0) << interpName(k);
    EXPECT_EQ(value(k, 3.5, -7.25, 0.0), 3.5) << interpName(k);
    EXPECT_EQ(value(k, 3.5, -7.25, 1.0), -7.25) << interpName(k);
  }
}

TEST(Interpolation, Midpoints) {
  EXPECT_NEAR(ease(Interp::Linear, 0.5), 0.5, kEps);
  EXPECT_NEAR(ease(Interp::Faired, 0.5), 0.5, kEps);  // (1 − cos π/2)/2
  EXPECT_NEAR(ease(Interp::Constant, 0.5), 0.0, kEps);
  EXPECT_NEAR(ease(Interp::Accelerate, 0.5), 1.0 - std::sqrt(0.5), kEps);  // 1 − cos π/4
  EXPECT_NEAR(ease(Interp::Decelerate, 0.5), std::sqrt(0.5), kEps);        // sin π/4
  EXPECT_NEAR(value(Interp::Linear, 10, 20, 0.5), 15, kEps);
  EXPECT_NEAR(value(Interp::Faired, 10, 20, 0.5), 15, kEps);
  EXPECT_NEAR(value(Interp::Constant, 10, 20, 0.5), 10, kEps);
}

TEST(Interpolation, ClosedFormsAtQuarter) {
  using std::numbers::pi;
  EXPECT_NEAR(ease(Interp::Faired, 0.25), (1 - std::cos(pi / 4)) / 2, kEps);
  EXPECT_NEAR(ease(Interp::Accelerate, 0.25), 1 - std::cos(pi / 8), kEps);
  EXPECT_NEAR(ease(Interp::Decelerate, 0.25), std::sin(pi / 8), kEps);
}

TEST(Interpolation, AccelerateAndDecelerateMirrorEachOther) {
  for (double t = 0; t <= 1.0; t += 0.05)
    EXPECT_NEAR(ease(Interp::Accelerate, t), 1.0 - ease(Interp::Decelerate, 1.0 - t), kEps);
}

TEST(Interpolation, FairedIsSymmetric) {
  for (double t = 0; t <= 1.0; t += 0.05)
    EXPECT_NEAR(ease(Interp::Faired, t), 1.0 - ease(Interp::Faired, 1.0 - t), kEps);
}

TEST(Interpolation, MonotonicWhereItShouldBe) {
  for (Interp k : kAll) {
    double prev = ease(k, 0.0);
    for (int i = 1; i <= 1000; ++i) {
      double e = ease(k, i / 1000.0);
      if (k == Interp::Constant)
        EXPECT_GE(e, prev);
      else
        EXPECT_GT(e, prev) << interpName(k) << " at " << i;
      prev = e;
    }
  }
}

TEST(Interpolation, SpeedProfiles) {
  // Accelerate: steps grow; decelerate: steps shrink; faired: grow then shrink.
  auto step = [](Interp k, int i) { return ease(k, (i + 1) / 10.0) - ease(k, i / 10.0); };
  for (int i = 0; i + 1 < 10; ++i) {
    EXPECT_LT(step(Interp::Accelerate, i), step(Interp::Accelerate, i + 1));
    EXPECT_GT(step(Interp::Decelerate, i), step(Interp::Decelerate, i + 1));
    EXPECT_NEAR(step(Interp::Linear, i), 0.1, kEps);
  }
  EXPECT_LT(step(Interp::Faired, 0), step(Interp::Faired, 4));
  EXPECT_NEAR(step(Interp::Faired, 4), step(Interp::Faired, 5), kEps);
  EXPECT_GT(step(Interp::Faired, 5), step(Interp::Faired, 9));
}

TEST(Interpolation, ClampsOutOfRange) {
  for (Interp k : kAll) {
    EXPECT_EQ(ease(k, -1.0), 0.0);
    EXPECT_EQ(ease(k, 2.0), 1.0);
    EXPECT_EQ(value(k, 1, 2, -0.5), 1.0);
    EXPECT_EQ(value(k, 1, 2, 1.5), 2.0);
  }
}

TEST(Interpolation, InbetweensPerFrame) {
  Series s = inbetweens(Interp::Linear, 0, 10, 4);
  ASSERT_TRUE(s.ok());
  ASSERT_EQ(s.values.size(), 5u);
  for (int i = 0; i <= 4; ++i) EXPECT_NEAR(s.values[i], 2.5 * i, kEps);
}

TEST(Interpolation, ConstantHoldsThenJumps) {
  Series s = inbetweens(Interp::Constant, 2, 9, 3);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s.values, (std::vector<double>{2, 2, 2, 9}));
}

TEST(Interpolation, SingleFrameKeyTakesTheEndValue) {
  Series s = inbetweens(Interp::Faired, 2, 9, 0);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s.values, (std::vector<double>{9}));
}

TEST(Interpolation, NegativeSpanIsAnError) {
  Series s = inbetweens(Interp::Linear, 0, 1, -3);
  EXPECT_FALSE(s.ok());
  EXPECT_TRUE(s.values.empty());
}

TEST(Interpolation, Names) {
  EXPECT_EQ(interpName(Interp::Faired), "faired");
  EXPECT_EQ(interpName(Interp::Decelerate), "decelerate");
}

}  // namespace
}  // namespace ctl
