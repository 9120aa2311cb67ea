#include "compiler/motion/track.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace ctl {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

bool finite(glm::dvec2 p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

// d clamped to [0, length]; NaN counts as 0.
double clampDistance(const Track& t, double d) {
  const double length = trackLength(t);
  if (!(d > 0.0)) return 0.0;
  return d < length ? d : length;
}

// The first non-finite point, if any.
std::optional<TrackError> checkFinite(std::span<const glm::dvec2> points) {
  for (size_t i = 0; i < points.size(); ++i)
    if (!finite(points[i]))
      return TrackError{"point has a coordinate that is not a finite number", i};
  return std::nullopt;
}

TrackError tooFew(const char* what, size_t need, size_t got) {
  return TrackError{fmt::format("{} needs at least {} distinct points, got {}", what, need, got),
                    std::nullopt};
}

// §3.3.1: the arc length is the sum of the evaluated polyline's line segments.
Outcome<Track> finish(TrackKind kind, std::vector<glm::dvec2> points) {
  Track t;
  t.kind = kind;
  t.cumulative.reserve(points.size());
  t.cumulative.push_back(0.0);
  for (size_t i = 1; i < points.size(); ++i)
    t.cumulative.push_back(t.cumulative.back() + glm::distance(points[i - 1], points[i]));
  if (points.size() < 2 || !(t.cumulative.back() > 0.0) || !std::isfinite(t.cumulative.back()))
    return TrackError{"track has no length", std::nullopt};
  t.closed = points.front() == points.back();
  t.points = std::move(points);
  return t;
}

double segmentLength(const Track& t, size_t i) {
  return glm::distance(t.points[i], t.points[i + 1]);
}

}  // namespace

Outcome<Track> polylineTrack(std::span<const glm::dvec2> input, bool closed) {
  if (auto e = checkFinite(input)) return *e;
  std::vector<glm::dvec2> p(input.begin(), input.end());
  if (closed && p.size() > 2 && p.back() == p.front()) p.pop_back();  // already closed
  if (p.size() < 2) return tooFew("a straight-line track", 2, p.size());
  for (size_t i = 1; i < p.size(); ++i)
    if (p[i] == p[i - 1])
      return TrackError{
          "point repeats the one before it; a track cannot stand still (use a "
          "hold segment)",
          i};
  if (closed) p.push_back(p.front());  // §3.2: the segment from last back to first
  return finish(TrackKind::Polyline, std::move(p));
}

Outcome<Track> circleTrack(const CircleSpec& c) {
  if (!finite(c.centre) || !std::isfinite(c.startDeg))
    return TrackError{"circle centre and start angle must be finite numbers", std::nullopt};
  if (!(c.radius > 0.0) || !std::isfinite(c.radius))
    return TrackError{fmt::format("circle radius must be positive, got {}", c.radius),
                      std::nullopt};
  if (!(c.sweepDeg > 0.0 && c.sweepDeg <= 360.0))
    return TrackError{fmt::format("circle sweep must be in (0, 360] degrees, got {}", c.sweepDeg),
                      std::nullopt};
  if (c.resolution < 3 || c.resolution > kMaxCircleResolution)
    return TrackError{fmt::format("circle resolution must be 3 to {} points, got {}",
                                  kMaxCircleResolution, c.resolution),
                      std::nullopt};
  // Heading convention (SPEC §12): clockwise seen from above is increasing θ.
  const double sign = c.direction == Turn::Clockwise ? 1.0 : -1.0;
  std::vector<glm::dvec2> p;
  p.reserve(static_cast<size_t>(c.resolution) + 1);
  for (int k = 0; k <= c.resolution; ++k) {
    const double deg = c.startDeg + sign * c.sweepDeg * k / c.resolution;
    p.push_back(c.centre +
                c.radius * glm::dvec2(std::sin(deg * kDegToRad), std::cos(deg * kDegToRad)));
  }
  if (c.sweepDeg == 360.0) p.back() = p.front();  // the full circle closes exactly
  auto t = finish(TrackKind::Circle, std::move(p));
  if (t) t->resolution = c.resolution;
  return t;
}

Outcome<Track> freehandTrack(std::span<const glm::dvec2> input) {
  if (auto e = checkFinite(input)) return *e;
  std::vector<glm::dvec2> p;
  p.reserve(input.size());
  for (const auto& q : input)
    if (p.empty() || q != p.back()) p.push_back(q);  // a pause of the pen is no motion
  if (p.size() < 2) return tooFew("a freehand track", 2, p.size());
  return finish(TrackKind::Freehand, std::move(p));
}

Outcome<Track> splineTrack(std::span<const glm::dvec2> points, bool closed, int resolution,
                           std::span<const VertexMove> moves) {
  auto s = interpolateBSpline(points, closed);
  if (!s) return s.error();
  for (size_t i = 0; i < moves.size(); ++i) {
    s = moveVertex(std::move(*s), moves[i].index, moves[i].position);
    if (!s) return TrackError{s.error().message, i};  // locate the offending move
  }
  return splineTrack(*s, resolution);
}

Outcome<Track> splineTrack(const ctl::BSpline& spline, int resolution) {
  if (resolution < 1 || resolution > kMaxSplineResolution)
    return TrackError{fmt::format("B-spline resolution must be 1 to {} points per segment, got {}",
                                  kMaxSplineResolution, resolution),
                      std::nullopt};
  if (segmentCount(spline) == 0) return TrackError{"B-spline has no segments", std::nullopt};
  auto t = finish(TrackKind::BSpline, evaluateBSpline(spline, resolution));
  if (!t) return t;
  t->spline = spline;
  t->resolution = resolution;
  return t;
}

double trackLength(const Track& t) {
  return t.cumulative.empty() ? 0.0 : t.cumulative.back();
}

double distanceAtFraction(const Track& t, double fraction) {
  if (!(fraction > 0.0)) return 0.0;
  if (fraction >= 1.0) return trackLength(t);
  return fraction * trackLength(t);
}

// §3.3.1: subtract every whole line segment d engulfs, the residue r lies on the next.
// cumulative[i] is the sum of the segments before point i, so the engulfed ones are those
// with cumulative[i + 1] <= d; a zero-length segment is always engulfed.
TrackLocation locate(const Track& t, double d) {
  if (t.points.size() < 2 || t.cumulative.size() != t.points.size()) return {};
  d = clampDistance(t, d);
  const size_t last = t.points.size() - 2;
  auto it = std::upper_bound(t.cumulative.begin(), t.cumulative.end(), d);
  size_t i = static_cast<size_t>(it - t.cumulative.begin()) - 1;  // cumulative[0] = 0 <= d
  i = std::min(i, last);
  return {i, d - t.cumulative[i]};
}

glm::dvec2 pointAt(const Track& t, double d) {
  if (t.points.empty()) return glm::dvec2(0.0);
  if (t.points.size() < 2) return t.points.front();
  const TrackLocation loc = locate(t, d);
  const glm::dvec2 a = t.points[loc.segment], b = t.points[loc.segment + 1];
  const double len = segmentLength(t, loc.segment);
  if (len == 0.0) return a;
  if (loc.residue >= len) return b;
  return a + (b - a) * (loc.residue / len);  // the residue placed along the segment
}

TrackTangent tangentAt(const Track& t, double d) {
  if (t.points.size() < 2) return {};
  const size_t segs = t.points.size() - 1;
  size_t i = locate(t, d).segment;
  // A collapsed segment (zero length, up to rounding) has no direction of its own: use
  // the next real one, else the previous.
  const double tiny = 1e-12 * (1.0 + trackLength(t));
  const auto collapsed = [&](size_t k) { return segmentLength(t, k) <= tiny; };
  size_t j = i;
  while (j < segs && collapsed(j)) ++j;
  if (j == segs) {
    j = i;
    while (j > 0 && collapsed(j)) --j;
  }
  const double len = segmentLength(t, j);
  if (len == 0.0) return {};
  const glm::dvec2 dir = (t.points[j + 1] - t.points[j]) / len;
  return {dir, headingDegrees(dir)};
}

TrackNearest nearestOnTrack(const Track& t, glm::dvec2 p, double from) {
  if (t.points.empty()) return {};
  if (t.points.size() < 2) return {0.0, t.points.front(), glm::distance(p, t.points.front())};
  from = clampDistance(t, from);
  const TrackLocation start = locate(t, from);
  // Ties within rounding go to the first candidate along the track.
  const double tie = 1e-12 * (1.0 + trackLength(t));
  TrackNearest best;
  bool have = false;
  for (size_t i = start.segment; i + 1 < t.points.size(); ++i) {
    const glm::dvec2 a = t.points[i], b = t.points[i + 1];
    const double len = segmentLength(t, i);
    const double lo = i == start.segment && len > 0.0 ? std::min(start.residue / len, 1.0) : 0.0;
    double u = len > 0.0 ? glm::dot(p - a, b - a) / (len * len) : 0.0;
    u = std::clamp(u, lo, 1.0);
    const bool atStart = i == start.segment && u == lo;
    const glm::dvec2 q = u >= 1.0 ? b : (atStart ? pointAt(t, from) : a + u * (b - a));
    const double along =
        u >= 1.0 ? t.cumulative[i + 1] : (atStart ? from : t.cumulative[i] + u * len);
    const double off = glm::distance(p, q);
    if (!have || off < best.offset - tie) {
      best = {along, q, off};
      have = true;
    }
  }
  return best;
}

double headingDegrees(glm::dvec2 direction) {
  if (direction.x == 0.0 && direction.y == 0.0) return 0.0;
  const double deg = std::atan2(direction.x, direction.y) / kDegToRad;  // θ from +z toward +x
  return deg <= -180.0 ? deg + 360.0 : deg;
}

glm::dvec2 groundDirection(double degrees) {
  return {std::sin(degrees * kDegToRad), std::cos(degrees * kDegToRad)};
}

}  // namespace ctl
