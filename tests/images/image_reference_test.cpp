// Reference images (tests/images/README.md): every tests/images/scenes/NAME.ctl is rendered
// by the real `ctl render` — compiler, table, runtime, image file — and compared with
// tests/images/reference/NAME.png within a tolerance. On a mismatch the frame and a diff
// image stay in the build folder and the failure says where.
// CTL_UPDATE_REFERENCES=1 rewrites the references instead (look at each one).
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <vector>

#include "runtime/image/image_io.h"

namespace fs = std::filesystem;

namespace {

// The tolerance, in 8-bit sRGB steps (what the PNG holds): at least 99% of the pixels have
// every channel within kPixelSteps of the reference, and the mean difference over every
// channel of every pixel is at most kMeanSteps. Renders on one machine are byte-identical;
// the slack is for another compiler or CPU moving the odd edge pixel.
constexpr int kPixelSteps = 3;
constexpr double kPixelShare = 0.99;
constexpr double kMeanSteps = 1.0;

struct Comparison {
  bool sameSize = false;
  double withinShare = 0;  // pixels whose channels are all within kPixelSteps
  double meanSteps = 0;
  int maxSteps = 0;
  bool ok() const { return sameSize && withinShare >= kPixelShare && meanSteps <= kMeanSteps; }
};

struct Picture {
  int width = 0, height = 0;
  std::vector<std::uint8_t> bytes;  // r, g, b per pixel, 8-bit sRGB
};

std::optional<Picture> load(const fs::path& file, std::string& error) {
  auto img = ctl::runtime::readImage(file, &error);
  if (!img) return std::nullopt;
  return Picture{img->width, img->height, ctl::runtime::toSrgb8(*img)};
}

Comparison compare(const Picture& actual, const Picture& reference) {
  Comparison c;
  c.sameSize = actual.width == reference.width && actual.height == reference.height;
  if (!c.sameSize) return c;
  const size_t pixels = size_t(actual.width) * actual.height;
  size_t within = 0;
  double sum = 0;
  for (size_t p = 0; p < pixels; ++p) {
    int worst = 0;
    for (size_t ch = 0; ch < 3; ++ch) {
      const int d = std::abs(int(actual.bytes[3 * p + ch]) - int(reference.bytes[3 * p + ch]));
      worst = std::max(worst, d);
      sum += d;
    }
    c.maxSteps = std::max(c.maxSteps, worst);
    if (worst <= kPixelSteps) ++within;
  }
  c.withinShare = pixels ? double(within) / pixels : 1.0;
  c.meanSteps = pixels ? sum / (3.0 * pixels) : 0.0;
  return c;
}

// |actual - reference| per channel, times 8, so that a step of 32 is full white.
ctl::runtime::Image diffImage(const Picture& actual, const Picture& reference) {
  ctl::runtime::Image d = ctl::runtime::makeImage(actual.width, actual.height);
  for (size_t i = 0; i < d.rgb.size(); ++i)
    d.rgb[i] = std::min(
        1.0f, 8.0f * float(std::abs(int(actual.bytes[i]) - int(reference.bytes[i]))) / 255.0f);
  return d;
}

std::vector<std::string> sceneNames() {
  std::vector<std::string> out;
  for (const auto& f : fs::directory_iterator(fs::path(CTL_IMAGES_DIR) / "scenes"))
    if (f.path().extension() == ".ctl") out.push_back(f.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

fs::path referenceOf(const std::string& name) {
  return fs::path(CTL_IMAGES_DIR) / "reference" / (name + ".png");
}

// `ctl render scenes/NAME.ctl --frames 1 -o OUT/NAME.png`, from the scenes folder.
int render(const std::string& name, const fs::path& out, std::string& output) {
  const std::string cmd =
      fmt::format("cd '{}/scenes' && '{}' render '{}.ctl' --frames 1 --threads 2 -o '{}' 2>&1",
                  CTL_IMAGES_DIR, CTL_BINARY, name, out.string());
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  size_t n;
  while (p && (n = fread(buf, 1, sizeof buf, p)) > 0) output.append(buf, n);
  const int rc = p ? pclose(p) : -1;
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

class ImageReference : public testing::TestWithParam<std::string> {};

TEST_P(ImageReference, RendersLikeTheReference) {
  const std::string& name = GetParam();
  const fs::path out = fs::path(CTL_IMAGES_OUT) / (name + ".png");
  fs::create_directories(out.parent_path());
  fs::remove(out);
  std::string output;
  ASSERT_EQ(render(name, out, output), 0) << output;

  const fs::path reference = referenceOf(name);
  if (std::getenv("CTL_UPDATE_REFERENCES")) {
    fs::copy_file(out, reference, fs::copy_options::overwrite_existing);
    GTEST_SKIP() << "updated " << reference << ": look at it before committing";
  }
  std::string error;
  const auto actual = load(out, error);
  ASSERT_TRUE(actual) << error;
  const auto want = load(reference, error);
  ASSERT_TRUE(want) << "no usable reference " << reference << " (" << error
                    << "); create it with CTL_UPDATE_REFERENCES=1 ctest -R ImageReference";

  const Comparison c = compare(*actual, *want);
  if (c.ok()) return;
  std::string where = fmt::format("the frame is {}", out.string());
  if (c.sameSize) {
    const fs::path diff = fs::path(CTL_IMAGES_OUT) / (name + ".diff.png");
    const auto written = ctl::runtime::writeImage(diff, diffImage(*actual, *want));
    where += written ? fmt::format(", the difference (× 8) {}", diff.string())
                     : fmt::format(" (the diff image could not be written: {})", written.error);
  }
  ADD_FAILURE() << fmt::format(
      "{} differs from {}: {}×{} against {}×{}; {:.2f}% of the pixels within {} steps "
      "(need {:.0f}%), mean difference {:.3f} steps (at most {}), largest {}; {}",
      name, reference.string(), actual->width, actual->height, want->width, want->height,
      100 * c.withinShare, kPixelSteps, 100 * kPixelShare, c.meanSteps, kMeanSteps, c.maxSteps,
      where);
}

INSTANTIATE_TEST_SUITE_P(Scenes, ImageReference, testing::ValuesIn(sceneNames()),
                         [](const testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

// The tolerance tells the pictures apart: no reference passes for another scene's.
TEST(ImageReferenceTolerance, EveryReferenceFailsAgainstEveryOther) {
  std::vector<std::pair<std::string, Picture>> refs;
  for (const auto& name : sceneNames()) {
    std::string error;
    auto p = load(referenceOf(name), error);
    ASSERT_TRUE(p) << error;
    refs.emplace_back(name, std::move(*p));
  }
  ASSERT_GE(refs.size(), 2u);
  for (size_t i = 0; i < refs.size(); ++i) {
    EXPECT_TRUE(compare(refs[i].second, refs[i].second).ok()) << refs[i].first;
    for (size_t j = i + 1; j < refs.size(); ++j)
      EXPECT_FALSE(compare(refs[i].second, refs[j].second).ok())
          << refs[i].first << " passes as " << refs[j].first;
  }
}

// A few stray pixels pass; a shifted edge does not.
TEST(ImageReferenceTolerance, StrayPixelsPassAMovedEdgeFails) {
  Picture a{64, 48, std::vector<std::uint8_t>(64 * 48 * 3, 100)};
  Picture b = a;
  for (int p = 0; p < 30; ++p) b.bytes[3 * size_t(p * 97)] = 200;  // 30 pixels, 1%
  EXPECT_TRUE(compare(a, b).ok());
  Picture c = a;
  for (int y = 0; y < 48; ++y)
    for (int x = 30; x < 32; ++x) c.bytes[3 * size_t(y * 64 + x) + 1] = 255;  // a 2-px stripe
  EXPECT_FALSE(compare(a, c).ok());
  Picture d{48, 64, a.bytes};
  EXPECT_FALSE(compare(a, d).ok());
}

}  // namespace
