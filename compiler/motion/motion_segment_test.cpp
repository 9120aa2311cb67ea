#include "compiler/motion/motion_segment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <string>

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

SegmentRequest seg(Style style, Method method, std::optional<int> frames, double length) {
  SegmentRequest q;
  q.style = style;
  q.method = method;
  q.frames = frames;
  q.length = length;
  return q;
}

// Per-frame steps of a segment, the first from the start location.
std::vector<double> steps(double start, const std::vector<double>& d) {
  std::vector<double> out;
  double prev = start;
  for (double x : d) out.push_back(x - prev), prev = x;
  return out;
}

bool nonDecreasing(double start, const std::vector<double>& d) {
  double prev = start;
  for (double x : d) {
    if (x < prev - 1e-12) return false;
    prev = x;
  }
  return true;
}

// ---------------------------------------------------------------- trigonometric

TEST(Trig, CurvesAtTheirEnds) {
  EXPECT_NEAR(trigAccelerate(0), 0, kTol);
  EXPECT_NEAR(trigAccelerate(1), 1, kTol);
  EXPECT_NEAR(trigDecelerate(0), 0, kTol);
  EXPECT_NEAR(trigDecelerate(1), 1, kTol);
  EXPECT_NEAR(trigBoth(0.5), 0.5, kTol);
  EXPECT_NEAR(trigBoth(1), 1, kTol);
}

TEST(Trig, AccelerateFromRest) {
  // (3.4c): l(t) = L(1 − cos(πt/2)), t = frame/n.
  const double L = 50, s0 = 7;
  const int n = 10;
  SegmentResult r = planSegment(at(s0, 0), seg(Style::Accelerate, Method::Trigonometric, n, L));
  ASSERT_EQ(r.distances.size(), 10u);
  for (int k = 1; k <= n; ++k)
    EXPECT_NEAR(r.distances[k - 1], s0 + L * (1 - std::cos(kPi / 2 * k / n)), kTol) << k;
  EXPECT_EQ(r.method, Method::Trigonometric);
  EXPECT_TRUE(r.findings.empty());
  EXPECT_FALSE(r.changeOver);
  EXPECT_NEAR(r.state.distance, s0 + L, kTol);
  EXPECT_NEAR(r.state.speed, L * std::sin(kPi / (2 * n)), kTol);  // last step
}

TEST(Trig, AccelerateThenDecelerateFromRest) {
  // (3.4d): l(t) = L(1 − cos πt)/2.
  const double L = 80;
  const int n = 16;
  for (Method m : {Method::Trigonometric, Method::Default, Method::Law}) {
    SegmentResult r = planSegment(at(0, 0), seg(Style::AccelerateDecelerate, m, n, L));
    ASSERT_EQ(r.distances.size(), 16u);
    for (int k = 1; k <= n; ++k)
      EXPECT_NEAR(r.distances[k - 1], L * (1 - std::cos(kPi * k / n)) / 2, kTol) << k;
    EXPECT_EQ(r.method, Method::Trigonometric);  // one law cannot do both
    EXPECT_TRUE(r.findings.empty());
  }
}

TEST(Trig, DecelerateEnteredAtTheSineSpeed) {
  // (3.4e): l(t) = L·sin(πt/2); entered at its own initial speed Lπ/(2n) it is smooth.
  const double L = 30;
  const int n = 12;
  const double u = L * kPi / (2 * n);
  SegmentResult r = planSegment(at(0, u), seg(Style::Decelerate, Method::Trigonometric, n, L));
  for (int k = 1; k <= n; ++k)
    EXPECT_NEAR(r.distances[k - 1], L * std::sin(kPi / 2 * k / n), kTol) << k;
  EXPECT_EQ(r.method, Method::Trigonometric);
  EXPECT_TRUE(r.findings.empty());
}

TEST(Trig, ChangeOverIsTangent) {
  // Entering an acceleration with speed: u·t + δt²/2 until τ, then the curve, with
  // equal position and equal speed at τ.
  const double u = 1, L = 50;
  const int n = 20;
  auto co = trigChangeOver(Style::Accelerate, u, L, n);
  ASSERT_TRUE(co);
  EXPECT_GT(co->time, 0);
  EXPECT_LT(co->time, n);
  const double w = kPi / (2 * n), tau = co->time;
  EXPECT_NEAR(u * tau + co->increment * tau * tau / 2, L * (1 - std::cos(w * tau)), 1e-9);
  EXPECT_NEAR(u + co->increment * tau, L * w * std::sin(w * tau), 1e-9);
  EXPECT_GT(co->increment, 0);
}

TEST(Trig, AccelerateWithSpeedChangesOverWithoutAJump) {
  const double u = 1, L = 50, s0 = 100;
  const int n = 20;
  SegmentResult r = planSegment(at(s0, u), seg(Style::Accelerate, Method::Trigonometric, n, L));
  ASSERT_TRUE(r.changeOver);
  auto co = trigChangeOver(Style::Accelerate, u, L, n);
  ASSERT_TRUE(co);
  EXPECT_EQ(r.method, Method::Trigonometric);
  EXPECT_TRUE(r.findings.empty());
  const double w = kPi / (2 * n);
  for (int k = 1; k <= n; ++k) {
    double expect = k < co->time ? u * k + co->increment * k * k / 2  // progression
                                 : L * (1 - std::cos(w * k));         // (3.4c)
    EXPECT_NEAR(r.distances[k - 1], s0 + expect, kTol) << k;
  }
  // Before the change-over the speed grows in arithmetic progression by δ.
  std::vector<double> st = steps(s0, r.distances);
  for (int k = 2; k < co->time; ++k) EXPECT_NEAR(st[k - 1] - st[k - 2], co->increment, kTol);
  // No speed jump: from the incoming speed on, no frame changes speed by more than
  // the larger per-frame change of either curve (δ, or the curve's L·ω²).
  const double bound = std::max(co->increment, L * w * w) + kTol;
  double prev = u, worst = 0;
  for (double s : st) {
    EXPECT_GE(s, u - kTol);
    worst = std::max(worst, std::abs(s - prev));
    prev = s;
  }
  EXPECT_LE(worst, bound);
  // The thesis' plain rule (keep the speed until the curve gets ahead) jumps more.
  double naiveWorst = 0, p = 0, v = u;
  for (int k = 1; k <= n; ++k) {
    double next = std::max(p + u, L * (1 - std::cos(w * k)));
    naiveWorst = std::max(naiveWorst, std::abs((next - p) - v));
    v = next - p, p = next;
  }
  EXPECT_GT(naiveWorst, 2 * worst);
  EXPECT_NEAR(r.state.distance, s0 + L, kTol);
}

TEST(Trig, AccelerateWithMoreSpeedUsesTheProgressionThroughout) {
  // No tangent point inside the segment: the progression runs to the end (the law).
  const double u = 2, L = 50;
  const int n = 20;
  EXPECT_FALSE(trigChangeOver(Style::Accelerate, u, L, n));
  SegmentResult r = planSegment(at(0, u), seg(Style::Accelerate, Method::Trigonometric, n, L));
  EXPECT_EQ(r.method, Method::Law);
  const double a = 2 * (L - u * n) / (n * n);
  for (int k = 1; k <= n; ++k) EXPECT_NEAR(r.distances[k - 1], u * k + a * k * k / 2, kTol);
  EXPECT_TRUE(r.findings.empty());
}

TEST(Trig, DecelerateWithSpeedStaysBelowTheIncomingSpeed) {
  // Incoming speed between the sine's initial speed and 2L/n: a tangent join.
  const double u = 2.8, L = 15;
  const int n = 10;
  SegmentResult r = planSegment(at(0, u), seg(Style::Decelerate, Method::Trigonometric, n, L));
  ASSERT_TRUE(r.changeOver);
  EXPECT_EQ(r.method, Method::Trigonometric);
  EXPECT_TRUE(r.findings.empty());
  std::vector<double> st = steps(0, r.distances);
  double prev = u;
  for (double s : st) {
    EXPECT_LE(s, u + kTol);
    EXPECT_LE(s, prev + kTol);  // never speeds up
    EXPECT_GE(s, 0);
    prev = s;
  }
  EXPECT_NEAR(r.distances.back(), L, kTol);
  EXPECT_LT(u - st[0], 0.2);  // enters at nearly the incoming speed
}

TEST(Trig, DecelerateWhereTheSineWouldOutrunTheIncomingSpeed) {
  // The sine starts at Lπ/(2n) > u: the law keeps the speed below u instead.
  const double u = 2, L = 15;
  const int n = 10;
  SegmentResult r = planSegment(at(0, u), seg(Style::Decelerate, Method::Trigonometric, n, L));
  for (double s : steps(0, r.distances)) EXPECT_LE(s, u + kTol);
  EXPECT_EQ(r.method, Method::Law);
  EXPECT_NEAR(r.distances.back(), L, kTol);
}

// ---------------------------------------------------------------- law

TEST(Law, FitsDistanceAndTime) {
  // (3.4h) with a = 2(L − u·n)/n².
  const double u = 1.5, L = 40;
  const int n = 12;
  LawFit fit = fitLaw(u, L, n);
  EXPECT_NEAR(fit.acceleration, 2 * (L - u * n) / (n * n), kTol);
  EXPECT_FALSE(fit.reverses);
  SegmentResult r = planSegment(at(3, u), seg(Style::Accelerate, Method::Law, n, L));
  EXPECT_EQ(r.method, Method::Law);
  for (int k = 1; k <= n; ++k)
    EXPECT_NEAR(r.distances[k - 1], 3 + u * k + fit.acceleration * k * k / 2, kTol) << k;
  EXPECT_NEAR(r.state.distance, 3 + L, kTol);
  EXPECT_NEAR(r.state.speed, u + fit.acceleration * (n - 0.5), kTol);
  EXPECT_TRUE(r.findings.empty());
}

TEST(Law, FromRestIsTheDefault) {
  const double L = 50;
  const int n = 10;
  SegmentResult r = planSegment(at(0, 0), seg(Style::Accelerate, Method::Default, n, L));
  EXPECT_EQ(r.method, Method::Law);
  for (int k = 1; k <= n; ++k) EXPECT_NEAR(r.distances[k - 1], L * k * k / (n * n), kTol);
}

TEST(Law, SmoothInterchangeAtEntry) {
  // The first step differs from the incoming speed by a/2: no jump.
  const double u = 4, L = 20;
  const int n = 8;
  SegmentResult r = planSegment(at(0, u), seg(Style::Decelerate, Method::Law, n, L));
  LawFit fit = fitLaw(u, L, n);
  EXPECT_NEAR(r.distances[0] - u, fit.acceleration / 2, kTol);
  EXPECT_TRUE(r.findings.empty());
}

TEST(Law, DecelerateToRestIsNotRejected) {
  // L = u·n/2 ends with zero velocity: the boundary case, accepted.
  const double u = 9.5;
  const int n = 10;
  EXPECT_FALSE(fitLaw(u, u * n / 2, n).reverses);
  EXPECT_NEAR(fitLaw(u, u * n / 2, n).acceleration, -u / n, kTol);
}

// Fig 3.10: decelerating over a short distance in a long time: only by overshooting
// and coming back could the law meet both constraints.
constexpr double kFigU = 4, kFigL = 10;
constexpr int kFigN = 10;

TEST(Law, RejectsFigure310Deceleration) {
  LawFit fit = fitLaw(kFigU, kFigL, kFigN);
  EXPECT_LT(kFigU + fit.acceleration * kFigN, 0);
  EXPECT_TRUE(fit.reverses);
  // Unchecked, the law would go back: its distance-time graph has a maximum.
  double peak = 0;
  for (int k = 1; k <= kFigN; ++k) peak = std::max(peak, lawDistance(kFigU, fit.acceleration, k));
  EXPECT_GT(peak, kFigL);
}

TEST(Default, PlacesFigure310WithTheTrigFallbackWithoutReversing) {
  const double s0 = 25;
  SegmentResult r =
      planSegment(at(s0, kFigU), seg(Style::Decelerate, Method::Default, kFigN, kFigL));
  EXPECT_EQ(r.method, Method::Trigonometric);
  ASSERT_EQ(r.distances.size(), 10u);
  EXPECT_TRUE(nonDecreasing(s0, r.distances));
  for (int k = 1; k <= kFigN; ++k)  // (3.4e)
    EXPECT_NEAR(r.distances[k - 1], s0 + kFigL * std::sin(kPi / 2 * k / kFigN), kTol);
  EXPECT_NEAR(r.state.distance, s0 + kFigL, kTol);
  // The sine ignores the incoming speed (§3.4.5): warning (iii), no error.
  EXPECT_TRUE(r.has(Finding::DecelerationNotSmooth));
  EXPECT_FALSE(r.has(Finding::LawRejected));
  EXPECT_FALSE(r.hasError());
}

TEST(Law, ExplicitLawRejectedFallsBackWithAWarning) {
  SegmentResult r = planSegment(at(0, kFigU), seg(Style::Decelerate, Method::Law, kFigN, kFigL));
  EXPECT_TRUE(r.has(Finding::LawRejected));
  EXPECT_EQ(r.method, Method::Trigonometric);
  EXPECT_TRUE(nonDecreasing(0, r.distances));
}

// ---------------------------------------------------------------- progression

TEST(Progression, FitsWithAVirtualFrame) {
  // (3.4i) with a = u and N = n + 1 terms (the previous penultimate position is the
  // virtual first frame): S = N/2 (2u + (N−1)d) = L + u.
  const double u = 1.5, L = 40;
  const int n = 12;
  ProgressionFit fit = fitProgression(u, L, n);
  const int N = n + 1;
  EXPECT_NEAR(N / 2.0 * (2 * u + (N - 1) * fit.increment), L + u, kTol);
  EXPECT_NEAR(fit.increment, 2 * (L - n * u) / (n * (n + 1.0)), kTol);
  SegmentResult r =
      planSegment(at(2, u), seg(Style::Accelerate, Method::ArithmeticProgression, n, L));
  EXPECT_EQ(r.method, Method::ArithmeticProgression);
  std::vector<double> st = steps(2, r.distances);
  for (int k = 1; k <= n; ++k) {
    EXPECT_NEAR(r.distances[k - 1], 2 + u * k + fit.increment * k * (k + 1) / 2, kTol);
    EXPECT_NEAR(st[k - 1], u + k * fit.increment, kTol);  // terms a + kd
  }
  EXPECT_NEAR(r.state.distance, 2 + L, kTol);
  EXPECT_TRUE(r.findings.empty());
}

TEST(Progression, EquivalentToTheLaw) {
  // §3.4.4: d plays the part of a: same sign, same end, same excess over constant
  // speed; d = a·n/(n+1) and the positions differ by a·k(n−k)/(2(n+1)).
  for (double u : {0.0, 1.0, 3.0})
    for (double L : {10.0, 30.0, 60.0})
      for (int n : {2, 5, 10, 40}) {
        LawFit law = fitLaw(u, L, n);
        ProgressionFit ap = fitProgression(u, L, n);
        EXPECT_NEAR(ap.increment, law.acceleration * n / (n + 1.0), kTol);
        EXPECT_EQ(std::signbit(ap.increment), std::signbit(law.acceleration));
        EXPECT_NEAR(progressionDistance(u, ap.increment, n), L, kTol);
        EXPECT_NEAR(lawDistance(u, law.acceleration, n), L, kTol);
        for (int k = 0; k <= n; ++k) {
          double diff =
              lawDistance(u, law.acceleration, k) - progressionDistance(u, ap.increment, k);
          EXPECT_NEAR(diff, -law.acceleration * k * (n - k) / (2.0 * (n + 1)), kTol);
        }
      }
}

TEST(Progression, RejectsFigure310TooAndDefaultFallsBack) {
  EXPECT_TRUE(fitProgression(kFigU, kFigL, kFigN).reverses);
  SegmentResult r = planSegment(
      at(0, kFigU), seg(Style::Decelerate, Method::ArithmeticProgression, kFigN, kFigL));
  EXPECT_TRUE(r.has(Finding::LawRejected));
  EXPECT_TRUE(nonDecreasing(0, r.distances));
}

// ---------------------------------------------------------------- constant and hold

TEST(Constant, AsManyWholeFramesAsFit) {
  // §3.3.1: ⌊L/u⌋ frames at the carried speed; the segment ends at the last.
  SegmentResult r = planSegment(at(5, 3), seg(Style::Constant, Method::Default, std::nullopt, 10));
  ASSERT_EQ(r.distances.size(), 3u);
  EXPECT_NEAR(r.distances[0], 8, kTol);
  EXPECT_NEAR(r.distances[1], 11, kTol);
  EXPECT_NEAR(r.distances[2], 14, kTol);
  EXPECT_NEAR(r.state.distance, 14, kTol);  // not 15: the residue is left over
  EXPECT_NEAR(r.state.speed, 3, kTol);
  EXPECT_TRUE(r.findings.empty());
}

TEST(Constant, ExactMultipleIsNotLostToRounding) {
  SegmentResult r =
      planSegment(at(0, 0.1), seg(Style::Constant, Method::Default, std::nullopt, 0.3));
  EXPECT_EQ(r.distances.size(), 3u);
  SegmentResult r2 =
      planSegment(at(0, 2.5), seg(Style::Constant, Method::Default, std::nullopt, 100));
  EXPECT_EQ(r2.distances.size(), 40u);
  EXPECT_NEAR(r2.state.distance, 100, kTol);
}

TEST(Constant, ToEndLandsWithAShortenedLastStep) {
  // `to end`: the whole frames at the carried speed, then what is left in one step.
  SegmentRequest q = seg(Style::Constant, Method::Default, std::nullopt, 10);
  q.land = true;
  SegmentResult r = planSegment(at(5, 3), q);
  ASSERT_EQ(r.distances.size(), 4u);
  EXPECT_NEAR(r.distances[2], 14, kTol);
  EXPECT_NEAR(r.distances[3], 15, kTol);  // on the end, one unit after the last whole frame
  EXPECT_NEAR(r.state.distance, 15, kTol);
  EXPECT_NEAR(r.state.speed, 3, kTol);  // it arrived at speed 3 …
  EXPECT_TRUE(r.findings.empty());
  // … so stopping dead there is checked at that speed (§3.6.1 iv).
  EXPECT_TRUE(
      planSegment(r.state, seg(Style::Hold, Method::Default, 5, 0)).has(Finding::SuddenHalt));
  // An exact multiple needs no extra step.
  q.length = 9;
  EXPECT_EQ(planSegment(at(5, 3), q).distances.size(), 3u);
}

TEST(Constant, WithFramesSpacesThemEvenly) {
  SegmentResult r = planSegment(at(0, 2), seg(Style::Constant, Method::Default, 4, 12));
  ASSERT_EQ(r.distances.size(), 4u);
  for (int k = 1; k <= 4; ++k) EXPECT_NEAR(r.distances[k - 1], 3 * k, kTol);
  EXPECT_NEAR(r.state.speed, 3, kTol);
  EXPECT_TRUE(r.findings.empty());
}

TEST(Hold, StaysPut) {
  SegmentResult r = planSegment(at(42, 0.3), seg(Style::Hold, Method::Default, 6, 0));
  ASSERT_EQ(r.distances.size(), 6u);
  for (double d : r.distances) EXPECT_EQ(d, 42);
  EXPECT_EQ(r.state.speed, 0);
  EXPECT_EQ(r.state.distance, 42);
  EXPECT_TRUE(r.findings.empty());  // 0.3 is below the sudden-halt threshold
}

// ---------------------------------------------------------------- verifier findings

TEST(Verifier, ConstantFromRestWarns) {  // §3.6.1 (i)
  SegmentResult r = planSegment(at(0, 0), seg(Style::Constant, Method::Default, 4, 8));
  EXPECT_EQ(r.findings, std::vector<Finding>{Finding::ConstantFromRest});
  EXPECT_NEAR(r.distances.back(), 8, kTol);
}

TEST(Verifier, ConstantFromRestWithoutFramesIsAnError) {
  SegmentResult r = planSegment(at(0, 0), seg(Style::Constant, Method::Default, std::nullopt, 8));
  EXPECT_EQ(r.findings, std::vector<Finding>{Finding::ConstantNeedsFrames});
  EXPECT_TRUE(r.distances.empty());
  EXPECT_TRUE(r.hasError());
}

TEST(Verifier, ConstantOvershootPlacesOneFrame) {  // §3.6.1 (ii)
  SegmentResult r = planSegment(at(10, 5), seg(Style::Constant, Method::Default, std::nullopt, 3));
  EXPECT_EQ(r.findings, std::vector<Finding>{Finding::ConstantOvershoot});
  ASSERT_EQ(r.distances.size(), 1u);
  EXPECT_NEAR(r.distances[0], 13, kTol);
  EXPECT_NEAR(r.state.speed, 3, kTol);  // decreased
}

TEST(Verifier, DecelerationNotSmoothWarns) {  // §3.6.1 (iii)
  SegmentResult r =
      planSegment(at(0, kFigU), seg(Style::Decelerate, Method::Trigonometric, kFigN, kFigL));
  EXPECT_EQ(r.findings, std::vector<Finding>{Finding::DecelerationNotSmooth});
}

TEST(Verifier, SuddenHaltAboveTheThreshold) {  // §3.6.1 (iv)
  SegmentRequest hold = seg(Style::Hold, Method::Default, 5, 0);
  EXPECT_EQ(planSegment(at(0, 4), hold).findings, std::vector<Finding>{Finding::SuddenHalt});
  EXPECT_TRUE(planSegment(at(0, 1.0), hold).findings.empty());  // at the threshold
  MotionSettings strict;
  strict.suddenHaltSpeed = 0.1;
  EXPECT_TRUE(planSegment(at(0, 0.3), hold, strict).has(Finding::SuddenHalt));
}

TEST(Verifier, DecelerateFromRestIsAnError) {  // §3.6.2 (i)
  for (Method m : {Method::Default, Method::Trigonometric, Method::Law, Method::Fairing}) {
    SegmentResult r = planSegment(at(0, 0), seg(Style::Decelerate, m, 5, 10));
    EXPECT_EQ(r.findings, std::vector<Finding>{Finding::DecelerateFromRest});
    EXPECT_TRUE(r.hasError());
    // Best effort: evenly spaced, so later segments can still be planned.
    ASSERT_EQ(r.distances.size(), 5u);
    EXPECT_NEAR(r.distances.back(), 10, kTol);
  }
}

TEST(Verifier, OneFrameDecelerationLongerThanTheSpeedIsAnError) {  // §3.6.2 (ii)
  SegmentResult r = planSegment(at(0, 2), seg(Style::Decelerate, Method::Default, 1, 3));
  EXPECT_EQ(r.findings, std::vector<Finding>{Finding::DecelerationTooLong});
  EXPECT_TRUE(
      planSegment(at(0, 2), seg(Style::Decelerate, Method::Default, 1, 1.5)).findings.empty());
}

TEST(Verifier, AccelerationShorterThanOneFrameIsAnError) {  // §3.6.2 (iii)
  SegmentResult r = planSegment(at(0, 3), seg(Style::Accelerate, Method::Default, 4, 2));
  EXPECT_EQ(r.findings, std::vector<Finding>{Finding::AccelerationTooShort});
  EXPECT_TRUE(r.hasError());
}

TEST(Verifier, AccelerationThatMustSlowDownWarns) {
  SegmentResult r = planSegment(at(0, 2), seg(Style::Accelerate, Method::Default, 5, 5));
  EXPECT_TRUE(r.has(Finding::AccelerationSlowsDown));
  EXPECT_FALSE(r.hasError());
  EXPECT_TRUE(nonDecreasing(0, r.distances));
}

TEST(Verifier, DecelerationThatMustSpeedUpWarns) {
  SegmentResult r = planSegment(at(0, 1), seg(Style::Decelerate, Method::Default, 5, 10));
  EXPECT_EQ(r.findings, std::vector<Finding>{Finding::DecelerationSpeedsUp});
}

TEST(Verifier, AccelerationIgnoringTheSpeedWarns) {
  // Accelerate where even the law reverses: the bare curve, with a speed jump.
  SegmentResult r = planSegment(at(0, 6), seg(Style::Accelerate, Method::Default, 5, 10));
  EXPECT_TRUE(r.has(Finding::AccelerationNotSmooth));
  EXPECT_TRUE(r.has(Finding::AccelerationSlowsDown));
  EXPECT_TRUE(nonDecreasing(0, r.distances));
}

TEST(Verifier, InvalidRequests) {
  EXPECT_TRUE(
      planSegment({}, seg(Style::Accelerate, Method::Default, 0, 10)).has(Finding::InvalidSegment));
  EXPECT_TRUE(planSegment({}, seg(Style::Accelerate, Method::Default, std::nullopt, 10))
                  .has(Finding::InvalidSegment));
  EXPECT_TRUE(
      planSegment({}, seg(Style::Accelerate, Method::Default, 5, -1)).has(Finding::InvalidSegment));
  EXPECT_TRUE(planSegment({}, seg(Style::Accelerate, Method::Default, 5, NAN))
                  .has(Finding::InvalidSegment));
  EXPECT_TRUE(planSegment(at(0, 1e-8), seg(Style::Constant, Method::Default, std::nullopt, 1e3))
                  .has(Finding::InvalidSegment));  // 10¹¹ frames
  SegmentResult r = planSegment(at(3, 1), seg(Style::Hold, Method::Default, -2, 0));
  EXPECT_TRUE(r.has(Finding::InvalidSegment));
  EXPECT_TRUE(r.distances.empty());
  EXPECT_EQ(r.state.distance, 3);  // state untouched
}

TEST(Verifier, CleanSequenceHasNoFindings) {
  // Accelerate from rest, constant, decelerate to rest, hold.
  std::vector<SegmentRequest> qs{seg(Style::Accelerate, Method::Default, 10, 50),
                                 seg(Style::Constant, Method::Default, std::nullopt, 100)};
  PathMotion p = planPath(qs);
  ASSERT_EQ(p.segments.size(), 2u);
  const double u = p.state.speed;
  EXPECT_NEAR(u, 9.5, kTol);
  qs.push_back(seg(Style::Decelerate, Method::Default, 10, u * 10 / 2));
  qs.push_back(seg(Style::Hold, Method::Default, 5, 0));
  p = planPath(qs);
  for (const SegmentResult& r : p.segments)
    EXPECT_TRUE(r.findings.empty()) << findingCode(r.findings[0]);
  EXPECT_EQ(p.distances.size(), 1u + 10 + 10 + 10 + 5);
  EXPECT_EQ(p.distances[0], 0);
  EXPECT_TRUE(nonDecreasing(0, p.distances));
  EXPECT_EQ(p.state.speed, 0);
  EXPECT_NEAR(p.state.distance, 50 + 95 + 47.5, kTol);
  // Same sequence with the trigonometric method and a sine deceleration entered at
  // its own speed: clean too.
  PathMotion t = planPath(
      std::vector<SegmentRequest>{seg(Style::Accelerate, Method::Trigonometric, 10, 50),
                                  seg(Style::Constant, Method::Default, std::nullopt, 100)});
  const double v = t.state.speed;
  PathMotion t2 = planPath(std::vector<SegmentRequest>{seg(Style::Decelerate, Method::Trigonometric,
                                                           10, v * 2 * 10 / kPi),
                                                       seg(Style::Hold, Method::Default, 5, 0)},
                           t.state);
  for (const SegmentResult& r : t.segments) EXPECT_TRUE(r.findings.empty());
  for (const SegmentResult& r : t2.segments) EXPECT_TRUE(r.findings.empty());
}

TEST(Verifier, CodesAreStableAndDistinct) {
  std::set<std::string> codes;
  int errors = 0;
  for (int i = 0; i <= static_cast<int>(Finding::InvalidSegment); ++i) {
    Finding f = static_cast<Finding>(i);
    codes.insert(std::string(findingCode(f)));
    EXPECT_FALSE(findingMessage(f).empty());
    errors += isError(f);
  }
  EXPECT_EQ(codes.size(), static_cast<size_t>(Finding::InvalidSegment) + 1);
  EXPECT_EQ(errors, 5);
  EXPECT_EQ(findingCode(Finding::SuddenHalt), "sudden-halt");
  EXPECT_EQ(findingCode(Finding::DecelerateFromRest), "decelerate-from-rest");
  EXPECT_FALSE(isError(Finding::MassEntersMoving));
  EXPECT_TRUE(isError(Finding::AccelerationTooShort));
}

// ---------------------------------------------------------------- properties

TEST(Properties, NeverReversesAndKeepsTheStyle) {
  // Over a sweep: distances never decrease and every segment ends at its length;
  // decelerations never go faster than the incoming speed and accelerations never
  // slower, unless the verifier said the constraints force it.
  for (Style style : {Style::Accelerate, Style::Decelerate, Style::AccelerateDecelerate})
    for (Method m : {Method::Default, Method::Trigonometric, Method::Law,
                     Method::ArithmeticProgression, Method::Fairing})
      for (double u : {0.0, 0.5, 2.0, 5.0})
        for (double L : {0.5, 5.0, 20.0, 80.0})
          for (int n : {1, 2, 5, 20}) {
            SegmentResult r = planSegment(at(1, u), seg(style, m, n, L));
            std::string ctx = std::string(styleName(style)) + " " + std::string(methodName(m)) +
                              " u=" + std::to_string(u) + " L=" + std::to_string(L) +
                              " n=" + std::to_string(n);
            ASSERT_EQ(r.distances.size(), static_cast<size_t>(n)) << ctx;
            EXPECT_TRUE(nonDecreasing(1, r.distances)) << ctx;
            EXPECT_NEAR(r.distances.back(), 1 + L, 1e-9 * (1 + L)) << ctx;
            if (r.hasError() || m == Method::Fairing) continue;
            for (double s : steps(1, r.distances)) {
              if (style == Style::Decelerate && !r.has(Finding::DecelerationSpeedsUp)) {
                EXPECT_LE(s, u + 1e-9) << ctx;
              }
              if (style == Style::Accelerate && !r.has(Finding::AccelerationSlowsDown)) {
                EXPECT_GE(s, u - 1e-9) << ctx;
              }
            }
          }
}

// §3.4.2 with different in- and out-fairing: (3.4f) counts each of the n + n' fairing
// frames as 2/π of a steady frame, v = total − (1 − 2/π)(n + n'); (3.4a) over the n
// in-fairing frames, steady, (3.4b) over the n' out-fairing frames.
TEST(Fairing, DifferentInAndOutFairing) {
  SegmentRequest q = seg(Style::AccelerateDecelerate, Method::Fairing, 20, 10);
  q.fairingFrames = 4;
  q.fairingOutFrames = 6;
  SegmentResult r = planSegment(at(0, 0), q);
  ASSERT_FALSE(r.hasError());
  ASSERT_EQ(r.distances.size(), 20u);
  const double v = 20 - (1 - 2 / kPi) * 10, V = 10 / v;
  const double in = 2 * 4 * V / kPi, out = 2 * 6 * V / kPi;
  for (int k = 1; k <= 4; ++k)
    EXPECT_NEAR(r.distances[k - 1], in * (1 - std::cos(kPi * k / 8)), kTol) << k;
  for (int k = 1; k <= 10; ++k) EXPECT_NEAR(r.distances[3 + k], in + V * k, kTol) << k;
  for (int k = 1; k <= 6; ++k)
    EXPECT_NEAR(r.distances[13 + k], in + 10 * V + out * std::sin(kPi * k / 12), kTol) << k;
  EXPECT_NEAR(r.distances.back(), 10, kTol);
  // Slower out than in: the last step is smaller than the first.
  EXPECT_LT(r.distances[19] - r.distances[18], r.distances[0]);
  EXPECT_EQ(r.method, Method::Fairing);
}

TEST(Names, StylesAndMethods) {
  EXPECT_EQ(styleName(Style::AccelerateDecelerate), "accelerate-decelerate");
  EXPECT_EQ(methodName(Method::ArithmeticProgression), "progression");
}

}  // namespace
}  // namespace ctl
