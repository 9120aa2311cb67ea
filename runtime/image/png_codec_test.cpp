// PNG through libpng (png_codec.h) gives the pixels OpenImageIO gave: every file below is
// decoded both ways and compared value for value, and frames written by libpng are read
// back by OpenImageIO as the frames it wrote itself.
#include "runtime/image/png_codec.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <csetjmp>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "runtime/image/codec.h"
#include "runtime/image/image_io.h"
#include "runtime/image/memory_file.h"

namespace ctl::runtime {
namespace {

// What a test file is: a colour type, a bit depth, and the colour-space chunks.
struct Kind {
  const char* name;
  int colorType;
  int bitDepth;
  bool interlaced = false;
  double gamma = 0;  // gAMA chunk when > 0 (the file's gamma, 1/2.2 for most)
  bool srgbChunk = false;
};

void appendTo(png_structp png, png_bytep data, png_size_t n) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<char*>(data), n);
}

// A width×height file of `kind`, its samples (or palette entries) a scramble of the depth's
// values, written with libpng's own API.
std::string testPng(const Kind& kind, int width, int height) {
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    ADD_FAILURE() << "libpng failed writing " << kind.name;
    return "";
  }
  png_set_write_fn(png, &out, appendTo, nullptr);
  png_set_IHDR(png, info, width, height, kind.bitDepth, kind.colorType,
               kind.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  std::vector<png_color> palette(1u << kind.bitDepth);
  if (kind.colorType == PNG_COLOR_TYPE_PALETTE) {
    for (std::size_t i = 0; i < palette.size(); ++i)
      palette[i] = {png_byte(i * 37), png_byte(255 - i * 11), png_byte(i * 101)};
    png_set_PLTE(png, info, palette.data(), int(palette.size()));
  }
  if (kind.srgbChunk) png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  if (kind.gamma > 0) png_set_gAMA(png, info, kind.gamma);
  png_write_info(png, info);
  const std::size_t rowBytes = png_get_rowbytes(png, info);
  std::vector<png_byte> image(rowBytes * height);
  for (std::size_t i = 0; i < image.size(); ++i) image[i] = png_byte((i * 131) ^ (i >> 3));
  std::vector<png_bytep> rows(height);
  for (int y = 0; y < height; ++y) rows[y] = image.data() + rowBytes * y;
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

const ImageCodec& oiio() {
  std::string error;
  const ImageCodec* codec = imageCodec(error);
  EXPECT_NE(codec, nullptr) << error;
  return *codec;
}

TEST(PngCodec, DecodesEveryKindOfFileAsOpenImageIODid) {
  const Kind kinds[] = {
      {"rgb8", PNG_COLOR_TYPE_RGB, 8},
      {"rgb16", PNG_COLOR_TYPE_RGB, 16},
      {"grey8", PNG_COLOR_TYPE_GRAY, 8},
      {"grey16", PNG_COLOR_TYPE_GRAY, 16},
      {"grey1", PNG_COLOR_TYPE_GRAY, 1},
      {"grey2", PNG_COLOR_TYPE_GRAY, 2},
      {"grey4", PNG_COLOR_TYPE_GRAY, 4},
      {"palette8", PNG_COLOR_TYPE_PALETTE, 8},
      {"palette4", PNG_COLOR_TYPE_PALETTE, 4},
      {"palette1", PNG_COLOR_TYPE_PALETTE, 1},
      {"interlaced", PNG_COLOR_TYPE_RGB, 8, true},
      {"interlaced16", PNG_COLOR_TYPE_GRAY, 16, true},
      {"srgb", PNG_COLOR_TYPE_RGB, 8, false, 0.45455, true},
      {"gamma22", PNG_COLOR_TYPE_RGB, 8, false, 0.45455},
      {"linear", PNG_COLOR_TYPE_RGB, 16, false, 1.0},
      {"nearlyLinear", PNG_COLOR_TYPE_RGB, 8, false, 0.998},
      {"srgbOnly", PNG_COLOR_TYPE_RGB, 16, false, 0, true},
  };
  for (const Kind& kind : kinds) {
    const std::string bytes = testPng(kind, 61, 37);
    ASSERT_TRUE(isPng(bytes)) << kind.name;
    const PngRead ours = decodePng(kind.name, bytes, kMaxFramePixels);
    ASSERT_TRUE(ours.pixels) << kind.name << ": " << ours.error;
    EXPECT_FALSE(ours.transparent);
    std::string error;
    const std::optional<DecodedPixels> theirs =
        oiio().decode(std::string(kind.name) + ".png", bytes, kMaxFramePixels, error);
    ASSERT_TRUE(theirs) << kind.name << ": " << error;
    EXPECT_EQ(ours.pixels->width, theirs->width) << kind.name;
    EXPECT_EQ(ours.pixels->height, theirs->height) << kind.name;
    EXPECT_EQ(ours.pixels->channels, theirs->channels) << kind.name;
    EXPECT_EQ(ours.pixels->srgb, theirs->srgb) << kind.name;
    EXPECT_EQ(ours.pixels->values, theirs->values) << kind.name;  // bit for bit
  }
}

// Grey, one sample a pixel, every value of `depth` bits once (16 × 16 or 256 × 256).
std::string rampPng(int depth) {
  const int size = depth == 8 ? 16 : 256;
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  std::vector<png_byte> row(std::size_t(size) * depth / 8);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    ADD_FAILURE() << "libpng failed writing the ramp";
    return "";
  }
  png_set_write_fn(png, &out, appendTo, nullptr);
  png_set_IHDR(png, info, size, size, depth, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const unsigned v = unsigned(y * size + x);
      if (depth == 8) {
        row[x] = png_byte(v);
      } else {
        row[2 * x] = png_byte(v >> 8);
        row[2 * x + 1] = png_byte(v);
      }
    }
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

TEST(PngCodec, EveryEightAndSixteenBitSampleIsOpenImageIOsFloat) {
  for (int depth : {8, 16}) {
    const std::string out = rampPng(depth);
    const PngRead ours = decodePng("ramp.png", out, kMaxFramePixels);
    std::string error;
    const std::optional<DecodedPixels> theirs =
        oiio().decode("ramp.png", out, kMaxFramePixels, error);
    ASSERT_TRUE(ours.pixels && theirs) << ours.error << error;
    EXPECT_EQ(ours.pixels->values, theirs->values) << depth;
    EXPECT_EQ(ours.pixels->values.back(), 1.0f);
  }
}

TEST(PngCodec, AFileWithAlphaIsLeftToOpenImageIO) {
  for (const Kind& kind : {Kind{"rgba", PNG_COLOR_TYPE_RGB_ALPHA, 8},
                           Kind{"greyAlpha", PNG_COLOR_TYPE_GRAY_ALPHA, 16}}) {
    const PngRead ours = decodePng(kind.name, testPng(kind, 9, 5), kMaxFramePixels);
    EXPECT_TRUE(ours.transparent) << kind.name;
    EXPECT_FALSE(ours.pixels);
    EXPECT_EQ(ours.error, "");
  }
}

TEST(PngCodec, ATextureWithAlphaReadsAsOpenImageIOReadIt) {
  // Two pixels, white and fully transparent, then opaque red: OpenImageIO multiplies the
  // colour by the alpha, so the first reads black (libpng alone would have given white).
  std::string file;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_byte pixels[] = {255, 255, 255, 0, 255, 0, 0, 255};
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    FAIL() << "libpng failed writing the texture";
  }
  png_set_write_fn(png, &file, appendTo, nullptr);
  png_set_IHDR(png, info, 2, 1, 8, PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_row(png, pixels);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("ctl_png_alpha_" + std::to_string(::getpid()) + ".png");
  { std::ofstream(path, std::ios::binary) << file; }
  std::string error;
  const std::optional<Image> image = readImage(path, &error, kMaxTexturePixels);
  std::filesystem::remove(path);
  ASSERT_TRUE(image) << error;
  EXPECT_EQ(pixelAt(*image, 0, 0), glm::vec3(0, 0, 0));
  EXPECT_EQ(pixelAt(*image, 1, 0), glm::vec3(1, 0, 0));
}

// The file OpenImageIO wrote for a frame before PNG went through libpng (codec_oiio.cpp's
// settings then: zlib level 1, filter "none" for line drawings).
std::string oiioPng(int width, int height, const std::vector<std::uint8_t>& srgb, bool lines) {
  MemoryFile memory;
  auto out = OIIO::ImageOutput::create("f.png", &memory);
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", "sRGB");
  spec.attribute("Software", "Controller");
  spec.attribute("DateTime", "");
  spec.attribute("png:compressionLevel", 1);
  if (lines) spec.attribute("png:filter", 8);
  EXPECT_TRUE(out && out->open("f.png", spec));
  EXPECT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, srgb.data()));
  EXPECT_TRUE(out->close());
  return memory.bytes();
}

TEST(PngCodec, FramesAreThePixelsOpenImageIOWrote) {
  Image frame = makeImage(97, 41);
  for (std::size_t i = 0; i < frame.rgb.size(); ++i)
    frame.rgb[i] = float((i * 2654435761u) % 1000) / 900.0f;  // some past 1, clamped
  const std::vector<std::uint8_t> srgb = toSrgb8(frame);
  for (bool lines : {false, true}) {
    std::string error;
    const std::optional<std::string> ours = encodePng(97, 41, srgb.data(), lines, error);
    ASSERT_TRUE(ours) << error;
    const std::string theirs = oiioPng(97, 41, srgb, lines);
    const std::optional<DecodedPixels> a = oiio().decode("ours.png", *ours, kMaxFramePixels, error);
    const std::optional<DecodedPixels> b =
        oiio().decode("theirs.png", theirs, kMaxFramePixels, error);
    ASSERT_TRUE(a && b) << error;
    EXPECT_TRUE(a->srgb);
    EXPECT_EQ(a->channels, 3);
    EXPECT_EQ(a->values, b->values) << lines;
    // And libpng reads back the bytes given.
    const PngRead back = decodePng("ours.png", *ours, kMaxFramePixels);
    ASSERT_TRUE(back.pixels) << back.error;
    for (std::size_t i = 0; i < srgb.size(); ++i)
      ASSERT_EQ(back.pixels->values[i], float(srgb[i]) * (1.0f / 255.0f)) << i;
  }
}

TEST(PngCodec, ABrokenFileSaysWhyWithItsName) {
  std::string bytes = testPng({"rgb8", PNG_COLOR_TYPE_RGB, 8}, 40, 30);
  const PngRead cut = decodePng("cut.png", bytes.substr(0, bytes.size() / 2), kMaxFramePixels);
  EXPECT_FALSE(cut.pixels);
  EXPECT_EQ(cut.error, "cannot read 'cut.png': the file ends before its image does");
  bytes[bytes.size() / 2] ^= 0x55;  // inside the compressed pixels: a CRC error
  const PngRead bad = decodePng("bad.png", bytes, kMaxFramePixels);
  EXPECT_FALSE(bad.pixels);
  EXPECT_EQ(bad.error.rfind("cannot read 'bad.png': ", 0), 0u) << bad.error;
  EXPECT_GT(bad.error.size(), std::string("cannot read 'bad.png': ").size() + 3) << bad.error;
  const PngRead header = decodePng("short.png", bytes.substr(0, 20), kMaxFramePixels);
  EXPECT_FALSE(header.pixels);
  EXPECT_EQ(header.error,
            "cannot read 'short.png': the file ends before its image does: its IHDR chunk "
            "declares 13 bytes, and 0 are left");
}

// Found by tests/fuzz/fuzz_png: a chunk libpng keeps whole (here tEXt) declaring 1.9 GB
// in a file of a hundred bytes was allocated at its declared length before a byte of it
// was read. A chunk longer than what the file has left is refused from its header.
TEST(PngCodec, AChunkLongerThanTheFileIsRefusedBeforeItIsAllocated) {
  const std::string good = testPng({"rgb8", PNG_COLOR_TYPE_RGB, 8}, 4, 3);
  const std::size_t afterHeader = 8 + 4 + 4 + 13 + 4;  // the signature, then IHDR whole
  auto withText = [&](std::uint32_t length, const std::string& data) {
    std::string chunk = {char(length >> 24), char(length >> 16), char(length >> 8), char(length)};
    chunk += "tEXt" + data + std::string(4, '\0');  // a CRC, wrong
    return good.substr(0, afterHeader) + chunk + good.substr(afterHeader);
  };
  const std::string huge = withText(0x74455874, "Key");
  const std::size_t left = huge.size() - afterHeader - 8 - 4;  // after its length and type
  const PngRead read = decodePng("huge.png", huge, kMaxFramePixels);
  EXPECT_FALSE(read.pixels);
  EXPECT_EQ(read.error,
            fmt::format("cannot read 'huge.png': the file ends before its image does: its tEXt "
                        "chunk declares 1950701684 bytes, and {} are left",
                        left));
  // One byte longer than the rest of the file is refused too; a chunk that fits is read
  // (libpng then finds its CRC wrong: an error of its own, not an allocation).
  EXPECT_FALSE(decodePng("over.png", withText(left + 1, "Key"), kMaxFramePixels).error.empty());
  const PngRead fits = decodePng("fits.png", withText(3, "Key"), kMaxFramePixels);
  EXPECT_EQ(fits.error.find("declares"), std::string::npos) << fits.error;
}

TEST(PngCodec, OnlyASignatureMakesAPng) {
  EXPECT_TRUE(isPng(std::string("\x89PNG\r\n\x1a\n", 8)));
  EXPECT_FALSE(isPng(std::string("\x89PNG\r\n\x1a", 7)));
  EXPECT_FALSE(isPng("GIF89a.."));
  EXPECT_FALSE(isPng(""));
}

}  // namespace
}  // namespace ctl::runtime
