// Staggers (§5.3.3, SPEC §8 and §12): a vibration after an impact, or a shake, done the
// traditional way rather than as a damped oscillation. Between two frames the object swings
// from extreme to extreme n times, each extreme smaller and on the other side, coming to rest at
// its equilibrium angle. The result is an angle per frame; the axis it turns about (a principal
// axis, or any direction) and what it is added to are the caller's business.
#pragma once

#include <string>
#include <vector>

namespace ctl {

enum class StaggerDecay {
  Linear,      // §5.3.3 "a simple linear division": |extreme i| = A(1 − i/n)
  Exponential  // |extreme i| = A·ratio^i for i < n (each extreme a fixed fraction of the last)
};

// The exponential decay's default ratio: each extreme half the one before.
inline constexpr double kDefaultStaggerRatio = 0.5;

struct Stagger {
  int startFrame = 0;  // F0: the object is at its first extreme
  int endFrame = 0;    // F1: the object is at rest (angle 0)
  // n, the number of oscillations: one oscillation is one swing from an extreme to the next, so
  // there are n + 1 extremes, the last being the equilibrium.
  int swings = 1;
  double amplitude = 0.0;  // A, the maximum swing angle in degrees; its sign is the first side
  StaggerDecay decay = StaggerDecay::Linear;
  double ratio = kDefaultStaggerRatio;  // Exponential only, in (0, 1]
};

struct StaggerPlan {
  // The n + 1 extremes: e_i = (−1)^i·|A_i|·sign(A), e_0 = A, e_n = 0.
  std::vector<double> extremes;
  // The n + 1 swing boundaries as frame offsets from F0: 0 = b_0 < b_1 < … < b_n = F1 − F0.
  // Swing i takes b_{i+1} − b_i frames (they sum to the range).
  std::vector<int> boundaries;
  // The angle at each frame offset 0..F1 − F0: e_0 first, 0 last.
  std::vector<double> angles;
  std::string error;  // empty when the arguments were valid
  bool ok() const { return error.empty(); }
};

// §5.3.3: the frames are allocated by the deceleration function (3.4b) over the whole range:
// the real boundaries are F·sin(π/2 · i/n), so successive swings get fewer frames. Each is
// rounded to the nearest frame, then nudged so every swing has at least one frame. Empty when
// swings ≤ 0 or frames < swings.
std::vector<int> staggerBoundaries(int frames, int swings);

// The whole stagger: extremes, boundaries and, per frame, each swing interpolated from its
// extreme to the next with the acceleration function (3.4a) over [0, π/2] — slow out of an
// extreme and fast into the next, the "snap". Errors: swings ≤ 0, fewer frames than swings
// (end − start < n), a non-finite amplitude, an exponential ratio outside (0, 1].
StaggerPlan stagger(const Stagger& s);

}  // namespace ctl
