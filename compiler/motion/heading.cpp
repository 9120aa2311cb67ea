#include "compiler/motion/heading.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace ctl {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

}  // namespace

glm::dvec3 headingDirection(double degrees) {
  double r = degrees * kDegToRad;
  return {std::sin(r), 0.0, std::cos(r)};  // SPEC §12: 0 = +z, 90 = +x
}

double normaliseHeading(double degrees) {
  double a = std::fmod(degrees, 360.0);
  if (a < 0) a += 360.0;
  return a >= 360.0 ? 0.0 : a;  // −1e-18 + 360 rounds to 360
}

double normaliseTurn(double degrees) {
  double a = normaliseHeading(degrees);
  return a > 180.0 ? a - 360.0 : a;
}

double unwrapNear(double degrees, double reference) {
  double d = normaliseHeading(degrees - reference);  // [0, 360)
  return reference + (d > 180.0 ? d - 360.0 : d);
}

std::optional<double> headingOf(glm::dvec2 d) {
  if (d.x == 0.0 && d.y == 0.0) return std::nullopt;
  return normaliseHeading(std::atan2(d.x, d.y) / kDegToRad);  // atan2(x, z): 0 at +z
}

std::optional<double> headingToward(glm::dvec2 fromXZ, glm::dvec2 atXZ) {
  return headingOf(atXZ - fromXZ);
}

Series revolve(double start, double angle, Turn direction, int frames, Interp kind) {
  if (!(angle >= 0.0)) {
    Series out;
    out.error = fmt::format(
        "a revolve turns through a non-negative angle (got {}°); give the direction instead",
        angle);
    return out;
  }
  double end = start + (direction == Turn::Clockwise ? angle : -angle);
  return inbetweens(kind, start, end, frames);
}

Series pan(double start, double end, int frames, PanWay way, Interp kind) {
  double delta = way == PanWay::Shortest ? normaliseTurn(end - start) : end - start;
  return inbetweens(kind, start, start + delta, frames);
}

}  // namespace ctl
