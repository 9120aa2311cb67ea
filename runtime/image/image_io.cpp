#include "runtime/image/image_io.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>

#include "base/atomic_write.h"
#include "base/file_read.h"
#include "runtime/image/codec.h"
#include "runtime/image/png_codec.h"
#include "runtime/image/srgb_byte.h"

namespace ctl::runtime {
namespace {

namespace fs = std::filesystem;

enum class Encoding { srgb8, linearHalf };

std::string lowerExtension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::optional<Encoding> encodingFor(const fs::path& path) {
  const std::string ext = lowerExtension(path);
  if (ext == ".png" || ext == ".tif" || ext == ".tiff" || ext == ".jpg" || ext == ".jpeg")
    return Encoding::srgb8;
  if (ext == ".exr") return Encoding::linearHalf;
  return std::nullopt;
}

ImageIoResult failure(std::string message) {
  return ImageIoResult{false, std::move(message)};
}

}  // namespace

float encodeSrgb(float linear) {
  const float v = std::clamp(linear, 0.0f, 1.0f);
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

float decodeSrgb(float encoded) {
  const float v = std::clamp(encoded, 0.0f, 1.0f);
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

std::vector<std::uint8_t> toSrgb8(const Image& image) {
  std::vector<std::uint8_t> bytes(image.rgb.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = srgbByte(image.rgb[i]);
  return bytes;
}

std::optional<std::string> encodeImage(const fs::path& path, const Image& image, std::string& error,
                                       Picture picture) {
  const std::string target = path.string();
  auto fail = [&](std::string why) -> std::optional<std::string> {
    error = fmt::format("cannot write '{}': {}", target, why);
    return std::nullopt;
  };
  const std::optional<Encoding> encoding = encodingFor(path);
  if (!encoding) return fail("unsupported image extension (use .png, .exr, .tif, .jpg)");
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != 3 * static_cast<std::size_t>(image.width) * image.height)
    return fail("the image is empty or its size is inconsistent");

  std::string why;
  std::optional<std::string> bytes;
  if (lowerExtension(path) == ".png") {
    // libpng directly (png_codec.h): a render writing PNG never loads OpenImageIO.
    const std::vector<std::uint8_t> srgb = toSrgb8(image);
    bytes = encodePng(image.width, image.height, srgb.data(), picture == Picture::lines, why);
  } else {
    const ImageCodec* codec = imageCodec(why);
    if (!codec) return fail(why);
    if (*encoding == Encoding::srgb8) {
      const std::vector<std::uint8_t> srgb = toSrgb8(image);
      bytes = codec->encode(target, image.width, image.height, srgb.data(), true, why);
    } else {
      bytes = codec->encode(target, image.width, image.height, image.rgb.data(), false, why);
    }
  }
  if (!bytes) return fail(why);
  return bytes;
}

bool isImageFormat(const fs::path& path) {
  return encodingFor(path).has_value();
}

ImageIoResult writeImage(const fs::path& path, const Image& image, Picture picture) {
  std::string error;
  const std::optional<std::string> bytes = encodeImage(path, image, error, picture);
  if (!bytes) return failure(std::move(error));
  if (base::WriteResult w = base::writeFileAtomic(path, *bytes); !w) return failure(w.error);
  ImageIoResult result;
  result.bytes = bytes->size();
  return result;
}

std::optional<Image> readImage(const fs::path& path, std::string* error, std::uint64_t maxPixels) {
  auto fail = [&](std::string message) -> std::optional<Image> {
    if (error) *error = std::move(message);
    return std::nullopt;
  };
  const std::string name = path.string();
  std::string readError;
  const std::optional<std::string> bytes = base::readFile(path, readError);
  if (!bytes) return fail(readError);
  std::string why;
  std::optional<DecodedPixels> d;
  // A PNG (by its signature, whatever its name) through libpng (png_codec.h), unless it has
  // alpha; anything else through OpenImageIO.
  bool viaCodec = !isPng(*bytes);
  if (!viaCodec) {
    PngRead png = decodePng(name, *bytes, maxPixels);
    if (png.transparent)
      viaCodec = true;
    else if (!png.pixels)
      return fail(std::move(png.error));
    else
      d = std::move(png.pixels);
  }
  if (viaCodec) {
    const ImageCodec* codec = imageCodec(why);
    if (!codec) return fail(fmt::format("cannot read '{}': {}", name, why));
    d = codec->decode(name, *bytes, maxPixels, why);
    if (!d) return fail(why);
  }
  const int channels = d->channels;
  const std::vector<float>& raw = d->values;
  const bool decode = d->srgb;
  Image image = makeImage(d->width, d->height);
  const std::size_t pixels = static_cast<std::size_t>(d->width) * d->height;
  for (std::size_t p = 0; p < pixels; ++p) {
    for (int c = 0; c < 3; ++c) {
      const float v = raw[p * channels + (channels >= 3 ? c : 0)];
      image.rgb[3 * p + c] = decode ? decodeSrgb(v) : v;
    }
  }
  return image;
}

}  // namespace ctl::runtime
