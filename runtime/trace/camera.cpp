#include "runtime/trace/camera.h"

#include <algorithm>
#include <cmath>

namespace ctl::runtime {

Vec3 viewDirection(double heading, double tilt) {
  const double h = glm::radians(heading), t = glm::radians(tilt);
  return {std::sin(h) * std::cos(t), std::sin(t), std::cos(h) * std::cos(t)};
}

void lookAt(Camera& camera, const Vec3& from, const Vec3& to) {
  const Vec3 d = to - from;
  const double ground = std::hypot(d.x, d.z);
  camera.position = from;
  camera.heading = ground > 0.0 ? glm::degrees(std::atan2(d.x, d.z)) : 0.0;
  camera.tilt = glm::degrees(std::atan2(d.y, ground));
}

double lensAngleForScreen(double width, double distance) {
  return glm::degrees(2.0 * std::atan2(0.5 * width, distance));
}

CameraFrame cameraFrame(const Camera& camera, int width, int height) {
  CameraFrame f;
  f.width = std::max(width, 1);
  f.height = std::max(height, 1);
  f.position = camera.position;
  const double h = glm::radians(camera.heading), t = glm::radians(camera.tilt);
  f.forward = viewDirection(camera.heading, camera.tilt);
  // In this left-handed, y-up world, +x is to the right when looking along +z.
  const Vec3 right(std::cos(h), 0.0, -std::sin(h));
  const Vec3 up(-std::sin(h) * std::sin(t), std::cos(t), -std::cos(h) * std::sin(t));
  // Screen rotation rolls the camera clockwise (seen from behind): up turns toward right.
  const double r = glm::radians(camera.screenRotation);
  f.right = std::cos(r) * right - std::sin(r) * up;
  f.up = std::cos(r) * up + std::sin(r) * right;
  const double lens = std::clamp(camera.lensAngle, 1e-3, 179.0);
  const double aspect =
      camera.aspect > 0.0 ? camera.aspect : static_cast<double>(f.width) / f.height;
  f.halfWidth = std::tan(0.5 * glm::radians(lens));
  f.halfHeight = f.halfWidth / aspect;
  return f;
}

Ray primaryRay(const CameraFrame& f, double x, double y) {
  const double sx = (2.0 * x / f.width - 1.0) * f.halfWidth;
  const double sy = (1.0 - 2.0 * y / f.height) * f.halfHeight;
  return Ray{f.position, glm::normalize(f.forward + sx * f.right + sy * f.up)};
}

Vec3 toCameraSpace(const CameraFrame& f, const Vec3& point) {
  const Vec3 d = point - f.position;
  return {glm::dot(d, f.right), glm::dot(d, f.up), glm::dot(d, f.forward)};
}

glm::dvec2 cameraSpaceToImage(const CameraFrame& f, const Vec3& c) {
  const double sx = c.x / c.z, sy = c.y / c.z;
  return glm::dvec2((sx / f.halfWidth + 1.0) * 0.5 * f.width,
                    (1.0 - sy / f.halfHeight) * 0.5 * f.height);
}

std::optional<glm::dvec2> projectToImage(const CameraFrame& f, const Vec3& point) {
  const Vec3 c = toCameraSpace(f, point);
  if (c.z <= 0.0) return std::nullopt;
  return cameraSpaceToImage(f, c);
}

}  // namespace ctl::runtime
