// The pencil test (SPEC §9, thesis §4.3.2): a wire-frame sequence of the set and one cast
// member (or, with no cast member, the set alone as a camera sees it), for a frame range,
// optionally only every n-th frame. Only the drawn frames are written, each under its own
// frame number, so `ctl video` — which shows a missing frame's predecessor in its place
// (video.h) — plays a pencil test of every 8th frame in the right time, flickering as the
// thesis says.
//
// The scenes come from a PencilSceneSource: whoever can turn the animation table and its
// models into a runtime::Scene (scene_from_table) supplies, per frame, the scene that
// holds the set's models and only the chosen cast member, seen from the chosen camera.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "runtime/trace/scene.h"
#include "runtime/wire/wire.h"

namespace ctl::runtime {

// first, first + every, … up to last (every < 1 counts as 1).
std::vector<int> pencilFrames(int first, int last, int every);

// The scene of one frame for the pencil test, or nullopt with `error` set.
using PencilSceneSource = std::function<std::optional<Scene>(int frame, std::string& error)>;

struct PencilRequest {
  int first = 1, last = 1, every = 1;
  std::vector<int> frames;  // these frames (ascending) instead of first..last every n-th
  std::string output;       // a frame-number pattern, "out/pencil.####.png" (frame_pattern.h)
  WireSettings style;       // size and colours of each frame
};

struct PencilResult {
  bool ok = true;
  std::string error;
  std::vector<std::string> written;  // the files, in frame order
};

// Draws and writes every selected frame; stops at the first frame that fails.
PencilResult runPencil(const PencilRequest& request, const PencilSceneSource& source);

}  // namespace ctl::runtime
