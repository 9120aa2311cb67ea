// Writing frames to image files and reading them back, with OpenImageIO. The format
// follows the extension: .png, .tif/.tiff and .jpg/.jpeg are written as 8-bit sRGB,
// .exr as half-float linear.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "runtime/image/image.h"

namespace ctl::runtime {

struct ImageIoResult {
  bool ok = true;
  std::string error;  // what went wrong, with OpenImageIO's own message
  explicit operator bool() const { return ok; }
};

// Writes atomically: into a temporary file in the same directory, renamed over `path`
// only once complete. On failure nothing is left behind and `path` is untouched.
ImageIoResult writeImage(const std::filesystem::path& path, const Image& image);

// Reads any format OpenImageIO knows into linear RGB (integer formats are taken as sRGB
// and decoded, unless the file says it is linear; grey is spread to RGB, alpha dropped).
std::optional<Image> readImage(const std::filesystem::path& path, std::string* error = nullptr);

// The sRGB transfer curve (IEC 61966-2-1) and its inverse, on [0,1].
float encodeSrgb(float linear);
float decodeSrgb(float encoded);

// The 8-bit sRGB bytes written for an image: clamp to [0,1], encode, round.
std::vector<std::uint8_t> toSrgb8(const Image& image);

}  // namespace ctl::runtime
