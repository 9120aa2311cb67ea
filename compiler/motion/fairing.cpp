#include "compiler/motion/fairing.h"

#include <cmath>
#include <numbers>

namespace ctl {

double fairingVirtualFrames(const FairingShape& s) {
  // §3.4.2 (3.4f): each fairing frame counts 2/π of a steady frame.
  return s.frames() - (1.0 - 2.0 / std::numbers::pi) * (s.in + s.out);
}

double fairingSteadySpeed(double length, const FairingShape& s) {
  double v = fairingVirtualFrames(s);
  return v > 0 ? length / v : 0.0;
}

std::vector<double> fairingOffsets(double length, const FairingShape& s) {
  std::vector<double> out;
  if (s.frames() <= 0 || s.in < 0 || s.steady < 0 || s.out < 0) return out;
  const double pi = std::numbers::pi;
  const double speed = fairingSteadySpeed(length, s);
  // Over a fairing of n frames the quarter-circle projection covers 2n/π frames'
  // worth at the steady speed; (3.4a) with that amplitude ends at the steady speed.
  const double inLength = speed * 2.0 * s.in / pi;
  const double outLength = speed * 2.0 * s.out / pi;
  out.reserve(s.frames());
  for (int k = 1; k <= s.in; ++k) out.push_back(inLength * (1.0 - std::cos(pi * k / (2.0 * s.in))));
  for (int k = 1; k <= s.steady; ++k) out.push_back(inLength + speed * k);
  const double outStart = inLength + speed * s.steady;
  for (int k = 1; k <= s.out; ++k)
    out.push_back(outStart + outLength * std::sin(pi * k / (2.0 * s.out)));  // (3.4b)
  return out;
}

}  // namespace ctl
