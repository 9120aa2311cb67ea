#include "runtime/image/contact_sheet.h"

#include <gtest/gtest.h>

#include "runtime/image/bitmap_font.h"

namespace ctl::runtime {
namespace {

Image flat(int w, int h, float v) {
  Image im = makeImage(w, h);
  fillImage(im, Colour(v));
  return im;
}

TEST(ContactSheet, TilesInRowsWithNumbersAndMissingFramesCrossedOut) {
  std::vector<SheetFrame> frames;
  for (int f = 1; f <= 7; ++f) {
    SheetFrame s;
    s.frame = f;
    if (f != 5) s.image = flat(40, 30, 0.1f * f);
    frames.push_back(std::move(s));
  }
  SheetSettings st;
  st.columns = 3;
  SheetLayout L;
  const Image sheet = contactSheet(frames, st, &L);
  ASSERT_EQ(L.tileOrigin.size(), 7u);
  EXPECT_EQ(L.tileWidth, 40);
  EXPECT_EQ(L.tileHeight, 30);
  // Three columns, three rows; frame 4 starts the second row.
  EXPECT_EQ(L.tileOrigin[3].x, L.tileOrigin[0].x);
  EXPECT_GT(L.tileOrigin[3].y, L.tileOrigin[0].y + 30);
  EXPECT_EQ(sheet.width, st.gap + 3 * (40 + st.gap));
  // Each tile holds its frame's picture.
  for (int i : {0, 1, 2, 3, 5, 6}) {
    const auto o = L.tileOrigin[i];
    EXPECT_FLOAT_EQ(pixelAt(sheet, o.x + 3, o.y + 3).g, 0.1f * (i + 1)) << i;
  }
  // Frame 5 is missing: a red cross through its tile.
  const auto m = L.tileOrigin[4];
  const glm::vec3 c = pixelAt(sheet, m.x + 20, m.y + 15);
  EXPECT_GT(c.r, 0.4f);
  EXPECT_LT(c.g, 0.2f);
  // A number under every tile: some light pixels in the label strip.
  for (size_t i = 0; i < 7; ++i) {
    const auto o = L.tileOrigin[i];
    float best = 0;
    for (int y = o.y + 30; y < o.y + 30 + L.labelHeight; ++y)
      for (int x = o.x; x < o.x + 40; ++x) best = std::max(best, pixelAt(sheet, x, y).r);
    EXPECT_GT(best, 0.7f) << "label of frame " << i + 1;
  }
}

TEST(ContactSheet, FramesAreScaledToTheTileWidth) {
  std::vector<SheetFrame> frames(2);
  frames[0].frame = 1;
  frames[0].image = flat(80, 40, 0.5f);
  frames[1].frame = 2;
  frames[1].image = flat(160, 80, 0.25f);  // another size: fitted to the first's tile
  SheetSettings st;
  st.tileWidth = 20;
  SheetLayout L;
  const Image sheet = contactSheet(frames, st, &L);
  EXPECT_EQ(L.tileHeight, 10);
  EXPECT_FLOAT_EQ(pixelAt(sheet, L.tileOrigin[1].x + 5, L.tileOrigin[1].y + 5).r, 0.25f);
  const Image half = resizeImage(flat(4, 4, 1.0f), 2, 2);
  EXPECT_FLOAT_EQ(pixelAt(half, 1, 1).r, 1.0f);
}

TEST(ContactSheet, ALabelReplacesTheFrameNumber) {
  // The same tile labelled "1" and "pacman": the longer label lights more pixels, and
  // they are the label's own (the catalogue's names, runtime/output/catalogue.h).
  auto litPixels = [](const std::string& label) {
    std::vector<SheetFrame> frames(1);
    frames[0].frame = 1;
    frames[0].image = flat(80, 40, 0.0f);
    frames[0].label = label;
    SheetLayout L;
    const Image sheet = contactSheet(frames, {}, &L);
    int lit = 0;
    for (int y = L.tileOrigin[0].y + 40; y < L.tileOrigin[0].y + 40 + L.labelHeight; ++y)
      for (int x = 0; x < sheet.width; ++x) lit += pixelAt(sheet, x, y).r > 0.5f;
    return lit;
  };
  const int number = litPixels(""), named = litPixels("pacman");
  EXPECT_GT(number, 0);
  EXPECT_GT(named, 3 * number);
  int expected = 0;
  for (char c : std::string("pacman"))
    for (int row = 0; row < kGlyphHeight; ++row)
      for (int col = 0; col < kGlyphWidth; ++col) expected += glyphPixel(c, col, row);
  EXPECT_EQ(named, expected);
}

}  // namespace
}  // namespace ctl::runtime
