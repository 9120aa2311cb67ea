// Interpolating uniform cubic B-spline in the ground plane (§3.2.1, §3.2.2; Barsky and
// Greenberg 1980). The control vertices are solved so the curve passes through the
// animator's points; they may then be moved one at a time (§3.2.3), which changes only
// the segments that vertex influences. Points are xz: glm::dvec2 with .x = x, .y = z.
//
// Segment i, t in [0,1], uses four consecutive vertices W0..W3 (Foley and van Dam's M):
//   Q(t) = [(1-t)^3 W0 + (3t^3 - 6t^2 + 4) W1 + (-3t^3 + 3t^2 + 3t + 1) W2 + t^3 W3] / 6
// so Q(0) = (W0 + 4 W1 + W2) / 6 and joints are C2 by construction.
//
// Open, points P0..Pn (n >= 1): n segments, n + 3 vertices V0..V(n+2); segment i uses
//   V(i)..V(i+3) and runs from P(i) to P(i+1). End conditions: natural (zero second
//   derivative) at both ends, which fixes V1 = P0 and V(n+1) = Pn and makes the phantom
//   ends V0 = 2 P0 - V2 and V(n+2) = 2 Pn - Vn; the interior V2..Vn solve the tridiagonal
//   system V(k) + 4 V(k+1) + V(k+2) = 6 P(k), k = 1..n-1.
// Closed, points P0..P(m-1) (m >= 3): m segments (the last runs from P(m-1) back to P0,
//   §3.2.2), m vertices taken cyclically; vertex j sits opposite P(j) and segment i uses
//   V(i-1)..V(i+2). The cyclic system V(j-1) + 4 V(j) + V(j+1) = 6 P(j) makes the curve C2
//   across the seam too.
#pragma once

#include <array>
#include <cstddef>
#include <glm/vec2.hpp>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace ctl {

// Why a track (or spline) could not be built, phrased for a diagnostic; `index` is the
// offending input point or control vertex (0-based), so the caller can point at it.
struct TrackError {
  std::string message;
  std::optional<size_t> index;
};

// A value, or the TrackError saying why there is none.
template <class T>
class Outcome {
 public:
  Outcome(T value) : value_(std::move(value)) {}  // implicit: `return track;`
  Outcome(TrackError error) : error_(std::move(error)) {}
  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  const T& operator*() const& { return *value_; }
  T& operator*() & { return *value_; }
  T&& operator*() && { return std::move(*value_); }
  const T* operator->() const { return &*value_; }
  T* operator->() { return &*value_; }
  const TrackError& error() const { return error_; }

 private:
  std::optional<T> value_;
  TrackError error_;
};

struct BSpline {
  bool closed = false;
  std::vector<glm::dvec2> points;    // the interpolated data points P, as given
  std::vector<glm::dvec2> vertices;  // control vertices V: solved, then maybe moved
};

// Points per segment unless the track says otherwise (§3.2.2: "ten coordinates").
inline constexpr int kDefaultSplineResolution = 10;
inline constexpr int kMaxSplineResolution = 10000;

// Solves the spline through `points` (§3.2.2). Fails on fewer than 2 points (3 closed),
// a non-finite coordinate, or a point equal to the one before it (closed: a last point
// equal to the first is dropped, the seam segment closes the curve anyway).
Outcome<BSpline> interpolateBSpline(std::span<const glm::dvec2> points, bool closed);

size_t segmentCount(const BSpline& s);
// Indices into s.vertices of the four vertices segment `segment` uses, in order.
std::array<size_t, 4> segmentVertices(const BSpline& s, size_t segment);
// The segments control vertex `vertex` influences, ascending: up to 4, fewer at an open
// end or on a 3-point closed curve (§3.2.3 local control; the thesis says "the two cubic
// segments", but a uniform cubic vertex weighs on four).
std::vector<size_t> influencedSegments(const BSpline& s, size_t vertex);

// Position and derivatives (order 0..3, with respect to t) of a segment at t in [0,1].
glm::dvec2 evaluateSegment(const BSpline& s, size_t segment, double t);
glm::dvec2 segmentDerivative(const BSpline& s, size_t segment, double t, int order);

// Moves control vertex `vertex` to `position` (§3.2.3); the data points stay as given.
Outcome<BSpline> moveVertex(BSpline s, size_t vertex, glm::dvec2 position);

// The `resolution` + 1 points of one segment at t = k / resolution, k = 0..resolution;
// the last is computed as the start of the next segment when there is one (see below).
std::vector<glm::dvec2> segmentPoints(const BSpline& s, size_t segment, int resolution);
// The whole curve as a polyline: segment i occupies points [i * res, (i + 1) * res],
// sharing its end points with its neighbours; a joint is always computed as the start of
// the next segment, so a closed curve ends exactly on its first point.
std::vector<glm::dvec2> evaluateBSpline(const BSpline& s, int resolution);
// Recomputes only `segments` of a polyline made by evaluateBSpline with the same
// resolution (§3.2.3: only the influenced segments are redrawn). False, and nothing
// changed, if the polyline does not have that shape.
bool reevaluateSegments(const BSpline& s, int resolution, std::span<const size_t> segments,
                        std::vector<glm::dvec2>& polyline);

// Thomas algorithm: sub[i] x[i-1] + diag[i] x[i] + super[i] x[i+1] = rhs[i] (sub[0] and
// super[n-1] unused). Empty on a zero pivot; no pivoting, meant for diagonally dominant
// systems such as the spline's (1 4 1).
std::optional<std::vector<glm::dvec2>> solveTridiagonal(std::span<const double> sub,
                                                        std::span<const double> diag,
                                                        std::span<const double> super,
                                                        std::span<const glm::dvec2> rhs);
// The cyclic system: as above plus `upper` at (0, n-1) and `lower` at (n-1, 0), n >= 3,
// solved by Sherman-Morrison on top of the Thomas algorithm. Empty when singular.
std::optional<std::vector<glm::dvec2>> solveCyclicTridiagonal(std::span<const double> sub,
                                                              std::span<const double> diag,
                                                              std::span<const double> super,
                                                              double upper, double lower,
                                                              std::span<const glm::dvec2> rhs);

}  // namespace ctl
