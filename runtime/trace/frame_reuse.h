// Frame-to-frame reuse: in a shot where the camera, the lights and most of the cast
// stand still, most pixels of a frame are the pixels of an earlier one. A pixel traced
// in frame g can be copied into frame h when no ray cast for it in g — camera, shadow,
// mirror and refraction rays, each up to where it stopped — came near anything that
// differs between g and h: every query those rays made has the same answer in h, so the
// pixel is the same bits (the jitter depends only on the pixel and the seed).
//
// So when a job traces a pixel it also asks, of each of its rays, which of the next
// frames first moves something the ray passes (watchFor lists the boxes), and keeps,
// with the pixel, the last frame it stays valid through. A frame traces only the
// pixels that have run out and copies the rest. The pictures are exactly those that
// rendering each frame alone gives, whatever the thread count (frame_reuse_test.cpp
// checks it); only the time differs.
#pragma once

#include <cstdint>
#include <vector>

#include "runtime/image/image.h"
#include "runtime/trace/scene.h"
#include "runtime/trace/shapes.h"

namespace ctl::runtime {

// What differs between two frames' scenes: `everything` when the camera, a light, the
// background, the ambient light, the fog or a model differs, or the cast is not the
// same list of instances; otherwise the instances that moved or changed materials.
struct SceneChange {
  bool everything = false;
  std::vector<int> instances;
};
SceneChange sceneChange(const Scene& from, const Scene& to);

// A world box around every primitive of the instance, padded beyond the tracer's own
// boxes (a ray that meets any of its primitives meets this box). Non-finite (a
// degenerate transform): the whole of space.
Aabb instanceBounds(const Scene& scene, const Instance& instance);

// A box a ray of a pixel traced now must keep out of for the pixel to stay valid in
// frame `frame` (a position in the job's list of frames) and after.
struct WatchedBox {
  Aabb box;
  int frame = 0;
};

// What the pixels traced in the frame at list position `at` watch: for each instance
// that differs in a later frame, its box now (from the first frame it differs in) and its
// box in each frame it differs in, in the order of frame; `horizon` is the last frame a
// pixel that meets none of them is valid through: the last of `later` (the scenes at
// positions at + 1, at + 2, ...) before the first that changes everything.
struct Watch {
  std::vector<WatchedBox> boxes;
  int horizon = 0;
};
Watch watchFor(const Scene& now, int at, const std::vector<const Scene*>& later);

// The pixels a job carries from frame to frame: each one's picture value, its first-pass
// value (adaptive sampling) and the last frame position it is valid through.
struct ReusableFrame {
  Image image;
  Image centre;
  std::vector<int> validThrough;  // row-major
};

// Which pixels frame position `frame` copies from `kept`: 1 where the pixel is valid
// through it and, with adaptive sampling, so are its 4-neighbours (their first-pass
// colours decide whether it is refined).
std::vector<std::uint8_t> reusablePixels(const ReusableFrame& kept, int frame, bool adaptive);

}  // namespace ctl::runtime
