#include "runtime/trace/frame_reuse.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ctl::runtime {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool finite(const Aabb& b) {
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(b.lo[a]) || !std::isfinite(b.hi[a])) return false;
  return true;
}

}  // namespace

Aabb instanceBounds(const Scene& scene, const Instance& instance) {
  const Aabb space{Vec3(-kInf), Vec3(kInf)};
  if (instance.model < 0 || instance.model >= static_cast<int>(scene.models.size())) return space;
  Aabb box{Vec3(kInf), Vec3(-kInf)};
  for (const Primitive& p : scene.models[static_cast<std::size_t>(instance.model)].primitives) {
    const Aabb b =
        transformBounds(instance.transform * primitiveMatrix(p), unitBounds(p.shape, p.tube));
    if (!finite(b)) return space;
    box.lo = glm::min(box.lo, b.lo);
    box.hi = glm::max(box.hi, b.hi);
  }
  if (box.lo.x > box.hi.x) return box;  // no primitives: nothing to meet
  // Ten times the tracer's padding of its own world boxes (kWorldBoxPad), so that no
  // crossing the tracer finds in double precision lies outside.
  return paddedBox(box, 10 * kWorldBoxPad);
}

SceneChange sceneChange(const Scene& from, const Scene& to) {
  SceneChange change;
  if (!(from.camera == to.camera) || from.lights != to.lights || from.background != to.background ||
      from.ambient != to.ambient || !(from.fog == to.fog) || from.models != to.models ||
      from.instances.size() != to.instances.size()) {
    change.everything = true;
    return change;
  }
  for (std::size_t i = 0; i < from.instances.size(); ++i)
    if (!(from.instances[i] == to.instances[i])) change.instances.push_back(static_cast<int>(i));
  return change;
}

Watch watchFor(const Scene& now, int at, const std::vector<const Scene*>& later) {
  Watch watch;
  watch.horizon = at;
  std::vector<std::uint8_t> seen(now.instances.size(), 0);
  for (std::size_t k = 0; k < later.size(); ++k) {
    const SceneChange change = sceneChange(now, *later[k]);
    if (change.everything) break;
    const int frame = at + 1 + static_cast<int>(k);
    for (const int i : change.instances) {
      const auto u = static_cast<std::size_t>(i);
      if (!seen[u]) {
        seen[u] = 1;
        watch.boxes.push_back({instanceBounds(now, now.instances[u]), frame});
      }
      watch.boxes.push_back({instanceBounds(*later[k], later[k]->instances[u]), frame});
    }
    watch.horizon = frame;
  }
  return watch;
}

std::vector<std::uint8_t> reusablePixels(const ReusableFrame& kept, int frame, bool adaptive) {
  const int w = kept.image.width, h = kept.image.height;
  std::vector<std::uint8_t> reuse(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
  if (kept.validThrough.size() != reuse.size()) return reuse;
  const auto valid = [&](int x, int y) {
    return kept.validThrough[static_cast<std::size_t>(y) * w + x] >= frame;
  };
  // Rows in parallel: a frame that copies most pixels spends little else.
  tbb::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < w; ++x) {
        bool ok = valid(x, y);
        if (ok && adaptive)
          ok = (x == 0 || valid(x - 1, y)) && (x + 1 == w || valid(x + 1, y)) &&
               (y == 0 || valid(x, y - 1)) && (y + 1 == h || valid(x, y + 1));
        reuse[static_cast<std::size_t>(y) * w + x] = ok;
      }
  });
  return reuse;
}

}  // namespace ctl::runtime
