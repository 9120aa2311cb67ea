#include "compiler/motion/fairing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "compiler/motion/motion_segment.h"

namespace ctl {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-9;

MotionState at(double distance, double speed) {
  MotionState s;
  s.distance = distance;
  s.speed = speed;
  return s;
}

TEST(Fairing, VirtualFramesInFairingOnly) {
  // (3.4f): v = (m+n) − n(1 − 2/π).
  for (int n : {1, 3, 8})
    for (int m : {0, 5, 20}) {
      double v = (m + n) - n * (1 - 2 / kPi);
      EXPECT_NEAR(fairingVirtualFrames({n, m, 0}), v, kTol) << n << " " << m;
    }
}

TEST(Fairing, VirtualFramesWithOutFairing) {
  // (3.4g): v = (m+2n) − 2n(1 − 2/π).
  for (int n : {1, 3, 8})
    for (int m : {0, 5, 20}) {
      double v = (m + 2 * n) - 2 * n * (1 - 2 / kPi);
      EXPECT_NEAR(fairingVirtualFrames({n, m, n}), v, kTol) << n << " " << m;
    }
}

TEST(Fairing, SteadySpeedIsLengthOverVirtualFrames) {
  const double L = 120;
  FairingShape in{6, 14, 0}, both{6, 14, 6};
  EXPECT_NEAR(fairingSteadySpeed(L, in), L / (14 + 6 * 2 / kPi), kTol);
  EXPECT_NEAR(fairingSteadySpeed(L, both), L / (14 + 12 * 2 / kPi), kTol);
  // §3.4.2: faster than the speed reached without fairing (length / frames).
  EXPECT_GT(fairingSteadySpeed(L, in), L / in.frames());
  EXPECT_GT(fairingSteadySpeed(L, both), L / both.frames());
}

TEST(Fairing, FramePositionsFollowThePhases) {
  const double L = 100;
  const int n = 5, m = 10;
  FairingShape shape{n, m, n};
  std::vector<double> d = fairingOffsets(L, shape);
  ASSERT_EQ(d.size(), 20u);
  const double V = L / ((m + 2 * n) - 2 * n * (1 - 2 / kPi));
  const double in = 2 * n * V / kPi;  // in-fairing length: the arc AB projected
  for (int k = 1; k <= n; ++k)        // (3.4a)
    EXPECT_NEAR(d[k - 1], in * (1 - std::cos(kPi * k / (2 * n))), kTol) << k;
  for (int j = 1; j <= m; ++j) EXPECT_NEAR(d[n + j - 1], in + V * j, kTol) << j;
  for (int j = 1; j <= n; ++j)  // (3.4b)
    EXPECT_NEAR(d[n + m + j - 1], in + V * m + in * std::sin(kPi * j / (2 * n)), kTol) << j;
  EXPECT_NEAR(d.back(), L, kTol);
}

TEST(Fairing, InFairingEndsAtTheSteadySpeed) {
  // The in-fairing curve's slope at its end is V; the steps approach it from below.
  const double L = 60;
  FairingShape shape{8, 12, 0};
  std::vector<double> d = fairingOffsets(L, shape);
  const double V = fairingSteadySpeed(L, shape);
  double lastIn = d[7] - d[6];
  EXPECT_LT(lastIn, V);
  EXPECT_GT(lastIn, V * (1 - kPi / (4 * 8)));
  EXPECT_NEAR(d[8] - d[7], V, kTol);
  EXPECT_NEAR(d.back(), L, kTol);
}

TEST(Fairing, WithoutSteadyPhaseItIsTheTrigonometricCurve) {
  const double L = 40;
  std::vector<double> acc = fairingOffsets(L, {10, 0, 0});
  for (int k = 1; k <= 10; ++k) EXPECT_NEAR(acc[k - 1], L * trigAccelerate(k / 10.0), kTol);
  std::vector<double> both = fairingOffsets(L, {10, 0, 10});
  for (int k = 1; k <= 20; ++k) EXPECT_NEAR(both[k - 1], L * trigBoth(k / 20.0), kTol);
  std::vector<double> dec = fairingOffsets(L, {0, 0, 10});
  for (int k = 1; k <= 10; ++k) EXPECT_NEAR(dec[k - 1], L * trigDecelerate(k / 10.0), kTol);
}

TEST(Fairing, NoFramesNoOffsets) {
  EXPECT_TRUE(fairingOffsets(10, {}).empty());
  EXPECT_TRUE(fairingOffsets(10, {-1, 3, 0}).empty());
  EXPECT_EQ(fairingSteadySpeed(10, {}), 0.0);
}

TEST(Fairing, PlannedAsASegmentMethod) {
  SegmentRequest q{Style::AccelerateDecelerate, Method::Fairing, 20, 100.0, 5, std::nullopt};
  SegmentResult r = planSegment(at(10, 0), q);
  EXPECT_EQ(r.method, Method::Fairing);
  std::vector<double> d = fairingOffsets(100, {5, 10, 5});
  ASSERT_EQ(r.distances.size(), d.size());
  for (size_t i = 0; i < d.size(); ++i) EXPECT_NEAR(r.distances[i], 10 + d[i], kTol);
  EXPECT_TRUE(r.findings.empty());
  EXPECT_NEAR(r.state.distance, 110, kTol);
}

TEST(Fairing, DefaultFairingFramesIsAQuarterPerPhase) {
  SegmentRequest q{Style::Accelerate, Method::Fairing, 20, 50.0, std::nullopt, std::nullopt};
  SegmentResult r = planSegment({}, q);
  std::vector<double> d = fairingOffsets(50, {5, 15, 0});
  ASSERT_EQ(r.distances.size(), d.size());
  for (size_t i = 0; i < d.size(); ++i) EXPECT_NEAR(r.distances[i], d[i], kTol);
}

TEST(Fairing, InFairingWithSpeedIsNotSmooth) {
  // §3.4.5: the fairing formula does not take the incoming speed into account.
  SegmentRequest q{Style::Accelerate, Method::Fairing, 20, 50.0, 5, std::nullopt};
  EXPECT_TRUE(planSegment(at(0, 4), q).has(Finding::AccelerationNotSmooth));
  EXPECT_FALSE(planSegment(at(0, 0), q).has(Finding::AccelerationNotSmooth));
}

TEST(Fairing, OutFairingFromTheSteadySpeedIsSmooth) {
  // Out-fairing entered at exactly its steady speed: no warning; far from it: one.
  FairingShape shape{0, 10, 5};
  const double L = 50;
  const double V = fairingSteadySpeed(L, shape);
  SegmentRequest q{Style::Decelerate, Method::Fairing, 15, L, 5, std::nullopt};
  SegmentResult r = planSegment(at(0, V), q);
  EXPECT_TRUE(r.findings.empty());
  EXPECT_NEAR(r.distances[0], V, kTol);
  EXPECT_TRUE(planSegment(at(0, V + 3), q).has(Finding::DecelerationNotSmooth));
}

}  // namespace
}  // namespace ctl
