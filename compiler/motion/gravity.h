// Gravity height in-betweens (§5.3.4, SPEC §8 and §12). The constant-acceleration law (3.4h)
// s = ut + at²/2 with the acceleration fixed at g(1 − ar) for every object, never solved to fit
// the key; heights are y up, vertical speeds positive up, in units per frame (the thesis' time
// unit is the frame).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace ctl {

// §5.3.4: "we use a value of 10 units for g": 10 units/frame², fitting the thesis' sets that are
// hundreds of units across. Sets in metres want 9.81 m/s², i.e. perFrameSquared(9.81, fps).
inline constexpr double kDefaultGravity = 10.0;

// An acceleration given per second² as per frame², at `fps` frames per second: a / fps².
// None when fps ≤ 0.
std::optional<double> perFrameSquared(double perSecondSquared, double fps);

struct Gravity {
  double g = kDefaultGravity;  // units/frame², ≥ 0 (0: outer space, no fall)
  double airResistance = 0.0;  // ar ∈ [0,1]: 0 none, 1 cancels gravity (§5.3.4)
  double ground = 0.0;         // the set's ground level: a fall stops there
};

// §5.3.4: air resistance scales the gravity displacement by (1 − ar): a = g(1 − ar).
// Returns a negative value when the settings are invalid (see gravityError).
double effectiveGravity(const Gravity& gravity);
// Why the settings are invalid ("" when valid): g < 0, ar outside [0,1], non-finite values.
std::string gravityError(const Gravity& gravity);

struct GravityPath {
  // Height at frame offsets 0..; a fall that lands early has impactFrame + 1 values, the frames
  // after impact being dropped ("any residual frames are ignored").
  std::vector<double> heights;
  // A fall: the offset of the frame where the object reaches its stop level (the end height or
  // the ground, whichever first), or −1 when it is still falling at the last frame. A throw:
  // its end frame (offset = frames).
  int impactFrame = -1;
  bool hitGround = false;     // the stop level reached is the ground (the end height is not)
  double initialSpeed = 0.0;  // vertical speed u used, per frame (solved for a throw)
  double endSpeed = 0.0;      // last step, heights[n] − heights[n−1]: the speed carried on
  std::string error;          // empty when the arguments were valid
  bool ok() const { return error.empty(); }
};

// "Fall" from `startHeight` with the carried vertical speed `speed` (0 at rest; positive up:
// it first rises) for at most `frames` frames, until it comes down to the stop level
// max(endHeight, ground). y(k) = start + u·k − a·k²/2. The frame that would pass the stop level
// is placed on it instead, so the last step is shorter than the free-fall step of that frame:
// the "crash" of Fig 5.5. (It is usually shorter than the step before it as well, but need not
// be when the level is crossed late in a frame.) A start already at the level with no upward
// speed lands at frame 0. Errors: frames ≤ 0, start below the ground, end height above the
// start, invalid gravity.
GravityPath gravityFall(double startHeight, double endHeight, int frames, double speed,
                        const Gravity& gravity);

// "Throw": the initial vertical speed u = (end − start)/n + a·n/2 is solved so that the height
// is `endHeight` exactly at the end frame n = `frames` under the fixed acceleration; the object
// rises and falls (Fig 5.6). The arc never dips below its ends, so it stays above the ground.
// Errors: frames ≤ 0, either end below the ground, invalid gravity.
GravityPath gravityThrow(double startHeight, double endHeight, int frames, const Gravity& gravity);

}  // namespace ctl
