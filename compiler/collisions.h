// Collision warnings (§5.4.3 iii: "some form of automatic collision detection in Controller
// would be desirable"): frame ranges where two cast members' bounding spheres overlap. A
// model's sphere is centred on its origin and holds every primitive (unit sizes as the
// renderer draws them: sphere radius 1, cube edge 1, cylinder and cone radius 1 and height 1,
// torus ring 1 plus its tube; planes are ground, not bodies, and are left out).
#pragma once

#include <glm/vec3.hpp>
#include <vector>

#include "compiler/program.h"

namespace ctl {

// The radius of the sphere about the model's origin that holds all its primitives.
double modelRadius(const decl::Model& model);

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
