#include "runtime/image/raster.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace ctl::runtime {
namespace {

double fpart(double x) {
  return x - std::floor(x);
}
double rfpart(double x) {
  return 1.0 - fpart(x);
}

// Distance from p to the segment a-b.
double segmentDistance(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b) {
  const glm::dvec2 ab = b - a, ap = p - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(ap, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(ap - t * ab);
}

}  // namespace

void fillImage(Image& image, const Colour& c) {
  for (size_t i = 0; i + 2 < image.rgb.size(); i += 3) {
    image.rgb[i] = c.r;
    image.rgb[i + 1] = c.g;
    image.rgb[i + 2] = c.b;
  }
}

bool clipSegment(glm::dvec2& a, glm::dvec2& b, const glm::dvec2& lo, const glm::dvec2& hi) {
  double t0 = 0.0, t1 = 1.0;
  const glm::dvec2 d = b - a;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x - lo.x, hi.x - a.x, a.y - lo.y, hi.y - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double r = q[i] / p[i];
    if (p[i] < 0.0) {
      if (r > t1) return false;
      t0 = std::max(t0, r);
    } else {
      if (r < t0) return false;
      t1 = std::min(t1, r);
    }
  }
  if (!(std::isfinite(t0) && std::isfinite(t1))) return false;
  const glm::dvec2 a0 = a;
  a = a0 + t0 * d;
  b = a0 + t1 * d;
  return true;
}

void drawLine(Image& image, glm::dvec2 a, glm::dvec2 b, const Colour& c, float alpha) {
  if (!(std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(b.x) && std::isfinite(b.y)))
    return;
  // Wu's algorithm puts pixel centres on integers; ours are at i + 0.5.
  a -= 0.5;
  b -= 0.5;
  if (!clipSegment(a, b, {-1.0, -1.0}, {double(image.width), double(image.height)})) return;
  const bool steep = std::abs(b.y - a.y) > std::abs(b.x - a.x);
  if (steep) {
    std::swap(a.x, a.y);
    std::swap(b.x, b.y);
  }
  if (a.x > b.x) std::swap(a, b);
  auto plot = [&](int x, int y, double cover) {
    const float w = float(cover) * alpha;
    if (steep)
      blendPixel(image, y, x, c, w);
    else
      blendPixel(image, x, y, c, w);
  };
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double gradient = dx == 0.0 ? 1.0 : dy / dx;
  // First end point.
  double xend = std::round(a.x);
  double yend = a.y + gradient * (xend - a.x);
  double xgap = rfpart(a.x + 0.5);
  const int x1 = int(xend);
  int y = int(std::floor(yend));
  plot(x1, y, rfpart(yend) * xgap);
  plot(x1, y + 1, fpart(yend) * xgap);
  double intery = yend + gradient;
  // Second end point.
  xend = std::round(b.x);
  yend = b.y + gradient * (xend - b.x);
  xgap = fpart(b.x + 0.5);
  const int x2 = int(xend);
  if (x2 == x1) return;  // a line shorter than a pixel: its one column is drawn
  y = int(std::floor(yend));
  plot(x2, y, rfpart(yend) * xgap);
  plot(x2, y + 1, fpart(yend) * xgap);
  for (int x = x1 + 1; x < x2; ++x) {
    const int iy = int(std::floor(intery));
    const double f = intery - iy;
    plot(x, iy, 1.0 - f);
    plot(x, iy + 1, f);
    intery += gradient;
  }
}

void drawThickLine(Image& image, glm::dvec2 a, glm::dvec2 b, double width, const Colour& c,
                   float alpha) {
  if (!(std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(b.x) && std::isfinite(b.y)))
    return;
  const double r = 0.5 * std::max(width, 0.0) + 0.5;  // reach of any coverage
  const double y0 = std::max(std::floor(std::min(a.y, b.y) - r), 0.0);
  const double y1 = std::min(std::ceil(std::max(a.y, b.y) + r), double(image.height));
  for (int y = int(y0); y < int(y1); ++y) {
    const double yc = y + 0.5;
    // The part of the segment within r of this row bounds the pixels it can cover.
    double xlo, xhi;
    if (a.y == b.y) {
      xlo = std::min(a.x, b.x);
      xhi = std::max(a.x, b.x);
    } else {
      double t0 = (yc - r - a.y) / (b.y - a.y), t1 = (yc + r - a.y) / (b.y - a.y);
      if (t0 > t1) std::swap(t0, t1);
      t0 = std::clamp(t0, 0.0, 1.0);
      t1 = std::clamp(t1, 0.0, 1.0);
      const double xa = a.x + t0 * (b.x - a.x), xb = a.x + t1 * (b.x - a.x);
      xlo = std::min(xa, xb);
      xhi = std::max(xa, xb);
    }
    const int xs = int(std::max(std::floor(xlo - r), 0.0));
    const int xe = int(std::min(std::ceil(xhi + r), double(image.width)));
    for (int x = xs; x < xe; ++x) {
      const double d = segmentDistance({x + 0.5, yc}, a, b);
      const double cover = std::clamp(0.5 * width + 0.5 - d, 0.0, 1.0);
      if (cover > 0.0) blendPixel(image, x, y, c, float(cover) * alpha);
    }
  }
}

void fillRect(Image& image, double x0, double y0, double x1, double y1, const Colour& c,
              float alpha) {
  const int xs = int(std::clamp(std::ceil(x0 - 0.5), 0.0, double(image.width)));
  const int xe = int(std::clamp(std::ceil(x1 - 0.5), 0.0, double(image.width)));
  const int ys = int(std::clamp(std::ceil(y0 - 0.5), 0.0, double(image.height)));
  const int ye = int(std::clamp(std::ceil(y1 - 0.5), 0.0, double(image.height)));
  for (int y = ys; y < ye; ++y)
    for (int x = xs; x < xe; ++x) blendPixel(image, x, y, c, alpha);
}

void drawSquare(Image& image, glm::dvec2 p, double size, double width, const Colour& c,
                float alpha) {
  const double h = 0.5 * size;
  const double w = 0.5 * width;
  // Four bands that meet without overlapping, so each pixel is blended once.
  fillRect(image, p.x - h - w, p.y - h - w, p.x + h + w, p.y - h + w, c, alpha);
  fillRect(image, p.x - h - w, p.y + h - w, p.x + h + w, p.y + h + w, c, alpha);
  fillRect(image, p.x - h - w, p.y - h + w, p.x - h + w, p.y + h - w, c, alpha);
  fillRect(image, p.x + h - w, p.y - h + w, p.x + h + w, p.y + h - w, c, alpha);
}

void drawCross(Image& image, glm::dvec2 p, double size, double width, const Colour& c,
               bool diagonal, float alpha) {
  const double h = 0.5 * size;
  if (diagonal) {
    const double d = h / std::sqrt(2.0);
    drawThickLine(image, p + glm::dvec2(-d, -d), p + glm::dvec2(d, d), width, c, alpha);
    drawThickLine(image, p + glm::dvec2(-d, d), p + glm::dvec2(d, -d), width, c, alpha);
    return;
  }
  const double w = 0.5 * width;
  fillRect(image, p.x - h, p.y - w, p.x + h, p.y + w, c, alpha);
  fillRect(image, p.x - w, p.y - h, p.x + w, p.y - w, c, alpha);
  fillRect(image, p.x - w, p.y + w, p.x + w, p.y + h, c, alpha);
}

void fillDisc(Image& image, glm::dvec2 p, double r, const Colour& c, float alpha) {
  const int xs = int(std::max(std::floor(p.x - r - 1), 0.0));
  const int xe = int(std::min(std::ceil(p.x + r + 1), double(image.width)));
  const int ys = int(std::max(std::floor(p.y - r - 1), 0.0));
  const int ye = int(std::min(std::ceil(p.y + r + 1), double(image.height)));
  for (int y = ys; y < ye; ++y)
    for (int x = xs; x < xe; ++x) {
      const double d = glm::length(glm::dvec2(x + 0.5, y + 0.5) - p);
      const double cover = std::clamp(r + 0.5 - d, 0.0, 1.0);
      if (cover > 0.0) blendPixel(image, x, y, c, float(cover) * alpha);
    }
}

}  // namespace ctl::runtime
