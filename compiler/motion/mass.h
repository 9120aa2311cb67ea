// Faking mass (§3.5, SPEC §6): with the mass facility on, the animator gives a
// segment's style, frames and the object's mass; the system decides the distance.
//
// * Method A (§3.5.1): segment length = k × time / mass (3.5b), k from the distance
//   a unit-mass object covers in a given time; the trig, law or fairing curve then
//   places the frames.
// * Method B (§3.5.2), preferred: the acceleration curves v = t²/(t² + b) with
//   b = mass × 10⁵, s(t) = t − √b·atan(t/√b) (3.5f), scaled by K = D / s₁(T) where s₁
//   uses b for unit mass. Curve time counts frames from t = 1; it runs forward while
//   accelerating, backward while decelerating and stays while constant, carried in
//   MotionState::massTime.
//
// Decisions (SPEC §12):
// * Method A, accelerating with speed u: (3.5b) gives the distance gained over
//   carrying on, L = u·n + k·n/mass (from rest, the thesis' length). Decelerating:
//   the length that lets the chosen curve start at u and end at rest (law u·n/2,
//   progression u(n−1)/2, sine 2u·n/π, out-fairing u·v). Constant: u·n.
// * Method B accelerate-then-decelerate: ⌊n/2⌋ frames forward, the odd middle frame
//   (if any) constant, ⌊n/2⌋ back. Decelerating past curve time 0 rests there.
//   An object entering moving (not by the mass facility) joins the curve where its
//   per-frame step equals the current speed.
// * Fairing with mass (§3.5.1): fairing frames per phase = round(0.5 × mass), at least
//   1, capped so all fairing phases together take at most half the segment's frames
//   (MassSettings::fairingFramesPerMass, maxFairingProportion).
#pragma once

#include "compiler/motion/motion_segment.h"

namespace ctl {

// The user's distance scale: a unit-mass object accelerating from rest covers
// `distance` in `frames` frames.
struct MassScale {
  double distance = 0;
  int frames = 0;
};

struct MassSettings {
  double bFactor = 1e5;               // §3.5.2: b = mass × 10⁵
  double fairingFramesPerMass = 0.5;  // §3.5.1: fairing frames ∝ mass
  double maxFairingProportion = 0.5;  // §3.5.1: cap on all fairing frames / segment frames
};

enum class MassMethod {
  Scaled,  // A, §3.5.1
  Curves,  // B, §3.5.2
};

struct MassRequest {
  Style style = Style::Accelerate;
  int frames = 0;
  double mass = 1;
  MassMethod method = MassMethod::Curves;
  Method curve = Method::Default;  // method A: the curve that places the frames
};

// (3.5b): k × frames / mass with k = distance / frames of the scale.
double massLength(double mass, int frames, const MassScale& unit);

double massCurveB(double mass, const MassSettings& settings = {});  // b = mass × factor
double massCurveSpeed(double t, double b);     // (3.5d) with a = 1: t²/(t² + b)
double massCurveDistance(double t, double b);  // (3.5f): t − √b·atan(t/√b)
// K = D / s₁(T), s₁ using b for unit mass.
double massDistanceScale(const MassScale& unit, const MassSettings& settings = {});
// The curve time whose step K·(s(τ) − s(τ−1)) equals `speed` (s(t) = 0 for t <= 0).
double massCurveTimeForSpeed(double speed, double scale, double b);

// §3.5.1: fairing frames per phase for a segment of `frames` with `phases` fairing
// phases (1 or 2).
int massFairingFrames(double mass, int frames, int phases, const MassSettings& settings = {});

// One segment with the mass facility. Findings: MassEntersMoving (§3.6.3) when the
// object moves but not by the mass facility, DecelerateFromRest,
// MassDecelerationTooLong, SuddenHalt for holds, InvalidSegment; method A adds the
// findings of the curve it uses.
SegmentResult planMassSegment(const MotionState& state, const MassRequest& request,
                              const MassScale& unit, const MassSettings& massSettings = {},
                              const MotionSettings& settings = {});

}  // namespace ctl
