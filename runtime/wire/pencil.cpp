#include "runtime/wire/pencil.h"

#include <fmt/format.h>

#include <filesystem>

#include "runtime/image/frame_pattern.h"
#include "runtime/image/image_io.h"

namespace ctl::runtime {

std::vector<int> pencilFrames(int first, int last, int every) {
  std::vector<int> frames;
  const int step = std::max(every, 1);
  for (long long f = first; f <= last; f += step) frames.push_back(int(f));
  return frames;
}

PencilResult runPencil(const PencilRequest& req, const PencilSceneSource& source) {
  PencilResult r;
  if (!hasFrameField(req.output)) {
    r.ok = false;
    r.error =
        fmt::format("the output '{}' needs a frame number field, like pencil.####.png", req.output);
    return r;
  }
  const std::filesystem::path dir = std::filesystem::path(req.output).parent_path();
  std::error_code ec;
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);
  const std::vector<int> frames =
      req.frames.empty() ? pencilFrames(req.first, req.last, req.every) : req.frames;
  for (int frame : frames) {
    std::string error;
    const std::optional<Scene> scene = source(frame, error);
    if (!scene) {
      r.ok = false;
      r.error = fmt::format("frame {}: {}", frame, error);
      return r;
    }
    const Image image = renderWire(*scene, req.style);
    const std::string path = framePath(req.output, frame);
    if (auto w = writeImage(path, image); !w) {
      r.ok = false;
      r.error = w.error;
      return r;
    }
    r.written.push_back(path);
  }
  return r;
}

}  // namespace ctl::runtime
