#include "compiler/motion/gravity.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace ctl {
namespace {

// (3.4h) with the acceleration pointing down: s = ut − at²/2.
double heightAt(double start, double u, double a, int k) {
  double t = static_cast<double>(k);
  return start + u * t - 0.5 * a * t * t;
}

void finish(GravityPath& p) {
  size_t n = p.heights.size();
  p.endSpeed = n >= 2 ? p.heights[n - 1] - p.heights[n - 2] : p.initialSpeed;
}

}  // namespace

std::optional<double> perFrameSquared(double perSecondSquared, double fps) {
  if (!(fps > 0.0) || !std::isfinite(fps)) return std::nullopt;
  return perSecondSquared / (fps * fps);
}

std::string gravityError(const Gravity& gravity) {
  if (!(gravity.g >= 0.0) || !std::isfinite(gravity.g))
    return fmt::format("gravity must be a finite value ≥ 0 (got {})", gravity.g);
  if (!(gravity.airResistance >= 0.0 && gravity.airResistance <= 1.0))
    return fmt::format("air resistance must be between 0 and 1 (got {})", gravity.airResistance);
  if (!std::isfinite(gravity.ground))
    return fmt::format("the ground level must be finite (got {})", gravity.ground);
  return "";
}

double effectiveGravity(const Gravity& gravity) {
  if (!gravityError(gravity).empty()) return -1.0;
  return gravity.g * (1.0 - gravity.airResistance);  // §5.3.4: scaled by (1 − ar)
}

GravityPath gravityFall(double startHeight, double endHeight, int frames, double speed,
                        const Gravity& gravity) {
  GravityPath p;
  p.error = gravityError(gravity);
  if (!p.ok()) return p;
  if (frames <= 0) {
    p.error = fmt::format("a fall needs at least one frame (got {})", frames);
  } else if (!std::isfinite(startHeight) || !std::isfinite(endHeight) || !std::isfinite(speed)) {
    p.error = "a fall needs finite heights and speed";
  } else if (startHeight < gravity.ground) {
    p.error =
        fmt::format("a fall cannot start below the ground ({} < {})", startHeight, gravity.ground);
  } else if (endHeight > startHeight) {
    p.error = fmt::format("a fall cannot end above its start ({} > {}); use a throw", endHeight,
                          startHeight);
  }
  if (!p.ok()) return p;

  const double a = effectiveGravity(gravity);
  const double stop = std::max(endHeight, gravity.ground);  // whichever comes first
  p.hitGround = endHeight <= gravity.ground;
  p.initialSpeed = speed;
  p.heights.push_back(startHeight);
  if (startHeight <= stop && speed <= 0.0) {  // already there, not rising
    p.impactFrame = 0;
    finish(p);
    return p;
  }
  for (int k = 1; k <= frames; ++k) {
    double y = heightAt(startHeight, speed, a, k);
    if (y <= stop) {
      p.heights.push_back(stop);  // §5.3.4: the shorter last step, the "crash"
      p.impactFrame = k;          // residual frames are ignored
      break;
    }
    p.heights.push_back(y);
  }
  finish(p);
  return p;
}

GravityPath gravityThrow(double startHeight, double endHeight, int frames, const Gravity& gravity) {
  GravityPath p;
  p.error = gravityError(gravity);
  if (!p.ok()) return p;
  if (frames <= 0) {
    p.error = fmt::format("a throw needs at least one frame (got {})", frames);
  } else if (!std::isfinite(startHeight) || !std::isfinite(endHeight)) {
    p.error = "a throw needs finite heights";
  } else if (startHeight < gravity.ground || endHeight < gravity.ground) {
    p.error = fmt::format("a throw cannot start or end below the ground ({})", gravity.ground);
  }
  if (!p.ok()) return p;

  const double a = effectiveGravity(gravity);
  const double n = frames;
  // SPEC §12: end = start + u·n − a·n²/2, solved for u; a itself is never solved.
  p.initialSpeed = (endHeight - startHeight) / n + 0.5 * a * n;
  p.heights.reserve(static_cast<size_t>(frames) + 1);
  for (int k = 0; k < frames; ++k) p.heights.push_back(heightAt(startHeight, p.initialSpeed, a, k));
  p.heights.push_back(endHeight);  // exactly the key
  p.impactFrame = frames;
  p.hitGround = endHeight <= gravity.ground;
  finish(p);
  return p;
}

}  // namespace ctl
