// The wire-frame renderer (SPEC §9, thesis §4.5's "mesh renderer" and §4.3.2's pencil
// test): every primitive of every solid of every instance drawn as a line mesh, with no
// CSG (a subtracted primitive is drawn like any other) and no hidden-line removal.
//
// Each primitive kind has a fixed line mesh in its unit space (sizes in scene.h):
//   sphere, ellipsoid  6 great circles through the poles and 5 parallels
//   cube               its 12 edges
//   cylinder           the two rims and 8 generators
//   cone               the base rim and 8 generators to the apex
//   torus              12 tube circles and 4 circles around the ring
//   plane              a grid of unit squares over [-20, 20]² of its unit space
// plus, with `contours`, the exact outline the viewer sees of every sphere, ellipsoid,
// cylinder and cone (the circle or generators where the view grazes the surface), so
// the wire frame's silhouette is the ray tracer's.
//
// Projection is the tracer's own camera (camera.h: toCameraSpace, cameraSpaceToImage);
// lines are clipped against a near plane in camera space, then to the image, and drawn
// anti-aliased (raster.h, Xiaolin Wu). Deterministic: the same scene gives the same
// bytes. One core; no threads.
#pragma once

#include <optional>

#include "runtime/image/image.h"
#include "runtime/image/raster.h"
#include "runtime/trace/camera.h"
#include "runtime/trace/scene.h"

namespace ctl::runtime {

enum class WireColouring {
  material,  // each solid's material colour (the instance's overrides applied); a
             // colour too dark to see on the background is lifted toward grey
  kind,      // one colour per primitive kind (wireKindColour)
};

struct WireSettings {
  int width = 640;
  int height = 480;
  Rgb background{0.0};  // the image is cleared to this (renderWire only)
  WireColouring colouring = WireColouring::material;
  std::optional<Rgb> colour;  // when set, every line is this colour
  float alpha = 1.0f;         // line opacity
  bool contours = true;       // also draw the view-dependent outlines (see above)
};

// How world points reach the image. Perspective is the tracer's camera; parallel looks
// along the same camera's forward axis with a screen `parallelWidth` set units across
// (the plan view's parallel projection, §2.4.1), its height following the image aspect.
struct WireView {
  CameraFrame frame;
  bool parallel = false;
  double parallelWidth = 1.0;
};

WireView perspectiveView(const Camera& camera, int width, int height);
WireView parallelView(const Camera& camera, double screenWidth, int width, int height);

// Where a world point lands in the image under `view` (nullopt: behind a perspective
// camera). For a perspective view this is camera.h's projectToImage.
std::optional<glm::dvec2> projectPoint(const WireView& view, const Vec3& point);

Colour wireKindColour(Shape kind);

// A fresh image of settings.width x settings.height, cleared to the background, with
// the scene's wire frame drawn as scene.camera sees it.
Image renderWire(const Scene& scene, const WireSettings& settings);

// Draws the wire frame of `scene` over what `image` holds, as `view` sees it (the view's
// frame must be for the image's size). Instances whose index is not in `only` are left
// out when `only` is given (the pencil test's set-and-one-cast-member, §4.3.2).
void drawWire(Image& image, const Scene& scene, const WireView& view, const WireSettings& settings,
              const std::vector<int>* only = nullptr);

// The number of line segments drawWire would draw for `scene` before clipping (for the
// benchmark's report).
size_t wireSegmentCount(const Scene& scene, bool contours);

}  // namespace ctl::runtime
