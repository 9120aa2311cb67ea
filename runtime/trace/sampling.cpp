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

// Calls run(x0, x1, y, rays) for runs of up to `length` consecutive pixels of a tile's
// row, x0 <= x < x1, tile by tile in parallel; returns the rays.
template <typename RunFn>
std::uint64_t forEachRun(int width, int height, int tile, int length, const RunFn& run) {
  const int tilesX = (width + tile - 1) / tile, tilesY = (height + tile - 1) / tile;
  std::atomic<std::uint64_t> rays{0};
  tbb::parallel_for(tbb::blocked_range<int>(0, tilesX * tilesY),
                    [&](const tbb::blocked_range<int>& r) {
                      std::uint64_t local = 0;
                      for (int t = r.begin(); t != r.end(); ++t) {
                        const int x0 = (t % tilesX) * tile, y0 = (t / tilesX) * tile;
                        const int x1 = std::min(x0 + tile, width);
                        for (int y = y0; y < std::min(y0 + tile, height); ++y)
                          for (int x = x0; x < x1; x += length)
                            run(x, std::min(x + length, x1), y, local);
                      }
                      rays += local;
                    });
  return rays;
}

// Calls pixel(x, y, rays) for every pixel, tile by tile in parallel; returns the rays.
template <typename PixelFn>
std::uint64_t forEachPixel(int width, int height, int tile, const PixelFn& pixel) {
  return forEachRun(width, height, tile, 1,
                    [&](int x, int, int y, std::uint64_t& rays) { pixel(x, y, rays); });
}

// Pixels whose centres a one-ray pass asks of the batch function together.
constexpr int kCentreRun = 4;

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

std::vector<std::uint8_t> pixelsToRefine(const Image& first, double threshold,
                                         const std::vector<std::uint8_t>* skip) {
  const int w = first.width, h = first.height;
  const std::size_t pixels = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  std::vector<std::uint8_t> refine(pixels, 0);
  const auto at = [&](int x, int y) { return static_cast<std::size_t>(y) * w + x; };
  const auto wanted = [&](int x, int y) { return !skip || !(*skip)[at(x, y)]; };
  // Each pixel's displayed channels, computed once (colourDistance's terms: the pow in
  // the sRGB encoding was most of a reused frame's time), for the pixels decided and
  // their neighbours.
  std::vector<double> shown(pixels * 3);
  tbb::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < w; ++x) {
        if (!(wanted(x, y) || (x > 0 && wanted(x - 1, y)) || (x + 1 < w && wanted(x + 1, y)) ||
              (y > 0 && wanted(x, y - 1)) || (y + 1 < h && wanted(x, y + 1))))
          continue;
        const glm::vec3 v = pixelAt(first, x, y);
        for (int c = 0; c < 3; ++c)
          shown[at(x, y) * 3 + c] =
              double(encodeSrgb(static_cast<float>(std::clamp(double(v[c]), 0.0, 1.0))));
      }
  });
  // A pixel is refined when it is at least `threshold` from a 4-neighbour (so both of
  // such a pair are): decided pixel by pixel, rows in parallel, each written once.
  const auto differs = [&](std::size_t p, std::size_t q) {
    double d = 0;
    for (int c = 0; c < 3; ++c) d += std::abs(shown[p * 3 + c] - shown[q * 3 + c]);
    return d >= threshold;
  };
  tbb::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < w; ++x) {
        if (!wanted(x, y)) continue;
        const std::size_t p = at(x, y);
        refine[p] = (x > 0 && differs(p, at(x - 1, y))) ||
                    (x + 1 < w && differs(p, at(x + 1, y))) ||
                    (y > 0 && differs(p, at(x, y - 1))) || (y + 1 < h && differs(p, at(x, y + 1)));
      }
  });
  // A one-pixel image has no neighbour to differ from: threshold 0 still refines it.
  if (pixels == 1 && threshold <= 0 && wanted(0, 0)) refine[0] = 1;
  return refine;
}

Image samplePixels(const RenderSettings& rs, const SampleFunction& sample, RenderStats* stats,
                   ReusableFrame* kept, int frame, int horizon) {
  return samplePixels(
      rs,
      [&](int count, const double* xs, const double* ys, SampleTally* tallies, Rgb* colours) {
        for (int k = 0; k < count; ++k) colours[k] = sample(xs[k], ys[k], tallies[k]);
      },
      stats, kept, frame, horizon);
}

Image samplePixels(const RenderSettings& rs, const SampleBatchFunction& batch, RenderStats* stats,
                   ReusableFrame* kept, int frame, int horizon) {
  const int width = std::max(rs.width, 1), height = std::max(rs.height, 1);
  const int n = std::max(rs.samplesPerAxis, 1);
  const int tile = std::max(rs.tileSize, 1);
  const std::uint64_t seed = mix(rs.seed);
  const bool adaptive = rs.adaptive && n > 1;
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  const auto at = [&](int x, int y) { return static_cast<std::size_t>(y) * width + x; };
  // Without pixels carried from earlier frames, the picture and the first pass are
  // local; with them, sampled pixels replace theirs in place.
  ReusableFrame local;
  ReusableFrame& out = kept ? *kept : local;
  std::vector<std::uint8_t> reuse;  // the pixels copied (none: every pixel is sampled)
  if (kept && kept->image.width == width && kept->image.height == height &&
      kept->validThrough.size() == pixels &&
      (!adaptive || (kept->centre.width == width && kept->centre.height == height))) {
    reuse = reusablePixels(*kept, frame, adaptive);
  } else {
    out.image = makeImage(width, height);
    out.centre = adaptive ? makeImage(width, height) : Image{};
    out.validThrough.assign(kept ? pixels : 0, 0);
  }
  const auto reused = [&](int x, int y) { return !reuse.empty() && reuse[at(x, y)]; };
  // A sampled pixel's validity: the least of its samples' (each written by the one
  // thread sampling that pixel).
  const bool keep = kept != nullptr;
  // The full pattern: n × n cells, each sample jittered inside its cell (n = 1: the centre),
  // asked in runs of kSampleBatch and summed in the cells' order.
  const auto full = [&](int x, int y, std::uint64_t& rays, int& valid) {
    Rgb sum(0.0);
    const std::uint64_t px =
        mix(seed ^ ((static_cast<std::uint64_t>(y) << 32) | static_cast<unsigned>(x)));
    double xs[kSampleBatch], ys[kSampleBatch];
    SampleTally tallies[kSampleBatch];
    Rgb colours[kSampleBatch];
    int count = 0;
    const auto flush = [&] {
      batch(count, xs, ys, tallies, colours);
      for (int k = 0; k < count; ++k) {
        sum += colours[k];
        rays += tallies[k].rays;
        valid = std::min(valid, tallies[k].validThrough);
      }
      count = 0;
    };
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        double jx = 0.5, jy = 0.5;
        if (n > 1) {
          const std::uint64_t h = mix(px ^ static_cast<std::uint64_t>(j * n + i));
          jx = unitInterval(h);
          jy = unitInterval(mix(h));
        }
        xs[count] = x + (i + jx) / n;
        ys[count] = y + (j + jy) / n;
        tallies[count] = SampleTally{0, horizon};
        if (++count == kSampleBatch) flush();
      }
    }
    if (count > 0) flush();
    return sum / static_cast<double>(n * n);
  };
  const auto noteValid = [&](int x, int y, int valid) {
    if (keep) out.validThrough[at(x, y)] = valid;
  };
  RenderStats st;
  const std::uint64_t reusedCount =
      static_cast<std::uint64_t>(std::count(reuse.begin(), reuse.end(), 1));
  // One ray through the centre of each pixel of the run [x0, x1) of row y not reused,
  // the centres asked together; each colour stored in `image` (`asFull`: as full() makes
  // a one-sample pixel, summed from +0, which turns a -0 channel into +0), each validity
  // noted.
  const auto centres = [&](Image& image, int x0, int x1, int y, std::uint64_t& rays, bool asFull) {
    double xs[kCentreRun], ys[kCentreRun];
    SampleTally tallies[kCentreRun];
    Rgb colours[kCentreRun];
    int at[kCentreRun];
    int count = 0;
    for (int x = x0; x < x1; ++x) {
      if (reused(x, y)) continue;
      xs[count] = x + 0.5;
      ys[count] = y + 0.5;
      tallies[count] = SampleTally{0, horizon};
      at[count++] = x;
    }
    if (count == 0) return;
    batch(count, xs, ys, tallies, colours);
    for (int k = 0; k < count; ++k) {
      rays += tallies[k].rays;
      store(image, at[k], y, asFull ? Rgb(0.0) + colours[k] : colours[k]);
      noteValid(at[k], y, std::min(horizon, tallies[k].validThrough));
    }
  };
  if (!adaptive && n == 1) {
    st.rays = forEachRun(width, height, tile, kCentreRun,
                         [&](int x0, int x1, int y, std::uint64_t& rays) {
                           centres(out.image, x0, x1, y, rays, true);
                         });
    st.refinedPixels = 0;
  } else if (!adaptive) {
    st.rays = forEachPixel(width, height, tile, [&](int x, int y, std::uint64_t& rays) {
      if (reused(x, y)) return;
      int valid = horizon;
      store(out.image, x, y, full(x, y, rays, valid));
      noteValid(x, y, valid);
    });
    st.refinedPixels = pixels - reusedCount;
  } else {
    // A reused pixel's first-pass colour stays the one kept: its neighbours that are
    // sampled again decide their refinement on it.
    st.rays = forEachRun(width, height, tile, kCentreRun,
                         [&](int x0, int x1, int y, std::uint64_t& rays) {
                           centres(out.centre, x0, x1, y, rays, false);
                         });
    // Decided only for the pixels sampled again: a reused pixel keeps its value.
    const std::vector<std::uint8_t> refine =
        pixelsToRefine(out.centre, rs.adaptiveThreshold, reuse.empty() ? nullptr : &reuse);
    // Refinement writes only the picture and the validity, and reads only the first pass
    // and the mask.
    st.rays += forEachPixel(width, height, tile, [&](int x, int y, std::uint64_t& rays) {
      if (reused(x, y)) return;
      if (!refine[at(x, y)]) {
        store(out.image, x, y, Rgb(pixelAt(out.centre, x, y)));
        return;
      }
      int valid = keep ? out.validThrough[at(x, y)] : horizon;
      store(out.image, x, y, full(x, y, rays, valid));
      noteValid(x, y, valid);
    });
    st.refinedPixels = static_cast<std::uint64_t>(std::count(refine.begin(), refine.end(), 1));
  }
  st.reusedPixels = reusedCount;
  if (stats) *stats = st;
  return kept ? kept->image : std::move(local.image);
}

}  // namespace ctl::runtime
