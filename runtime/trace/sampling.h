// Anti-aliasing: where in each pixel the tracer samples, and how samples make the pixel.
//
// Full supersampling: n × n stratified samples per pixel, each jittered inside its cell
// by a hash of (seed, pixel, cell) — the same pattern every run.
//
// Adaptive (RenderSettings::adaptive, `ctl render --adaptive [THRESHOLD]`), after
// POV-Ray's `+A0.3 +AM1`: a first pass shoots one ray through each pixel's centre; a
// pixel whose centre colour differs from a 4-neighbour's by at least the threshold is
// then sampled again with the full n × n pattern above (the centre ray is not reused),
// so a refined pixel has exactly the value full supersampling gives it, and threshold
// 0 refines every pixel. Which pixels are refined is decided from the whole first pass
// before any refinement starts, so neither tile order nor thread count can change it.
//
// Tiles are rendered in parallel (TBB); each pixel depends only on its own samples,
// summed in a fixed order, so the image is bit-identical whatever the thread count.
//
// Frame-to-frame reuse (frame_reuse.h): given the pixels a job carries, only those
// no longer valid are sampled; the others are copied, and what is sampled is kept.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "runtime/image/image.h"
#include "runtime/trace/frame_reuse.h"
#include "runtime/trace/tracer.h"

namespace ctl::runtime {

// What one sample reports besides its colour: the rays it cast, and the last frame
// (frame_reuse.h) it stays valid through, which it lowers when a ray meets a watched box.
struct SampleTally {
  std::uint64_t rays = 0;
  int validThrough = 0;
};

// The colour seen through image-plane point (x, y), in pixels from the top-left corner;
// adds what it did to `tally`. Called from many threads at once.
using SampleFunction = std::function<Rgb(double x, double y, SampleTally& tally)>;

// A pixel's samples at once, so that a tracer can send them through together (a packet):
// colours[k] is the colour seen through (xs[k], ys[k]), and tallies[k] gets what that
// sample did, for k < count (count <= kSampleBatch). Each sample's answer must be what
// it would be alone: the samples are summed in the same order either way.
inline constexpr int kSampleBatch = 16;
using SampleBatchFunction = std::function<void(int count, const double* xs, const double* ys,
                                               SampleTally* tallies, Rgb* colours)>;

// The picture `sample` makes under the settings' size, samples, seed, tiles and adaptive
// threshold; stats (when given) gets the rays cast and the pixels refined and reused.
// With `kept` (the pixels a job carries, see frame_reuse.h) this is frame position
// `frame`: the pixels reusablePixels() allows are copied from it, the others sampled,
// each sample starting out valid through `horizon`, and kept there in their place (a
// `kept` of another size is started afresh).
Image samplePixels(const RenderSettings& settings, const SampleFunction& sample,
                   RenderStats* stats = nullptr, ReusableFrame* kept = nullptr, int frame = 0,
                   int horizon = 0);
// The same picture, a pixel's full pattern asked of `batch` at once (in runs of
// kSampleBatch when n × n is larger), and the centres of a one-ray pass (the adaptive
// first pass, or n = 1) four pixels of a tile's row at a time.
Image samplePixels(const RenderSettings& settings, const SampleBatchFunction& batch,
                   RenderStats* stats = nullptr, ReusableFrame* kept = nullptr, int frame = 0,
                   int horizon = 0);

// How far apart two colours look: the sum over r, g, b of the absolute difference of
// their sRGB-encoded values on [0, 1] (clamped first), so 0 to 3 — POV-Ray's
// colour distance, taken on what is displayed, so an edge in the shadows counts.
double colourDistance(const Rgb& a, const Rgb& b);

// Which pixels of a first pass (one sample each) need the full pattern: 1 where the
// pixel's colour is at least `threshold` from its left, right, upper or lower
// neighbour's (both pixels of such a pair are refined). Row-major, width × height.
// Pixels `skip` marks (row-major, 1 = not wanted) are left 0 and cost nothing.
std::vector<std::uint8_t> pixelsToRefine(const Image& firstPass, double threshold,
                                         const std::vector<std::uint8_t>* skip = nullptr);

}  // namespace ctl::runtime
