// An affine map of 3-space kept as the top three rows of its 4 × 4 matrix: the tracer
// carries every ray into each primitive's unit space it meets, and the full dmat4 ×
// dvec4 products spent a quarter of their work on the bottom row and on multiplying by
// the direction's w = 0 (issue 11).
#pragma once

#include "runtime/trace/scene.h"

namespace ctl::runtime {

struct AffineMap {
  Vec3 column[4]{Vec3(1.0, 0.0, 0.0), Vec3(0.0, 1.0, 0.0), Vec3(0.0, 0.0, 1.0), Vec3(0.0)};

  static AffineMap of(const Mat4& m) {
    AffineMap a;
    for (int c = 0; c < 4; ++c) a.column[c] = Vec3(m[c]);
    return a;
  }
  // The sums are grouped as glm's dmat4 × dvec4 groups them, (x + y) + (z + w), so a
  // point lands on the same bits as Vec3(m * dvec4(p, 1)) (w = 1 multiplies exactly).
  Vec3 point(const Vec3& p) const {
    return (column[0] * p.x + column[1] * p.y) + (column[2] * p.z + column[3]);
  }
  // The same for a direction (w = 0), up to the sign of a zero component.
  Vec3 vector(const Vec3& v) const { return (column[0] * v.x + column[1] * v.y) + column[2] * v.z; }
};

}  // namespace ctl::runtime
