#include "compiler/motion/mass.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "compiler/motion/fairing.h"

namespace ctl {

namespace {

bool validMass(const MotionState& s, const MassRequest& q, const MassScale& unit,
               const MassSettings& ms) {
  return q.frames >= 1 && q.frames <= 1000000 && std::isfinite(q.mass) && q.mass > 0 &&
         unit.frames >= 1 && std::isfinite(unit.distance) && unit.distance >= 0 && ms.bFactor > 0 &&
         std::isfinite(s.speed) && s.speed >= 0 && s.massTime >= 0;
}

// Method A (§3.5.1): decide the length, then plan with the chosen curve.
SegmentResult planScaled(const MotionState& s, const MassRequest& q, const MassScale& unit,
                         const MassSettings& ms, const MotionSettings& settings) {
  const int n = q.frames;
  const double u = s.speed;
  SegmentRequest req{q.style, q.curve, n, 0.0, std::nullopt, std::nullopt};
  const int phases = q.style == Style::AccelerateDecelerate ? 2 : 1;
  if (q.curve == Method::Fairing) req.fairingFrames = massFairingFrames(q.mass, n, phases, ms);
  switch (q.style) {
    case Style::Accelerate:
    case Style::AccelerateDecelerate:
      req.length = u * n + massLength(q.mass, n, unit);  // (3.5b) over carrying on
      break;
    case Style::Decelerate:
      // The length that lets the curve start at u and end at rest.
      switch (q.curve) {
        case Method::Trigonometric:
          req.length = 2.0 * u * n / std::numbers::pi;
          break;
        case Method::ArithmeticProgression:
          req.length = u * (n - 1) / 2.0;
          break;
        case Method::Fairing: {
          int f = *req.fairingFrames;
          req.length = u * fairingVirtualFrames({0, n - f, f});
          break;
        }
        default:
          req.length = u * n / 2.0;
          break;
      }
      break;
    case Style::Constant:
      req.length = u * n;
      break;
    case Style::Hold:
      break;
  }
  return planSegment(s, req, settings);
}

// Method B (§3.5.2): travel along K·s(τ), τ carried in the state.
SegmentResult planCurves(const MotionState& s, const MassRequest& q, double tau0,
                         const MassScale& unit, const MassSettings& ms) {
  const int n = q.frames;
  const double b = massCurveB(q.mass, ms);
  const double K = massDistanceScale(unit, ms);
  auto at = [&](double t) { return K * massCurveDistance(std::max(0.0, t), b); };
  SegmentResult r;
  r.method = Method::Default;
  r.state = s;
  std::vector<double> offs;
  double tau = tau0;
  switch (q.style) {
    case Style::Accelerate:  // forward along the curve, the first frame at τ0 + 1
      for (int k = 1; k <= n; ++k) offs.push_back(at(tau0 + k) - at(tau0));
      tau = tau0 + n;
      break;
    case Style::Decelerate:  // back down the curve: the acceleration time-reversed
      if (s.speed <= kRestSpeed) {
        r.findings.push_back(Finding::DecelerateFromRest);  // §3.6.2 (i)
        offs.assign(n, 0.0);
        break;
      }
      if (tau0 - n < -1e-9) r.findings.push_back(Finding::MassDecelerationTooLong);
      for (int k = 1; k <= n; ++k) offs.push_back(at(tau0) - at(tau0 - k));
      tau = std::max(0.0, tau0 - n);
      break;
    case Style::AccelerateDecelerate: {
      const int h = n / 2;
      for (int k = 1; k <= h; ++k) offs.push_back(at(tau0 + k) - at(tau0));
      const double peak = tau0 + h;
      double base = offs.empty() ? 0.0 : offs.back();
      if (n % 2) {  // the middle frame keeps the peak speed
        base += at(peak) - at(peak - 1);
        offs.push_back(base);
      }
      for (int k = 1; k <= h; ++k) offs.push_back(base + at(peak) - at(peak - k));
      break;
    }
    case Style::Constant:  // curve time stays; the carried speed
      if (s.speed <= kRestSpeed) r.findings.push_back(Finding::ConstantFromRest);
      for (int k = 1; k <= n; ++k) offs.push_back(s.speed * k);
      break;
    case Style::Hold:
      break;  // handled by the caller
  }
  placeFrames(r, s, offs);
  r.state.massTime = tau;
  return r;
}

}  // namespace

double massLength(double mass, int frames, const MassScale& unit) {
  const double k = unit.distance / unit.frames;  // unit mass covers D in T frames
  return k * frames / mass;                      // (3.5b)
}

double massCurveB(double mass, const MassSettings& settings) {
  return mass * settings.bFactor;
}

double massCurveSpeed(double t, double b) {
  return t * t / (t * t + b);
}

double massCurveDistance(double t, double b) {
  const double r = std::sqrt(b);
  const double x = t / r;
  // s = √b (x − atan x); for small x the difference cancels, so sum the series
  // x³/3 − x⁵/5 + x⁷/7 − ... (≈ t³/(3b) for small t).
  if (std::abs(x) < 0.1) {
    double x2 = x * x, term = x * x2, sum = 0;
    for (int k = 3; k < 40; k += 2) {
      sum += ((k / 2) % 2 ? 1.0 : -1.0) * term / k;
      term *= x2;
    }
    return r * sum;
  }
  return t - r * std::atan(x);
}

double massDistanceScale(const MassScale& unit, const MassSettings& settings) {
  double s1 = massCurveDistance(unit.frames, massCurveB(1.0, settings));
  return s1 > 0 ? unit.distance / s1 : 0.0;
}

double massCurveTimeForSpeed(double speed, double scale, double b) {
  auto step = [&](double t) {
    return scale * (massCurveDistance(t, b) - massCurveDistance(std::max(0.0, t - 1), b));
  };
  double lo = 0, hi = 1000 * std::sqrt(b);
  if (step(hi) <= speed) return hi;  // the curve never gets that fast: its top speed
  for (int i = 0; i < 200; ++i) {
    double mid = (lo + hi) / 2;
    (step(mid) < speed ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

int massFairingFrames(double mass, int frames, int phases, const MassSettings& settings) {
  const int cap = static_cast<int>(
      std::floor(settings.maxFairingProportion * frames / std::max(1, phases) + 1e-9));
  const int want = std::max(1, static_cast<int>(std::lround(settings.fairingFramesPerMass * mass)));
  return std::max(0, std::min(want, cap));
}

SegmentResult planMassSegment(const MotionState& state, const MassRequest& q, const MassScale& unit,
                              const MassSettings& ms, const MotionSettings& settings) {
  if (!validMass(state, q, unit, ms)) {
    SegmentResult r;
    r.state = state;
    r.findings.push_back(Finding::InvalidSegment);
    return r;
  }
  const bool moving = state.speed > kRestSpeed;
  SegmentResult r;
  if (q.style == Style::Hold) {
    r = planSegment(
        state, {Style::Hold, Method::Default, q.frames, 0.0, std::nullopt, std::nullopt}, settings);
  } else if (q.method == MassMethod::Scaled) {
    r = planScaled(state, q, unit, ms, settings);
  } else {
    // Curve time carried over; an object moving without one (it entered moving, or
    // method A brought it to speed) joins the curve where the step is its speed.
    double tau0 = state.massTime;
    if (moving && tau0 <= 0)
      tau0 =
          massCurveTimeForSpeed(state.speed, massDistanceScale(unit, ms), massCurveB(q.mass, ms));
    r = planCurves(state, q, tau0, unit, ms);
  }
  // §3.6.3: the mass is emphasised from rest; an object that enters moving is warned.
  if (moving && !state.massDriven && q.style != Style::Hold)
    r.findings.insert(r.findings.begin(), Finding::MassEntersMoving);
  if (!r.distances.empty()) r.state.massDriven = true;
  if (q.style == Style::Hold) r.state.massTime = 0;
  return r;
}

}  // namespace ctl
