// Anticipation (§6.3.1, future work in the thesis; SPEC §8): "first moving the object (in
// reverse)" before the action — a wind-up opposite to the coming motion over the n frames
// before it starts. The object goes back a given distance and returns, faired both ways, so it
// is at its own position again on the action's first frame and the action itself is unchanged.
#pragma once

#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "compiler/motion/interpolation.h"

namespace ctl {

// The share of the wind-up spent going back: 2/3 out, 1/3 returning — a slow wind-up and a
// quicker release into the action, as a cartoon character gathers itself before dashing off.
inline constexpr double kDefaultAnticipationOut = 2.0 / 3.0;

// The signed offset along the coming motion at frame offsets 0..frames, where offset 0 is
// `frames` frames before the action and offset `frames` is its first frame: 0, faired (3.4a
// over [0,π]) down to −distance at offset m = round(frames·outFraction) (kept within
// 1..frames − 1), faired back to 0. Works for any parameter (a heading turns the other way
// first). Errors: frames < 2, a negative or non-finite distance, outFraction outside (0,1).
Series anticipation(double distance, int frames, double outFraction = kDefaultAnticipationOut);

struct AnticipationPath {
  std::vector<glm::dvec3> offsets;  // frames + 1 world offsets to add to the object's position
  std::string error;                // empty when the arguments were valid
  bool ok() const { return error.empty(); }
};

// The same wind-up as a 3D offset against `motionDirection` (the direction of the coming move,
// e.g. its first step; any length). Extra error: a zero direction.
AnticipationPath anticipationOffsets(glm::dvec3 motionDirection, double distance, int frames,
                                     double outFraction = kDefaultAnticipationOut);

}  // namespace ctl
