// A tiny built-in bitmap font: printable ASCII in 5 x 7 pixel glyphs, for frame numbers,
// labels and legends in the pictures the runtime writes (plan view, storyboard). Built
// in, so a picture has the same bytes on every machine whatever fonts are installed.
// Characters outside ASCII 32..126 are drawn as '?'.
#pragma once

#include <string_view>

#include "runtime/image/image.h"
#include "runtime/image/raster.h"

namespace ctl::runtime {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;
inline constexpr int kGlyphAdvance = 6;  // glyph plus one column of space

// Whether glyph `c` has its pixel at (column, row), row 0 at the top.
bool glyphPixel(char c, int column, int row);

struct TextStyle {
  int scale = 1;  // each font pixel is scale x scale image pixels
  Colour colour{1.0f};
  float alpha = 1.0f;
  bool halo = false;  // a one-font-pixel outline in haloColour, for text over pictures
  Colour haloColour{0.0f};
};

// The size of a one-line text in image pixels (no trailing space column).
int textWidth(std::string_view text, int scale = 1);
inline int textHeight(int scale = 1) {
  return kGlyphHeight * scale;
}

// Draws one line of text with its top-left corner at (x, y); clipped to the image.
void drawText(Image& image, int x, int y, std::string_view text, const TextStyle& style);

}  // namespace ctl::runtime
