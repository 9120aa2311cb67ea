// The traditional-animation helpers (§5.3, §6.3.1) put on planned frames: each turns the
// helper's statements into per-frame offsets and rotations that the planner adds after
// the object's own motion. The curves themselves are in compiler/motion/wind.h, stagger.h,
// anticipation.h and squash.h; this is where they meet the scene's frames.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "compiler/motion/wind.h"
#include "compiler/plan/provenance.h"
#include "compiler/sema/program.h"
#include "compiler/syntax/diagnostics.h"

namespace ctl {

// Per frame from the scene's first: an offset to add to the location, a rotation, and the
// statements that acted (for the read-out).
struct FrameEffects {
  std::vector<glm::dvec3> offset;
  std::vector<glm::dmat3> rotation;
  std::vector<std::vector<Effect>> effects;
  explicit FrameEffects(size_t frames = 0);
};

// §5.3.2 wind on one object of mass `mass`: every wind statement acts from its first frame
// (the scene's, when it has none) to its last, its displacement (s = ut + at²/2 downwind)
// added to the location and its tilt (faired over the ramp frames) a world-space rotation
// about the object's pivot. After a gust ends the object stays where it was blown and its
// tilt eases back to upright over the same ramp. Several statements (gusts) add up; the
// rotation is world space. `limited` reports a tilt held at the 90° limit.
FrameEffects windOn(const std::vector<decl::Wind>& winds, double mass, int first, int last,
                    bool& limited);

// §5.3.3 staggers: a rotation in the object's own space about each stagger's axis, zero
// outside its frames. A camera's stagger (`view`) turns its view the same way.
FrameEffects staggersOf(const decl::Object& object, int first, int last, Diagnostics& diags);

// §6.3.1 anticipation: over frames a..b the object winds up against the motion that follows
// frame b (the first step of its own motion after b), and is back in place at b.
FrameEffects anticipationsOf(const decl::Object& object, const std::vector<glm::dvec3>& own,
                             int first, Diagnostics& diags);

// The direction of motion at frame index i of `positions` (§3.4.1: the last step; the next
// one at a standstill's start; else the last step that moved; else straight up).
glm::dvec3 motionDirection(const std::vector<glm::dvec3>& positions, size_t i);

}  // namespace ctl
