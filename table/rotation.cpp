#include "table/rotation.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/matrix.hpp>
#include <numbers>

namespace ctl {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

glm::dmat3 axisRotation(glm::dvec3 axis, double degrees) {
  double len = glm::length(axis);
  if (!(len > 0.0) || degrees == 0.0) return glm::dmat3(1.0);
  glm::dvec3 k = axis / len;
  double c = std::cos(degrees * kDeg), s = std::sin(degrees * kDeg);
  glm::dmat3 cross(0.0);  // column-major: cross * v = k × v
  cross[1][0] = -k.z;
  cross[2][0] = k.y;
  cross[0][1] = k.z;
  cross[2][1] = -k.x;
  cross[0][2] = -k.y;
  cross[1][2] = k.x;
  return glm::dmat3(c) + s * cross + (1.0 - c) * glm::outerProduct(k, k);
}

glm::dmat3 headingMatrix(double degrees) {
  return axisRotation({0, 1, 0}, degrees);
}
glm::dmat3 tiltMatrix(double degrees) {
  return axisRotation({1, 0, 0}, -degrees);
}
glm::dmat3 orientation(double heading, double tilt) {
  return headingMatrix(heading) * tiltMatrix(tilt);
}

AxisAngle axisAngleOf(const glm::dmat3& rotation) {
  AxisAngle out;
  glm::dquat q = glm::quat_cast(rotation);  // the same right-hand component formula
  if (q.w < 0) q = -q;
  double s = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  double degrees = 2.0 * std::atan2(s, q.w) / kDeg;  // [0, 180]
  if (!(s > 0.0) || std::fabs(degrees) < 1e-9) return out;
  glm::dvec3 axis(q.x / s, q.y / s, q.z / s);
  int big = 0;
  for (int i = 1; i < 3; ++i)
    if (std::fabs(axis[i]) > std::fabs(axis[big]) + 1e-12) big = i;
  if (axis[big] < 0) {
    axis = -axis;
    degrees = -degrees;
  }
  out.axis = axis;
  out.degrees = degrees;
  return out;
}

}  // namespace ctl
