#include "runtime/image/contact_sheet.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "runtime/image/bitmap_font.h"
#include "runtime/image/image_io.h"

namespace ctl::runtime {
namespace {

Colour grey(float srgbValue) {
  return Colour(decodeSrgb(srgbValue));
}

}  // namespace

Image resizeImage(const Image& src, int width, int height) {
  Image out = makeImage(std::max(width, 1), std::max(height, 1));
  if (src.width == out.width && src.height == out.height) return src;
  const double sx = double(src.width) / out.width, sy = double(src.height) / out.height;
  for (int y = 0; y < out.height; ++y) {
    const int y0 = int(std::floor(y * sy)), y1 = std::max(y0 + 1, int(std::floor((y + 1) * sy)));
    for (int x = 0; x < out.width; ++x) {
      const int x0 = int(std::floor(x * sx)), x1 = std::max(x0 + 1, int(std::floor((x + 1) * sx)));
      double acc[3] = {0, 0, 0};
      int n = 0;
      for (int j = y0; j < std::min(y1, src.height); ++j)
        for (int i = x0; i < std::min(x1, src.width); ++i) {
          const size_t k = pixelIndex(src, i, j);
          for (int c = 0; c < 3; ++c) acc[c] += src.rgb[k + c];
          ++n;
        }
      const size_t o = pixelIndex(out, x, y);
      for (int c = 0; c < 3; ++c) out.rgb[o + c] = n ? float(acc[c] / n) : 0.0f;
    }
  }
  return out;
}

Image contactSheet(const std::vector<SheetFrame>& frames, const SheetSettings& s,
                   SheetLayout* layoutOut) {
  SheetLayout L;
  const Image* firstImage = nullptr;
  for (const auto& f : frames)
    if (f.image) {
      firstImage = &*f.image;
      break;
    }
  const int srcW = firstImage ? firstImage->width : 160;
  const int srcH = firstImage ? firstImage->height : 120;
  L.tileWidth = s.tileWidth > 0 ? s.tileWidth : srcW;
  L.tileHeight = std::max(1, int(std::lround(double(L.tileWidth) * srcH / srcW)));
  const int scale = std::max(1, L.tileWidth / 160);
  L.labelHeight = textHeight(scale) + 6 * scale;
  const int columns = std::clamp(s.columns, 1, std::max(1, int(frames.size())));
  const int rows = (int(frames.size()) + columns - 1) / columns;
  const int gap = std::max(s.gap, 0);
  const int titleH = s.title.empty() ? 0 : textHeight(scale) + 2 * gap;
  const int W = gap + columns * (L.tileWidth + gap);
  const int H = titleH + gap + std::max(rows, 1) * (L.tileHeight + L.labelHeight + gap);
  Image sheet = makeImage(W, H);
  fillImage(sheet, grey(0.12f));
  TextStyle text;
  text.scale = scale;
  text.colour = grey(0.92f);
  if (!s.title.empty()) drawText(sheet, gap, gap, s.title, text);
  for (size_t i = 0; i < frames.size(); ++i) {
    const int col = int(i) % columns, row = int(i) / columns;
    const int x = gap + col * (L.tileWidth + gap);
    const int y = titleH + gap + row * (L.tileHeight + L.labelHeight + gap);
    L.tileOrigin.push_back({x, y});
    const SheetFrame& f = frames[i];
    if (f.image) {
      const Image tile = resizeImage(*f.image, L.tileWidth, L.tileHeight);
      for (int ty = 0; ty < L.tileHeight; ++ty)
        std::copy_n(&tile.rgb[pixelIndex(tile, 0, ty)], 3 * L.tileWidth,
                    &sheet.rgb[pixelIndex(sheet, x, y + ty)]);
    } else {
      const Colour red = {decodeSrgb(0.85f), decodeSrgb(0.2f), decodeSrgb(0.2f)};
      fillRect(sheet, x, y, x + L.tileWidth, y + L.tileHeight, grey(0.05f));
      drawThickLine(sheet, {x + 1.0, y + 1.0}, {x + L.tileWidth - 1.0, y + L.tileHeight - 1.0},
                    2.0 * scale, red);
      drawThickLine(sheet, {x + L.tileWidth - 1.0, y + 1.0}, {x + 1.0, y + L.tileHeight - 1.0},
                    2.0 * scale, red);
      TextStyle miss = text;
      miss.colour = red;
      miss.halo = true;
      const std::string m = "missing";
      drawText(sheet, x + (L.tileWidth - textWidth(m, scale)) / 2,
               y + (L.tileHeight - textHeight(scale)) / 2, m, miss);
    }
    const std::string label = f.label.empty() ? std::to_string(f.frame) : f.label;
    drawText(sheet, x + (L.tileWidth - textWidth(label, scale)) / 2, y + L.tileHeight + 3 * scale,
             label, text);
  }
  if (layoutOut) *layoutOut = std::move(L);
  return sheet;
}

}  // namespace ctl::runtime
