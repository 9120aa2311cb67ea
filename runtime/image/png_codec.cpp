#include "runtime/image/png_codec.h"

#include <fmt/format.h>
#include <png.h>

#include <array>
#include <cctype>
#include <cmath>
#include <csetjmp>
#include <cstring>
#include <vector>

namespace ctl::runtime {
namespace {

// libpng reports an error by calling this and expects it not to return: the message is
// kept and control goes back to the setjmp of the call that failed. Each function below
// that calls libpng sets its own jump point and holds no C++ object a jump would skip.
struct Session {
  std::string error;
  // Reading: the file's bytes and how far libpng has got.
  const std::string* bytes = nullptr;
  std::size_t at = 0;
  // Writing: the file so far.
  std::string* out = nullptr;
};

Session& sessionOf(png_structp png) {
  return *static_cast<Session*>(png_get_error_ptr(png));
}

void onError(png_structp png, png_const_charp message) {
  sessionOf(png).error = message && *message ? message : "libpng gave no reason";
  png_longjmp(png, 1);
}

// Warnings (a bad ancillary chunk, which libpng skips) are not errors, and a library
// writes nothing to the terminal.
void onWarning(png_structp, png_const_charp) {}

void readBytes(png_structp png, png_bytep data, png_size_t length) {
  Session& s = *static_cast<Session*>(png_get_io_ptr(png));
  if (length > s.bytes->size() - s.at) png_error(png, "the file ends before its image does");
  std::memcpy(data, s.bytes->data() + s.at, length);
  s.at += length;
}

void writeBytes(png_structp png, png_bytep data, png_size_t length) {
  static_cast<Session*>(png_get_io_ptr(png))
      ->out->append(reinterpret_cast<const char*>(data), length);
}

void flushNothing(png_structp) {}

// The read or write structures, destroyed however the session ended.
struct ReadStruct {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~ReadStruct() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

struct WriteStruct {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~WriteStruct() { png_destroy_write_struct(&png, info ? &info : nullptr); }
};

// What the header says, once libpng's transformations are set: OpenImageIO's (png_pvt.h,
// read_info): palettes to RGB, grey of 1–4 bits to 8, a transparent colour to alpha
// (png_set_expand), 16-bit samples in the machine's byte order.
struct Header {
  png_uint_32 width = 0, height = 0;
  int bitDepth = 0, channels = 0;
  bool linear = false;
};

bool readHeader(ReadStruct& r, Header& h) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_read_info(r.png, r.info);
  png_set_expand(r.png);
  png_set_swap(r.png);  // a no-op for 8-bit samples
  png_set_interlace_handling(r.png);
  png_read_update_info(r.png, r.info);
  h.width = png_get_image_width(r.png, r.info);
  h.height = png_get_image_height(r.png, r.info);
  h.bitDepth = png_get_bit_depth(r.png, r.info);
  h.channels = png_get_channels(r.png, r.info);
  // OpenImageIO calls an image linear when it has no sRGB chunk and its gAMA, rounded to a
  // hundredth as OpenImageIO rounds it, is 1; everything else it reads as sRGB.
  int intent = 0;
  double gamma = 0;
  if (!png_get_sRGB(r.png, r.info, &intent) && png_get_gAMA(r.png, r.info, &gamma) && gamma > 0) {
    const float g = std::round(float(100.0 * float(1.0 / gamma))) / 100.0f;
    h.linear = g == 1.0f;
  }
  return true;
}

bool readRows(ReadStruct& r, png_bytepp rows) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_read_image(r.png, rows);
  png_read_end(r.png, nullptr);
  return true;
}

bool writeAll(WriteStruct& w, int width, int height, png_bytepp rows, bool lines) {
  if (setjmp(png_jmpbuf(w.png))) return false;
  png_set_IHDR(w.png, w.info, png_uint_32(width), png_uint_32(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // The chunks OpenImageIO wrote (sRGB with gAMA and cHRM, a zero offset, its colour-space
  // note and the software's name), so that a frame is the same file as before.
  png_set_sRGB_gAMA_and_cHRM(w.png, w.info, PNG_sRGB_INTENT_ABSOLUTE);
  png_set_oFFs(w.png, w.info, 0, 0, PNG_OFFSET_PIXEL);
  std::array<png_text, 2> text{};
  text[0].compression = text[1].compression = PNG_TEXT_COMPRESSION_NONE;
  text[0].key = const_cast<char*>("oiio:ColorSpace");
  text[0].text = const_cast<char*>("sRGB");
  text[1].key = const_cast<char*>("Software");
  text[1].text = const_cast<char*>("Controller");
  png_set_text(w.png, w.info, text.data(), int(text.size()));
  // zlib level 1, not 6: half the CPU to encode, files 10–35% larger (docs/render.md).
  png_set_compression_level(w.png, 1);
  // A line drawing's rows are mostly one colour: choosing a filter for each cost more than
  // it saved (docs/render.md, Output).
  png_set_filter(w.png, PNG_FILTER_TYPE_BASE, lines ? PNG_FILTER_NONE : PNG_ALL_FILTERS);
  png_write_info(w.png, w.info);
  png_write_image(w.png, rows);
  png_write_end(w.png, nullptr);
  return true;
}

// OpenImageIO's conversion of integer samples to float (fmath.h, convert_type): the
// sample times the reciprocal of the largest, in float.
std::array<float, 256> eightBitValues() {
  std::array<float, 256> v{};
  for (int k = 0; k < 256; ++k) v[k] = float(k) * (1.0f / 255.0f);
  return v;
}

// libpng allocates a chunk it keeps whole (text, an ICC profile) at the length the chunk
// declares, before reading it: a 2 KB file declaring a 1.9 GB tEXt chunk was a 1.9 GB
// allocation (found by tests/fuzz/fuzz_png; png_set_chunk_malloc_max does not stop it in
// Debian's libpng 1.6.39). So every chunk but the pixels' (IDAT, which libpng reads piece
// by piece) must fit in what the file has left: length, type, data, CRC (PNG §5.3).
std::optional<std::string> chunkPastTheEnd(const std::string& bytes) {
  std::size_t at = 8;  // after the signature
  while (at + 8 <= bytes.size()) {
    const auto byte = [&](std::size_t i) { return std::uint32_t(std::uint8_t(bytes[at + i])); };
    const std::uint32_t length = byte(0) << 24 | byte(1) << 16 | byte(2) << 8 | byte(3);
    std::string type = bytes.substr(at + 4, 4);
    for (char& c : type)
      if (!std::isalpha(static_cast<unsigned char>(c))) c = '?';
    const std::size_t left = bytes.size() - at - 8;
    if (type != "IDAT" && std::uint64_t(length) + 4 > left)
      return fmt::format(
          "the file ends before its image does: its {} chunk declares {} bytes, "
          "and {} are left",
          type, length, left < 4 ? 0 : left - 4);
    if (type == "IEND") break;
    at += 12 + std::size_t(length);
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> encodePng(int width, int height, const std::uint8_t* srgb, bool lines,
                                     std::string& error) {
  Session session;
  std::string file;
  session.out = &file;
  WriteStruct w;
  w.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &session, onError, onWarning);
  if (w.png) w.info = png_create_info_struct(w.png);
  if (!w.png || !w.info) {
    error = "libpng could not start (out of memory)";
    return std::nullopt;
  }
  png_set_write_fn(w.png, &session, writeBytes, flushNothing);
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y)
    rows[y] = const_cast<png_bytep>(srgb + 3 * static_cast<std::size_t>(width) * y);
  if (!writeAll(w, width, height, rows.data(), lines)) {
    error = session.error;
    return std::nullopt;
  }
  return file;
}

bool isPng(const std::string& bytes) {
  return bytes.size() >= 8 &&
         png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) == 0;
}

PngRead decodePng(const std::string& name, const std::string& bytes, std::uint64_t maxPixels) {
  PngRead result;
  auto fail = [&](const std::string& why) {
    result.error = fmt::format("cannot read '{}': {}", name, why);
    return std::move(result);
  };
  if (std::optional<std::string> why = chunkPastTheEnd(bytes)) return fail(*why);
  Session session;
  session.bytes = &bytes;
  ReadStruct r;
  r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &session, onError, onWarning);
  if (r.png) r.info = png_create_info_struct(r.png);
  if (!r.png || !r.info) return fail("libpng could not start (out of memory)");
  png_set_read_fn(r.png, &session, readBytes);

  Header h;
  if (!readHeader(r, h)) return fail(session.error);
  // The budget before a pixel is decompressed: a few bytes can declare 15000×15000.
  const std::uint64_t declared = std::uint64_t(h.width) * h.height;
  if (declared > maxPixels)
    return fail(
        fmt::format("it declares {}×{} pixels, more than the budget of {} pixels "
                    "(docs/limits.md)",
                    h.width, h.height, maxPixels));
  if (h.channels == 2 || h.channels == 4) {
    result.transparent = true;
    return result;
  }

  const std::size_t samples = std::size_t(h.width) * h.channels;
  const std::size_t rowBytes = samples * (h.bitDepth == 16 ? 2 : 1);
  std::vector<png_byte> buffer(rowBytes * h.height);
  std::vector<png_bytep> rows(h.height);
  for (png_uint_32 y = 0; y < h.height; ++y) rows[y] = buffer.data() + rowBytes * y;
  if (!readRows(r, rows.data())) return fail(session.error);

  DecodedPixels d;
  d.width = int(h.width);
  d.height = int(h.height);
  d.channels = h.channels;
  d.srgb = !h.linear;
  d.values.resize(samples * h.height);
  if (h.bitDepth == 16) {
    for (std::size_t i = 0; i < d.values.size(); ++i) {
      std::uint16_t v;
      std::memcpy(&v, buffer.data() + 2 * i, 2);
      d.values[i] = float(v) * (1.0f / 65535.0f);
    }
  } else {
    static const std::array<float, 256> value = eightBitValues();
    for (std::size_t i = 0; i < d.values.size(); ++i) d.values[i] = value[buffer[i]];
  }
  result.pixels = std::move(d);
  return result;
}

}  // namespace ctl::runtime
