// Heading: the angle of an object in the ground plane from its default direction (§4.2.2).
// Convention (SPEC §12), used everywhere: θ in degrees, direction (sin θ, 0, cos θ); θ = 0 is
// +z (a camera's default, §4.2.2 (i)), θ = 90 is +x. Positive θ turns +z toward +x, which is
// clockwise seen from above in this left-handed, y-up world.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>

#include "compiler/motion/interpolation.h"

namespace ctl {

// Unit direction in the ground plane: (sin θ, 0, cos θ).
glm::dvec3 headingDirection(double degrees);

// An angle in [0, 360).
double normaliseHeading(double degrees);
// An angle in (−180, 180].
double normaliseTurn(double degrees);
// The angle equal to `degrees` modulo 360 that is nearest to `reference` (ties go up). Keeps a
// per-frame series continuous (no 359 → 0 jump) when it is made frame by frame.
double unwrapNear(double degrees, double reference);

// Heading of an xz direction (x, z) in [0, 360); none for the zero vector. The "tangent" option
// of §4.2.2 is the heading of the path's tangent, plus the user's fixed offset.
std::optional<double> headingOf(glm::dvec2 directionXZ);
// §4.2.2 "point": the heading that aims from `fromXZ` at the xz point `atXZ`, in [0, 360);
// none when the two coincide (the caller keeps the previous heading). A point at +x is 90°.
std::optional<double> headingToward(glm::dvec2 fromXZ, glm::dvec2 atXZ);

enum class Turn { Clockwise, Anticlockwise };  // seen from above: + and − θ

// §4.2.2 "revolve": turn through `angle` degrees (≥ 0; several turns allowed) in the given
// direction over `frames` frames, interpolated with `kind`. frames + 1 headings starting at
// `start`, not normalised (a 720° revolve climbs to start + 720): normalise for display.
// Errors: negative angle, negative frames.
Series revolve(double start, double angle, Turn direction, int frames,
               Interp kind = Interp::Linear);

enum class PanWay {
  Shortest,  // the smaller of the two turns; exactly 180° goes clockwise
  AsWritten  // the literal difference end − start: 10 → 350 turns 340° clockwise
};

// §4.2.2 "pan": interpolate from heading `start` to heading `end` over `frames` frames (faired by
// default). frames + 1 headings starting at `start`, not normalised. Error: negative frames.
Series pan(double start, double end, int frames, PanWay way = PanWay::Shortest,
           Interp kind = Interp::Faired);

}  // namespace ctl
