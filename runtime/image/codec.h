// The image codec: the OpenImageIO calls ctl makes, for every format but PNG (png_codec.h
// reads and writes PNG without it), in a module of their own (codec_oiio.cpp, built as
// ctl_codec_oiio.so) that is loaded the first time a program encodes or decodes such an image.
// OpenImageIO links some 260 shared libraries (OpenCV, GDCM, DCMTK, FFmpeg, libheif, …); loading
// and relocating them cost every ctl process 0.45 CPU-seconds and 130 MB resident, `ctl check` and
// `ctl lsp` included, which never touch an image. Pixels are converted on this side (image_io.cpp);
// the module only encodes and decodes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ctl::runtime {

// Pixels a decoder read: `channels` floats a pixel (1 to 3), as OpenImageIO gives them.
struct DecodedPixels {
  int width = 0, height = 0, channels = 0;
  std::vector<float> values;
  bool srgb = false;  // integer samples not marked linear: decode the sRGB curve
};

// One table of entry points, returned by the module's `ctl_image_codec`. `abi` is
// kCodecAbi: a module from another build is refused rather than called.
struct ImageCodec {
  std::uint32_t abi;
  // The file's bytes for 8-bit sRGB (`eightBit`) or float linear RGB pixels, in the
  // format `target`'s extension names (not PNG, which png_codec.h writes); nullopt and the
  // reason in `error`.
  std::optional<std::string> (*encode)(const std::string& target, int width, int height,
                                       const void* pixels, bool eightBit, std::string& error);
  // Decodes `bytes` (the file `name`'s, already read); nullopt and the whole message in
  // `error`. An image declaring more than `maxPixels` pixels is refused from its header.
  std::optional<DecodedPixels> (*decode)(const std::string& name, const std::string& bytes,
                                         std::uint64_t maxPixels, std::string& error);
  // An animated GIF of 8-bit sRGB frames of one size; nullopt and the reason in `error`.
  std::optional<std::string> (*encodeGif)(int width, int height,
                                          const std::vector<std::vector<std::uint8_t>>& frames,
                                          float fps, bool loop, std::string& error);
};

inline constexpr std::uint32_t kCodecAbi = 3;

// The codec, loaded on first use (once per process: dlopen keeps one copy however often
// it is asked); null and the reason, naming the module's path, when it cannot be loaded.
const ImageCodec* imageCodec(std::string& error);

}  // namespace ctl::runtime
