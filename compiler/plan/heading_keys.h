// Heading keys (§4.2.2): the angle of a camera, cast member or spot light in the ground
// plane, by one of six modes — fixed, pan, revolve, point, track, tangent. Pan and revolve
// interpolate from the start value (SPEC §7); fixed, point, track and tangent decide each
// frame themselves from where things are. Angles follow SPEC §12 (compiler/motion/heading.h) and
// are kept continuous from frame to frame (no 359 → 0 jump).
#pragma once

#include <functional>
#include <glm/vec2.hpp>
#include <optional>
#include <string>

#include "compiler/plan/keyframes.h"
#include "compiler/sema/program.h"

namespace ctl {

// What the modes need to know about the scene, frame by frame.
struct HeadingContext {
  // The object's own planned xz location.
  std::function<glm::dvec2(int frame)> position;
  // A cast member's planned xz location ("track"); none when it has no such member.
  std::function<std::optional<glm::dvec2>(const std::string& cast, int frame)> target;
  // The heading of the object's path tangent ("tangent"); none when it has no path.
  std::function<std::optional<double>(int frame)> tangent;
};

// Pan is faired unless the key names a curve (a camera pan eases in and out, §4.2.3's
// reasoning for zooms); revolve is linear unless it names one (a steady turn).
KeyValues headingKey(const decl::Key& key, double start, const HeadingContext& context);

}  // namespace ctl
