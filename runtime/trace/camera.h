// Primary rays from a Camera (conventions in scene.h and SPEC §3, §12).
#pragma once

#include <optional>

#include "runtime/trace/scene.h"
#include "runtime/trace/spans.h"

namespace ctl::runtime {

// The unit view direction for a heading and tilt in degrees:
// (sin h cos t, sin t, cos h cos t).
Vec3 viewDirection(double heading, double tilt);

// Heading and tilt (degrees) that look from `from` toward `to` (Appendix A's VIEW and
// SCENE_CENTRE). Straight up or down gives heading 0.
void lookAt(Camera& camera, const Vec3& from, const Vec3& to);

// The horizontal field of view of a screen `width` wide at `distance` from the eye
// (Appendix A's SCREEN: 1 x 1 at distance 1 is 53.13 degrees).
double lensAngleForScreen(double width, double distance);

// A camera set up for one image size.
struct CameraFrame {
  Vec3 position{0.0};
  Vec3 forward{0.0, 0.0, 1.0};  // unit view direction
  Vec3 right{1.0, 0.0, 0.0};    // unit, image +x (after screen rotation)
  Vec3 up{0.0, 1.0, 0.0};       // unit, image up (after screen rotation)
  double halfWidth = 1.0;       // tan(lens / 2): the screen at distance 1
  double halfHeight = 1.0;
  int width = 1;
  int height = 1;
};

CameraFrame cameraFrame(const Camera& camera, int width, int height);

// The ray through image position (x, y), in pixels from the top-left corner of the
// image (pixel (i, j) covers [i, i+1) x [j, j+1); its centre is (i + 0.5, j + 0.5)).
// The direction is unit length.
Ray primaryRay(const CameraFrame& frame, double x, double y);

// Where a world point appears, in the same image coordinates; nullopt when it is not in
// front of the camera.
std::optional<glm::dvec2> projectToImage(const CameraFrame& frame, const Vec3& point);

// The two halves of projectToImage, for renderers that clip in between (wire.h): a
// world point in camera space (x along `right`, y along `up`, z the depth along
// `forward`), and a camera-space point with z > 0 on the image.
Vec3 toCameraSpace(const CameraFrame& frame, const Vec3& point);
glm::dvec2 cameraSpaceToImage(const CameraFrame& frame, const Vec3& c);

}  // namespace ctl::runtime
