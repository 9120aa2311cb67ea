// Wind (§5.3.2, SPEC §8 and §12): a Beaufort force and the direction it comes from, constant
// over the scene. It tilts an object toward where it blows and displaces it that way; both are
// added after the object's own motion as a "wind matrix".
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

namespace ctl {

inline constexpr int kBeaufortMax = 12;
// §5.3.2: "assigning an object a mass of greater than 4095 units" makes it immune.
inline constexpr double kWindImmuneMass = 4095.0;
// The displacement's force scale (SPEC §12: S as a force is far too large in set units): the
// acceleration is scale·S/mass units/frame². With 0.01, Fig 5.2's force 5 and mass 25 give
// a = 0.0124 and a drift from rest of 0.62 units after 10 frames, 2.48 after 20 and 9.92 after
// 40: a visible, growing drift in a set tens of units across. Given per second², convert with
// perFrameSquared (compiler/motion/gravity.h).
inline constexpr double kDefaultWindScale = 0.01;
// §5.3.2: tilt angle = k × strength / mass, "for simplicity we use k = 1"; in degrees.
inline constexpr double kDefaultWindTiltGain = 1.0;
// k·S/mass reaches 4095° for a hurricane on a unit mass; past 90° the object would lie through
// the ground. The thesis leaves toppling to the animator, so the tilt is capped here and the
// result says so (the caller may warn).
inline constexpr double kDefaultWindTiltLimit = 90.0;

struct Wind {
  int force = 0;  // Beaufort B, 0..12
  double from =
      0.0;  // heading the wind comes from (compiler/motion/heading.h); it blows toward from+180
};

struct WindSettings {
  double scale = kDefaultWindScale;          // units/frame² per unit of S/mass, ≥ 0
  double tiltGain = kDefaultWindTiltGain;    // k, ≥ 0
  double tiltLimit = kDefaultWindTiltLimit;  // degrees, in (0, 180]
  int rampFrames = 0;         // frames to reach the full tilt; 0 = the default 2(13 − B)
  double initialSpeed = 0.0;  // u, drift speed already carried at offset 0 (units/frame)
};

// §5.3.2 (*): S = 2^B − 1: 0, 1, 3, 7, …, 4095. None for B outside 0..12.
std::optional<int> windStrength(int force);
// §5.3.2: the default number of tilt interpolation frames, 2(13 − B): 26 for B = 0 down to 2
// for B = 12. None for B outside 0..12.
std::optional<int> windRampFrames(int force);
// §5.3.2: the wind has no noticeable effect when S is less than the mass; a mass above 4095 is
// immune. So it moves masses 0 < m ≤ S.
bool windMoves(int strength, double mass);
// The unit xz vector the wind blows toward: the heading direction of from + 180.
glm::dvec2 downwindOf(const Wind& wind);

// The wind's effect on one object (one mass), worked out once.
struct WindEffect {
  bool affected = false;      // windMoves(S, mass)
  bool immune = false;        // mass > 4095
  int strength = 0;           // S
  int rampFrames = 0;         // frames to reach maxTilt
  double maxTilt = 0.0;       // degrees, k·S/mass capped at the limit; 0 when unaffected
  bool tiltLimited = false;   // k·S/mass exceeded the limit (the object would topple)
  double acceleration = 0.0;  // a = scale·S/mass, units/frame²; 0 when unaffected
  double initialSpeed = 0.0;  // u
  glm::dvec2 downwind{0.0, 1.0};
  std::string error;  // empty when the arguments were valid
  bool ok() const { return error.empty(); }
};

// Errors: force outside 0..12, mass ≤ 0, negative scale or gain, tilt limit outside (0, 180],
// negative ramp frames.
WindEffect windEffect(const Wind& wind, double mass, const WindSettings& settings = {});

struct WindFrame {
  glm::dvec2 offset{0.0, 0.0};  // xz displacement in the downwind direction
  double tilt = 0.0;            // degrees, the object's up axis leaning downwind
};

// The wind at frame offset k since it began acting (k ≤ 0: none yet). Tilt: faired (3.4a) from 0
// to maxTilt over rampFrames, then held. Displacement: (3.4h) s = u·k + a·k²/2 downwind.
WindFrame windAt(const WindEffect& effect, int k);
// windAt for k = 0..count − 1 (empty for count ≤ 0 or an effect with an error).
std::vector<WindFrame> windFrames(const WindEffect& effect, int count);

// §5.3.2 "wind matrix", applied after the object's own motion: tilt the object about its
// world-space pivot (its location for the frame, after its own heading and tilt) so that its up
// axis (0,1,0) leans toward `downwind` by frame.tilt, then translate by frame.offset.
glm::dmat4 windMatrix(const WindFrame& frame, glm::dvec2 downwind, glm::dvec3 pivot);

}  // namespace ctl
