// A table row's frame transform (SPEC §4, thesis §4.5; the formulas are in
// docs/table-format.md): world-from-model matrices for cast members and the camera a
// camera row describes. The runtime's own copy of the convention — it reads only the
// table — written with the same rotation formula as the planner's.
#pragma once

#include "runtime/scene.h"
#include "table/table.h"

namespace ctl::runtime {

// R(k, θ)·v = v cos θ + (k × v) sin θ + k (k·v)(1 − cos θ); the axis need not be unit;
// a zero axis or angle gives the identity.
glm::dmat3 axisRotation(const Vec3& axis, double degrees);

// The volume-keeping squash by s along the unit axis d: s·d dᵀ + (I − d dᵀ)/√s.
glm::dmat3 squashMatrix(const Vec3& axis, double squash);

// p ↦ position + pivot + H·T·E·(scale·Q·p − pivot), as one matrix.
Mat4 castTransform(const table::Row& row, const Vec3& pivot);

// The viewer of a camera row: position, heading, tilt, lens (zoom), screen rotation,
// with the row's extra rotation (a stagger's camera shake) folded into heading, tilt and
// screen rotation. `aspect` is the screen's width / height.
Camera cameraFromRow(const table::Row& row, double aspect);

}  // namespace ctl::runtime
