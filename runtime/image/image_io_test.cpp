#include "runtime/image/image_io.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace ctl::runtime {
namespace {

namespace fs = std::filesystem;

// A fresh directory under the system temporary directory, removed afterwards.
class ImageIo : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           (std::string("ctl_image_io_") + info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::size_t filesIn(const fs::path& d) const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(d), {}));
  }

  fs::path dir_;
};

// A gradient covering [0,1], with (unless smooth) a fine pattern of values outside
// it (clamped when written).
Image gradient(int w, int h, bool smooth = false) {
  Image img = makeImage(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = pixelIndex(img, x, y);
      img.rgb[i] = static_cast<float>(x) / (w - 1);
      img.rgb[i + 1] = static_cast<float>(y) / (h - 1);
      img.rgb[i + 2] = !smooth && (x + y) % 3 == 0 ? 1.5f : 0.25f;
    }
  }
  return img;
}

TEST(Srgb, CurveRoundTripsEveryByte) {
  EXPECT_FLOAT_EQ(encodeSrgb(0.0f), 0.0f);
  EXPECT_FLOAT_EQ(encodeSrgb(1.0f), 1.0f);
  EXPECT_NEAR(encodeSrgb(0.5f), 0.7354f, 1e-4);
  EXPECT_NEAR(decodeSrgb(0.5f), 0.2140f, 1e-4);
  Image img = makeImage(256, 1);
  for (int k = 0; k < 256; ++k) img.rgb[3 * k] = decodeSrgb(k / 255.0f);
  const std::vector<std::uint8_t> bytes = toSrgb8(img);
  for (int k = 0; k < 256; ++k) EXPECT_EQ(bytes[3 * k], k);
}

TEST(Srgb, EveryByteIsTheCurvesWhateverTheValuesCollideIn) {
  // toSrgb8 looks most bytes up in a table of runs of floats (srgb_byte.h): many distinct
  // values, repeated, out of range and NaN, must each give what the curve and the
  // rounding give.
  Image img = makeImage(300, 100);
  for (std::size_t i = 0; i < img.rgb.size(); ++i)
    img.rgb[i] = i % 97 == 0   ? std::nanf("")
                 : i % 89 == 0 ? -0.5f
                 : i % 83 == 0 ? 2.0f
                               : float((i * 7919) % 50000) / 49999.0f;
  const std::vector<std::uint8_t> bytes = toSrgb8(img);
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    const float v = std::isnan(img.rgb[i]) ? 0.0f : img.rgb[i];
    ASSERT_EQ(bytes[i], std::uint8_t(std::lround(encodeSrgb(v) * 255.0f))) << i << " " << v;
  }
}

TEST_F(ImageIo, LineDrawingsAreTheSamePixelsUnfiltered) {
  Image img = makeImage(64, 48);
  for (int x = 0; x < 64; ++x) img.rgb[3 * (20 * 64 + x)] = 0.8f;  // a red line on black
  const fs::path shaded = dir_ / "shaded.png", lines = dir_ / "lines.png";
  ASSERT_TRUE(writeImage(shaded, img).ok);
  ASSERT_TRUE(writeImage(lines, img, Picture::lines).ok);
  const std::optional<Image> a = readImage(shaded), b = readImage(lines);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(toSrgb8(*a), toSrgb8(*b));
  EXPECT_EQ(toSrgb8(*b), toSrgb8(img));
}

TEST_F(ImageIo, PngReadsBackEqual) {
  const Image frame = gradient(64, 48);
  const fs::path file = dir_ / "frame_0001.png";
  const ImageIoResult written = writeImage(file, frame);
  ASSERT_TRUE(written.ok) << written.error;
  EXPECT_EQ(filesIn(dir_), 1u);  // no temporary left behind
  std::string error;
  const std::optional<Image> back = readImage(file, &error);
  ASSERT_TRUE(back.has_value()) << error;
  EXPECT_EQ(back->width, 64);
  EXPECT_EQ(back->height, 48);
  // Exactly the bytes that were meant to be written...
  EXPECT_EQ(toSrgb8(*back), toSrgb8(frame));
  // ...which are the frame to within 8-bit sRGB quantisation.
  for (std::size_t i = 0; i < frame.rgb.size(); ++i)
    EXPECT_NEAR(back->rgb[i], std::clamp(frame.rgb[i], 0.0f, 1.0f), 0.01f);
}

TEST_F(ImageIo, ExrIsLinearHalfFloat) {
  const Image img = gradient(17, 9);
  const fs::path file = dir_ / "frame.exr";
  ASSERT_TRUE(writeImage(file, img).ok);
  const std::optional<Image> back = readImage(file);
  ASSERT_TRUE(back.has_value());
  for (std::size_t i = 0; i < img.rgb.size(); ++i)
    EXPECT_NEAR(back->rgb[i], img.rgb[i], 1e-3f * std::max(1.0f, img.rgb[i]));  // not clamped
}

TEST_F(ImageIo, TiffAndJpegByExtension) {
  for (const char* name : {"a.tif", "b.TIFF", "c.jpg", "d.jpeg"}) {
    const fs::path file = dir_ / name;
    const bool lossy = file.extension() == ".jpg" || file.extension() == ".jpeg";
    const Image img = gradient(32, 16, lossy);
    const ImageIoResult result = writeImage(file, img);
    ASSERT_TRUE(result.ok) << name << ": " << result.error;
    const std::optional<Image> back = readImage(file);
    ASSERT_TRUE(back.has_value()) << name;
    const std::vector<std::uint8_t> want = toSrgb8(img), got = toSrgb8(*back);
    int worst = 0;
    double total = 0;
    for (std::size_t i = 0; i < want.size(); ++i) {
      const int e = std::abs(want[i] - got[i]);
      worst = std::max(worst, e);
      total += e;
    }
    if (lossy)
      EXPECT_LT(total / want.size(), 5) << name;
    else
      EXPECT_EQ(worst, 0) << name;
  }
  EXPECT_EQ(filesIn(dir_), 4u);
}

TEST_F(ImageIo, FailedWriteReportsAndLeavesNoFile) {
  // The "directory" is a regular file, so nothing can be created in it (even as root).
  const fs::path notADir = dir_ / "plain_file";
  std::ofstream(notADir) << "x";
  const fs::path target = notADir / "frame.png";
  const ImageIoResult result = writeImage(target, gradient(8, 8));
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.error.find("frame.png"), std::string::npos) << result.error;
  EXPECT_GT(result.error.size(), target.string().size() + 10) << result.error;
  EXPECT_FALSE(fs::exists(target));
  EXPECT_EQ(filesIn(dir_), 1u);  // only plain_file

  const fs::path missing = dir_ / "no" / "such" / "dir" / "frame.exr";
  EXPECT_FALSE(writeImage(missing, gradient(8, 8)).ok);
  EXPECT_FALSE(fs::exists(dir_ / "no"));
}

TEST_F(ImageIo, FailedWriteKeepsTheOldFile) {
  const fs::path file = dir_ / "keep.png";
  ASSERT_TRUE(writeImage(file, gradient(8, 8)).ok);
  const auto before = fs::file_size(file);
  Image broken = gradient(8, 8);
  broken.rgb.pop_back();  // inconsistent size
  const ImageIoResult result = writeImage(file, broken);
  EXPECT_FALSE(result.ok);
  EXPECT_FALSE(result.error.empty());
  EXPECT_EQ(fs::file_size(file), before);
  EXPECT_TRUE(readImage(file).has_value());
  EXPECT_EQ(filesIn(dir_), 1u);
}

TEST_F(ImageIo, UnknownExtensionIsRefused) {
  const ImageIoResult result = writeImage(dir_ / "frame.xyz", gradient(4, 4));
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.error.find("extension"), std::string::npos) << result.error;
  EXPECT_EQ(filesIn(dir_), 0u);
}

TEST_F(ImageIo, ReadingAMissingFileSaysWhy) {
  std::string error;
  EXPECT_FALSE(readImage(dir_ / "absent.png", &error).has_value());
  EXPECT_NE(error.find("absent.png"), std::string::npos) << error;
}

// Issue 17: TIFF frames differed between runs, because the TIFF writer stamps the time of
// writing (the DateTime tag). docs/render.md promises byte-identical frames.
TEST_F(ImageIo, TiffFilesCarryNoTimeStamp) {
  std::string error;
  const std::optional<std::string> bytes = encodeImage("f.tif", gradient(8, 8), error);
  ASSERT_TRUE(bytes) << error;
  ASSERT_TRUE(writeImage(dir_ / "f.tif", gradient(8, 8)));
  auto in = OIIO::ImageInput::open((dir_ / "f.tif").string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().find_attribute("DateTime"), nullptr)
      << in->spec().get_string_attribute("DateTime");
  in->close();
  std::ifstream file(dir_ / "f.tif", std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(file), {}), *bytes);
}

TEST_F(ImageIo, EveryFormatEncodesTheSameBytesTwice) {
  for (const char* name : {"f.png", "f.tif", "f.jpg", "f.exr"}) {
    std::string error;
    const auto a = encodeImage(name, gradient(16, 8), error);
    const auto b = encodeImage(name, gradient(16, 8), error);
    ASSERT_TRUE(a && b) << error;
    EXPECT_EQ(*a, *b) << name;
  }
}

TEST_F(ImageIo, ATextureThatIsNotAFileIsRefusedWithoutHanging) {
  std::string error;
  EXPECT_FALSE(readImage(dir_, &error));
  EXPECT_EQ(error, "cannot read '" + dir_.string() + "': it is a directory, not a file");
  EXPECT_FALSE(readImage("/dev/zero", &error));
  EXPECT_EQ(error, "cannot read '/dev/zero': it is a character device, not a file");
  const fs::path fifo = dir_ / "texture.png";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  EXPECT_FALSE(readImage(fifo, &error));
  EXPECT_EQ(error, "cannot read '" + fifo.string() + "': it is a FIFO, not a file");
}

// A PNG declaring `width`×`height` pixels with the start of a zlib stream as its image
// data: 69 bytes, like the file in issue 17.
std::string pngHeaderOnly(std::uint32_t width, std::uint32_t height) {
  auto be32 = [](std::string& s, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) s += char((v >> shift) & 0xff);
  };
  auto crc32 = [](const std::string& bytes) {  // PNG's CRC (ISO 3309), bit by bit
    std::uint32_t c = 0xffffffffu;
    for (unsigned char b : bytes) {
      c ^= b;
      for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return c ^ 0xffffffffu;
  };
  auto chunk = [&](std::string& out, const std::string& type, const std::string& data) {
    be32(out, std::uint32_t(data.size()));
    out += type + data;
    be32(out, crc32(type + data));
  };
  std::string png = "\x89PNG\r\n\x1a\n";
  std::string ihdr;
  be32(ihdr, width);
  be32(ihdr, height);
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8-bit RGB, deflate, no interlace
  chunk(png, "IHDR", ihdr);
  chunk(png, "IDAT", std::string("\x78\x9c\xed\xc1\x01\x0d\x00\x00\x00\xc2\xa0\xf7", 12));
  chunk(png, "IEND", "");
  return png;
}

// Issue 17: a file of a few dozen bytes declaring 15000×15000 pixels was decoded as a
// texture (2.7 GB of floats allocated). The header is read first and the size refused.
TEST_F(ImageIo, ADecompressionBombIsRefusedFromItsHeader) {
  const fs::path bomb = dir_ / "bomb.png";
  { std::ofstream(bomb, std::ios::binary) << pngHeaderOnly(15000, 15000); }
  ASSERT_EQ(fs::file_size(bomb), 69u);
  std::string error;
  EXPECT_FALSE(readImage(bomb, &error, kMaxTexturePixels));
  EXPECT_EQ(error, "cannot read '" + bomb.string() +
                       "': it declares 15000×15000 pixels, more than the budget of 16777216 "
                       "pixels (docs/limits.md)");
}

// The budget at the limit and one past it.
TEST_F(ImageIo, AnImageAtItsPixelBudgetIsReadAndOnePastItIsNot) {
  const fs::path file = dir_ / "small.png";
  ASSERT_TRUE(writeImage(file, gradient(4, 4)));
  std::string error;
  EXPECT_TRUE(readImage(file, &error, 16)) << error;
  EXPECT_FALSE(readImage(file, &error, 15));
  EXPECT_NE(error.find("it declares 4×4 pixels, more than the budget of 15 pixels"),
            std::string::npos)
      << error;
  EXPECT_EQ(kMaxTexturePixels, 4096u * 4096u);  // docs/limits.md
}

TEST(ImageIoData, ReadsTheTestTexture) {
  const std::optional<Image> tex =
      readImage(std::string(CTL_TEST_DATA) + "/images/texture_red_blue.png");
  ASSERT_TRUE(tex.has_value());
  EXPECT_EQ(tex->width, 16);
  EXPECT_EQ(tex->height, 8);
  EXPECT_EQ(pixelAt(*tex, 0, 0), glm::vec3(1, 0, 0));
  EXPECT_EQ(pixelAt(*tex, 15, 7), glm::vec3(0, 0, 1));
}

}  // namespace
}  // namespace ctl::runtime
