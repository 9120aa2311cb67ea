// Drawing on an Image (image.h): anti-aliased lines, rectangles, marks. Every shape is
// blended over what is there by its coverage, `pixel = pixel (1 - a) + colour a`, in
// linear RGB, in a fixed order: the same calls give the same bytes. Coordinates are
// image pixels from the top-left corner, as in camera.h: pixel (i, j) covers
// [i, i+1) x [j, j+1) and its centre is (i + 0.5, j + 0.5). Everything is clipped to the
// image, so shapes may lie partly (or wholly) outside it.
#pragma once

#include <glm/glm.hpp>

#include "runtime/image/image.h"

namespace ctl::runtime {

using Colour = glm::vec3;  // linear RGB

// Blends one pixel; outside the image nothing happens.
inline void blendPixel(Image& image, int x, int y, const Colour& c, float a) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height || a <= 0.0f) return;
  float* p = &image.rgb[pixelIndex(image, x, y)];
  if (a >= 1.0f) {
    p[0] = c.r, p[1] = c.g, p[2] = c.b;
    return;
  }
  const float b = 1.0f - a;
  p[0] = p[0] * b + c.r * a;
  p[1] = p[1] * b + c.g * a;
  p[2] = p[2] * b + c.b * a;
}

void fillImage(Image& image, const Colour& c);

// Cuts the segment a-b to the box [lo, hi] (Liang–Barsky); false when nothing is left.
bool clipSegment(glm::dvec2& a, glm::dvec2& b, const glm::dvec2& lo, const glm::dvec2& hi);

// A one-pixel anti-aliased line (Xiaolin Wu's algorithm, with sub-pixel end points):
// the wire frame's line. `alpha` scales its coverage.
void drawLine(Image& image, glm::dvec2 a, glm::dvec2 b, const Colour& c, float alpha = 1.0f);

// A line `width` pixels wide with round ends, anti-aliased by the distance of each pixel
// centre from the segment (a one-pixel ramp at the edge): for plan-view tracks.
void drawThickLine(Image& image, glm::dvec2 a, glm::dvec2 b, double width, const Colour& c,
                   float alpha = 1.0f);

// The pixels whose centres lie in [x0, x1) x [y0, y1).
void fillRect(Image& image, double x0, double y0, double x1, double y1, const Colour& c,
              float alpha = 1.0f);

// The outline of a square `size` pixels across centred on p, lines `width` wide.
void drawSquare(Image& image, glm::dvec2 p, double size, double width, const Colour& c,
                float alpha = 1.0f);

// An upright cross (+) or a diagonal one (x), `size` pixels across, centred on p.
void drawCross(Image& image, glm::dvec2 p, double size, double width, const Colour& c,
               bool diagonal = false, float alpha = 1.0f);

// A filled disc of radius r, anti-aliased at its edge.
void fillDisc(Image& image, glm::dvec2 p, double r, const Colour& c, float alpha = 1.0f);

}  // namespace ctl::runtime
