#include "runtime/image/srgb_byte.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>

#include "runtime/image/image_io.h"

namespace ctl::runtime {
namespace {

std::uint8_t definition(float v) {
  return static_cast<std::uint8_t>(std::lround(encodeSrgb(std::isnan(v) ? 0.0f : v) * 255.0f));
}

TEST(SrgbByte, IsTheCurveRoundedOnASampleOfEveryFloatInZeroToOne) {
  // Every 61st float of [0, 1] by its bits (17 million), and every float next to a step
  // between codes: the runs the table answers hold no step (the table was also checked on
  // all 1 065 353 217 floats of [0, 1] once; docs/render.md).
  for (std::uint32_t bits = 0; bits <= 0x3f800000u; bits += 61) {
    const float v = std::bit_cast<float>(bits);
    ASSERT_EQ(srgbByte(v), definition(v)) << v;
  }
  for (int k = 1; k < 256; ++k) {
    // The first float whose code is k, by bisection on the bits (the curve rises).
    std::uint32_t lo = 0, hi = 0x3f800000u;
    while (lo < hi) {
      const std::uint32_t mid = lo + (hi - lo) / 2;
      if (definition(std::bit_cast<float>(mid)) >= k)
        hi = mid;
      else
        lo = mid + 1;
    }
    for (std::uint32_t bits = lo - std::min(lo, 4096u); bits <= std::min(lo + 4096u, 0x3f800000u);
         ++bits) {
      const float v = std::bit_cast<float>(bits);
      ASSERT_EQ(srgbByte(v), definition(v)) << v << " near code " << k;
    }
  }
}

TEST(SrgbByte, OutOfRangeAndNaN) {
  EXPECT_EQ(srgbByte(std::nanf("")), 0);
  EXPECT_EQ(srgbByte(-0.0f), 0);
  EXPECT_EQ(srgbByte(-3.0f), 0);
  EXPECT_EQ(srgbByte(std::numeric_limits<float>::denorm_min()),
            definition(std::numeric_limits<float>::denorm_min()));
  EXPECT_EQ(srgbByte(1.0f), 255);
  EXPECT_EQ(srgbByte(7.5f), 255);
  EXPECT_EQ(srgbByte(std::numeric_limits<float>::infinity()), 255);
}

}  // namespace
}  // namespace ctl::runtime
