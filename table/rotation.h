// The rotations of an object's frame transform (SPEC §4, §12; thesis §4.5, the table's
// row transform in docs/table-format.md). They belong to the table's convention, so the
// planner (which writes heading, tilt and the extra rotation) and the runtime (which
// builds matrices from them) share this one copy. One formula for a rotation by θ about a unit
// axis k, written with the component cross product so no handedness is assumed:
//   R(k, θ)·v = v cos θ + (k × v) sin θ + k (k·v)(1 − cos θ)
// Heading is R(y, heading): +z turns toward +x. Tilt is R(x, −tilt): +z turns up toward
// +y. An object's own axes are H·T: its +z looks along (sin h cos t, sin t, cos h cos t).
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace ctl {

glm::dmat3 axisRotation(glm::dvec3 axis, double degrees);  // axis need not be unit; 0: identity
glm::dmat3 headingMatrix(double degrees);
glm::dmat3 tiltMatrix(double degrees);
// H·T: object space to world directions, for a heading and tilt.
glm::dmat3 orientation(double heading, double tilt);

// A rotation as one axis and angle, written the same way every time: the angle in
// (−180, 180], the axis unit with its largest component (the first, on a tie) positive.
// The identity (|angle| below 1e-9 degrees) is 0 about (0, 1, 0).
struct AxisAngle {
  glm::dvec3 axis{0, 1, 0};
  double degrees = 0;
};
AxisAngle axisAngleOf(const glm::dmat3& rotation);

}  // namespace ctl
