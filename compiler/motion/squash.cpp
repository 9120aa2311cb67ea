#include "compiler/motion/squash.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace ctl {

SquashScale squashStretch(glm::dvec3 direction, double factor) {
  SquashScale out;
  double len = glm::length(direction);
  if (!(len > 0.0) || !std::isfinite(len)) {
    out.error = "squash and stretch needs a direction (it is zero)";
  } else if (!(factor > 0.0) || !std::isfinite(factor)) {
    out.error = fmt::format("the squash/stretch factor must be finite and > 0 (got {})", factor);
  }
  if (!out.ok()) return out;

  glm::dvec3 d = direction / len;
  glm::dmat3 along = glm::outerProduct(d, d);
  // §6.3.1 squash and stretch, volume kept: s along d, 1/√s on the plane across it.
  out.scale = factor * along + (glm::dmat3(1.0) - along) / std::sqrt(factor);
  return out;
}

StretchFactor stretchFromSpeed(double speed, const StretchSettings& settings) {
  StretchFactor out;
  if (!(speed >= 0.0) || !std::isfinite(speed)) {
    out.error = fmt::format("a speed is a finite magnitude ≥ 0 (got {})", speed);
  } else if (!(settings.gain >= 0.0) || !std::isfinite(settings.gain)) {
    out.error = fmt::format("the stretch gain must be finite and ≥ 0 (got {})", settings.gain);
  } else if (!(settings.maxStretch >= 1.0)) {
    out.error = fmt::format("the stretch limit must be ≥ 1 (got {})", settings.maxStretch);
  }
  if (!out.ok()) return out;

  double s = 1.0 + settings.gain * speed;
  out.limited = s > settings.maxStretch;
  out.factor = std::min(s, settings.maxStretch);
  return out;
}

SquashScale stretchForVelocity(glm::dvec3 velocity, const StretchSettings& settings) {
  SquashScale out;
  double speed = glm::length(velocity);
  if (!std::isfinite(speed)) {
    out.error = "the velocity must be finite";
    return out;
  }
  if (speed == 0.0) return out;  // identity
  StretchFactor f = stretchFromSpeed(speed, settings);
  if (!f.ok()) {
    out.error = f.error;
    return out;
  }
  return squashStretch(velocity, f.factor);
}

}  // namespace ctl
