#include "compiler/motion/mass.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "compiler/motion/fairing.h"

namespace ctl {
namespace {

constexpr double kTol = 1e-9;
constexpr double kPi = std::numbers::pi;
const MassScale kUnit{60.0, 25};  // a unit mass covers 60 units in 25 frames from rest

MassRequest mass(Style style, int frames, double m, MassMethod method = MassMethod::Curves,
                 Method curve = Method::Default) {
  MassRequest q;
  q.style = style;
  q.frames = frames;
  q.mass = m;
  q.method = method;
  q.curve = curve;
  return q;
}

MotionState at(double distance, double speed) {
  MotionState s;
  s.distance = distance;
  s.speed = speed;
  return s;
}

std::vector<double> steps(double start, const std::vector<double>& d) {
  std::vector<double> out;
  double prev = start;
  for (double x : d) out.push_back(x - prev), prev = x;
  return out;
}

// Composite Simpson's rule.
template <class F>
double integrate(F f, double a, double b, int intervals) {
  double h = (b - a) / intervals, sum = f(a) + f(b);
  for (int i = 1; i < intervals; ++i) sum += f(a + i * h) * (i % 2 ? 4 : 2);
  return sum * h / 3;
}

// ---------------------------------------------------------------- method B curve

TEST(MassCurve, DistanceIsTheIntegralOfTheSpeed) {
  // (3.5f) is ∫ t²/(t² + b) dt (3.5e with a = 1): check against Simpson.
  for (double b : {10.0, 1e5, 2e5, 1e7})
    for (double t : {1.0, 7.0, 25.0, 300.0, 2000.0}) {
      double num = integrate([&](double x) { return massCurveSpeed(x, b); }, 0, t, 20000);
      EXPECT_NEAR(massCurveDistance(t, b), num, 1e-9 * std::max(num, 1e-12) + 1e-15)
          << "b=" << b << " t=" << t;
    }
}

TEST(MassCurve, SmallTimeIsCubic) {
  // s ≈ t³/(3b) for t ≪ √b: why distance halves as mass doubles.
  const double b = massCurveB(1);
  EXPECT_EQ(b, 1e5);
  for (double t : {1.0, 5.0, 25.0}) {
    double x2 = t * t / b;
    EXPECT_NEAR(massCurveDistance(t, b) / (t * t * t / (3 * b)), 1, 0.6 * x2 + 1e-12);
  }
  // The thesis' footnote: t = 1, b = 10⁵ gives s ≈ 0.000003.
  EXPECT_NEAR(massCurveDistance(1, 1e5), 3.333e-6, 1e-9);
}

TEST(MassCurve, SpeedFamily) {
  EXPECT_EQ(massCurveSpeed(0, 1e5), 0);
  EXPECT_NEAR(massCurveSpeed(std::sqrt(1e5), 1e5), 0.5, kTol);
  EXPECT_LT(massCurveSpeed(100, 2e5), massCurveSpeed(100, 1e5));  // heavier is slower
  EXPECT_NEAR(massCurveSpeed(1e6, 10), 1, 1e-9);                  // tends to 1/a
  MassSettings s;
  s.bFactor = 1e3;
  EXPECT_EQ(massCurveB(4, s), 4e3);
}

TEST(MassCurve, ScaleCalibratesUnitMass) {
  // K = D / s₁(T).
  double K = massDistanceScale(kUnit);
  EXPECT_NEAR(K * massCurveDistance(25, 1e5), 60, kTol);
  SegmentResult r = planMassSegment({}, mass(Style::Accelerate, 25, 1), kUnit);
  ASSERT_EQ(r.distances.size(), 25u);
  EXPECT_NEAR(r.distances.back(), 60, kTol);
  EXPECT_TRUE(r.findings.empty());
}

TEST(MassCurve, AccelerateFollowsTheCurveFromT1) {
  const double m = 3, b = 3e5, K = massDistanceScale(kUnit);
  SegmentResult r = planMassSegment(at(10, 0), mass(Style::Accelerate, 12, m), kUnit);
  for (int k = 1; k <= 12; ++k)
    EXPECT_NEAR(r.distances[k - 1], 10 + K * massCurveDistance(k, b), kTol) << k;
  EXPECT_EQ(r.state.massTime, 12);
  EXPECT_TRUE(r.state.massDriven);
  EXPECT_NEAR(r.state.speed, K * (massCurveDistance(12, b) - massCurveDistance(11, b)), kTol);
}

// ---------------------------------------------------------------- doubling the mass

TEST(MassDoubling, MethodAHalvesTheDistance) {
  for (Method curve : {Method::Default, Method::Trigonometric, Method::Law})
    for (double m : {1.0, 5.0, 20.0}) {
      SegmentResult light =
          planMassSegment({}, mass(Style::Accelerate, 30, m, MassMethod::Scaled, curve), kUnit);
      SegmentResult heavy =
          planMassSegment({}, mass(Style::Accelerate, 30, 2 * m, MassMethod::Scaled, curve), kUnit);
      EXPECT_NEAR(light.distances.back() / heavy.distances.back(), 2, kTol);
      // Every frame, not only the last: the same curve, half the scale.
      for (size_t i = 0; i < light.distances.size(); ++i)
        EXPECT_NEAR(light.distances[i], 2 * heavy.distances[i], kTol);
    }
}

TEST(MassDoubling, MethodBRoughlyHalvesTheDistance) {
  for (double m : {1.0, 5.0, 20.0, 50.0})
    for (int T : {10, 25, 50}) {
      SegmentResult light = planMassSegment({}, mass(Style::Accelerate, T, m), kUnit);
      SegmentResult heavy = planMassSegment({}, mass(Style::Accelerate, T, 2 * m), kUnit);
      double ratio = light.distances.back() / heavy.distances.back();
      // s = √b(x³/3 − x⁵/5 + ...), x = t/√b, so the ratio is
      // 2(1 − 3x²/5)/(1 − 3x²/10) + O(x⁴): a little under 2, close since b is large.
      double x2 = T * T / massCurveB(m);
      EXPECT_LE(ratio, 2);
      EXPECT_GT(ratio, 2 * (1 - 0.3 * x2) - 1e-12) << m << " " << T;
      EXPECT_GT(ratio, 1.98);
    }
}

TEST(MassMethodA, LengthFromTimeAndMass) {
  // (3.5b): k × time / mass, k from the scale.
  EXPECT_NEAR(massLength(1, 25, kUnit), 60, kTol);
  EXPECT_NEAR(massLength(4, 50, kUnit), 60.0 / 25 * 50 / 4, kTol);
  const double L = massLength(2, 20, kUnit);
  SegmentResult r =
      planMassSegment({}, mass(Style::Accelerate, 20, 2, MassMethod::Scaled, Method::Law), kUnit);
  for (int k = 1; k <= 20; ++k) EXPECT_NEAR(r.distances[k - 1], L * k * k / 400.0, kTol);
  EXPECT_EQ(r.method, Method::Law);
  SegmentResult t = planMassSegment(
      {}, mass(Style::Accelerate, 20, 2, MassMethod::Scaled, Method::Trigonometric), kUnit);
  for (int k = 1; k <= 20; ++k)
    EXPECT_NEAR(t.distances[k - 1], L * (1 - std::cos(kPi / 2 * k / 20)), kTol);
  EXPECT_TRUE(t.state.massDriven);
}

TEST(MassMethodA, AccelerateDecelerateToRest) {
  // Accelerate, carry on, then decelerate: the system picks each length; clean.
  MotionState s;
  for (Method curve :
       {Method::Default, Method::Law, Method::ArithmeticProgression, Method::Trigonometric}) {
    s = {};
    SegmentResult a =
        planMassSegment(s, mass(Style::Accelerate, 20, 4, MassMethod::Scaled, curve), kUnit);
    SegmentResult c =
        planMassSegment(a.state, mass(Style::Constant, 10, 4, MassMethod::Scaled, curve), kUnit);
    SegmentResult d =
        planMassSegment(c.state, mass(Style::Decelerate, 20, 4, MassMethod::Scaled, curve), kUnit);
    EXPECT_TRUE(a.findings.empty()) << methodName(curve);
    EXPECT_TRUE(c.findings.empty()) << methodName(curve);
    EXPECT_TRUE(d.findings.empty()) << methodName(curve) << " " << findingCode(d.findings[0]);
    EXPECT_NEAR(c.state.speed, a.state.speed, kTol);
    EXPECT_LT(d.state.speed, 0.3 * a.state.speed);  // nearly at rest
    for (double st : steps(c.state.distance, d.distances)) EXPECT_LE(st, c.state.speed + kTol);
  }
}

// ---------------------------------------------------------------- method B states

TEST(MassStates, CurveTimeRunsForwardStaysAndRunsBack) {
  const double m = 2;
  SegmentResult a = planMassSegment({}, mass(Style::Accelerate, 15, m), kUnit);
  EXPECT_EQ(a.state.massTime, 15);
  SegmentResult c = planMassSegment(a.state, mass(Style::Constant, 10, m), kUnit);
  EXPECT_EQ(c.state.massTime, 15);
  EXPECT_NEAR(c.state.speed, a.state.speed, kTol);
  for (double s : steps(a.state.distance, c.distances)) EXPECT_NEAR(s, a.state.speed, kTol);
  SegmentResult d = planMassSegment(c.state, mass(Style::Decelerate, 15, m), kUnit);
  EXPECT_EQ(d.state.massTime, 0);
  EXPECT_TRUE(a.findings.empty());
  EXPECT_TRUE(c.findings.empty());
  EXPECT_TRUE(d.findings.empty());
  // Back down the curve: the deceleration is the acceleration time-reversed, as
  // fast as the acceleration was (§3.5.2), and covers the same distance.
  std::vector<double> up = steps(0, a.distances), down = steps(c.state.distance, d.distances);
  ASSERT_EQ(up.size(), down.size());
  for (size_t i = 0; i < up.size(); ++i) EXPECT_NEAR(down[i], up[up.size() - 1 - i], kTol);
  EXPECT_NEAR(d.state.distance - c.state.distance, a.state.distance, kTol);
  // The interchange is smooth: the first decelerating step is the last speed.
  EXPECT_NEAR(down[0], c.state.speed, kTol);
}

TEST(MassStates, DecelerateLongerThanTheAccelerationStopsEarly) {
  SegmentResult a = planMassSegment({}, mass(Style::Accelerate, 8, 1), kUnit);
  SegmentResult d = planMassSegment(a.state, mass(Style::Decelerate, 12, 1), kUnit);
  EXPECT_EQ(d.findings, std::vector<Finding>{Finding::MassDecelerationTooLong});
  ASSERT_EQ(d.distances.size(), 12u);
  for (int k = 8; k < 12; ++k) EXPECT_NEAR(d.distances[k], d.distances[7], kTol);  // at rest
  EXPECT_NEAR(d.state.distance, 2 * a.state.distance, kTol);
  EXPECT_EQ(d.state.massTime, 0);
  EXPECT_EQ(d.state.speed, 0);
}

TEST(MassStates, AccelerateThenDecelerateIsSymmetric) {
  for (int n : {10, 11}) {
    SegmentResult r = planMassSegment({}, mass(Style::AccelerateDecelerate, n, 2), kUnit);
    ASSERT_EQ(r.distances.size(), static_cast<size_t>(n));
    std::vector<double> st = steps(0, r.distances);
    for (int i = 0; i < n / 2; ++i) EXPECT_NEAR(st[i], st[n - 1 - i], kTol) << n << " " << i;
    EXPECT_EQ(r.state.massTime, 0);
    EXPECT_TRUE(r.findings.empty());
  }
}

TEST(MassStates, HoldComesToRest) {
  SegmentResult a = planMassSegment({}, mass(Style::Accelerate, 25, 1), kUnit);
  SegmentResult h = planMassSegment(a.state, mass(Style::Hold, 4, 1), kUnit);
  ASSERT_EQ(h.distances.size(), 4u);
  EXPECT_EQ(h.state.speed, 0);
  EXPECT_EQ(h.state.massTime, 0);
  EXPECT_TRUE(h.has(Finding::SuddenHalt));  // 25 frames in, the speed is ~6.9 a frame
}

TEST(MassStates, DecelerateFromRestIsAnError) {
  for (MassMethod m : {MassMethod::Curves, MassMethod::Scaled}) {
    SegmentResult r = planMassSegment({}, mass(Style::Decelerate, 5, 1, m), kUnit);
    EXPECT_TRUE(r.has(Finding::DecelerateFromRest));
    EXPECT_TRUE(r.hasError());
  }
}

// ---------------------------------------------------------------- §3.6.3

TEST(MassEntering, MovingObjectIsWarned) {
  MotionState moving = at(0, 2);  // reached its speed without the mass facility
  for (MassMethod m : {MassMethod::Curves, MassMethod::Scaled}) {
    SegmentResult r = planMassSegment(moving, mass(Style::Accelerate, 10, 3, m), kUnit);
    EXPECT_TRUE(r.has(Finding::MassEntersMoving));
    EXPECT_FALSE(r.hasError());
    EXPECT_TRUE(r.state.massDriven);
  }
  // At rest, or moving by the mass facility: no warning.
  EXPECT_TRUE(planMassSegment({}, mass(Style::Accelerate, 10, 3), kUnit).findings.empty());
  SegmentResult a = planMassSegment({}, mass(Style::Accelerate, 10, 3), kUnit);
  EXPECT_FALSE(planMassSegment(a.state, mass(Style::Accelerate, 10, 3), kUnit)
                   .has(Finding::MassEntersMoving));
}

TEST(MassEntering, MovingObjectJoinsTheCurveAtItsSpeed) {
  const double u = 2;
  SegmentResult d = planMassSegment(at(0, u), mass(Style::Decelerate, 5, 3), kUnit);
  EXPECT_TRUE(d.has(Finding::MassEntersMoving));
  EXPECT_NEAR(d.distances[0], u, 1e-9);  // first step = incoming speed
  SegmentResult a = planMassSegment(at(0, u), mass(Style::Accelerate, 5, 3), kUnit);
  EXPECT_GT(a.distances[0], u);
  EXPECT_LT(a.distances[0], u * 1.1);
  double tau = massCurveTimeForSpeed(u, massDistanceScale(kUnit), massCurveB(3));
  EXPECT_NEAR(a.state.massTime, tau + 5, 1e-9);
}

TEST(MassEntering, AfterPlainSegmentsTheFacilityIsNotDriving) {
  // A plain segment resets the mass state; a later mass segment warns.
  SegmentRequest q;
  q.style = Style::Accelerate;
  q.frames = 10;
  q.length = 30;
  SegmentResult plain = planSegment({}, q);
  EXPECT_FALSE(plain.state.massDriven);
  EXPECT_TRUE(planMassSegment(plain.state, mass(Style::Constant, 5, 1), kUnit)
                  .has(Finding::MassEntersMoving));
}

TEST(MassEntering, ConstantBetweenMassSegmentsKeepsTheMassState) {
  // §3.5.2: the curve time stays while constant; the deceleration after it continues the
  // curve, unwarned (plan.cpp plans a mass path's constant segments with planSegment).
  SegmentResult a = planMassSegment({}, mass(Style::Accelerate, 10, 3), kUnit);
  SegmentRequest q;
  q.style = Style::Constant;
  q.frames = 5;
  q.length = a.state.speed * 5;
  SegmentResult c = planSegment(a.state, q);
  EXPECT_TRUE(c.state.massDriven);
  EXPECT_NEAR(c.state.massTime, a.state.massTime, kTol);
  q.frames = std::nullopt;  // `constant for D`: as many whole frames as fit
  q.length = a.state.speed * 3.5;
  SegmentResult c2 = planSegment(c.state, q);
  EXPECT_NEAR(c2.state.massTime, a.state.massTime, kTol);
  SegmentResult d = planMassSegment(c2.state, mass(Style::Decelerate, 10, 3), kUnit);
  EXPECT_TRUE(d.findings.empty());
  EXPECT_NEAR(d.distances[0] - c2.state.distance, a.state.speed, 1e-6);
  // Curve time runs back over the same steps: it comes to rest where it started.
  EXPECT_NEAR(d.state.massTime, 0, 1e-9);
}

TEST(MassEntering, MethodAThenMethodBJoinsTheCurve) {
  SegmentResult a =
      planMassSegment({}, mass(Style::Accelerate, 20, 2, MassMethod::Scaled, Method::Law), kUnit);
  SegmentResult d = planMassSegment(a.state, mass(Style::Decelerate, 5, 2), kUnit);
  EXPECT_TRUE(d.findings.empty());
  EXPECT_NEAR(d.distances[0] - a.state.distance, a.state.speed, 1e-9);
}

// ---------------------------------------------------------------- fairing with mass

TEST(MassFairing, FramesProportionalToMassAndCapped) {
  // 0.5 fairing frames per unit mass, at least 1; all phases together at most half.
  EXPECT_EQ(massFairingFrames(10, 40, 1), 5);
  EXPECT_EQ(massFairingFrames(20, 40, 1), 10);
  EXPECT_EQ(massFairingFrames(0.2, 40, 1), 1);
  EXPECT_EQ(massFairingFrames(100, 40, 1), 20);  // capped: same for all heavier masses
  EXPECT_EQ(massFairingFrames(200, 40, 1), 20);
  EXPECT_EQ(massFairingFrames(100, 40, 2), 10);
  EXPECT_EQ(massFairingFrames(10, 1, 1), 0);  // no room for fairing
  MassSettings s;
  s.fairingFramesPerMass = 1;
  s.maxFairingProportion = 0.25;
  EXPECT_EQ(massFairingFrames(7, 40, 1, s), 7);
  EXPECT_EQ(massFairingFrames(70, 40, 1, s), 10);
}

TEST(MassFairing, MethodAWithFairing) {
  SegmentResult r = planMassSegment(
      {}, mass(Style::Accelerate, 40, 10, MassMethod::Scaled, Method::Fairing), kUnit);
  EXPECT_EQ(r.method, Method::Fairing);
  const double L = massLength(10, 40, kUnit);
  std::vector<double> d = fairingOffsets(L, {5, 35, 0});
  ASSERT_EQ(r.distances.size(), d.size());
  for (size_t i = 0; i < d.size(); ++i) EXPECT_NEAR(r.distances[i], d[i], kTol);
  // Decelerating with fairing: steady at the carried speed, then out-fairing.
  SegmentResult o = planMassSegment(
      r.state, mass(Style::Decelerate, 20, 10, MassMethod::Scaled, Method::Fairing), kUnit);
  EXPECT_TRUE(o.findings.empty());
  EXPECT_NEAR(o.distances[0] - r.state.distance, r.state.speed, kTol);
}

TEST(MassInvalid, Rejected) {
  EXPECT_TRUE(
      planMassSegment({}, mass(Style::Accelerate, 10, 0), kUnit).has(Finding::InvalidSegment));
  EXPECT_TRUE(
      planMassSegment({}, mass(Style::Accelerate, 0, 1), kUnit).has(Finding::InvalidSegment));
  EXPECT_TRUE(planMassSegment({}, mass(Style::Accelerate, 10, 1), MassScale{})
                  .has(Finding::InvalidSegment));
}

}  // namespace
}  // namespace ctl
