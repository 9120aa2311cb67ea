// Writing frames to image files and reading them back: PNG with libpng (png_codec.h), the
// other formats with OpenImageIO (codec.h, loaded on first use). The format follows the
// extension: .png, .tif/.tiff and .jpg/.jpeg are written as 8-bit sRGB,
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
  std::string error;        // "cannot write 'PATH': …", with OpenImageIO's or the OS's reason
  std::uint64_t bytes = 0;  // the size of the file written
  explicit operator bool() const { return ok; }
};

// What a picture is, for the encoder: `lines` (a wire frame, the plan view: flat colour and
// thin lines) is written with PNG's row filter "none" (libpng's PNG_FILTER_NONE) instead
// of libpng's per-row choice among all five: measured on a wire frame and a plan view, 2–3×
// less CPU to encode and files 6–15% smaller; the same pixels. Other formats ignore it.
enum class Picture { shaded, lines };

// The file's bytes for `image`, in the format `path`'s extension names, encoded in memory;
// nullopt and `error` when it cannot be. Reproducible: the same image gives the same bytes
// (no time stamp: TIFF's DateTime tag is left out).
std::optional<std::string> encodeImage(const std::filesystem::path& path, const Image& image,
                                       std::string& error, Picture picture = Picture::shaded);

// encodeImage, then base/atomic_write: the previous file is intact until the new one is
// whole; a symlink, a device or a FIFO is written through. On failure nothing is left.
ImageIoResult writeImage(const std::filesystem::path& path, const Image& image,
                         Picture picture = Picture::shaded);

// Whether writeImage knows the format `path`'s extension names (case ignored): commands
// check an output pattern with it before doing any work.
bool isImageFormat(const std::filesystem::path& path);

// Pixel budgets for images read (docs/limits.md). The header is read first, so an image
// declaring more pixels than its budget is refused before a byte of it is decoded: a few
// bytes of PNG can declare 15000×15000 pixels (2.7 GB as floats).
inline constexpr std::uint64_t kMaxTexturePixels = 4096ull * 4096;  // 16 Mpixel, ~400 MB read
inline constexpr std::uint64_t kMaxFramePixels = 16384ull * 16384;  // table::kMaxWidth squared

// Reads PNG (known by its signature, whatever the name: libpng, or OpenImageIO for one with
// alpha) and any format OpenImageIO knows into linear RGB (integer formats are taken as
// sRGB and decoded, unless the file says it is linear; grey is spread to RGB; alpha is
// dropped after OpenImageIO has multiplied the colour by it).
// Only a regular file is read (base/file_read): a directory, a device or a FIFO is refused,
// and so is an image of more than `maxPixels` pixels, with its size in the message.
std::optional<Image> readImage(const std::filesystem::path& path, std::string* error = nullptr,
                               std::uint64_t maxPixels = kMaxFramePixels);

// The sRGB transfer curve (IEC 61966-2-1) and its inverse, on [0,1].
float encodeSrgb(float linear);
float decodeSrgb(float encoded);

// The 8-bit sRGB bytes written for an image: clamp to [0,1], encode, round.
std::vector<std::uint8_t> toSrgb8(const Image& image);

}  // namespace ctl::runtime
