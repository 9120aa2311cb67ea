#include "compiler/plan/effects_plan.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "compiler/motion/anticipation.h"
#include "compiler/motion/interpolation.h"
#include "compiler/motion/stagger.h"
#include "table/rotation.h"

namespace ctl {

FrameEffects::FrameEffects(size_t frames)
    : offset(frames, glm::dvec3(0.0)), rotation(frames, glm::dmat3(1.0)), effects(frames) {}

FrameEffects windOn(const std::vector<decl::Wind>& winds, double mass, int first, int last,
                    bool& limited) {
  size_t n = size_t(std::max(0, last - first + 1));
  FrameEffects out(n);
  limited = false;
  for (const auto& w : winds) {
    WindSettings settings;
    if (w.ramp) settings.rampFrames = w.ramp->frames;
    if (w.scale) settings.scale = *w.scale;
    WindEffect e = windEffect(Wind{w.force, w.from}, mass, settings);
    if (!e.ok() || !e.affected) continue;  // §5.3.2: S below the mass, or immune
    limited |= e.tiltLimited;
    int a = w.frames ? w.frames->first : first;
    int b = w.frames ? w.frames->last : last;
    WindFrame atEnd = windAt(e, b - a);
    glm::dvec2 d = e.downwind;
    std::string what = fmt::format("wind force {}", w.force);
    for (size_t i = 0; i < n; ++i) {
      int f = first + int(i);
      if (f < a) continue;
      WindFrame wf;
      if (f <= b) {
        wf = windAt(e, f - a);
      } else {  // after the gust: blown there, easing back upright
        wf.offset = atEnd.offset;
        double t = e.rampFrames > 0 ? double(f - b) / e.rampFrames : 1.0;
        wf.tilt = value(Interp::Faired, atEnd.tilt, 0.0, t);
      }
      out.offset[i] += glm::dvec3(wf.offset.x, 0.0, wf.offset.y);
      // §5.3.2: the wind matrix tilts the object's up axis toward downwind.
      out.rotation[i] = axisRotation({d.y, 0.0, -d.x}, wf.tilt) * out.rotation[i];
      if (f <= b || wf.tilt != 0.0 || wf.offset != glm::dvec2(0.0))
        out.effects[i].push_back({what, w.range});
    }
  }
  return out;
}

FrameEffects staggersOf(const decl::Object& o, int first, int last, Diagnostics& diags) {
  size_t n = size_t(std::max(0, last - first + 1));
  FrameEffects out(n);
  for (const auto& s : o.staggers) {
    Stagger spec;
    spec.startFrame = s.frames.first;
    spec.endFrame = s.frames.last;
    spec.swings = s.swings;
    spec.amplitude = s.angle;
    spec.decay = s.exponential ? StaggerDecay::Exponential : StaggerDecay::Linear;
    StaggerPlan p = stagger(spec);
    if (!p.ok()) {
      diags.error(s.range, p.error, DiagCode::BadStagger);
      continue;
    }
    glm::dvec3 axis(s.axis[0], s.axis[1], s.axis[2]);
    for (size_t k = 0; k < p.angles.size(); ++k) {
      int i = s.frames.first + int(k) - first;
      if (i < 0 || i >= int(n)) continue;
      out.rotation[size_t(i)] = out.rotation[size_t(i)] * axisRotation(axis, p.angles[k]);
      out.effects[size_t(i)].push_back({s.view ? "stagger view" : "stagger", s.range});
    }
  }
  return out;
}

glm::dvec3 motionDirection(const std::vector<glm::dvec3>& pos, size_t i) {
  constexpr double kStill = 1e-12;
  if (i > 0 && glm::length(pos[i] - pos[i - 1]) > kStill) return pos[i] - pos[i - 1];
  if (i + 1 < pos.size() && glm::length(pos[i + 1] - pos[i]) > kStill) return pos[i + 1] - pos[i];
  for (size_t j = std::min(i, pos.size() - 1); j > 0; --j)
    if (glm::length(pos[j] - pos[j - 1]) > kStill) return pos[j] - pos[j - 1];
  return {0, 1, 0};
}

FrameEffects anticipationsOf(const decl::Object& o, const std::vector<glm::dvec3>& own, int first,
                             Diagnostics& diags) {
  FrameEffects out(own.size());
  for (const auto& an : o.anticipations) {
    int b = an.frames.last - first;
    // The coming motion: the first step after frame b that moves.
    glm::dvec3 dir(0.0);
    for (size_t j = size_t(std::max(0, b)); j + 1 < own.size(); ++j)
      if (glm::length(own[j + 1] - own[j]) > 1e-12) {
        dir = own[j + 1] - own[j];
        break;
      }
    if (glm::length(dir) == 0.0) {
      diags.error(an.range,
                  fmt::format("'{}' does not move after frame {}: an anticipation winds up for a "
                              "coming motion",
                              o.name, an.frames.last),
                  DiagCode::BadAnticipation);
      continue;
    }
    AnticipationPath p = anticipationOffsets(dir, an.distance, an.frames.last - an.frames.first);
    if (!p.ok()) {
      diags.error(an.range, p.error, DiagCode::BadAnticipation);
      continue;
    }
    for (size_t k = 0; k < p.offsets.size(); ++k) {
      int i = an.frames.first + int(k) - first;
      if (i < 0 || i >= int(own.size())) continue;
      out.offset[size_t(i)] += p.offsets[k];
      out.effects[size_t(i)].push_back({"anticipation", an.range});
    }
  }
  return out;
}

}  // namespace ctl
