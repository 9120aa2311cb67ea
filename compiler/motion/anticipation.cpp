#include "compiler/motion/anticipation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace ctl {

Series anticipation(double distance, int frames, double outFraction) {
  Series out;
  if (frames < 2) {
    out.error =
        fmt::format("an anticipation needs at least 2 frames to go out and back (got {})", frames);
  } else if (!(distance >= 0.0) || !std::isfinite(distance)) {
    out.error = fmt::format("the anticipation distance must be finite and ≥ 0 (got {})", distance);
  } else if (!(outFraction > 0.0 && outFraction < 1.0)) {
    out.error =
        fmt::format("the anticipation's wind-up share must be in (0, 1) (got {})", outFraction);
  }
  if (!out.ok()) return out;

  int m = static_cast<int>(std::lround(frames * outFraction));
  m = std::clamp(m, 1, frames - 1);
  out.values.reserve(static_cast<size_t>(frames) + 1);
  // §6.3.1: the "opposite" of the coming motion, faired out ...
  for (int k = 0; k <= m; ++k)
    out.values.push_back(value(Interp::Faired, 0.0, -distance, static_cast<double>(k) / m));
  // ... and faired back, arriving as the action begins.
  for (int k = m + 1; k <= frames; ++k)
    out.values.push_back(
        value(Interp::Faired, -distance, 0.0, static_cast<double>(k - m) / (frames - m)));
  return out;
}

AnticipationPath anticipationOffsets(glm::dvec3 motionDirection, double distance, int frames,
                                     double outFraction) {
  AnticipationPath p;
  double len = glm::length(motionDirection);
  if (!(len > 0.0) || !std::isfinite(len)) {
    p.error = "an anticipation needs the direction of the coming motion (it is zero)";
    return p;
  }
  Series s = anticipation(distance, frames, outFraction);
  if (!s.ok()) {
    p.error = s.error;
    return p;
  }
  glm::dvec3 unit = motionDirection / len;
  p.offsets.reserve(s.values.size());
  for (double v : s.values) p.offsets.push_back(v * unit);
  return p;
}

}  // namespace ctl
