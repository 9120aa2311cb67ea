#include "compiler/motion/stagger.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "compiler/motion/interpolation.h"

namespace ctl {

std::vector<int> staggerBoundaries(int frames, int swings) {
  std::vector<int> b;
  if (swings <= 0 || frames < swings) return b;
  b.resize(static_cast<size_t>(swings) + 1);
  for (int i = 0; i <= swings; ++i) {
    // §5.3.3 / SPEC §12: boundaries at F·sin(π/2 · i/n), from the deceleration function (3.4b)
    double real = frames * std::sin(std::numbers::pi / 2.0 * i / swings);
    b[i] = static_cast<int>(std::lround(real));
  }
  b.front() = 0;
  b.back() = frames;
  // At least one frame per swing: push forward, then pull back from the end.
  for (int i = 1; i < swings; ++i) b[i] = std::max(b[i], b[i - 1] + 1);
  for (int i = swings - 1; i >= 1; --i) b[i] = std::min(b[i], b[i + 1] - 1);
  return b;
}

StaggerPlan stagger(const Stagger& s) {
  StaggerPlan p;
  const int frames = s.endFrame - s.startFrame;
  if (s.swings <= 0) {
    p.error = fmt::format("a stagger needs at least one oscillation (got {})", s.swings);
  } else if (frames < s.swings) {
    p.error = fmt::format("a stagger of {} oscillations needs at least {} frames (got {})",
                          s.swings, s.swings, frames);
  } else if (!std::isfinite(s.amplitude)) {
    p.error = "the stagger's swing angle must be finite";
  } else if (s.decay == StaggerDecay::Exponential && !(s.ratio > 0.0 && s.ratio <= 1.0)) {
    p.error = fmt::format("the stagger's decay ratio must be in (0, 1] (got {})", s.ratio);
  }
  if (!p.ok()) return p;

  const int n = s.swings;
  p.extremes.resize(static_cast<size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) {
    double size = s.decay == StaggerDecay::Linear
                      ? s.amplitude * (1.0 - static_cast<double>(i) / n)  // §12: A(1 − i/n)
                      : (i < n ? s.amplitude * std::pow(s.ratio, i) : 0.0);
    p.extremes[i] = i % 2 == 0 ? size : -size;  // extremes alternate sides
  }
  p.extremes.back() = 0.0;  // at rest: exactly the equilibrium

  p.boundaries = staggerBoundaries(frames, n);
  p.angles.reserve(static_cast<size_t>(frames) + 1);
  int swing = 0;
  for (int k = 0; k <= frames; ++k) {
    while (swing + 1 < n && k >= p.boundaries[swing + 1]) ++swing;
    int b0 = p.boundaries[swing], b1 = p.boundaries[swing + 1];
    double t = static_cast<double>(k - b0) / (b1 - b0);
    // §5.3.3: (3.4a) over [0, π/2], more frames out of an extreme than into the next
    p.angles.push_back(value(Interp::Accelerate, p.extremes[swing], p.extremes[swing + 1], t));
  }
  return p;
}

}  // namespace ctl
