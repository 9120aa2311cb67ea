// Collision warnings (§5.4.3 iii: "some form of automatic collision detection in Controller
// would be desirable"): frame ranges where two cast members' bounding spheres overlap. A
// model's sphere is centred on the centre of its bounding box, so a model drawn away from its
// origin is bounded where it is, and holds every primitive (unit sizes as the renderer draws
// them: sphere radius 1, cube edge 1, cylinder and cone radius 1 and height 1, torus ring 1
// plus its tube; planes are ground, not bodies, and are left out).
#pragma once

#include <glm/vec3.hpp>
#include <vector>

#include "compiler/sema/program.h"

namespace ctl {

// A model's bounding sphere, in model space: centred on the centre of the axis-aligned box
// that holds every primitive's own bounding sphere, with the radius that holds them all.
struct ModelBound {
  glm::dvec3 centre{0.0};
  double radius = 0;  // 0: no bodies (an empty model, or planes only)
};
ModelBound modelBound(const decl::Model& model);

// One cast member at one frame, as a sphere; absent frames (outside cue..cut) do not collide.
struct Body {
  glm::dvec3 centre{0.0};
  double radius = 0;
  bool present = true;
};

struct Overlap {
  size_t a = 0, b = 0;  // indices into the bodies' outer vector, a < b
  int first = 0, last = 0;
};

// bodies[object][frame index]; frames count from `firstFrame`. Overlaps in order of the
// pair, then of the first frame.
std::vector<Overlap> overlaps(const std::vector<std::vector<Body>>& bodies, int firstFrame);

}  // namespace ctl
