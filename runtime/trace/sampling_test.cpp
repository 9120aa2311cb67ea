#include "runtime/trace/sampling.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstring>

#include "runtime/trace/csg.h"

namespace ctl::runtime {
namespace {

bool sameBytes(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height && a.rgb.size() == b.rgb.size() &&
         std::memcmp(a.rgb.data(), b.rgb.data(), a.rgb.size() * sizeof(float)) == 0;
}

RenderSettings settings(int width, int height, int n, bool adaptive, double threshold = 0.3) {
  RenderSettings r;
  r.width = width;
  r.height = height;
  r.samplesPerAxis = n;
  r.adaptive = adaptive;
  r.adaptiveThreshold = threshold;
  r.tileSize = 8;
  return r;
}

// Black left of x = 10.3, white right of it: one ray per call.
Rgb step(double x, double, SampleTally& tally) {
  ++tally.rays;
  return Rgb(x < 10.3 ? 0.0 : 1.0);
}

Image uniform(int w, int h, float v) {
  Image img = makeImage(w, h);
  std::fill(img.rgb.begin(), img.rgb.end(), v);
  return img;
}

// ---------------------------------------------------------------- the decision

TEST(Sampling, ColourDistanceIsTheSumOfEncodedChannelDifferences) {
  EXPECT_NEAR(colourDistance(Rgb(0.0), Rgb(1.0)), 3.0, 1e-6);
  EXPECT_NEAR(colourDistance(Rgb(1.0, 0, 0), Rgb(0, 0, 0)), 1.0, 1e-6);
  EXPECT_DOUBLE_EQ(colourDistance(Rgb(2.0), Rgb(7.0)), 0.0);  // both shown white
  // Encoded, not linear: 0.01 against 0.02 linear is 0.0999 against 0.1517 shown.
  EXPECT_NEAR(colourDistance(Rgb(0.01, 0, 0), Rgb(0.02, 0, 0)), 0.0519, 0.0005);
}

TEST(Sampling, TheRefinementIsColourDistanceBetweenNeighbours) {
  // Noise in every channel, some of it out of [0, 1]: each pixel refined exactly when
  // colourDistance to a 4-neighbour reaches the threshold; skipped pixels are left 0.
  Image img = makeImage(23, 17);
  std::uint64_t z = 7;
  for (float& v : img.rgb) {
    z = z * 6364136223846793005ull + 1442695040888963407ull;
    v = static_cast<float>(static_cast<double>(z >> 11) * 0x1.0p-53 * 1.4 - 0.2);
  }
  std::vector<std::uint8_t> skip(23 * 17, 0);
  for (std::size_t p = 0; p < skip.size(); p += 3) skip[p] = 1;
  for (const double threshold : {0.0, 0.1, 0.3, 0.9}) {
    const auto all = pixelsToRefine(img, threshold);
    const auto some = pixelsToRefine(img, threshold, &skip);
    for (int y = 0; y < 17; ++y)
      for (int x = 0; x < 23; ++x) {
        bool expected = false;
        const Rgb c(pixelAt(img, x, y));
        for (const auto& [dx, dy] : {std::pair{-1, 0}, {1, 0}, {0, -1}, {0, 1}}) {
          const int nx = x + dx, ny = y + dy;
          if (nx >= 0 && nx < 23 && ny >= 0 && ny < 17)
            expected = expected || colourDistance(c, Rgb(pixelAt(img, nx, ny))) >= threshold;
        }
        const std::size_t p = static_cast<std::size_t>(y) * 23 + x;
        EXPECT_EQ(all[p], expected) << x << "," << y << " at " << threshold;
        EXPECT_EQ(some[p], skip[p] ? 0 : expected) << x << "," << y << " at " << threshold;
      }
  }
}

TEST(Sampling, AFlatImageRefinesNothingAndThresholdZeroEverything) {
  const Image flat = uniform(7, 5, 0.4f);
  const auto none = pixelsToRefine(flat, 0.3);
  EXPECT_EQ(std::count(none.begin(), none.end(), 1), 0);
  const auto all = pixelsToRefine(flat, 0.0);
  EXPECT_EQ(std::count(all.begin(), all.end(), 1), 35);
}

TEST(Sampling, BothSidesOfAnEdgeAreRefinedAndNothingElse) {
  Image img = uniform(6, 4, 0.0f);
  for (int y = 0; y < 4; ++y)
    for (int x = 3; x < 6; ++x) {
      const std::size_t k = pixelIndex(img, x, y);
      img.rgb[k] = img.rgb[k + 1] = img.rgb[k + 2] = 1.0f;
    }
  const auto refine = pixelsToRefine(img, 0.3);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 6; ++x)
      EXPECT_EQ(refine[std::size_t(y) * 6 + x], (x == 2 || x == 3) ? 1 : 0) << x << "," << y;
  // A difference below the threshold is no edge.
  const auto high = pixelsToRefine(img, 3.01);
  EXPECT_EQ(std::count(high.begin(), high.end(), 1), 0);
}

// ---------------------------------------------------------------- the samples

TEST(Sampling, RefinedPixelsHaveTheFullPatternsValueAndTheRestTheCentres) {
  const int n = 3;
  RenderStats fullStats, adaptiveStats, centreStats;
  const Image full = samplePixels(settings(20, 4, n, false), step, &fullStats);
  const Image adaptive = samplePixels(settings(20, 4, n, true), step, &adaptiveStats);
  const Image centre = samplePixels(settings(20, 4, 1, false), step, &centreStats);
  EXPECT_EQ(fullStats.rays, 20u * 4 * n * n);
  EXPECT_EQ(centreStats.rays, 20u * 4);
  // Pixel 10 holds the edge; its centre (10.5) is white, pixel 9's (9.5) black: so
  // columns 9 and 10 are refined.
  EXPECT_EQ(adaptiveStats.refinedPixels, 2u * 4);
  EXPECT_EQ(adaptiveStats.rays, 20u * 4 + 2u * 4 * n * n);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 20; ++x) {
      const Image& expected = (x == 9 || x == 10) ? full : centre;
      EXPECT_EQ(pixelAt(adaptive, x, y), pixelAt(expected, x, y)) << x << "," << y;
    }
  // The edge pixel is a true mix: about 0.7 of it is white.
  EXPECT_NEAR(pixelAt(adaptive, 10, 0).r, 0.7, 0.2);
  EXPECT_EQ(pixelAt(adaptive, 9, 0).r, 0.0f);
}

TEST(Sampling, OneSamplePerPixelIgnoresAdaptive) {
  RenderStats stats;
  const Image a = samplePixels(settings(20, 4, 1, true), step, &stats);
  EXPECT_TRUE(sameBytes(a, samplePixels(settings(20, 4, 1, false), step)));
  EXPECT_EQ(stats.rays, 80u);
  EXPECT_EQ(stats.refinedPixels, 0u);
}

// ---------------------------------------------------------------- with the tracer

Scene sphereScene(bool withSphere) {
  Scene s;
  s.camera.position = {0, 0, -5};
  s.camera.lensAngle = 40;
  s.background = {0, 0, 1};
  s.ambient = Rgb(0.1);
  Light l;
  l.type = LightType::Point;
  l.origin = {0, 0, -10};
  s.lights.push_back(l);
  if (withSphere) {
    Model model;
    Primitive p;
    p.shape = Shape::Sphere;
    p.centre = tableVec(Vec3(0.3, 0.1, 0));
    p.scale = tableVec(Vec3(1.0));
    model.primitives.push_back(p);
    Solid solid;
    csgLeaf(solid.tree, 0);
    solid.material.name = "red";
    solid.material.colour = tableVec(Rgb(0.9, 0.1, 0.1));
    model.solids.push_back(std::move(solid));
    s.models.push_back(std::move(model));
    s.instances.push_back(Instance{0, Mat4(1.0), {}});
  }
  return s;
}

TEST(Sampling, AFlatImageCostsOneRayAPixel) {
  const Tracer tracer(sphereScene(false));
  RenderStats stats;
  tracer.render(settings(64, 48, 2, true), &stats);
  EXPECT_EQ(stats.rays, 64u * 48);
  EXPECT_EQ(stats.refinedPixels, 0u);
}

TEST(Sampling, AnEdgeIsRefinedAndOnlyNearIt) {
  const Tracer tracer(sphereScene(true));
  RenderStats adaptiveStats, fullStats;
  const Image adaptive = tracer.render(settings(64, 48, 2, true), &adaptiveStats);
  const Image full = tracer.render(settings(64, 48, 2, false), &fullStats);
  const Image centre = tracer.render(settings(64, 48, 1, false));
  // The sphere's outline is refined (its inside shades smoothly, the background is flat).
  EXPECT_GT(adaptiveStats.refinedPixels, 40u);
  EXPECT_LT(adaptiveStats.refinedPixels, 64u * 48 / 4);
  EXPECT_LT(adaptiveStats.rays, fullStats.rays / 2);
  int refined = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      const bool asFull = pixelAt(adaptive, x, y) == pixelAt(full, x, y);
      const bool asCentre = pixelAt(adaptive, x, y) == pixelAt(centre, x, y);
      EXPECT_TRUE(asFull || asCentre) << x << "," << y;
      refined += asFull && !asCentre;
    }
  EXPECT_GT(refined, 40);
}

TEST(Sampling, ThresholdZeroIsFullSupersamplingByteForByte) {
  const Tracer tracer(sphereScene(true));
  RenderStats stats;
  const Image zero = tracer.render(settings(64, 48, 2, true, 0.0), &stats);
  EXPECT_TRUE(sameBytes(zero, tracer.render(settings(64, 48, 2, false))));
  EXPECT_EQ(stats.refinedPixels, 64u * 48);
}

TEST(Sampling, AdaptiveIsTheSameWhateverTheThreadCount) {
  const Tracer tracer(sphereScene(true));
  RenderSettings r = settings(64, 48, 3, true, 0.1);
  r.tileSize = 5;
  Image one, two;
  RenderStats s1, s2;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = tracer.render(r, &s1);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = tracer.render(r, &s2);
  }
  EXPECT_TRUE(sameBytes(one, two));
  EXPECT_EQ(s1.rays, s2.rays);
  EXPECT_EQ(s1.refinedPixels, s2.refinedPixels);
}

}  // namespace
}  // namespace ctl::runtime
