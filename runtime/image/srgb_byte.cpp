#include "runtime/image/srgb_byte.h"

#include <bit>
#include <cmath>
#include <vector>

#include "runtime/image/image_io.h"

namespace ctl::runtime {
namespace {

constexpr unsigned kRunBits = 14;
constexpr std::uint32_t kOneBits = 0x3f800000u;  // 1.0f

std::uint8_t computed(float v) {
  return static_cast<std::uint8_t>(std::lround(encodeSrgb(v) * 255.0f));
}

// Per run of 2^kRunBits floats (by their bits) in [0, 1]: its code, or -1 when its first
// and last floats' codes differ. Built on first use (about 130 000 pow calls, 2 ms), then
// only read.
struct Runs {
  std::vector<std::int16_t> code;
  Runs() : code((kOneBits >> kRunBits) + 1) {
    for (std::uint32_t r = 0; r < code.size(); ++r) {
      const std::uint32_t first = r << kRunBits;
      const std::uint32_t last = std::min(first + ((1u << kRunBits) - 1), kOneBits);
      const std::uint8_t a = computed(std::bit_cast<float>(first));
      const std::uint8_t b = computed(std::bit_cast<float>(last));
      code[r] = a == b ? a : -1;
    }
  }
};

const Runs& runs() {
  static const Runs table;  // a constant of the curve: the same for every caller
  return table;
}

}  // namespace

std::uint8_t srgbByte(float v) {
  if (!(v > 0.0f)) return 0;  // NaN, zeros and negatives: encodeSrgb gives 0
  if (v > 1.0f) v = 1.0f;     // as encodeSrgb clamps
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(v);
  const std::int16_t code = runs().code[bits >> kRunBits];
  return code >= 0 ? static_cast<std::uint8_t>(code) : computed(v);
}

}  // namespace ctl::runtime
