// PNG, the default frame format (and the wire frames', the plan view's, most textures'),
// encoded and decoded with libpng directly, so that a render writing PNG frames never loads
// the OpenImageIO module (codec.h), whose 260 libraries cost a process about 0.4 CPU-seconds
// and 130 MB (docs/render.md, Start-up). Every other format still goes through the module.
// The pixels are those OpenImageIO wrote and read (ImageIo.PngPixelsAreOpenImageIOs).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "runtime/image/codec.h"

namespace ctl::runtime {

// The file's bytes for 8-bit sRGB pixels (3 a pixel, rows from the top): zlib level 1, and
// for a line drawing (`lines`) the row filter "none" (docs/render.md, Output). Nullopt and
// libpng's reason in `error`.
std::optional<std::string> encodePng(int width, int height, const std::uint8_t* srgb, bool lines,
                                     std::string& error);

// Whether `bytes` start with PNG's signature: such a file is read by decodePng whatever
// its name, any other by the module.
bool isPng(const std::string& bytes);

// What decodePng made of a file.
struct PngRead {
  std::optional<DecodedPixels> pixels;  // nullopt: `error` says why, unless `transparent`
  // It has alpha (a channel, or a transparent colour): left to OpenImageIO, which
  // multiplies the colour by it in its own rounding, so that such a texture keeps its pixels.
  bool transparent = false;
  std::string error;  // "cannot read 'NAME': …"
};

// Decodes the PNG `bytes` (the file `name`'s) as OpenImageIO did: palettes and grey of
// under 8 bits expanded, 16-bit samples kept, up to 3 channels; sRGB unless the file says
// gamma 1 without an sRGB chunk. An image declaring more than `maxPixels` pixels is
// refused from its header, before its pixels are decompressed.
PngRead decodePng(const std::string& name, const std::string& bytes, std::uint64_t maxPixels);

}  // namespace ctl::runtime
