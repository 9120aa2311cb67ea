// The motion verifier's findings (§3.6, SPEC §6). The motion planner returns them
// with each segment; the caller turns each into a diagnostic at the segment's source
// location, using the stable code to let a statement silence a warning.
//
// The thesis' five warnings and three errors come first; the rest are cases the
// thesis leaves unnamed that an animator should still hear about.
#pragma once

#include <string_view>

namespace ctl {

enum class Finding {
  // Warnings: the motion is unrealistic or not smooth, but may be what is wanted.
  ConstantFromRest,         // §3.6.1 (i): stationary object set to constant speed
  ConstantOvershoot,        // §3.6.1 (ii): one frame at the speed overshoots the segment
  DecelerationNotSmooth,    // §3.6.1 (iii): deceleration cannot be fitted in smoothly
  SuddenHalt,               // §3.6.1 (iv): hold while the speed is above the threshold
  MassEntersMoving,         // §3.6.3: mass facility on an object that enters moving
  AccelerationNotSmooth,    // §3.4.5: the curve ignores the incoming speed (a speed jump)
  AccelerationSlowsDown,    // accelerate, but its length is less than the speed covers
  DecelerationSpeedsUp,     // decelerate, but its length is more than the speed covers
  LawRejected,              // §3.4.3: the law (or progression) asked for would reverse
  MassDecelerationTooLong,  // §3.5.2: decelerating longer than it accelerated
  // Errors: the specification is impossible.
  DecelerateFromRest,    // §3.6.2 (i): stationary object asked to decelerate
  DecelerationTooLong,   // §3.6.2 (ii): one-frame deceleration beyond the speed
  AccelerationTooShort,  // §3.6.2 (iii): acceleration shorter than one frame's travel
  ConstantNeedsFrames,   // constant speed from rest with no frame count: no speed
  InvalidSegment,        // negative or non-finite length, frames < 1, mass <= 0
};

constexpr bool isError(Finding f) {
  return f >= Finding::DecelerateFromRest;
}

// Stable identifiers, used in diagnostics and to silence a warning per statement.
constexpr std::string_view findingCode(Finding f) {
  switch (f) {
    case Finding::ConstantFromRest:
      return "constant-from-rest";
    case Finding::ConstantOvershoot:
      return "constant-overshoot";
    case Finding::DecelerationNotSmooth:
      return "deceleration-not-smooth";
    case Finding::SuddenHalt:
      return "sudden-halt";
    case Finding::MassEntersMoving:
      return "mass-enters-moving";
    case Finding::AccelerationNotSmooth:
      return "acceleration-not-smooth";
    case Finding::AccelerationSlowsDown:
      return "acceleration-slows-down";
    case Finding::DecelerationSpeedsUp:
      return "deceleration-speeds-up";
    case Finding::LawRejected:
      return "law-rejected";
    case Finding::MassDecelerationTooLong:
      return "mass-deceleration-too-long";
    case Finding::DecelerateFromRest:
      return "decelerate-from-rest";
    case Finding::DecelerationTooLong:
      return "deceleration-too-long";
    case Finding::AccelerationTooShort:
      return "acceleration-too-short";
    case Finding::ConstantNeedsFrames:
      return "constant-needs-frames";
    case Finding::InvalidSegment:
      return "invalid-segment";
  }
  return "unknown";
}

// A default English message; the caller may add the segment's numbers.
constexpr std::string_view findingMessage(Finding f) {
  switch (f) {
    case Finding::ConstantFromRest:
      return "a stationary object is set to constant speed without first accelerating";
    case Finding::ConstantOvershoot:
      return "one frame at the current speed overshoots the segment: one frame is placed "
             "and the speed decreased";
    case Finding::DecelerationNotSmooth:
      return "the deceleration cannot be fitted in smoothly: the speed drops on entry";
    case Finding::SuddenHalt:
      return "hold while the object is moving fast: it comes to a sudden halt";
    case Finding::MassEntersMoving:
      return "the mass facility is used on an object that enters already moving";
    case Finding::AccelerationNotSmooth:
      return "the acceleration ignores the incoming speed: the speed jumps on entry";
    case Finding::AccelerationSlowsDown:
      return "the acceleration is shorter than the current speed covers in its frames: "
             "the object slows down";
    case Finding::DecelerationSpeedsUp:
      return "the deceleration is longer than the current speed covers in its frames: "
             "the object speeds up";
    case Finding::LawRejected:
      return "the law of constant acceleration would reverse the object: the "
             "trigonometric curve is used instead";
    case Finding::MassDecelerationTooLong:
      return "the object decelerates for longer than it accelerated: it comes to rest "
             "before the segment ends";
    case Finding::DecelerateFromRest:
      return "a stationary object cannot decelerate";
    case Finding::DecelerationTooLong:
      return "a one-frame deceleration is longer than the distance the current speed "
             "covers: only acceleration could do it";
    case Finding::AccelerationTooShort:
      return "the acceleration is shorter than the distance one frame covers at the "
             "current speed";
    case Finding::ConstantNeedsFrames:
      return "a stationary object has no speed to keep: give the number of frames";
    case Finding::InvalidSegment:
      return "the segment needs a length >= 0, frames >= 1 and a mass > 0";
  }
  return "unknown finding";
}

}  // namespace ctl
