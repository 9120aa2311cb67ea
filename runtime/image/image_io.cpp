#include "runtime/image/image_io.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>

#include "base/atomic_write.h"
#include "base/file_read.h"
#include "runtime/image/memory_file.h"

namespace ctl::runtime {
namespace {

namespace fs = std::filesystem;

enum class Encoding { srgb8, linearHalf };

constexpr int kPngCompressionLevel = 1;
constexpr int kPngFilterNone = 8;  // PNG_FILTER_NONE, as OpenImageIO's png:filter takes it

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

std::string orUnknown(std::string message) {
  return message.empty() ? std::string("no reason given") : message;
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
  // The pow is most of the encoding's time, and a picture holds few distinct values (a
  // wire frame: its background, its line colours and their anti-aliased blends): a
  // direct-mapped cache of value → byte, keyed by the value's bits, gives each byte as
  // the pow would, computed once a value (until another value takes its slot).
  // Every slot starts as +0.0's, whose byte is 0.
  constexpr std::size_t kSlots = 4096;
  std::vector<std::uint32_t> keys(kSlots, 0);
  std::vector<std::uint8_t> cached(kSlots, 0);
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    const float v = std::isnan(image.rgb[i]) ? 0.0f : image.rgb[i];
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(v);
    const std::size_t slot = (bits ^ (bits >> 12) ^ (bits >> 24)) % kSlots;
    if (keys[slot] != bits) {
      keys[slot] = bits;
      cached[slot] = static_cast<std::uint8_t>(std::lround(encodeSrgb(v) * 255.0f));
    }
    bytes[i] = cached[slot];
  }
  return bytes;
}

std::optional<std::string> encodeImage(const fs::path& path, const Image& image,
                                       std::string& error, Picture picture) {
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

  MemoryFile memory;
  auto out = OIIO::ImageOutput::create(target, &memory);
  if (!out) return fail(fmt::format("no writer: {}", orUnknown(OIIO::geterror())));

  OIIO::ImageSpec spec(image.width, image.height, 3,
                       *encoding == Encoding::srgb8 ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::HALF);
  const std::string ext = lowerExtension(path);
  const bool tiff = ext == ".tif" || ext == ".tiff";
  // TIFF: no colour-space tag. OpenImageIO 2.4 writes it in an EXIF directory and then
  // reads its main directory back, which it cannot do through a memory proxy (the file
  // came out without ImageLength). 8-bit files are read back as sRGB all the same.
  if (!tiff) spec.attribute("oiio:ColorSpace", *encoding == Encoding::srgb8 ? "sRGB" : "Linear");
  spec.attribute("Software", "Controller");
  // An empty DateTime keeps the TIFF writer from stamping the time of writing: frames of
  // one table are byte-identical from run to run (docs/render.md).
  spec.attribute("DateTime", "");
  if (ext == ".jpg" || ext == ".jpeg") spec.attribute("Compression", "jpeg:95");
  // zlib level 1, not OpenImageIO's 6: half the CPU to encode, files 10–35% larger
  // (measured; docs/render.md, Performance); the pixels are the same.
  if (ext == ".png") spec.attribute("png:compressionLevel", kPngCompressionLevel);
  if (ext == ".png" && picture == Picture::lines) spec.attribute("png:filter", kPngFilterNone);

  if (!out->open(target, spec)) return fail(orUnknown(out->geterror()));
  bool written;
  if (*encoding == Encoding::srgb8) {
    const std::vector<std::uint8_t> bytes = toSrgb8(image);
    written = out->write_image(OIIO::TypeDesc::UINT8, bytes.data());
  } else {
    written = out->write_image(OIIO::TypeDesc::FLOAT, image.rgb.data());
  }
  if (!written) {
    const std::string why = orUnknown(out->geterror());
    out->close();
    return fail(why);
  }
  if (!out->close()) return fail(orUnknown(out->geterror()));
  out.reset();
  return memory.bytes();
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
  // Decoded from the bytes read; a format whose reader takes no memory proxy opens the
  // file itself (it was checked to be a regular file).
  OIIO::Filesystem::IOMemReader memory(bytes->data(), bytes->size());
  auto in = OIIO::ImageInput::open(name, nullptr, &memory);
  if (!in) in = OIIO::ImageInput::open(name);
  if (!in) return fail(fmt::format("cannot read '{}': {}", name, orUnknown(OIIO::geterror())));
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    return fail(fmt::format("cannot read '{}': the image has no pixels", name));
  const std::uint64_t declared = std::uint64_t(spec.width) * std::uint64_t(spec.height);
  if (declared > maxPixels)
    return fail(
        fmt::format("cannot read '{}': it declares {}×{} pixels, more than the budget of {} pixels "
                    "(docs/limits.md)",
                    name, spec.width, spec.height, maxPixels));
  // Only the channels used: a header may declare thousands.
  const int channels = std::min(spec.nchannels, 3);
  std::vector<float> raw(static_cast<std::size_t>(declared) * channels);
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, raw.data()))
    return fail(fmt::format("cannot read '{}': {}", name, orUnknown(in->geterror())));
  const std::string space = spec.get_string_attribute("oiio:ColorSpace");
  const bool integer = spec.format.basetype != OIIO::TypeDesc::FLOAT &&
                       spec.format.basetype != OIIO::TypeDesc::HALF &&
                       spec.format.basetype != OIIO::TypeDesc::DOUBLE;
  const bool decode = integer && space != "Linear" && space != "linear";
  in->close();

  Image image = makeImage(spec.width, spec.height);
  const std::size_t pixels = static_cast<std::size_t>(spec.width) * spec.height;
  for (std::size_t p = 0; p < pixels; ++p) {
    for (int c = 0; c < 3; ++c) {
      const float v = raw[p * channels + (channels >= 3 ? c : 0)];
      image.rgb[3 * p + c] = decode ? decodeSrgb(v) : v;
    }
  }
  return image;
}

}  // namespace ctl::runtime
