#include "compiler/motion/motion_segment.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "compiler/motion/fairing.h"

namespace ctl {

namespace {

constexpr double kPi = std::numbers::pi;
// Relative slack when comparing a length with a distance the speed covers.
constexpr double kSlack = 1e-12;
// A segment longer than this many frames is refused (a tiny carried speed would
// otherwise ask constant speed for billions of frames).
constexpr double kMaxSegmentFrames = 1e6;

bool atRest(double speed) {
  return speed <= kRestSpeed;
}

// A trigonometric curve over a segment, in frames: F(t) and F'(t), t in [0, n].
struct TrigCurve {
  Style style;
  double length;
  int frames;

  double at(double t) const {
    double x = t / frames;
    switch (style) {
      case Style::Decelerate:
        return length * trigDecelerate(x);
      case Style::AccelerateDecelerate:
        return length * trigBoth(x);
      default:
        return length * trigAccelerate(x);
    }
  }
  double slope(double t) const {
    double w = kPi / (2.0 * frames);
    switch (style) {
      case Style::Decelerate:
        return length * w * std::cos(w * t);
      case Style::AccelerateDecelerate:
        return length * w * std::sin(2.0 * w * t);
      default:
        return length * w * std::sin(w * t);
    }
  }
};

std::vector<double> evenOffsets(double length, int frames) {
  std::vector<double> out;
  for (int k = 1; k <= frames; ++k) out.push_back(length * k / frames);
  return out;
}

std::vector<double> curveOffsets(const TrigCurve& c) {
  std::vector<double> out;
  for (int k = 1; k <= c.frames; ++k) out.push_back(c.at(k));
  return out;
}

std::vector<double> lawOffsets(double u, double a, int frames) {
  std::vector<double> out;
  for (int k = 1; k <= frames; ++k) out.push_back(lawDistance(u, a, k));
  return out;
}

void add(SegmentResult& r, Finding f) {
  if (!r.has(f)) r.findings.push_back(f);
}

// A speed jump on entry large enough to see (§3.4.5: "we lose the smoothness of the
// interchange"): the first step against the incoming speed.
void checkEntry(SegmentResult& r, Style style, double speed, const std::vector<double>& offs,
                const MotionSettings& settings) {
  if (offs.empty() || std::abs(offs[0] - speed) <= settings.suddenHaltSpeed) return;
  add(r,
      style == Style::Decelerate ? Finding::DecelerationNotSmooth : Finding::AccelerationNotSmooth);
}

// §3.4.1 with the change-over of the header comment.
void planTrig(SegmentResult& r, const MotionState& s, Style style, double length, int n,
              const MotionSettings& settings) {
  const double u = s.speed;
  TrigCurve curve{style, length, n};
  r.method = Method::Trigonometric;
  // A sine deceleration entered at its own initial speed is already smooth.
  bool matches = style == Style::Decelerate && std::abs(curve.slope(0) - u) <= 1e-9 * u;
  if (atRest(u) || matches) return placeFrames(r, s, curveOffsets(curve));
  if (auto co = trigChangeOver(style, u, length, n)) {
    std::vector<double> offs;
    for (int k = 1; k <= n; ++k)
      offs.push_back(k < co->time ? lawDistance(u, co->increment, k) : curve.at(k));
    r.changeOver = co->time;
    return placeFrames(r, s, offs);
  }
  // No change-over inside the segment: the progression runs to its end, which is
  // the law; one law cannot both accelerate and decelerate.
  LawFit law = fitLaw(u, length, n);
  if (style != Style::AccelerateDecelerate && !law.reverses) {
    r.method = Method::Law;
    return placeFrames(r, s, lawOffsets(u, law.acceleration, n));
  }
  // §3.4.5: the bare curve keeps the direction but ignores the incoming speed.
  std::vector<double> offs = curveOffsets(curve);
  checkEntry(r, style, u, offs, settings);
  placeFrames(r, s, offs);
}

// §3.4.3 / §3.4.4; `explicitly` = the user asked for this method, so a rejection
// is reported rather than silently replaced (§3.4.5 default strategy).
void planLaw(SegmentResult& r, const MotionState& s, Style style, double length, int n,
             bool progression, bool explicitly, const MotionSettings& settings) {
  const double u = s.speed;
  if (progression) {
    ProgressionFit fit = fitProgression(u, length, n);
    if (!fit.reverses) {
      std::vector<double> offs;
      for (int k = 1; k <= n; ++k) offs.push_back(progressionDistance(u, fit.increment, k));
      r.method = Method::ArithmeticProgression;
      return placeFrames(r, s, offs);
    }
  } else {
    LawFit fit = fitLaw(u, length, n);
    if (!fit.reverses) {
      r.method = Method::Law;
      return placeFrames(r, s, lawOffsets(u, fit.acceleration, n));
    }
  }
  // §3.4.3: the velocity would change sign (Fig 3.10): reject, fall back (§3.4.5).
  if (explicitly) add(r, Finding::LawRejected);
  planTrig(r, s, style, length, n, settings);
}

// §3.4.2: in-fairing, steady, out-fairing as the style asks.
void planFairing(SegmentResult& r, const MotionState& s, const SegmentRequest& q, int n,
                 const MotionSettings& settings) {
  const int phases = q.style == Style::AccelerateDecelerate ? 2 : 1;
  int f = q.fairingFrames
              ? *q.fairingFrames
              : std::max(1, static_cast<int>(std::lround(n * settings.fairingProportion)));
  FairingShape shape;
  if (q.style == Style::AccelerateDecelerate && q.fairingOutFrames) {
    // Different in- and out-fairing: each its own count, together at most the segment.
    const int in = std::clamp(f, 0, n);
    const int out = std::clamp(*q.fairingOutFrames, 0, n - in);
    shape = {in, n - in - out, out};
  } else {
    f = std::clamp(f, 0, n / phases);
    if (q.style == Style::Accelerate) shape = {f, n - f, 0};
    if (q.style == Style::Decelerate) shape = {0, n - f, f};
    if (q.style == Style::AccelerateDecelerate) shape = {f, n - 2 * f, f};
  }
  std::vector<double> offs = fairingOffsets(q.length, shape);
  r.method = Method::Fairing;
  // §3.4.5: "the formula for sinusoidal fairing does not take this into account".
  checkEntry(r, q.style, s.speed, offs, settings);
  placeFrames(r, s, offs);
}

void planMoving(SegmentResult& r, const MotionState& s, const SegmentRequest& q, int n,
                const MotionSettings& settings) {
  Method m = q.method;
  if (q.style == Style::AccelerateDecelerate && m != Method::Fairing) m = Method::Trigonometric;
  switch (m) {
    case Method::Default:
      return planLaw(r, s, q.style, q.length, n, false, false, settings);
    case Method::Law:
      return planLaw(r, s, q.style, q.length, n, false, true, settings);
    case Method::ArithmeticProgression:
      return planLaw(r, s, q.style, q.length, n, true, true, settings);
    case Method::Trigonometric:
      return planTrig(r, s, q.style, q.length, n, settings);
    case Method::Fairing:
      return planFairing(r, s, q, n, settings);
  }
}

// §3.5.2: the curve time stays while the speed is constant; a speed the constant segment
// changed (ConstantOvershoot, or a frame count over another length) rejoins the curve by
// its speed.
void keepMassState(SegmentResult& r, const MotionState& before) {
  r.state.massDriven = before.massDriven;
  const bool same = std::abs(r.state.speed - before.speed) <= 1e-9 * std::max(1.0, before.speed);
  r.state.massTime = same ? before.massTime : 0.0;
}

bool validRequest(const MotionState& s, const SegmentRequest& q) {
  if (!std::isfinite(s.speed) || s.speed < 0 || !std::isfinite(s.distance)) return false;
  if (q.frames && (*q.frames < 1 || *q.frames > kMaxSegmentFrames)) return false;
  if (!q.frames && q.style != Style::Constant) return false;
  if (q.fairingFrames && *q.fairingFrames < 0) return false;
  if (q.fairingOutFrames && *q.fairingOutFrames < 0) return false;
  if (q.style == Style::Hold) return true;  // a hold uses no length
  return std::isfinite(q.length) && q.length >= 0;
}

}  // namespace

std::string_view styleName(Style s) {
  switch (s) {
    case Style::Accelerate:
      return "accelerate";
    case Style::Decelerate:
      return "decelerate";
    case Style::Constant:
      return "constant";
    case Style::Hold:
      return "hold";
    case Style::AccelerateDecelerate:
      return "accelerate-decelerate";
  }
  return "unknown";
}

std::string_view methodName(Method m) {
  switch (m) {
    case Method::Default:
      return "default";
    case Method::Trigonometric:
      return "trigonometric";
    case Method::Law:
      return "law";
    case Method::ArithmeticProgression:
      return "progression";
    case Method::Fairing:
      return "fairing";
  }
  return "unknown";
}

bool SegmentResult::hasError() const {
  return std::any_of(findings.begin(), findings.end(), isError);
}

bool SegmentResult::has(Finding f) const {
  return std::find(findings.begin(), findings.end(), f) != findings.end();
}

double trigAccelerate(double t) {
  return 1.0 - std::cos(kPi / 2.0 * t);
}
double trigDecelerate(double t) {
  return std::sin(kPi / 2.0 * t);
}
double trigBoth(double t) {
  return (1.0 - std::cos(kPi * t)) / 2.0;
}

LawFit fitLaw(double speed, double length, int frames) {
  const double n = frames;
  LawFit fit;
  fit.acceleration = 2.0 * (length - speed * n) / (n * n);  // §3.4.3
  // Reject when the velocity would change sign (Fig 3.10); slack for "to rest".
  double end = speed + fit.acceleration * n;
  fit.reverses = end < -kSlack * (speed + std::abs(fit.acceleration) * n);
  return fit;
}

double lawDistance(double speed, double acceleration, double t) {
  return speed * t + acceleration * t * t / 2.0;  // (3.4h)
}

ProgressionFit fitProgression(double speed, double length, int frames) {
  // §3.4.4: N = n + 1 terms from a = u (the virtual frame) sum to L + u:
  // (N/2)(2u + (N−1)d) = L + u  =>  d = 2(L − n·u)/(n(n+1)).
  const double n = frames;
  ProgressionFit fit;
  fit.increment = 2.0 * (length - n * speed) / (n * (n + 1.0));
  double last = speed + n * fit.increment;
  fit.reverses = last < -kSlack * (speed + std::abs(fit.increment) * n);
  return fit;
}

double progressionDistance(double speed, double increment, int k) {
  return speed * k + increment * k * (k + 1) / 2.0;
}

std::optional<ChangeOver> trigChangeOver(Style style, double speed, double length, int frames) {
  if (atRest(speed) || frames < 1 || !(length > 0)) return std::nullopt;
  if (style != Style::Accelerate && style != Style::Decelerate &&
      style != Style::AccelerateDecelerate)
    return std::nullopt;
  TrigCurve c{style, length, frames};
  // Tangency of u·t + δt²/2 with F at τ: F(τ) = τ(u + F'(τ))/2 (then δ = (F'(τ) − u)/τ).
  auto g = [&](double t) { return c.at(t) - t * (speed + c.slope(t)) / 2.0; };
  const int samples = std::clamp(64 * frames, 256, 1 << 16);
  double t0 = static_cast<double>(frames) / samples, g0 = g(t0);
  for (int i = 2; i <= samples; ++i) {
    double t1 = static_cast<double>(frames) * i / samples, g1 = g(t1);
    if ((g0 < 0) != (g1 < 0)) {
      for (int it = 0; it < 100; ++it) {
        double tm = (t0 + t1) / 2, gm = g(tm);
        if ((gm < 0) == (g0 < 0))
          t0 = tm, g0 = gm;
        else
          t1 = tm;
      }
      double tau = (t0 + t1) / 2;
      return ChangeOver{tau, (c.slope(tau) - speed) / tau};
    }
    t0 = t1, g0 = g1;
  }
  return std::nullopt;
}

void placeFrames(SegmentResult& r, const MotionState& from, const std::vector<double>& offsets) {
  r.state = from;
  r.state.massTime = 0;
  r.state.massDriven = false;
  if (offsets.empty()) return;
  for (double d : offsets) r.distances.push_back(from.distance + d);
  double prev = offsets.size() > 1 ? offsets[offsets.size() - 2] : 0.0;
  r.state.distance = r.distances.back();
  r.state.speed = std::max(0.0, offsets.back() - prev);
}

SegmentResult planSegment(const MotionState& state, const SegmentRequest& q,
                          const MotionSettings& settings) {
  SegmentResult r;
  r.method = q.method;
  r.state = state;
  if (!validRequest(state, q)) {
    r.findings.push_back(Finding::InvalidSegment);
    return r;
  }
  const double u = state.speed;
  const double length = q.length;

  if (q.style == Style::Hold) {
    // §3.6.1 (iv): stopping dead from a speed above the threshold.
    if (u > settings.suddenHaltSpeed) add(r, Finding::SuddenHalt);
    r.method = Method::Default;
    placeFrames(r, state, std::vector<double>(*q.frames, 0.0));
    r.state.speed = 0;
    return r;
  }

  if (q.style == Style::Constant) {
    r.method = Method::Default;
    if (q.frames) {
      // §3.6.1 (i): allowed (a cast member may enter already moving), but warned.
      if (atRest(u)) add(r, Finding::ConstantFromRest);
      placeFrames(r, state, evenOffsets(length, *q.frames));
      keepMassState(r, state);
      return r;
    }
    if (atRest(u)) {
      r.findings.push_back(Finding::ConstantNeedsFrames);
      return r;
    }
    // §3.3.1: as many whole frames as fit; the segment ends at the last of them.
    double fit = std::floor(length / u + 1e-9);
    if (fit > kMaxSegmentFrames) {
      r.findings.push_back(Finding::InvalidSegment);
      return r;
    }
    if (fit < 1) {
      // §3.6.1 (ii): one frame is placed and the speed decreased.
      add(r, Finding::ConstantOvershoot);
      placeFrames(r, state, {length});
      keepMassState(r, state);
      return r;
    }
    std::vector<double> offs;
    for (int k = 1; k <= static_cast<int>(fit); ++k) offs.push_back(u * k);
    // `to end`: the rest of the way in one shortened step, arriving at speed u.
    const bool rest = q.land && length - offs.back() > kSlack * length;
    if (rest) offs.push_back(length);
    placeFrames(r, state, offs);
    if (rest) r.state.speed = u;
    keepMassState(r, state);
    return r;
  }

  const int n = *q.frames;
  if (q.style == Style::Accelerate && !atRest(u)) {
    // §3.6.2 (iii)
    if (length < u * (1 - kSlack))
      r.findings.push_back(Finding::AccelerationTooShort);
    else if (u * n > length * (1 + kSlack))
      add(r, Finding::AccelerationSlowsDown);
  }
  if (q.style == Style::Decelerate) {
    if (atRest(u))
      r.findings.push_back(Finding::DecelerateFromRest);  // §3.6.2 (i)
    else if (n == 1 && length > u * (1 + kSlack))
      r.findings.push_back(Finding::DecelerationTooLong);  // §3.6.2 (ii)
    else if (length > u * n * (1 + kSlack))
      add(r, Finding::DecelerationSpeedsUp);
  }
  if (r.hasError())
    placeFrames(r, state, evenOffsets(length, n));  // best effort
  else
    planMoving(r, state, q, n, settings);
  return r;
}

PathMotion planPath(std::span<const SegmentRequest> requests, MotionState start,
                    const MotionSettings& settings) {
  PathMotion path;
  path.distances.push_back(start.distance);
  path.state = start;
  for (const SegmentRequest& q : requests) {
    SegmentResult r = planSegment(path.state, q, settings);
    path.distances.insert(path.distances.end(), r.distances.begin(), r.distances.end());
    path.state = r.state;
    path.segments.push_back(std::move(r));
  }
  return path;
}

}  // namespace ctl
