#include "runtime/image/raster.h"

#include <gtest/gtest.h>

#include "runtime/image/bitmap_font.h"

namespace ctl::runtime {
namespace {

float red(const Image& im, int x, int y) {
  return pixelAt(im, x, y).r;
}

TEST(Raster, HorizontalLineThroughPixelCentresCoversOneRow) {
  Image im = makeImage(10, 5);
  drawLine(im, {0.5, 2.5}, {9.5, 2.5}, {1, 0, 0});
  for (int x = 0; x < 10; ++x) {
    EXPECT_FLOAT_EQ(red(im, x, 2), x == 0 || x == 9 ? 0.5f : 1.0f) << x;  // half-pixel ends
    EXPECT_FLOAT_EQ(red(im, x, 1), 0.0f);
    EXPECT_FLOAT_EQ(red(im, x, 3), 0.0f);
  }
}

TEST(Raster, WuLineSharesEachColumnBetweenTwoPixels) {
  Image im = makeImage(20, 20);
  drawLine(im, {1.5, 3.2}, {18.5, 9.7}, {1, 1, 1});
  for (int x = 2; x < 18; ++x) {
    float sum = 0;
    for (int y = 0; y < 20; ++y) sum += red(im, x, y);
    EXPECT_NEAR(sum, 1.0f, 1e-5) << x;
  }
}

TEST(Raster, SteepLinesAndReversedEndsDrawTheSamePixels) {
  Image a = makeImage(16, 16), b = makeImage(16, 16);
  drawLine(a, {3.3, 1.2}, {7.9, 14.6}, {1, 1, 1});
  drawLine(b, {7.9, 14.6}, {3.3, 1.2}, {1, 1, 1});
  EXPECT_EQ(a.rgb, b.rgb);
  float sum = 0;
  for (int x = 0; x < 16; ++x) sum += red(a, x, 8);
  EXPECT_NEAR(sum, 1.0f, 1e-5);
}

TEST(Raster, LinesFarOutsideAreClippedNotWalked) {
  Image im = makeImage(8, 8);
  drawLine(im, {-1e12, 4.5}, {1e12, 4.5}, {1, 1, 1});
  for (int x = 0; x < 8; ++x) EXPECT_FLOAT_EQ(red(im, x, 4), 1.0f);
  drawLine(im, {-50, -50}, {-10, 100}, {0, 1, 0});  // wholly outside: nothing
  for (int x = 0; x < 8; ++x) EXPECT_FLOAT_EQ(pixelAt(im, x, 0).g, 0.0f);
  drawLine(im, {NAN, 0}, {3, 3}, {0, 1, 0});
}

TEST(Raster, ClipSegmentCutsToTheBox) {
  glm::dvec2 a(-5, 5), b(15, 5);
  ASSERT_TRUE(clipSegment(a, b, {0, 0}, {10, 10}));
  EXPECT_DOUBLE_EQ(a.x, 0);
  EXPECT_DOUBLE_EQ(b.x, 10);
  glm::dvec2 c(-5, -5), d(-1, 20);
  EXPECT_FALSE(clipSegment(c, d, {0, 0}, {10, 10}));
}

TEST(Raster, ThickLineAndShapes) {
  Image im = makeImage(20, 20);
  drawThickLine(im, {2, 10}, {18, 10}, 3, {1, 0, 0});
  EXPECT_FLOAT_EQ(red(im, 10, 9), 1.0f);  // centre 9.5: 0.5 from the axis
  EXPECT_FLOAT_EQ(red(im, 10, 10), 1.0f);
  EXPECT_NEAR(red(im, 10, 11), 0.5f, 1e-6);  // centre 11.5: 1.5 away, on the edge
  EXPECT_FLOAT_EQ(red(im, 10, 13), 0.0f);
  Image sq = makeImage(20, 20);
  drawSquare(sq, {10.5, 10.5}, 6, 1, {0, 1, 0});  // centred on pixel (10, 10)
  EXPECT_FLOAT_EQ(pixelAt(sq, 7, 10).g, 1.0f);    // left side
  EXPECT_FLOAT_EQ(pixelAt(sq, 13, 10).g, 1.0f);   // right side
  EXPECT_FLOAT_EQ(pixelAt(sq, 10, 7).g, 1.0f);    // top
  EXPECT_FLOAT_EQ(pixelAt(sq, 10, 10).g, 0.0f);   // hollow
  EXPECT_FLOAT_EQ(pixelAt(sq, 6, 10).g, 0.0f);
  Image r = makeImage(4, 4);
  fillRect(r, 1, 1, 3, 3, {1, 1, 1}, 0.5f);
  EXPECT_FLOAT_EQ(red(r, 1, 1), 0.5f);
  EXPECT_FLOAT_EQ(red(r, 0, 0), 0.0f);
  EXPECT_FLOAT_EQ(red(r, 3, 3), 0.0f);
}

TEST(BitmapFont, GlyphsAndText) {
  EXPECT_TRUE(glyphPixel('1', 2, 0));
  EXPECT_FALSE(glyphPixel('1', 0, 0));
  EXPECT_FALSE(glyphPixel(' ', 2, 3));
  EXPECT_EQ(glyphPixel('\x01', 2, 6), glyphPixel('?', 2, 6));
  EXPECT_EQ(textWidth("12", 1), 11);
  EXPECT_EQ(textWidth("12", 2), 22);
  EXPECT_EQ(textWidth("", 2), 0);
  Image im = makeImage(20, 10);
  TextStyle st;
  st.scale = 2;
  drawText(im, 1, 1, "1", st);
  // '1' has its top pixel in column 2: image pixels x 5..6, y 1..2.
  EXPECT_FLOAT_EQ(red(im, 5, 1), 1.0f);
  EXPECT_FLOAT_EQ(red(im, 6, 2), 1.0f);
  EXPECT_FLOAT_EQ(red(im, 1, 1), 0.0f);
}

}  // namespace
}  // namespace ctl::runtime
