// A table row's frame transform (SPEC §4, thesis §4.5; the formulas are in
// docs/table-format.md): world-from-model matrices for cast members and the camera a
// camera row describes, built from the table's rotations (table/rotation.h), the same
// ones the planner writes them with.
#pragma once

#include "runtime/trace/scene.h"
#include "table/table.h"

namespace ctl::runtime {

// The volume-keeping squash by s along the unit axis d: s·d dᵀ + (I − d dᵀ)/√s.
glm::dmat3 squashMatrix(const Vec3& axis, double squash);

// p ↦ position + pivot + H·T·E·(scale·Q·p − pivot), as one matrix.
Mat4 castTransform(const table::Row& row, const Vec3& pivot);

// The viewer of a camera row: position, heading, tilt, lens (zoom), screen rotation,
// with the row's extra rotation (a stagger's camera shake) folded into heading, tilt and
// screen rotation. `aspect` is the screen's width / height.
Camera cameraFromRow(const table::Row& row, double aspect);

}  // namespace ctl::runtime
