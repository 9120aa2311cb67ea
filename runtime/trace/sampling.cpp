#include "runtime/trace/sampling.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "runtime/image/image_io.h"

namespace ctl::runtime {
namespace {

std::uint64_t mix(std::uint64_t z) {  // splitmix64's finaliser
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

double unitInterval(std::uint64_t h) {
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

void store(Image& image, int x, int y, const Rgb& c) {
  const std::size_t k = pixelIndex(image, x, y);
  image.rgb[k] = static_cast<float>(c.r);
  image.rgb[k + 1] = static_cast<float>(c.g);
  image.rgb[k + 2] = static_cast<float>(c.b);
}

// Calls pixel(x, y, rays) for every pixel, tile by tile in parallel; returns the rays.
template <typename PixelFn>
std::uint64_t forEachPixel(int width, int height, int tile, const PixelFn& pixel) {
  const int tilesX = (width + tile - 1) / tile, tilesY = (height + tile - 1) / tile;
  std::atomic<std::uint64_t> rays{0};
  tbb::parallel_for(tbb::blocked_range<int>(0, tilesX * tilesY),
                    [&](const tbb::blocked_range<int>& r) {
                      std::uint64_t local = 0;
                      for (int t = r.begin(); t != r.end(); ++t) {
                        const int x0 = (t % tilesX) * tile, y0 = (t / tilesX) * tile;
                        for (int y = y0; y < std::min(y0 + tile, height); ++y)
                          for (int x = x0; x < std::min(x0 + tile, width); ++x) pixel(x, y, local);
                      }
                      rays += local;
                    });
  return rays;
}

}  // namespace

double colourDistance(const Rgb& a, const Rgb& b) {
  double d = 0;
  for (int c = 0; c < 3; ++c) {
    const auto shown = [](double v) {
      return double(encodeSrgb(static_cast<float>(std::clamp(v, 0.0, 1.0))));
    };
    d += std::abs(shown(a[c]) - shown(b[c]));
  }
  return d;
}

std::vector<std::uint8_t> pixelsToRefine(const Image& first, double threshold) {
  const int w = first.width, h = first.height;
  std::vector<std::uint8_t> refine(static_cast<std::size_t>(w) * h, 0);
  const auto at = [&](int x, int y) { return Rgb(pixelAt(first, x, y)); };
  const auto mark = [&](int x0, int y0, int x1, int y1) {
    if (colourDistance(at(x0, y0), at(x1, y1)) >= threshold) {
      refine[static_cast<std::size_t>(y0) * w + x0] = 1;
      refine[static_cast<std::size_t>(y1) * w + x1] = 1;
    }
  };
  // Each pair of 4-neighbours once: with its right and its lower neighbour.
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (x + 1 < w) mark(x, y, x + 1, y);
      if (y + 1 < h) mark(x, y, x, y + 1);
    }
  // A one-pixel image has no neighbour to differ from: threshold 0 still refines it.
  if (w * h == 1 && threshold <= 0) refine[0] = 1;
  return refine;
}

Image samplePixels(const RenderSettings& rs, const SampleFunction& sample, RenderStats* stats) {
  const int width = std::max(rs.width, 1), height = std::max(rs.height, 1);
  const int n = std::max(rs.samplesPerAxis, 1);
  const int tile = std::max(rs.tileSize, 1);
  const std::uint64_t seed = mix(rs.seed);
  // The full pattern: n × n cells, each sample jittered inside its cell (n = 1: the centre).
  const auto full = [&](int x, int y, std::uint64_t& rays) {
    Rgb sum(0.0);
    const std::uint64_t px =
        mix(seed ^ ((static_cast<std::uint64_t>(y) << 32) | static_cast<unsigned>(x)));
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        double jx = 0.5, jy = 0.5;
        if (n > 1) {
          const std::uint64_t h = mix(px ^ static_cast<std::uint64_t>(j * n + i));
          jx = unitInterval(h);
          jy = unitInterval(mix(h));
        }
        sum += sample(x + (i + jx) / n, y + (j + jy) / n, rays);
      }
    }
    return sum / static_cast<double>(n * n);
  };
  Image image = makeImage(width, height);
  RenderStats st;
  if (!rs.adaptive || n == 1) {
    st.rays = forEachPixel(width, height, tile, [&](int x, int y, std::uint64_t& rays) {
      store(image, x, y, full(x, y, rays));
    });
    st.refinedPixels = n == 1 ? 0 : static_cast<std::uint64_t>(width) * height;
  } else {
    st.rays = forEachPixel(width, height, tile, [&](int x, int y, std::uint64_t& rays) {
      store(image, x, y, sample(x + 0.5, y + 0.5, rays));
    });
    const std::vector<std::uint8_t> refine = pixelsToRefine(image, rs.adaptiveThreshold);
    // Refinement writes only refined pixels and reads only the mask, never the image.
    st.rays += forEachPixel(width, height, tile, [&](int x, int y, std::uint64_t& rays) {
      if (refine[static_cast<std::size_t>(y) * width + x]) store(image, x, y, full(x, y, rays));
    });
    st.refinedPixels = static_cast<std::uint64_t>(std::count(refine.begin(), refine.end(), 1));
  }
  if (stats) *stats = st;
  return image;
}

}  // namespace ctl::runtime
