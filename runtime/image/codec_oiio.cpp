// The image codec module (codec.h): every OpenImageIO call ctl makes. Built as a shared
// module of its own and loaded on first use, so that a program that never reads or
// writes an image does not load OpenImageIO's libraries.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "runtime/image/codec.h"
#include "runtime/image/memory_file.h"

namespace ctl::runtime {
namespace {

std::string lowerExtension(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string orUnknown(std::string message) {
  return message.empty() ? std::string("no reason given") : message;
}

std::optional<std::string> encode(const std::string& target, int width, int height,
                                  const void* pixels, bool eightBit, std::string& error) {
  auto fail = [&](std::string why) -> std::optional<std::string> {
    error = std::move(why);
    return std::nullopt;
  };
  MemoryFile memory;
  auto out = OIIO::ImageOutput::create(target, &memory);
  if (!out) return fail(fmt::format("no writer: {}", orUnknown(OIIO::geterror())));

  OIIO::ImageSpec spec(width, height, 3, eightBit ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::HALF);
  const std::string ext = lowerExtension(target);
  const bool tiff = ext == ".tif" || ext == ".tiff";
  // TIFF: no colour-space tag. OpenImageIO 2.4 writes it in an EXIF directory and then
  // reads its main directory back, which it cannot do through a memory proxy (the file
  // came out without ImageLength). 8-bit files are read back as sRGB all the same.
  if (!tiff) spec.attribute("oiio:ColorSpace", eightBit ? "sRGB" : "Linear");
  spec.attribute("Software", "Controller");
  // An empty DateTime keeps the TIFF writer from stamping the time of writing: frames of
  // one table are byte-identical from run to run (docs/render.md).
  spec.attribute("DateTime", "");
  if (ext == ".jpg" || ext == ".jpeg") spec.attribute("Compression", "jpeg:95");

  if (!out->open(target, spec)) return fail(orUnknown(out->geterror()));
  const bool written =
      out->write_image(eightBit ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT, pixels);
  if (!written) {
    const std::string why = orUnknown(out->geterror());
    out->close();
    return fail(why);
  }
  if (!out->close()) return fail(orUnknown(out->geterror()));
  out.reset();
  return memory.bytes();
}

std::optional<DecodedPixels> decode(const std::string& name, const std::string& bytes,
                                    std::uint64_t maxPixels, std::string& error) {
  auto fail = [&](std::string message) -> std::optional<DecodedPixels> {
    error = std::move(message);
    return std::nullopt;
  };
  // Decoded from the bytes read; a format whose reader takes no memory proxy opens the
  // file itself (the caller checked it is a regular file).
  OIIO::Filesystem::IOMemReader memory(bytes.data(), bytes.size());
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
  DecodedPixels d;
  d.width = spec.width;
  d.height = spec.height;
  // Only the channels used: a header may declare thousands.
  d.channels = std::min(spec.nchannels, 3);
  d.values.resize(static_cast<std::size_t>(declared) * d.channels);
  if (!in->read_image(0, 0, 0, d.channels, OIIO::TypeDesc::FLOAT, d.values.data()))
    return fail(fmt::format("cannot read '{}': {}", name, orUnknown(in->geterror())));
  const std::string space = spec.get_string_attribute("oiio:ColorSpace");
  const bool integer = spec.format.basetype != OIIO::TypeDesc::FLOAT &&
                       spec.format.basetype != OIIO::TypeDesc::HALF &&
                       spec.format.basetype != OIIO::TypeDesc::DOUBLE;
  d.srgb = integer && space != "Linear" && space != "linear";
  in->close();
  return d;
}

std::optional<std::string> encodeGif(int width, int height,
                                     const std::vector<std::vector<std::uint8_t>>& frames,
                                     float fps, bool loop, std::string& error) {
  MemoryFile memory;
  auto out = OIIO::ImageOutput::create("video.gif", &memory);
  if (!out) {
    error = fmt::format("OpenImageIO cannot write GIF: {}", OIIO::geterror());
    return std::nullopt;
  }
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  spec.attribute("FramesPerSecond", fps);
  spec.attribute("gif:LoopCount", loop ? 0 : 1);
  std::vector<OIIO::ImageSpec> specs(frames.size(), spec);
  if (!out->open("video.gif", int(specs.size()), specs.data())) {
    error = orUnknown(out->geterror());
    return std::nullopt;
  }
  bool ok = true;
  for (size_t i = 0; i < frames.size() && ok; ++i) {
    if (i > 0) ok = out->open("video.gif", specs[i], OIIO::ImageOutput::AppendSubimage);
    ok = ok && out->write_image(OIIO::TypeDesc::UINT8, frames[i].data());
  }
  ok = out->close() && ok;
  if (!ok) {
    const std::string why = out->geterror();
    error = why.empty() ? "write failed" : why;
    return std::nullopt;
  }
  return memory.bytes();
}

const ImageCodec kCodec{kCodecAbi, encode, decode, encodeGif};

}  // namespace
}  // namespace ctl::runtime

// The module's one exported name (the rest is hidden: -fvisibility=hidden).
extern "C" __attribute__((visibility("default"))) const ctl::runtime::ImageCodec*
ctl_image_codec() {
  return &ctl::runtime::kCodec;
}
