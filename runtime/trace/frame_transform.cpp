#include "runtime/trace/frame_transform.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "runtime/trace/camera.h"
#include "table/rotation.h"

namespace ctl::runtime {

glm::dmat3 squashMatrix(const Vec3& axis, double squash) {
  const double len = glm::length(axis);
  if (squash == 1.0 || !(squash > 0.0) || !(len > 0.0)) return glm::dmat3(1.0);
  const Vec3 d = axis / len;
  const glm::dmat3 ddT = glm::outerProduct(d, d);
  return squash * ddT + (glm::dmat3(1.0) - ddT) / std::sqrt(squash);
}

Mat4 castTransform(const table::Row& row, const Vec3& pivot) {
  const glm::dmat3 rotate =
      orientation(row.heading, row.tilt) * axisRotation(vec(row.rotationAxis), row.rotation);
  const glm::dmat3 linear = rotate * (row.scale * squashMatrix(vec(row.squashAxis), row.squash));
  // p ↦ R·S·p + (position + pivot − R·pivot)
  Mat4 m(linear);
  const Vec3 offset = vec(row.position) + pivot - rotate * pivot;
  m[3] = glm::dvec4(offset, 1.0);
  return m;
}

Camera cameraFromRow(const table::Row& row, double aspect) {
  Camera c;
  c.position = vec(row.position);
  c.heading = row.heading;
  c.tilt = row.tilt;
  c.lensAngle = row.zoom > 0.0 ? row.zoom : 45.0;
  c.screenRotation = row.screen;
  c.aspect = aspect;
  if (row.rotation != 0.0) {
    // The shaken view: the camera's axes H·T·E, read back as heading, tilt and a roll.
    const glm::dmat3 m =
        orientation(row.heading, row.tilt) * axisRotation(vec(row.rotationAxis), row.rotation);
    const Vec3 forward = m * Vec3(0, 0, 1), up = m * Vec3(0, 1, 0);
    c.heading = glm::degrees(std::atan2(forward.x, forward.z));
    c.tilt = glm::degrees(std::asin(std::clamp(forward.y, -1.0, 1.0)));
    const double h = glm::radians(c.heading), t = glm::radians(c.tilt);
    const Vec3 right0(std::cos(h), 0.0, -std::sin(h));
    const Vec3 up0(-std::sin(h) * std::sin(t), std::cos(t), -std::cos(h) * std::sin(t));
    c.screenRotation += glm::degrees(std::atan2(glm::dot(up, right0), glm::dot(up, up0)));
  }
  return c;
}

}  // namespace ctl::runtime
