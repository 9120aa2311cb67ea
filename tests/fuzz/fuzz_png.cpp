// libFuzzer target over the PNG reader (runtime/image/png_codec: libpng with ctl's own
// error handling, byte source and pixel budget), which reads textures a script names.
// Besides crashes, hangs and sanitizer reports, it traps when a decoded image breaks
// the budget or its own shape, a value leaves [0, 1], or a refusal is not a
// "cannot read 'NAME': …" message. A file that decodes is encoded again and must decode
// to the same size. Run by tests/fuzz/smoke.sh.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/image/png_codec.h"

namespace {
// Small enough that a declared image's buffers stay far below libFuzzer's memory limit.
constexpr std::uint64_t kBudget = 1 << 20;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace ctl::runtime;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  (void)isPng(bytes);
  const PngRead read = decodePng("fuzz.png", bytes, kBudget);
  if (!read.pixels) {
    if (!read.transparent && read.error.rfind("cannot read 'fuzz.png': ", 0) != 0) __builtin_trap();
    return 0;
  }
  const DecodedPixels& d = *read.pixels;
  if (d.width < 1 || d.height < 1 || std::uint64_t(d.width) * d.height > kBudget) __builtin_trap();
  if (d.channels != 1 && d.channels != 3) __builtin_trap();
  if (d.values.size() != std::size_t(d.width) * d.height * d.channels) __builtin_trap();
  for (float v : d.values)
    if (!(v >= 0.0f && v <= 1.0f)) __builtin_trap();

  // What was read can be written, and reads back the same size.
  std::vector<std::uint8_t> srgb(std::size_t(d.width) * d.height * 3);
  for (std::size_t p = 0; p < std::size_t(d.width) * d.height; ++p)
    for (int c = 0; c < 3; ++c)
      srgb[3 * p + c] =
          static_cast<std::uint8_t>(d.values[p * d.channels + (d.channels == 3 ? c : 0)] * 255.0f);
  std::string error;
  const auto again = encodePng(d.width, d.height, srgb.data(), size % 2 == 1, error);
  if (!again) __builtin_trap();
  const PngRead back = decodePng("again.png", *again, kBudget);
  if (!back.pixels || back.pixels->width != d.width || back.pixels->height != d.height)
    __builtin_trap();
  return 0;
}
