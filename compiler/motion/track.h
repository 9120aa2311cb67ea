// A track: the spatial definition of a motion path in the ground plane (§3.2). Every kind
// (straight lines, circle, freehand, B-spline) becomes one polyline of evaluated xz
// points, traversed in drawing order (§3.3.1); arc length, frame locations, nearest
// points and tangents all come from that polyline. Points are glm::dvec2, .x = x, .y = z.
//
// Headings follow SPEC §12: direction (sin θ, cos θ) in xz, θ in degrees, 0 = +z, positive
// turns +z toward +x (clockwise seen from above). Reported headings lie in (-180, 180].
#pragma once

#include <cstddef>
#include <glm/vec2.hpp>
#include <optional>
#include <span>
#include <vector>

#include "compiler/motion/bspline.h"
#include "compiler/motion/heading.h"

namespace ctl {

enum class TrackKind { Polyline, Circle, Freehand, BSpline };
// Turn (clockwise / anticlockwise seen from above) comes from heading.h.

struct Track {
  TrackKind kind = TrackKind::Polyline;
  bool closed = false;  // ends exactly where it starts
  // Evaluated points in drawing order, >= 2; consecutive points are distinct except where a
  // moved control vertex collapsed part of a B-spline (such pieces are skipped).
  std::vector<glm::dvec2> points;
  std::vector<double> cumulative;  // cumulative[i]: arc length from points[0] to points[i]
  // B-spline tracks only: the solved (and moved) vertices, for the plan view and edits;
  // spline segment i is points[i * resolution .. (i + 1) * resolution].
  std::optional<ctl::BSpline> spline;
  int resolution = 0;  // B-spline: points per segment; circle: chords over the sweep
};

struct CircleSpec {
  glm::dvec2 centre{0.0};
  double radius = 0.0;
  double startDeg = 0.0;  // heading convention: start point = centre + r (sin θ, cos θ)
  Turn direction = Turn::Clockwise;
  double sweepDeg = 360.0;  // (0, 360]; 360 is the full, closed circle
  int resolution = 72;      // chords over the sweep, >= 3
};

inline constexpr int kDefaultCircleResolution = 72;
inline constexpr int kMaxCircleResolution = 100000;

// A control-vertex edit on a B-spline track (§3.2.3): vertex `index` (0-based, the
// numbering of BSpline::vertices) is moved to `position`.
struct VertexMove {
  size_t index = 0;
  glm::dvec2 position{0.0};
};

// Straight-line segments through the points (§3.2); `closed` adds the segment from the
// last point back to the first (a last point equal to the first is taken as that close).
// Fails on fewer than 2 points, non-finite coordinates, or a point repeating its predecessor.
Outcome<Track> polylineTrack(std::span<const glm::dvec2> points, bool closed = false);
// Fails on a radius that is not positive, a sweep outside (0, 360], a resolution below 3.
Outcome<Track> circleTrack(const CircleSpec& c);
// A dense drawn point list used as is, except that consecutive duplicates (a pen that
// paused) are dropped; fails when fewer than 2 distinct points remain.
Outcome<Track> freehandTrack(std::span<const glm::dvec2> points);
// Interpolating B-spline through the points (§3.2.2), `resolution` points per segment,
// then the vertex moves applied in order (§3.2.3). If a move fails (no such vertex, or a
// non-finite position) the error's index is the move's position in `moves`.
Outcome<Track> splineTrack(std::span<const glm::dvec2> points, bool closed,
                           int resolution = kDefaultSplineResolution,
                           std::span<const VertexMove> moves = {});
// A track from an already solved (perhaps edited) spline.
Outcome<Track> splineTrack(const ctl::BSpline& spline, int resolution = kDefaultSplineResolution);

// Total arc length of the evaluated polyline (§3.3.1).
double trackLength(const Track& t);
// Fraction of the track, clamped to [0, 1], as a distance along it.
double distanceAtFraction(const Track& t, double fraction);

// Where distance d along the track falls (§3.3.1): walk whole line segments while they
// can be engulfed, then the residue r lies on segment `segment` (points[segment] to
// points[segment + 1]). d is clamped to [0, length]; a d exactly on a joint lands at the
// start of the following segment (the end of the last at d = length).
struct TrackLocation {
  size_t segment = 0;
  double residue = 0.0;
};
TrackLocation locate(const Track& t, double d);
glm::dvec2 pointAt(const Track& t, double d);

// Direction of travel at distance d: the unit direction of the line segment d falls on
// (at a joint, the outgoing one) and its heading in degrees, (-180, 180].
struct TrackTangent {
  glm::dvec2 direction{0.0, 1.0};
  double headingDeg = 0.0;
};
TrackTangent tangentAt(const Track& t, double d);

// Nearest point of the track to p, considering only the part at or beyond distance
// `from` (the current frame location, for "up to" segment ends, §3.3.1). Points are
// projected onto the line segments, not just the evaluated points; on a tie the first
// along the track wins. `offset` is how far p is from the track.
struct TrackNearest {
  double distance = 0.0;  // along the track
  glm::dvec2 point{0.0};
  double offset = 0.0;
};
TrackNearest nearestOnTrack(const Track& t, glm::dvec2 p, double from = 0.0);

// Heading of a ground-plane direction, degrees in (-180, 180] (SPEC §12); 0 for a zero
// vector. And the unit direction of a heading.
double headingDegrees(glm::dvec2 direction);
glm::dvec2 groundDirection(double degrees);

}  // namespace ctl
