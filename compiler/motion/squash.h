// Squash and stretch (§6.3.1, future work in the thesis; SPEC §8): reduce the rigidity of a
// moving object with a volume-preserving scale along its direction of motion. A factor s > 1
// stretches along the direction and thins across it by 1/√s; s < 1 squashes (an impact) and
// widens. The factor is a parameter keyed like any other (compiler/motion/interpolation.h) or
// derived from speed; the matrix is applied where the renderer deforms the object, in the same
// space as the direction given.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <string>

namespace ctl {

// Stretch per unit of speed (units/frame): s = 1 + gain·speed. 0.1 suits the stdlib's sets,
// tens of units across: a ball crossing a 25-unit set in a second at 25 fps (1 unit/frame)
// stretches by 10%, a dash at 5 units/frame by 50%. For the thesis' sets, ten times larger,
// use 0.01.
inline constexpr double kDefaultStretchGain = 0.1;
// The cap on a speed-derived stretch: twice as long, 1/√2 as wide, however fast.
inline constexpr double kDefaultMaxStretch = 2.0;

struct SquashScale {
  glm::dmat3 scale{1.0};  // symmetric, det = 1
  std::string error;      // empty when the arguments were valid
  bool ok() const { return error.empty(); }
};

// The 3×3 scale s·d dᵀ + (I − d dᵀ)/√s for the unit direction d of `direction`: volume
// preserved, s·(1/√s)² = 1. Errors: a zero or non-finite direction, s ≤ 0 or non-finite.
SquashScale squashStretch(glm::dvec3 direction, double factor);

struct StretchSettings {
  double gain = kDefaultStretchGain;       // ≥ 0
  double maxStretch = kDefaultMaxStretch;  // ≥ 1
};

struct StretchFactor {
  double factor = 1.0;
  bool limited = false;  // the cap was reached
  std::string error;     // empty when the arguments were valid
  bool ok() const { return error.empty(); }
};

// s = min(1 + gain·speed, maxStretch) for a speed (a magnitude, units/frame; §3.4.1: the
// distance between the last two frame locations). Errors: a negative or non-finite speed, a
// negative gain, a cap below 1.
StretchFactor stretchFromSpeed(double speed, const StretchSettings& settings = {});

// The stretch for a velocity (per-frame displacement): along it, by stretchFromSpeed of its
// length. A zero velocity gives the identity (nothing to stretch along).
SquashScale stretchForVelocity(glm::dvec3 velocity, const StretchSettings& settings = {});

}  // namespace ctl
