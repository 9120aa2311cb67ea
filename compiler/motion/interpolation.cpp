#include "compiler/motion/interpolation.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace ctl {

std::string_view interpName(Interp kind) {
  switch (kind) {
    case Interp::Linear:
      return "linear";
    case Interp::Faired:
      return "faired";
    case Interp::Constant:
      return "constant";
    case Interp::Accelerate:
      return "accelerate";
    case Interp::Decelerate:
      return "decelerate";
  }
  return "linear";
}

double ease(Interp kind, double t) {
  using std::numbers::pi;
  // The ends are exact (cos π/2 is not 0 in floating point), so keys meet their values.
  if (!(t > 0.0)) return 0.0;
  if (t >= 1.0) return 1.0;
  switch (kind) {
    case Interp::Linear:
      return t;
    case Interp::Faired:
      return (1.0 - std::cos(pi * t)) / 2.0;  // (3.4a) over [0,π]
    case Interp::Constant:
      return 0.0;  // §4.2.1: hold the start value until the key
    case Interp::Accelerate:
      return 1.0 - std::cos(pi / 2.0 * t);  // (3.4a) over [0,π/2]
    case Interp::Decelerate:
      return std::sin(pi / 2.0 * t);  // (3.4b)
  }
  return t;
}

double value(Interp kind, double start, double end, double t) {
  // The ends are returned exactly, so a chain of keys joins without rounding drift.
  if (!(t > 0.0)) return start;
  if (t >= 1.0) return end;
  return start + (end - start) * ease(kind, t);
}

Series inbetweens(Interp kind, double start, double end, int frames) {
  Series out;
  if (frames < 0) {
    out.error = fmt::format("a key cannot end before it starts ({} frames)", frames);
    return out;
  }
  if (frames == 0) {
    out.values = {end};  // §4.2: a single frame location takes the value
    return out;
  }
  out.values.reserve(static_cast<size_t>(frames) + 1);
  for (int i = 0; i <= frames; ++i)
    out.values.push_back(value(kind, start, end, static_cast<double>(i) / frames));
  return out;
}

}  // namespace ctl
