// Sinusoidal fairing (§3.4.2, after Kingslake 1986): a point moving at a steady
// speed round quarter circle AB, straight BC and quarter circle CD, projected on the
// distance axis: in-fairing (acceleration from rest), steady speed, out-fairing
// (deceleration to rest). Pure math in distance along a track; no state.
#pragma once

#include <vector>

namespace ctl {

// Frames of each phase: in-fairing n, steady m, out-fairing (0, or n as the thesis
// has it; any count is allowed).
struct FairingShape {
  int in = 0;
  int steady = 0;
  int out = 0;

  int frames() const { return in + steady + out; }
};

// (3.4f)/(3.4g): v = total frames − (1 − 2/π) × fairing frames; a fairing frame is
// worth 2/π of a steady frame. v = (m+n) − n(1 − 2/π) for in-fairing only and
// v = (m+2n) − 2n(1 − 2/π) with out-fairing too.
double fairingVirtualFrames(const FairingShape& shape);

// The steady speed over B'C': length / v.
double fairingSteadySpeed(double length, const FairingShape& shape);

// Distance from the segment start at each of its frames 1..frames(): (3.4a) scaled to
// end the in-fairing at the steady speed, then steady, then (3.4b) for the
// out-fairing. The last value is `length`. Empty when the shape has no frames.
std::vector<double> fairingOffsets(double length, const FairingShape& shape);

}  // namespace ctl
