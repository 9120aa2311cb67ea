#include "compiler/motion/stagger.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>

namespace ctl {
namespace {

constexpr double kEps = 1e-9;

std::vector<int> counts(const std::vector<int>& b) {
  std::vector<int> c;
  for (size_t i = 1; i < b.size(); ++i) c.push_back(b[i] - b[i - 1]);
  return c;
}

TEST(Stagger, BoundariesFollowTheDecelerationFunction) {
  // 40·sin(0°, 22.5°, 45°, 67.5°, 90°) = 0, 15.31, 28.28, 36.96, 40.
  std::vector<int> b = staggerBoundaries(40, 4);
  EXPECT_EQ(b, (std::vector<int>{0, 15, 28, 37, 40}));
  EXPECT_EQ(counts(b), (std::vector<int>{15, 13, 9, 3}));
}

TEST(Stagger, AllocationSumsToTheRangeAndShrinks) {
  for (int frames : {10, 24, 40, 57, 100, 250}) {
    for (int n = 1; n <= 8 && n <= frames; ++n) {
      std::vector<int> b = staggerBoundaries(frames, n);
      ASSERT_EQ(b.size(), static_cast<size_t>(n) + 1);
      std::vector<int> c = counts(b);
      EXPECT_EQ(std::accumulate(c.begin(), c.end(), 0), frames) << frames << "/" << n;
      EXPECT_EQ(b.front(), 0);
      EXPECT_EQ(b.back(), frames);
      for (int x : c) EXPECT_GE(x, 1);
      // Nearest frame to F·sin(π/2 · i/n) whenever no swing had to be given a frame.
      bool nudged = false;
      for (int i = 0; i <= n; ++i) {
        double real = frames * std::sin(std::numbers::pi / 2 * i / n);
        if (std::abs(b[i] - real) > 0.5 + kEps) nudged = true;
      }
      if (frames >= 4 * n * n) {
        EXPECT_FALSE(nudged) << frames << "/" << n;
      }
      // Successive swings get fewer frames once the real counts differ by two or more.
      for (int i = 0; i + 1 < n; ++i) {
        double d0 = frames * (std::sin(std::numbers::pi / 2 * (i + 1) / n) -
                              std::sin(std::numbers::pi / 2 * i / n));
        double d1 = frames * (std::sin(std::numbers::pi / 2 * (i + 2) / n) -
                              std::sin(std::numbers::pi / 2 * (i + 1) / n));
        if (d0 - d1 >= 2) {
          EXPECT_GT(c[i], c[i + 1]) << frames << "/" << n << " swing " << i;
        }
      }
    }
  }
}

TEST(Stagger, EverySwingGetsAFrameWhenCrowded) {
  std::vector<int> b = staggerBoundaries(12, 10);
  ASSERT_EQ(b.size(), 11u);
  for (int x : counts(b)) EXPECT_GE(x, 1);
  EXPECT_EQ(b.back(), 12);
  EXPECT_EQ(counts(staggerBoundaries(5, 5)), (std::vector<int>{1, 1, 1, 1, 1}));
  EXPECT_TRUE(staggerBoundaries(4, 5).empty());
  EXPECT_TRUE(staggerBoundaries(10, 0).empty());
}

TEST(Stagger, AmplitudesDecayLinearlyAndAlternate) {
  StaggerPlan p = stagger({.startFrame = 100, .endFrame = 140, .swings = 4, .amplitude = 12});
  ASSERT_TRUE(p.ok()) << p.error;
  ASSERT_EQ(p.extremes.size(), 5u);
  // A(1 − i/n) on alternate sides.
  const double want[] = {12, -9, 6, -3, 0};
  for (int i = 0; i <= 4; ++i) EXPECT_NEAR(p.extremes[i], want[i], kEps) << i;
  for (int i = 0; i + 1 < 4; ++i) {
    EXPECT_LT(std::abs(p.extremes[i + 1]), std::abs(p.extremes[i]));
    EXPECT_LT(p.extremes[i] * p.extremes[i + 1], 0);
  }
}

TEST(Stagger, ExponentialDecay) {
  StaggerPlan p = stagger({.startFrame = 0,
                           .endFrame = 40,
                           .swings = 4,
                           .amplitude = 8,
                           .decay = StaggerDecay::Exponential});
  ASSERT_TRUE(p.ok());
  const double want[] = {8, -4, 2, -1, 0};
  for (int i = 0; i <= 4; ++i) EXPECT_NEAR(p.extremes[i], want[i], kEps) << i;
  StaggerPlan q = stagger({.startFrame = 0,
                           .endFrame = 40,
                           .swings = 3,
                           .amplitude = 9,
                           .decay = StaggerDecay::Exponential,
                           .ratio = 1.0 / 3});
  ASSERT_TRUE(q.ok());
  EXPECT_NEAR(q.extremes[1], -3, kEps);
  EXPECT_NEAR(q.extremes[2], 1, kEps);
}

TEST(Stagger, NegativeAmplitudeStartsOnTheOtherSide) {
  StaggerPlan p = stagger({.startFrame = 0, .endFrame = 20, .swings = 2, .amplitude = -6});
  ASSERT_TRUE(p.ok());
  EXPECT_NEAR(p.extremes[0], -6, kEps);
  EXPECT_NEAR(p.extremes[1], 3, kEps);
}

TEST(Stagger, AnglePerFrameHitsTheExtremesAtTheBoundaries) {
  StaggerPlan p = stagger({.startFrame = 100, .endFrame = 140, .swings = 4, .amplitude = 12});
  ASSERT_TRUE(p.ok());
  ASSERT_EQ(p.angles.size(), 41u);
  for (int i = 0; i <= 4; ++i) EXPECT_NEAR(p.angles[p.boundaries[i]], p.extremes[i], kEps) << i;
  EXPECT_EQ(p.angles.front(), 12.0);
  EXPECT_EQ(p.angles.back(), 0.0);
}

TEST(Stagger, EachSwingIsTheAccelerationFunction) {
  StaggerPlan p = stagger({.startFrame = 0, .endFrame = 40, .swings = 4, .amplitude = 12});
  ASSERT_TRUE(p.ok());
  for (int i = 0; i < 4; ++i) {
    int b0 = p.boundaries[i], b1 = p.boundaries[i + 1];
    double e0 = p.extremes[i], e1 = p.extremes[i + 1];
    for (int k = b0; k <= b1; ++k) {
      double t = static_cast<double>(k - b0) / (b1 - b0);
      EXPECT_NEAR(p.angles[k], e0 + (e1 - e0) * (1 - std::cos(std::numbers::pi / 2 * t)), kEps);
    }
    // Monotonic within a swing, and the snap: slower out of the extreme than into the next.
    for (int k = b0 + 1; k <= b1; ++k) {
      double step = (p.angles[k] - p.angles[k - 1]) / (e1 - e0);
      EXPECT_GT(step, 0);
      if (k > b0 + 1) {
        EXPECT_GT(step, (p.angles[k - 1] - p.angles[k - 2]) / (e1 - e0)) << "swing " << i;
      }
    }
  }
}

TEST(Stagger, OneSwing) {
  StaggerPlan p = stagger({.startFrame = 5, .endFrame = 9, .swings = 1, .amplitude = 10});
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.boundaries, (std::vector<int>{0, 4}));
  EXPECT_NEAR(p.angles[2], 10 * std::cos(std::numbers::pi / 4), kEps);
}

TEST(Stagger, InvalidArgumentsAreErrors) {
  EXPECT_FALSE(stagger({.startFrame = 0, .endFrame = 10, .swings = 0, .amplitude = 5}).ok());
  EXPECT_FALSE(stagger({.startFrame = 0, .endFrame = 10, .swings = -2, .amplitude = 5}).ok());
  EXPECT_FALSE(stagger({.startFrame = 0, .endFrame = 3, .swings = 4, .amplitude = 5}).ok());
  EXPECT_FALSE(stagger({.startFrame = 10, .endFrame = 0, .swings = 1, .amplitude = 5}).ok());
  EXPECT_FALSE(stagger({.startFrame = 0, .endFrame = 10, .swings = 2, .amplitude = NAN}).ok());
  EXPECT_FALSE(stagger({.startFrame = 0,
                        .endFrame = 10,
                        .swings = 2,
                        .amplitude = 5,
                        .decay = StaggerDecay::Exponential,
                        .ratio = 0})
                   .ok());
  StaggerPlan bad = stagger({.startFrame = 0, .endFrame = 3, .swings = 4, .amplitude = 5});
  EXPECT_TRUE(bad.angles.empty());
  EXPECT_FALSE(bad.error.empty());
}

}  // namespace
}  // namespace ctl
