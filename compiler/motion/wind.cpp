#include "compiler/motion/wind.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <numbers>

#include "compiler/motion/heading.h"
#include "compiler/motion/interpolation.h"

namespace ctl {
namespace {

bool validForce(int force) {
  return force >= 0 && force <= kBeaufortMax;
}

std::string settingsError(const WindSettings& s) {
  if (!(s.scale >= 0.0) || !std::isfinite(s.scale))
    return fmt::format("the wind scale must be a finite value ≥ 0 (got {})", s.scale);
  if (!(s.tiltGain >= 0.0) || !std::isfinite(s.tiltGain))
    return fmt::format("the wind tilt gain must be a finite value ≥ 0 (got {})", s.tiltGain);
  if (!(s.tiltLimit > 0.0 && s.tiltLimit <= 180.0))
    return fmt::format("the wind tilt limit must be in (0°, 180°] (got {})", s.tiltLimit);
  if (s.rampFrames < 0)
    return fmt::format("the wind tilt frames cannot be negative (got {})", s.rampFrames);
  if (!std::isfinite(s.initialSpeed))
    return fmt::format("the wind drift speed must be finite (got {})", s.initialSpeed);
  return "";
}

}  // namespace

std::optional<int> windStrength(int force) {
  if (!validForce(force)) return std::nullopt;
  return (1 << force) - 1;  // §5.3.2 (*): S = 2^B − 1
}

std::optional<int> windRampFrames(int force) {
  if (!validForce(force)) return std::nullopt;
  return 2 * (13 - force);  // §5.3.2: number of interpolation frames = 2(13 − B)
}

bool windMoves(int strength, double mass) {
  // §5.3.2: S less than the mass means no noticeable effect; mass > 4095 is immune.
  return mass > 0.0 && mass <= kWindImmuneMass && mass <= strength;
}

glm::dvec2 downwindOf(const Wind& wind) {
  glm::dvec3 d = headingDirection(wind.from + 180.0);
  return {d.x, d.z};
}

WindEffect windEffect(const Wind& wind, double mass, const WindSettings& settings) {
  WindEffect e;
  if (!validForce(wind.force)) {
    e.error = fmt::format("wind force must be a Beaufort number 0..12 (got {})", wind.force);
  } else if (!(mass > 0.0) || !std::isfinite(mass)) {
    e.error = fmt::format("mass must be a finite value > 0 (got {})", mass);
  } else if (!std::isfinite(wind.from)) {
    e.error = "the wind direction must be finite";
  } else {
    e.error = settingsError(settings);
  }
  if (!e.ok()) return e;

  e.strength = *windStrength(wind.force);
  e.rampFrames = settings.rampFrames > 0 ? settings.rampFrames : *windRampFrames(wind.force);
  e.downwind = downwindOf(wind);
  e.immune = mass > kWindImmuneMass;
  e.affected = windMoves(e.strength, mass);
  if (!e.affected) return e;

  double tilt = settings.tiltGain * e.strength / mass;  // §5.3.2: k × strength / mass
  e.tiltLimited = tilt > settings.tiltLimit;
  e.maxTilt = std::min(tilt, settings.tiltLimit);
  e.acceleration = settings.scale * e.strength / mass;  // Newton: a = F/m, F = scale·S
  e.initialSpeed = settings.initialSpeed;
  return e;
}

WindFrame windAt(const WindEffect& e, int k) {
  WindFrame f;
  if (!e.ok() || !e.affected || k <= 0) return f;
  // §5.3.2: the tilt is interpolated with (3.4a) "so that the motion is faired".
  double t = e.rampFrames > 0 ? static_cast<double>(k) / e.rampFrames : 1.0;
  f.tilt = value(Interp::Faired, 0.0, e.maxTilt, t);
  double kt = static_cast<double>(k);
  double s = e.initialSpeed * kt + 0.5 * e.acceleration * kt * kt;  // (3.4h)
  f.offset = s * e.downwind;
  return f;
}

std::vector<WindFrame> windFrames(const WindEffect& e, int count) {
  std::vector<WindFrame> out;
  if (!e.ok() || count <= 0) return out;
  out.reserve(static_cast<size_t>(count));
  for (int k = 0; k < count; ++k) out.push_back(windAt(e, k));
  return out;
}

glm::dmat4 windMatrix(const WindFrame& frame, glm::dvec2 downwind, glm::dvec3 pivot) {
  // Rotation about k = up × d (unit, horizontal): it takes up to cos(t)·up + sin(t)·d.
  // R = cos t·I + sin t·[k]× + (1 − cos t)·k kᵀ, written out so no handedness is assumed.
  double len = std::hypot(downwind.x, downwind.y);
  glm::dvec3 d = len > 0.0 ? glm::dvec3(downwind.x / len, 0.0, downwind.y / len) : glm::dvec3(0);
  glm::dvec3 k(d.z, 0.0, -d.x);
  double t = frame.tilt * std::numbers::pi / 180.0;
  double c = std::cos(t), s = std::sin(t);
  glm::dmat3 r(c);        // column-major: r[col][row]
  glm::dmat3 cross(0.0);  // [k]×, so cross * v = k × v
  cross[1][0] = -k.z;
  cross[2][0] = k.y;
  cross[0][1] = k.z;
  cross[2][1] = -k.x;
  cross[0][2] = -k.y;
  cross[1][2] = k.x;
  r += s * cross + (1.0 - c) * glm::outerProduct(k, k);

  glm::dmat4 m(r);
  glm::dvec3 moved = pivot + glm::dvec3(frame.offset.x, 0.0, frame.offset.y);
  // p ↦ moved + R(p − pivot)
  glm::dvec3 tr = moved - r * pivot;
  m[3] = glm::dvec4(tr, 1.0);
  return m;
}

}  // namespace ctl
