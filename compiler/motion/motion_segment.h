// Motion segments: the temporal definition of a path (§3.3–§3.4, SPEC §6).
//
// Pure math in distance along a track: no tracks, no I/O. A path's motion is a list
// of absolute distances along its track, one per frame. Each segment starts at the
// last frame location and appends its own frames; the state carried between
// segments is that location and the current speed, the distance between the last
// two frame locations (§3.4.1; 0 at rest).
//
// A segment of n frames places frames 1..n at t = frame/n; frame 0 is the previous
// segment's last frame, so the segment ends exactly `length` further on (except
// constant speed, which ends at its last whole frame, §3.3.1).
//
// Decisions where the thesis leaves things open (SPEC §12):
//
// * Trigonometric change-over when entering an acceleration with speed u (§3.4.1:
//   "increment the speed by some appropriate amount"). Before the change-over the
//   object follows s(t) = u·t + δ·t²/2, whose frame-to-frame speeds u + δ(k − ½)
//   grow in arithmetic progression by δ. The change-over time τ (a real number of
//   frames) and δ are chosen so this curve touches the trigonometric curve F
//   tangentially: s(τ) = F(τ) and s'(τ) = F'(τ), i.e. τ is the first root of
//   F(τ) − τ(u + F'(τ))/2 = 0 and δ = (F'(τ) − u)/τ. Position and speed match at
//   the change-over, so there is no speed jump. Frames before τ use s, frames from
//   τ on use F. The same join keeps a deceleration (sine curve) below the incoming
//   speed. Where no such τ exists in the segment the progression runs to the end,
//   which is the law of constant acceleration; where that would reverse, the bare
//   curve is used and the verifier reports the speed jump.
// * Hold: a speed above MotionSettings::suddenHaltSpeed is a sudden halt (§3.6.1 iv);
//   the same threshold decides when a speed jump on entry is worth a warning.
// * Constant speed with a frame count n places n frames at length/n; without one it
//   places ⌊length/u⌋ frames at the carried speed u (§3.3.1). Asked to land (`to end`)
//   it adds one shortened step for what is left, and the state keeps the speed u it
//   arrived at, so a hold after it is checked for a sudden halt at that speed.
// * Constant speed keeps the mass state (§3.5.2: curve time stays while constant), so a
//   mass segment after it continues the curve instead of warning mass-enters-moving.
// * Accelerate-then-decelerate needs two accelerations, which one law cannot give:
//   its default (and the law/progression methods) use the trigonometric curve.
// * An explicit law or progression that would reverse falls back to the
//   trigonometric curve with a LawRejected warning.
// * After an error the segment's frames are spaced evenly over its length (best
//   effort, the requested method reported), so that later segments can still be
//   planned and verified. An invalid request places no frames.
#pragma once

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "compiler/motion/verifier.h"

namespace ctl {

enum class Style { Accelerate, Decelerate, Constant, Hold, AccelerateDecelerate };

enum class Method {
  Default,                // §3.4.5: the law first, the trigonometric functions where it fails
  Trigonometric,          // §3.4.1
  Law,                    // §3.4.3: constant acceleration
  ArithmeticProgression,  // §3.4.4
  Fairing,                // §3.4.2: sinusoidal fairing
};

std::string_view styleName(Style s);
std::string_view methodName(Method m);

struct MotionState {
  double distance = 0;      // distance along the track of the last frame location
  double speed = 0;         // §3.4.1: distance between the last two frame locations
  double massTime = 0;      // §3.5.2: time on the mass curve (method B); 0 = at rest
  bool massDriven = false;  // §3.6.3: the speed was reached with the mass facility
};

struct SegmentRequest {
  Style style = Style::Constant;
  Method method = Method::Default;
  std::optional<int> frames;  // absent for constant speed: as many frames as fit
  double length = 0;          // distance along the track, resolved by the caller
  // Method::Fairing: frames of the in-fairing (of each fairing phase when
  // fairingOutFrames is absent); absent means MotionSettings::fairingProportion of the frames.
  std::optional<int> fairingFrames;
  // Method::Fairing, AccelerateDecelerate: frames of the out-fairing when it differs from
  // the in-fairing (§3.4.2: (3.4f) counts every fairing frame as 2/π of a steady one).
  std::optional<int> fairingOutFrames;
  // Constant speed without a frame count: land exactly on `length` (`to end`, the end of
  // the track) with a last, shortened step, instead of stopping at the last whole frame.
  bool land = false;
};

struct MotionSettings {
  // §3.6.1 (iv): speed (track units per frame) above which stopping in one frame is
  // unrealistic. Also the least speed jump on entry reported as not smooth.
  double suddenHaltSpeed = 1.0;
  // §3.4.2: default fairing frames per phase, as a proportion of the segment's frames.
  double fairingProportion = 0.25;
};

// Speeds at or below this are rest (guards rounding in "speed == 0").
inline constexpr double kRestSpeed = 1e-9;

struct SegmentResult {
  std::vector<double> distances;    // absolute distances of the new frames
  Method method = Method::Default;  // the method actually used
  MotionState state;                // after the segment
  std::vector<Finding> findings;
  std::optional<double> changeOver;  // §3.4.1 trig entered with speed: τ in frames

  bool hasError() const;
  bool has(Finding f) const;
};

// ---------------------------------------------------------------- the curves
// Trigonometric curves as a proportion of the segment length, t in [0, 1].
double trigAccelerate(double t);  // (3.4c): 1 − cos(πt/2)
double trigDecelerate(double t);  // (3.4e): sin(πt/2)
double trigBoth(double t);        // (3.4d): (1 − cos πt)/2

// §3.4.3 (3.4h): the acceleration that covers `length` in n frames from speed u,
// a = 2(L − u·n)/n², and whether the velocity would change sign (u + a·n < 0).
struct LawFit {
  double acceleration = 0;
  bool reverses = false;
};
LawFit fitLaw(double speed, double length, int frames);
double lawDistance(double speed, double acceleration, double t);  // u·t + a·t²/2

// §3.4.4 (3.4i): the progression a, a+d, ..., a+(N−1)d with a = the current speed
// (the step into the previous segment's last frame: its penultimate position is a
// virtual frame) and N = frames + 1 terms summing to length + speed, so
// d = 2(L − u·n)/(n(n+1)). Reverses when the last term u + n·d < 0.
struct ProgressionFit {
  double increment = 0;
  bool reverses = false;
};
ProgressionFit fitProgression(double speed, double length, int frames);
// Distance after k frames: u·k + d·k(k+1)/2.
double progressionDistance(double speed, double increment, int k);

// §3.4.1 change-over (see the header comment): for an Accelerate, Decelerate or
// AccelerateDecelerate trig curve over `length` and n frames entered at speed u > 0,
// the change-over time τ and the progression's increment δ; none if no tangent
// join exists within the segment.
struct ChangeOver {
  double time = 0;       // τ, frames from the segment start
  double increment = 0;  // δ, per frame
};
std::optional<ChangeOver> trigChangeOver(Style style, double speed, double length, int frames);

// ---------------------------------------------------------------- planning
// One segment from `state`. Never throws; impossible requests come back with error
// findings (and best-effort frames).
SegmentResult planSegment(const MotionState& state, const SegmentRequest& request,
                          const MotionSettings& settings = {});

// Chains segments. distances[0] is the start location (frame 0); each segment's
// frames follow. segments[i] is the result of requests[i].
struct PathMotion {
  std::vector<double> distances;
  std::vector<SegmentResult> segments;
  MotionState state;
};
PathMotion planPath(std::span<const SegmentRequest> requests, MotionState start = {},
                    const MotionSettings& settings = {});

// Helpers shared with the mass planner (compiler/motion/mass.cpp).
// Appends offsets from state.distance as the segment's frames and updates the state
// (speed = last step; a segment of no frames leaves the state alone).
void placeFrames(SegmentResult& result, const MotionState& from,
                 const std::vector<double>& offsets);

}  // namespace ctl
