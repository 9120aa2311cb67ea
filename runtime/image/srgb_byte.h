// The 8-bit sRGB code of a linear value, as every 8-bit image file gets it: clamped to
// [0, 1], encoded (encodeSrgb), times 255, rounded half away from zero; NaN as 0.
#pragma once

#include <cstdint>

namespace ctl::runtime {

// Bit for bit std::lround(encodeSrgb(v) * 255) (v = 0 for NaN), without the pow for most
// values: the floats of [0, 1] fall into runs of 2^14 consecutive ones, and a run that
// starts and ends on the same code has it in a table (the curve rises: every float of
// such a run has that code; srgb_byte_test.cpp checks it on a sample of all the floats).
// A run holding a step between codes is computed.
std::uint8_t srgbByte(float linear);

}  // namespace ctl::runtime
